"""The URDF: committed file = fresh generation, Table 3.1 in it, the Appendix chain in it
(read by yourdfpy, independently of Pinocchio), and the file found from an installed package."""

from __future__ import annotations

import math
import os
import shutil
import subprocess
import sys
import tomllib
import xml.etree.ElementTree as ElementTree
from pathlib import Path

import numpy as np
import pytest

import stickinsect.insect as insect
from reference import random_configuration
from stickinsect.insect import urdf
from stickinsect.insect.parameters import DEFAULT_PARAMETERS, LEG_NAMES
from stickinsect.sim.core import _core

P = DEFAULT_PARAMETERS
REPOSITORY = Path(__file__).resolve().parents[2]


def test_committed_urdf_is_a_fresh_generation():
    """urdf/stick_insect.urdf is byte-for-byte insect.urdf.urdf_text(): regenerate it if not
    (python -m stickinsect.insect.urdf)."""
    committed = insect.stick_insect_urdf().read_text(encoding="utf-8")
    fresh = urdf.urdf_text()
    if committed != fresh:
        first = next(
            i for i, (a, b) in enumerate(zip(committed.splitlines(), fresh.splitlines(), strict=False)) if a != b
        )
        pytest.fail(f"urdf/stick_insect.urdf is stale from line {first + 1}; run `python -m stickinsect.insect.urdf`")
    assert committed == fresh


def test_generation_follows_the_parameters():
    """A changed parameter changes the generated text, so the freshness test would catch a stale file."""
    committed = insect.stick_insect_urdf().read_text(encoding="utf-8")
    assert urdf.urdf_text(P.with_changes(alpha=math.radians(25.0))) != committed
    assert urdf.urdf_text(P.with_changes(attachment_x=(0.018, 0.003, -0.011))) != committed


def test_written_urdf_loads_to_the_same_dynamics(tmp_path, stick_insect, rng):
    """write_urdf to a new path gives a model with the same M and feet as the committed file."""
    path = urdf.write_urdf(tmp_path / "insect.urdf")
    assert path.read_text(encoding="utf-8") == urdf.urdf_text()
    fresh = insect.load(urdf_path=path)

    q = random_configuration(stick_insect, rng)
    np.testing.assert_allclose(fresh.mass_matrix(q), stick_insect.mass_matrix(q), rtol=1e-14, atol=0)
    np.testing.assert_allclose(fresh.foot_positions(q), stick_insect.foot_positions(q), rtol=1e-14, atol=0)


def _urdf_links():
    tree = ElementTree.parse(insect.stick_insect_urdf())
    return {link.get("name"): link for link in tree.getroot().iter("link")}


def test_urdf_masses_inertias_and_com_are_table_3_1():
    """Each link's <inertial> holds its segment's mass, cylinder inertia and COM (origin or l/2 along x)."""
    links = _urdf_links()
    assert sorted(links) == sorted(
        ["body"] + [f"{leg}_{part}" for leg in LEG_NAMES for part in ("coxa", "femur", "tibia", "foot")]
    )
    expected = {"body": (P.body, np.zeros(3))}
    for leg in LEG_NAMES:
        for part in ("coxa", "femur", "tibia"):
            segment = getattr(P, part)
            expected[f"{leg}_{part}"] = (segment, np.array([0.5 * segment.length, 0.0, 0.0]))
    total = 0.0
    for name, (segment, com) in expected.items():
        inertial = links[name].find("inertial")
        mass = float(inertial.find("mass").get("value"))
        origin = np.array([float(x) for x in inertial.find("origin").get("xyz").split()])
        element = inertial.find("inertia")
        tensor = np.array(
            [
                [float(element.get(f"i{a}{b}" if f"i{a}{b}" in element.attrib else f"i{b}{a}")) for b in "xyz"]
                for a in "xyz"
            ]
        )
        assert mass == pytest.approx(segment.mass, rel=1e-15), name
        np.testing.assert_allclose(origin, com, rtol=0, atol=1e-15, err_msg=name)
        np.testing.assert_allclose(tensor, segment.inertia, rtol=1e-15, atol=0, err_msg=name)
        total += mass
    assert total == pytest.approx(960e-6, rel=1e-12)


