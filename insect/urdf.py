"""Generate ``urdf/stick_insect.urdf`` from :mod:`insect.parameters` with yourdfpy.

Run ``python -m stickinsect.insect.urdf`` (or ``stickinsect urdf``) after changing a
parameter; a test fails while the committed file and a fresh generation differ.

Link frames are the thesis's frames (3.3.1): the root link ``body`` is frame B at the
body's centre of mass; link ``<leg>_coxa`` is frame 1, ``<leg>_femur`` frame 2 and
``<leg>_tibia`` frame 3 of that leg; ``<leg>_foot`` is frame E at the tibia's tip. The
joints reproduce (A.2)-(A.5) with SPEC's offsets: joint 1 sits at the attachment point
with orientation ^B R_0 and turns about -z (A.3 is a rotation by -theta1), joint 2 is
offset l1 along x_1, rotated -90 deg about x_1 and turns about -z (A.4), joint 3 is
offset l2 along x_2 and turns about +z (A.5). The right legs mirror the left ones, so
every axis flips sign there and equal angles give mirror-image poses.
"""

from __future__ import annotations

import argparse
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from stickinsect.insect.parameters import DEFAULT_PARAMETERS, LEG_NAMES, InsectParameters, Segment
from stickinsect.insect.resources import stick_insect_urdf

# Large enough never to bind in the simulation (the controller's torques are ~1e-4 N m);
# Pinocchio reads effort and velocity limits, so they must not be left empty.
_EFFORT_LIMIT = 1.0
_VELOCITY_LIMIT = 100.0

_BODY_COLOUR = (0.45, 0.55, 0.25, 1.0)
_LEG_COLOURS = ((0.55, 0.45, 0.25, 1.0), (0.40, 0.50, 0.20, 1.0), (0.30, 0.40, 0.15, 1.0))


def _transform(
    rotation: np.ndarray | None = None, translation: Sequence[float] | np.ndarray = (0.0, 0.0, 0.0)
) -> np.ndarray:
    matrix = np.eye(4)
    if rotation is not None:
        matrix[:3, :3] = rotation
    matrix[:3, 3] = translation
    return matrix


def _rotation_x(angle: float) -> np.ndarray:
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


# A URDF cylinder lies along its z axis; our segments lie along x.
_CYLINDER_ALONG_X = np.array([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]])


def _segment_link(
    yourdfpy: Any, name: str, segment: Segment, colour: tuple[float, float, float, float], centred: bool
) -> Any:  # yourdfpy (an untyped module) and its Link
    """A link whose inertial and cylinder visual describe ``segment``.

    ``centred`` puts the segment's middle at the link origin (the body); otherwise the
    segment runs from the origin along +x (a leg segment, COM at l/2).
    """
    centre = np.zeros(3) if centred else segment.center_of_mass
    inertial = yourdfpy.Inertial(origin=_transform(translation=centre), mass=segment.mass, inertia=segment.inertia)
    visual = yourdfpy.Visual(
        name=f"{name}_visual",
        origin=_transform(_CYLINDER_ALONG_X, centre),
        geometry=yourdfpy.Geometry(cylinder=yourdfpy.Cylinder(radius=segment.radius, length=segment.length)),
        material=yourdfpy.Material(name=f"{name}_colour", color=yourdfpy.Color(rgba=np.array(colour))),
    )
    return yourdfpy.Link(name=name, inertial=inertial, visuals=[visual])


def build_urdf(parameters: InsectParameters = DEFAULT_PARAMETERS) -> Any:  # yourdfpy.URDF
    """The stick insect as a ``yourdfpy.URDF`` object."""
    import yourdfpy  # heavy (trimesh); only the generator needs it

    links = [_segment_link(yourdfpy, "body", parameters.body, _BODY_COLOUR, centred=True)]
    joints = []
    l1, l2, l3 = (segment.length for segment in parameters.segments)
    for leg, leg_name in enumerate(LEG_NAMES):
        side = parameters.side_sign(leg)
        names = [f"{leg_name}_{segment}" for segment in ("coxa", "femur", "tibia")]
        for name, segment, colour in zip(names, parameters.segments, _LEG_COLOURS, strict=True):
            links.append(_segment_link(yourdfpy, name, segment, colour, centred=False))
        origins = (
            _transform(parameters.leg_base_rotation(leg), parameters.attachment_point(leg)),
            _transform(_rotation_x(-side * np.pi / 2.0), (l1, 0.0, 0.0)),
            _transform(translation=(l2, 0.0, 0.0)),
        )
        axes = (-side, -side, side)
        parents = ("body", names[0], names[1])
        for k in range(3):
            joints.append(
                yourdfpy.Joint(
                    name=f"{leg_name}_joint{k + 1}",
                    type="revolute",
                    parent=parents[k],
                    child=names[k],
                    origin=origins[k],
                    axis=np.array([0.0, 0.0, axes[k]]),
                    limit=yourdfpy.Limit(
                        effort=_EFFORT_LIMIT,
                        velocity=_VELOCITY_LIMIT,
                        lower=parameters.joint_lower[k],
                        upper=parameters.joint_upper[k],
                    ),
                )
            )
        links.append(yourdfpy.Link(name=f"{leg_name}_foot"))
        joints.append(
            yourdfpy.Joint(
                name=f"{leg_name}_foot_joint",
                type="fixed",
                parent=names[2],
                child=f"{leg_name}_foot",
                origin=_transform(translation=(l3, 0.0, 0.0)),
            )
        )
    robot = yourdfpy.Robot(name="stick_insect", links=links, joints=joints)
    return yourdfpy.URDF(robot=robot, build_scene_graph=False, load_meshes=False)


def urdf_text(parameters: InsectParameters = DEFAULT_PARAMETERS) -> str:
    """The URDF as a string, exactly as :func:`write_urdf` writes it."""
    from lxml import etree

    tree = build_urdf(parameters).write_xml()
    return etree.tostring(tree, xml_declaration=True, pretty_print=True, encoding="utf-8").decode()


def write_urdf(path: Path | None = None, parameters: InsectParameters = DEFAULT_PARAMETERS) -> Path:
    """Write the URDF to ``path`` (default: ``urdf/stick_insect.urdf``) and return the path."""
    path = Path(path) if path is not None else stick_insect_urdf()
    path.write_text(urdf_text(parameters), encoding="utf-8")
    return path


def main(argv: list[str] | None = None) -> int:
    """``python -m stickinsect.insect.urdf``: write the URDF (``--output``, default the package's); exit code 0."""
    parser = argparse.ArgumentParser(
        prog="python -m stickinsect.insect.urdf", description="Generate the stick insect's URDF."
    )
    parser.add_argument("--output", type=Path, default=None, help="file to write")
    arguments = parser.parse_args(argv)
    print(write_urdf(arguments.output))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
