"""Parameters: Table 3.1 in SI units, the cylinder inertias, (A.2), and the chosen values."""

from __future__ import annotations

import math

import numpy as np
import pytest

import stickinsect.insect as insect
from stickinsect.errors import InvalidInputError, StickInsectError
from stickinsect.insect.parameters import DEFAULT_PARAMETERS, LEG_NAMES, InsectParameters, Segment

MG, MM = 1e-6, 1e-3  # one milligram in kg, one millimetre in m

TABLE_3_1 = {  # mass (mg), length (mm), diameter (mm)
    "body": (872.4, 72.0, 5.0),
    "coxa": (3.3, 1.7, 1.5),
    "femur": (9.1, 12.3, 1.0),
    "tibia": (2.2, 11.6, 0.5),
}


@pytest.mark.parametrize("name", sorted(TABLE_3_1))
def test_segments_are_table_3_1_in_si(name):
    """Each segment's mass, length and diameter are Table 3.1's mg and mm converted to kg and m."""
    mass, length, diameter = TABLE_3_1[name]
    segment = getattr(DEFAULT_PARAMETERS, name)
    assert segment.mass == pytest.approx(mass * MG, rel=1e-12)
    assert segment.length == pytest.approx(length * MM, rel=1e-12)
    assert segment.diameter == pytest.approx(diameter * MM, rel=1e-12)


def test_total_mass_is_960_mg():
    """Body plus six legs of 3.3 + 9.1 + 2.2 mg: 872.4 + 87.6 = 960 mg."""
    assert DEFAULT_PARAMETERS.leg_mass == pytest.approx(14.6 * MG, rel=1e-12)
    assert DEFAULT_PARAMETERS.total_mass == pytest.approx(960.0 * MG, rel=1e-12)


def _cylinder_inertia_by_quadrature(mass, length, radius, nodes=6):
    """Second moments of a uniform solid cylinder along x, centred on its middle, by
    Gauss-Legendre quadrature in (x, r) and the trapezoid rule in phi (exact here)."""
    xg, xw = np.polynomial.legendre.leggauss(nodes)
    x, wx = 0.5 * length * xg, 0.5 * length * xw
    r, wr = 0.5 * radius * (xg + 1.0), 0.5 * radius * xw
    phi = np.linspace(0.0, 2 * math.pi, 16, endpoint=False)
    wphi = np.full_like(phi, 2 * math.pi / phi.size)
    X, R, P = np.meshgrid(x, r, phi, indexing="ij")
    W = np.einsum("i,j,k->ijk", wx, wr, wphi) * R  # dV = r dr dphi dx
    density = mass / (math.pi * radius**2 * length)
    y, z = R * np.cos(P), R * np.sin(P)
    moments = {
        "xx": np.sum(W * (y**2 + z**2)),
        "yy": np.sum(W * (X**2 + z**2)),
        "zz": np.sum(W * (X**2 + y**2)),
        "xy": -np.sum(W * X * y),
        "xz": -np.sum(W * X * z),
        "yz": -np.sum(W * y * z),
    }
    volume = np.sum(W)
    tensor = density * np.array(
        [
            [moments["xx"], moments["xy"], moments["xz"]],
            [moments["xy"], moments["yy"], moments["yz"]],
            [moments["xz"], moments["yz"], moments["zz"]],
        ]
    )
    return tensor, density * volume


@pytest.mark.parametrize("name", sorted(TABLE_3_1))
def test_segment_inertia_is_a_solid_cylinder(name):
    """Segment.inertia equals the volume integral of rho (r^2 I - r r^T) over the cylinder."""
    segment = getattr(DEFAULT_PARAMETERS, name)
    expected, mass = _cylinder_inertia_by_quadrature(segment.mass, segment.length, segment.radius)
    assert mass == pytest.approx(segment.mass, rel=1e-12)
    np.testing.assert_allclose(segment.inertia, expected, rtol=1e-10, atol=1e-12 * np.max(expected))


def test_leg_segment_centre_of_mass_is_mid_length():
    """Each leg segment's centre of mass (the thesis's l_ci) is at l/2 along its own x axis."""
    for segment in DEFAULT_PARAMETERS.segments:
        np.testing.assert_array_equal(segment.center_of_mass, [0.5 * segment.length, 0.0, 0.0])


def test_cylinder_exceeds_thin_rod_by_three_r_squared_over_l_squared():
    """Segment.inertia's docstring claim: I_yy = m l^2/12 (1 + 3 r^2/l^2), i.e. 0.14 %, 0.50 %, 58 %."""
    stated = {"coxa": 0.58, "femur": 5.0e-3, "tibia": 1.4e-3}
    for name, segment in zip(("coxa", "femur", "tibia"), DEFAULT_PARAMETERS.segments, strict=True):
        rod = segment.mass * segment.length**2 / 12.0
        excess = segment.inertia[1, 1] / rod - 1.0
        assert excess == pytest.approx(3.0 * segment.radius**2 / segment.length**2, rel=1e-12)
        assert excess == pytest.approx(stated[name], rel=0.02), f"{name}: {100 * excess:.2f} %"


