"""The insect's parameters: Table 3.1 in SI units and every choice the thesis leaves open.

One immutable place for the geometry, masses and inertias of the 24-DOF model of
Marvin (1992), chapter 3. Table 3.1 gives masses in mg and lengths in mm; here they are
kg and m. The values the thesis does not give (coxa attachment points, the tilt
``alpha`` of the coxa axis, joint limits, segment inertias, the nominal stance) are
chosen below, each with its reason; ``docs/model.md`` collects them.

Frames follow ``SPEC.md``: body frame B at the body's centre of mass, x forward, z up;
leg order L1, L2, L3, R1, R2, R3 (thesis legs 1..6).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from stickinsect.errors import InvalidInputError

#: Leg names in the array order used everywhere (thesis legs 1..6).
LEG_NAMES: tuple[str, ...] = ("L1", "L2", "L3", "R1", "R2", "R3")
#: Neighbouring legs of the same side (Fig. 2.2c), thesis numbering 1..6, in the order of
#: (2.3): the pair (i, j) has the phase difference phi_ij = theta_i - theta_j.
IPSILATERAL_PAIRS: tuple[tuple[int, int], ...] = ((2, 1), (3, 2), (5, 4), (6, 5))
#: Left-right neighbours (Fig. 2.2c), thesis numbering, in the order of (2.3).
CONTRALATERAL_PAIRS: tuple[tuple[int, int], ...] = ((4, 1), (5, 2), (6, 3))
#: Every neighbour pair: (21, 32, 54, 65, 41, 52, 63), the rows of (2.3).
NEIGHBOUR_PAIRS: tuple[tuple[int, int], ...] = IPSILATERAL_PAIRS + CONTRALATERAL_PAIRS
#: Segment names of one leg, proximal to distal (thesis links 1, 2, 3).
SEGMENT_NAMES: tuple[str, ...] = ("coxa", "femur", "tibia")
#: Standard gravity, m/s^2.
STANDARD_GRAVITY = 9.81


@dataclass(frozen=True)
class Segment:
    """A rigid segment modelled as a solid cylinder along its local x axis.

    Parameters
    ----------
    mass : float
        Mass in kg (Table 3.1).
    length : float
        Length in m (Table 3.1).
    diameter : float
        Diameter in m (Table 3.1).
    """

    mass: float
    length: float
    diameter: float

    @property
    def radius(self) -> float:
        """Half the diameter (m)."""
        return 0.5 * self.diameter

    @property
    def center_of_mass(self) -> np.ndarray:
        """Centre of mass in the segment frame: the cylinder's middle (the thesis's l_ci)."""
        return np.array([0.5 * self.length, 0.0, 0.0])

    @property
    def inertia(self) -> np.ndarray:
        """Inertia tensor about the centre of mass, in the segment frame (kg m^2).

        A solid cylinder with its axis along x: I_xx = m r^2 / 2 and
        I_yy = I_zz = m (3 r^2 + l^2) / 12. The thesis's MACSYMA code takes I_xx = 0 for
        the leg segments (thin rods); the cylinder keeps M positive definite for any
        configuration. Its I_yy exceeds the rod's m l^2 / 12 by the factor 1 + 3 r^2 / l^2:
        0.14 % for the tibia, 0.50 % for the femur and 58 % for the short, thick coxa.
        """
        m, r, length = self.mass, self.radius, self.length
        axial = 0.5 * m * r**2
        transverse = m * (3.0 * r**2 + length**2) / 12.0
        return np.diag([axial, transverse, transverse])


def _check_positive(name: str, value: float) -> None:
    if not (math.isfinite(value) and value > 0.0):
        raise InvalidInputError(f"{name} must be a finite positive number, got {value!r}")


@dataclass(frozen=True)
class InsectParameters:
    """Every parameter of the stick-insect model.

    Attributes
    ----------
    body, coxa, femur, tibia : Segment
        Table 3.1: body 872.4 mg, 72 mm, 5 mm; segment 1 (coxa) 3.3 mg, 1.7 mm, 1.5 mm;
        segment 2 (femur) 9.1 mg, 12.3 mm, 1.0 mm; segment 3 (tibia) 2.2 mg, 11.6 mm,
        0.5 mm.
    attachment_x : tuple of float
        Forward position (m) in B of the front, middle and hind coxa attachment points.
        Chosen +17, +3 and -11 mm: equal spacing of 14 mm between neighbours, which leaves
        room for a stride of up to 12 mm without neighbouring feet meeting, and the centre
        of mass between the middle and hind coxae, as in Carausius morosus, whose
        centre of mass lies behind the middle legs.
    attachment_y : float
        Lateral offset (m) of every attachment point: the body's radius, 2.5 mm, so the
        coxae sit on the body's side (``^B p_y`` of A.2).
    alpha : float
        Tilt (rad) of the coxa (joint 1) axis out of the body's z axis (A.2). 20 deg:
        the stick insect's thoraco-coxal axis is tilted, not vertical; with 20 deg the
        nominal stance keeps every joint well inside its limits and the knee well away
        from a straight leg (see ``docs/model.md``).
    joint_lower, joint_upper : tuple of float
        Joint limits (rad) of joints 1-3 (protraction, levation, flexion in the thesis's
        sign convention of A.3-A.5). Joint 1 +-60 deg, joint 2 -30..+90 deg, joint 3
        10..170 deg: the walk uses about -23..23, 37..60 and 99..115 deg; the limits on
        joint 3 keep the tibia from folding onto, or lining up with, the femur, where the
        leg Jacobian is singular.
    body_height : float
        Nominal body height H_B (m) above the ground, 8 mm (the body's underside then
        clears the ground by 5.5 mm).
    stance_width : float
        Nominal lateral distance W (m) of each foot out from its attachment point, 14 mm.
    gravity : float
        Magnitude of gravity (m/s^2), acting along -z of the inertial frame.
    """

    body: Segment = field(default_factory=lambda: Segment(872.4e-6, 72.0e-3, 5.0e-3))
    coxa: Segment = field(default_factory=lambda: Segment(3.3e-6, 1.7e-3, 1.5e-3))
    femur: Segment = field(default_factory=lambda: Segment(9.1e-6, 12.3e-3, 1.0e-3))
    tibia: Segment = field(default_factory=lambda: Segment(2.2e-6, 11.6e-3, 0.5e-3))
    attachment_x: tuple[float, float, float] = (17.0e-3, 3.0e-3, -11.0e-3)
    attachment_y: float = 2.5e-3
    alpha: float = math.radians(20.0)
    joint_lower: tuple[float, float, float] = (
        math.radians(-60.0),
        math.radians(-30.0),
        math.radians(10.0),
    )
    joint_upper: tuple[float, float, float] = (
        math.radians(60.0),
        math.radians(90.0),
        math.radians(170.0),
    )
    body_height: float = 8.0e-3
    stance_width: float = 14.0e-3
    gravity: float = STANDARD_GRAVITY

    def __post_init__(self) -> None:
        for name in ("body", "coxa", "femur", "tibia"):
            segment = getattr(self, name)
            for attribute in ("mass", "length", "diameter"):
                _check_positive(f"{name}.{attribute}", getattr(segment, attribute))
        _check_positive("attachment_y", self.attachment_y)
        _check_positive("body_height", self.body_height)
        _check_positive("stance_width", self.stance_width)
        _check_positive("gravity", self.gravity)
        for k, (lower, upper) in enumerate(zip(self.joint_lower, self.joint_upper, strict=True)):
            if not lower < upper:
                raise InvalidInputError(f"joint {k + 1} limits must satisfy lower < upper, got {lower} >= {upper}")

    def with_changes(self, **changes: Any) -> InsectParameters:
        """A copy with some fields replaced (the parameters themselves are immutable)."""
        return replace(self, **changes)

    @property
    def segments(self) -> tuple[Segment, Segment, Segment]:
        """The leg segments, proximal to distal."""
        return (self.coxa, self.femur, self.tibia)

    @property
    def leg_mass(self) -> float:
        """Mass of one leg (kg)."""
        return sum(segment.mass for segment in self.segments)

    @property
    def total_mass(self) -> float:
        """Mass of the whole insect (kg): 872.4 + 6 x 14.6 mg = 960 mg."""
        return self.body.mass + len(LEG_NAMES) * self.leg_mass

    def side_sign(self, leg: int) -> float:
        """+1 for a left leg (indices 0-2), -1 for a right leg (3-5)."""
        return 1.0 if leg < 3 else -1.0

    def attachment_point(self, leg: int) -> np.ndarray:
        """``^B p_0`` of leg ``leg`` (A.2): the coxa attachment point in body coordinates."""
        return np.array([self.attachment_x[leg % 3], self.side_sign(leg) * self.attachment_y, 0.0])

    def leg_base_rotation(self, leg: int) -> np.ndarray:
        """``^B R_0`` of leg ``leg``.

        (A.2) as printed is the left side's (x_0 points outward to +y, tilted down by
        alpha); the right side's is its mirror image in the body's x-z plane,
        S R S with S = diag(1, -1, 1), which is again a proper rotation.
        """
        ca, sa = math.cos(self.alpha), math.sin(self.alpha)
        left = np.array([[0.0, -1.0, 0.0], [ca, 0.0, sa], [-sa, 0.0, ca]])
        if leg < 3:
            return left
        mirror = np.diag([1.0, -1.0, 1.0])
        return mirror @ left @ mirror

    def nominal_foot_position(self, leg: int) -> np.ndarray:
        """The thesis's initial foot position (4.4) in body coordinates.

        Each foot a constant distance W out from its attachment point, level with it in
        the walking direction, and H_B below it, so that with the body at height H_B the
        foot is on the ground.
        """
        offset = np.array([0.0, self.side_sign(leg) * self.stance_width, -self.body_height])
        return self.attachment_point(leg) + offset


#: The insect of Table 3.1 with this toolkit's choices for what the thesis leaves open (SI units).
DEFAULT_PARAMETERS = InsectParameters()