def test_urdf_joint_limits_are_the_parameters(stick_insect):
    """Pinocchio reads each leg joint's limits as the parameters' joint_lower/joint_upper."""
    lower = np.tile(P.joint_lower, 6)
    upper = np.tile(P.joint_upper, 6)
    np.testing.assert_allclose(stick_insect.model.lowerPositionLimit[7:], lower, rtol=1e-15)
    np.testing.assert_allclose(stick_insect.model.upperPositionLimit[7:], upper, rtol=1e-15)


def test_urdf_encodes_the_appendix_chain_read_by_yourdfpy(thesis_insect, rng):
    """yourdfpy's forward kinematics of the file (not Pinocchio's) puts every foot at the chain's ^B p_E."""
    yourdfpy = pytest.importorskip("yourdfpy")
    model = yourdfpy.URDF.load(str(insect.stick_insect_urdf()), build_scene_graph=True, load_meshes=False)
    expected_names = [f"{leg}_joint{k}" for leg in LEG_NAMES for k in (1, 2, 3)]
    assert list(model.actuated_joint_names) == expected_names
    for _ in range(3):
        angles = rng.uniform(P.joint_lower, P.joint_upper, (6, 3))
        model.update_cfg(angles.ravel())
        for leg, name in enumerate(LEG_NAMES):
            transform = model.get_transform(frame_to=f"{name}_foot", frame_from="body")
            np.testing.assert_allclose(
                transform[:3, 3], thesis_insect.foot_position_body(leg, angles[leg]), rtol=0, atol=1e-15
            )


# ----------------------------------------------------------------------------- resources
def test_stick_insect_urdf_path_exists():
    """insect.stick_insect_urdf() names an existing file called stick_insect.urdf."""
    path = insect.stick_insect_urdf()
    assert path.is_file() and path.name == "stick_insect.urdf"


def test_urdf_is_found_from_an_installed_package(tmp_path):
    """Laid out as pyproject.toml installs it (urdf/ as stickinsect/urdf), stick_insect_urdf() finds the file."""
    # scikit-build-core's force-include: source (file or folder) -> its place in the wheel.
    included = tomllib.loads((REPOSITORY / "pyproject.toml").read_text())["tool"]["scikit-build"]["wheel"][
        "force-include"
    ]
    site = tmp_path / "site"
    for source, destination in included.items():
        target = site / destination
        if (REPOSITORY / source).is_dir():
            shutil.copytree(REPOSITORY / source, target, ignore=shutil.ignore_patterns("__pycache__"))
        else:
            target.parent.mkdir(parents=True, exist_ok=True)
            shutil.copy(REPOSITORY / source, target)
    package = site / "stickinsect"
    shutil.copy(_core.__file__, package / "sim" / "core")  # the compiled core, built by the install
    script = (
        # An editable install's import redirect (a meta-path finder) would win over PYTHONPATH.
        "import sys; sys.meta_path[:] = [f for f in sys.meta_path if 'Redirect' not in type(f).__name__];"
        "import stickinsect.insect as insect, pathlib; p = insect.stick_insect_urdf();"
        "print(pathlib.Path(insect.__file__).resolve().parent); print(p.resolve()); print(p.is_file())"
    )
    env = {**os.environ, "PYTHONPATH": str(site)}
    result = subprocess.run(
        [sys.executable, "-c", script], capture_output=True, text=True, env=env, cwd=tmp_path, timeout=60
    )
    assert result.returncode == 0, result.stderr
    located, path, exists = result.stdout.splitlines()
    assert Path(located) == (package / "insect").resolve(), "the copied package, not the installed one, was imported"
    assert exists == "True", f"stick_insect_urdf() returned {path!r}, which does not exist"
    assert Path(path) == (package / "urdf" / "stick_insect.urdf").resolve()