def test_base_rotation_left_is_a2_as_printed_right_is_its_mirror():
    """^B R_0 of the left legs is (A.2) verbatim; the right legs' is S (A.2) S, both proper rotations."""
    a = DEFAULT_PARAMETERS.alpha
    printed = np.array([[0, -1, 0], [math.cos(a), 0, math.sin(a)], [-math.sin(a), 0, math.cos(a)]])
    S = np.diag([1.0, -1.0, 1.0])
    for leg in range(6):
        R = DEFAULT_PARAMETERS.leg_base_rotation(leg)
        expected = printed if leg < 3 else S @ printed @ S
        np.testing.assert_allclose(R, expected, atol=1e-15)
        np.testing.assert_allclose(R.T @ R, np.eye(3), atol=1e-15)
        assert np.linalg.det(R) == pytest.approx(1.0, abs=1e-15)


def test_coxa_axis_is_tilted_alpha_out_of_the_body_z_axis_outward():
    """z_0 makes the angle alpha with z_B and leans outward (toward +y on the left, -y on the right)."""
    for leg in range(6):
        z0 = DEFAULT_PARAMETERS.leg_base_rotation(leg)[:, 2]
        assert math.acos(z0[2]) == pytest.approx(DEFAULT_PARAMETERS.alpha, abs=1e-12)
        assert np.sign(z0[1]) == DEFAULT_PARAMETERS.side_sign(leg)
        assert z0[0] == 0.0


def test_attachment_points_mirror_and_sit_on_the_body_surface():
    """Right attachment points mirror the left ones; all lie on the body's side (|y| = body radius)."""
    for leg in range(3):
        left, right = DEFAULT_PARAMETERS.attachment_point(leg), DEFAULT_PARAMETERS.attachment_point(leg + 3)
        np.testing.assert_array_equal(right, left * np.array([1.0, -1.0, 1.0]))
        assert left[1] == pytest.approx(DEFAULT_PARAMETERS.body.radius)
    xs = [DEFAULT_PARAMETERS.attachment_point(leg)[0] for leg in range(3)]
    assert xs[0] > xs[1] > 0.0 > xs[2], "front, middle ahead of the COM, hind behind it"
    assert max(abs(x) for x in xs) < 0.5 * DEFAULT_PARAMETERS.body.length, "coxae on the body"


def test_nominal_foot_is_w_out_and_h_b_below_its_attachment_point():
    """The initial foot position (4.4): W outward, level in x, H_B below the attachment point."""
    p = DEFAULT_PARAMETERS
    for leg, name in enumerate(LEG_NAMES):
        offset = p.nominal_foot_position(leg) - p.attachment_point(leg)
        outward = 1.0 if name.startswith("L") else -1.0
        np.testing.assert_allclose(offset, [0.0, outward * p.stance_width, -p.body_height], atol=1e-15)


def test_nominal_stance_is_inside_the_joint_limits_and_the_workspace():
    """The nominal stance is reachable with every joint at least 5 deg inside its limits."""
    p = DEFAULT_PARAMETERS
    margin = math.radians(5.0)
    for leg in range(6):
        angles = insect.kinematics.leg_inverse_kinematics(p, leg, p.nominal_foot_position(leg))
        assert np.all(angles > np.array(p.joint_lower) + margin), (LEG_NAMES[leg], np.degrees(angles))
        assert np.all(angles < np.array(p.joint_upper) - margin), (LEG_NAMES[leg], np.degrees(angles))


@pytest.mark.parametrize(
    "changes, named",
    [
        ({"femur": Segment(-1e-6, 12.3e-3, 1e-3)}, "femur.mass"),
        ({"tibia": Segment(2.2e-6, float("nan"), 0.5e-3)}, "tibia.length"),
        ({"body_height": 0.0}, "body_height"),
        ({"gravity": -9.81}, "gravity"),
        ({"joint_lower": (0.0, 0.0, 2.0), "joint_upper": (1.0, 1.0, 1.0)}, "joint 3"),
    ],
)
def test_bad_parameters_raise_naming_the_field(changes, named):
    """Non-positive or non-finite sizes and inverted joint limits raise InvalidInputError naming the field."""
    with pytest.raises(InvalidInputError, match=named) as info:
        DEFAULT_PARAMETERS.with_changes(**changes)
    assert isinstance(info.value, StickInsectError)


def test_parameters_are_immutable_and_with_changes_copies():
    """with_changes returns a new object and leaves the defaults untouched."""
    changed = DEFAULT_PARAMETERS.with_changes(alpha=0.0)
    assert changed.alpha == 0.0 and DEFAULT_PARAMETERS.alpha == pytest.approx(math.radians(20.0))
    with pytest.raises(AttributeError):
        DEFAULT_PARAMETERS.alpha = 0.0  # type: ignore[misc]
    assert isinstance(changed, InsectParameters)
