"""Independent reference models for the tests, imported as the package ``reference``.

The reference models here are written from the thesis and from first principles in plain
numpy, without Pinocchio's algorithms, so that the tests compare two routes to the same
physics:

* :class:`ThesisInsect` - the stick insect from Table 3.1 and the Appendix A chain
  (3.9, A.1-A.5, with SPEC's offsets), with the link velocities by the recursion
  (3.14)-(3.21) and ``M`` by (3.29), the potential by (3.28).
* :class:`ChainModel` - any Pinocchio model made of a free-flyer and revolute
  joints, rebuilt from its joint placements and link inertias only (for the
  example-robot-data quadrupeds), with ``M`` by the same sum over links (3.29).
* :func:`lagrangian_coriolis` - ``V(q, v)`` of (3.25) from finite differences of the
  kinetic energy in the thesis's coordinates (position, ZYX Euler angles, joints),
  mapped to Pinocchio's velocity (body twist).
"""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin

from stickinsect.insect.parameters import InsectParameters

SEED = 19920901
MIRROR = np.diag([1.0, -1.0, 1.0])
E_X, E_Y, E_Z = np.eye(3)


def hat(x: np.ndarray) -> np.ndarray:
    """(3.18): hat(x) y = x cross y."""
    return np.array([[0.0, -x[2], x[1]], [x[2], 0.0, -x[0]], [-x[1], x[0], 0.0]])


def invhat(matrix: np.ndarray) -> np.ndarray:
    """The vector of a skew-symmetric matrix (the MACSYMA code's invhat)."""
    return np.array([matrix[2, 1], matrix[0, 2], matrix[1, 0]])


def quaternion_rotation(quaternion_xyzw: np.ndarray) -> np.ndarray:
    """Rotation matrix of a unit quaternion stored (x, y, z, w), written out by hand."""
    x, y, z, w = quaternion_xyzw
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    )


def rotation_from_quaternion_of(rotation: np.ndarray) -> np.ndarray:
    """(x, y, z, w) of a rotation matrix (Shepperd's method), independent of Pinocchio."""
    trace = np.trace(rotation)
    candidates = [trace, rotation[0, 0], rotation[1, 1], rotation[2, 2]]
    k = int(np.argmax(candidates))
    if k == 0:
        w = 0.5 * math.sqrt(1.0 + trace)
        x = (rotation[2, 1] - rotation[1, 2]) / (4 * w)
        y = (rotation[0, 2] - rotation[2, 0]) / (4 * w)
        z = (rotation[1, 0] - rotation[0, 1]) / (4 * w)
    else:
        i, j, m = [(0, 1, 2), (1, 2, 0), (2, 0, 1)][k - 1]
        r = math.sqrt(1.0 + rotation[i, i] - rotation[j, j] - rotation[m, m])
        vector = np.empty(3)
        vector[i] = 0.5 * r
        vector[j] = (rotation[j, i] + rotation[i, j]) / (2 * r)
        vector[m] = (rotation[m, i] + rotation[i, m]) / (2 * r)
        w = (rotation[m, j] - rotation[j, m]) / (2 * r)
        x, y, z = vector
    quaternion = np.array([x, y, z, w])
    return quaternion / np.linalg.norm(quaternion)


def elementary_rotation(axis: np.ndarray, angle: float) -> np.ndarray:
    """Rodrigues' formula."""
    axis = np.asarray(axis, float) / np.linalg.norm(axis)
    K = hat(axis)
    return np.eye(3) + math.sin(angle) * K + (1.0 - math.cos(angle)) * K @ K


def rx(angle):
    return elementary_rotation(E_X, angle)


def ry(angle):
    return elementary_rotation(E_Y, angle)


def rz(angle):
    return elementary_rotation(E_Z, angle)


def joint_bounds(robot) -> tuple[np.ndarray, np.ndarray]:
    """Finite bounds of the leg joints: the model's limits, clipped to [-pi, pi]."""
    lower = np.clip(robot.model.lowerPositionLimit[7:], -math.pi, math.pi)
    upper = np.clip(robot.model.upperPositionLimit[7:], -math.pi, math.pi)
    return lower, upper


def random_unit_quaternion(rng) -> np.ndarray:
    quaternion = rng.normal(size=4)
    return quaternion / np.linalg.norm(quaternion)


def random_configuration(robot, rng, position_scale: float = 0.05, margin: float = 0.0) -> np.ndarray:
    """Random position, uniformly random attitude, leg joints uniform inside their limits.

    ``margin`` (rad) keeps the joints that far inside their limits.
    """
    lower, upper = joint_bounds(robot)
    joints = rng.uniform(lower + margin, upper - margin)
    return np.concatenate([rng.uniform(-position_scale, position_scale, 3), random_unit_quaternion(rng), joints])


def random_velocity(robot, rng, linear_scale: float = 0.05) -> np.ndarray:
    """Random twist (linear part scaled to the robot's size) and joint rates of order 1 rad/s."""
    v = rng.normal(size=robot.nv)
    v[:3] *= linear_scale
    return v


def central_difference(function, model, q, direction, step):
    """d/dt f(integrate(q, t direction)) at t = 0, by central differences on the manifold."""
    plus = np.asarray(function(pin.integrate(model, q, step * direction)))
    minus = np.asarray(function(pin.integrate(model, q, -step * direction)))
    return (plus - minus) / (2.0 * step)


def gradient_on_manifold(function, model, q, step):
    """Row j: d/dt f(integrate(q, t e_j)) - the derivative dual to the velocity v."""
    basis = np.eye(model.nv)
    return np.array([central_difference(function, model, q, basis[j], step) for j in range(model.nv)])


def velocity_blocks(robot) -> list[np.ndarray]:
    """Index groups of v whose entries share a scale: body linear, body angular, each leg."""
    return [np.arange(3), np.arange(3, 6)] + [np.asarray(leg) for leg in robot.leg_velocity_indices]


def assert_vector_close(actual, expected, blocks, rtol, atol_floor=0.0):
    """Each block of ``actual`` equals ``expected`` to ``rtol`` of that block's own size.

    The insect's body terms are about a thousand times its legs', so one tolerance over
    the whole vector would hide any error in the legs.
    """
    actual, expected = np.asarray(actual), np.asarray(expected)
    for block in blocks:
        scale = max(np.max(np.abs(expected[block])), atol_floor)
        error = np.max(np.abs(actual[block] - expected[block]))
        assert error <= rtol * scale, (
            f"block {block.tolist()}: error {error:.3e} exceeds {rtol:g} x scale {scale:.3e}\n"
            f"actual   {actual[block]}\nexpected {expected[block]}"
        )


def assert_mass_matrix_close(actual, expected, rtol):
    """``actual`` equals ``expected`` entrywise relative to sqrt(M_ii M_jj) (>= |M_ij|)."""
    scale = np.sqrt(np.outer(np.diag(expected), np.diag(expected)))
    error = np.abs(actual - expected) / scale
    worst = np.unravel_index(np.argmax(error), error.shape)
    assert error[worst] <= rtol, (
        f"M differs at {worst}: {actual[worst]:.6e} vs {expected[worst]:.6e} (relative {error[worst]:.3e} > {rtol:g})"
    )


# ----------------------------------------------------------------------------- the thesis's model
class ThesisInsect:
    """The stick insect written out from Table 3.1, (3.9)-(3.21), (3.27)-(3.29) and Appendix A.

    Configuration ``q`` and velocity ``v`` are Pinocchio's (position, quaternion (x,y,z,w),
    18 joints in leg order; body twist in B, 18 joint rates). Leg k's angles are
    ``q[7+3k : 10+3k]`` and its rates ``v[6+3k : 9+3k]`` (SPEC's numbering).
    """

    def __init__(self, parameters: InsectParameters) -> None:
        self.p = parameters
        self.nv = 24
        self.lengths = [s.length for s in (parameters.coxa, parameters.femur, parameters.tibia)]
        self.masses = [s.mass for s in (parameters.coxa, parameters.femur, parameters.tibia)]
        self.inertias = [s.inertia for s in (parameters.coxa, parameters.femur, parameters.tibia)]
        ca, sa = math.cos(parameters.alpha), math.sin(parameters.alpha)
        # (A.2) as printed: the left side's ^B R_0.
        self.R_B0_left = np.array([[0.0, -1.0, 0.0], [ca, 0.0, sa], [-sa, 0.0, ca]])

    # -- Appendix A, printed matrices and their derivatives
    @staticmethod
    def A1(yaw, pitch, roll):
        c4, s4, c5, s5, c6, s6 = (
            math.cos(yaw),
            math.sin(yaw),
            math.cos(pitch),
            math.sin(pitch),
            math.cos(roll),
            math.sin(roll),
        )
        return np.array(
            [
                [c4 * c5, c4 * s5 * s6 - s4 * c6, c4 * s5 * c6 + s4 * s6],
                [s4 * c5, s4 * s5 * s6 + c4 * c6, s4 * s5 * c6 - c4 * s6],
                [-s5, c5 * s6, c5 * c6],
            ]
        )

    @staticmethod
    def A3(t):
        c, s = math.cos(t), math.sin(t)
        return np.array([[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]])

    @staticmethod
    def dA3(t):
        c, s = math.cos(t), math.sin(t)
        return np.array([[-s, c, 0.0], [-c, -s, 0.0], [0.0, 0.0, 0.0]])

    @staticmethod
    def A4(t):
        c, s = math.cos(t), math.sin(t)
        return np.array([[c, s, 0.0], [0.0, 0.0, 1.0], [s, -c, 0.0]])

    @staticmethod
    def dA4(t):
        c, s = math.cos(t), math.sin(t)
        return np.array([[-s, c, 0.0], [0.0, 0.0, 0.0], [c, s, 0.0]])

    @staticmethod
    def A5(t):
        c, s = math.cos(t), math.sin(t)
        return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])

    @staticmethod
    def dA5(t):
        c, s = math.cos(t), math.sin(t)
        return np.array([[-s, -c, 0.0], [c, -s, 0.0], [0.0, 0.0, 0.0]])

    def leg_transforms(self, leg: int, angles):
        """Per leg: ^B p_0, ^B R_0, and for joints 1..3 the rotation ^{i-1}R_i, its
        relative angular velocity axis (3.17) in frame i-1, and the offset to the next
        frame (SPEC: 0 to frame 1, l1 to 2, l2 to 3, l3 to E)."""
        side_right = leg >= 3
        p0 = np.array([self.p.attachment_x[leg % 3], self.p.attachment_y, 0.0])
        R_B0 = self.R_B0_left
        rotations, axes = [], []
        for matrix, derivative, angle in zip(
            (self.A3, self.A4, self.A5), (self.dA3, self.dA4, self.dA5), angles, strict=True
        ):
            R, dR = matrix(angle), derivative(angle)
            if side_right:  # mirror image in the body's x-z plane, same angles
                R, dR = MIRROR @ R @ MIRROR, MIRROR @ dR @ MIRROR
            rotations.append(R)
            axes.append(invhat(dR @ R.T))  # (3.17): ^{i-1}Omega_i-hat = ^{i-1}Rdot_i ^iR_{i-1}
        if side_right:
            p0, R_B0 = MIRROR @ p0, MIRROR @ R_B0 @ MIRROR
        return p0, R_B0, rotations, axes

    # -- kinematics
    @staticmethod
    def body_pose(q):
        return np.asarray(q[:3], float), quaternion_rotation(q[3:7])

    def foot_position_body(self, leg: int, angles) -> np.ndarray:
        """(3.9) with SPEC's offsets: ^B p_E."""
        p0, R_B0, (R01, R12, R23), _ = self.leg_transforms(leg, angles)
        l1, l2, l3 = self.lengths
        # The mirror S = diag(1, -1, 1) leaves x alone, so the offsets along each frame's
        # x axis are the same on both sides.
        p_E_2 = np.array([l2, 0.0, 0.0]) + R23 @ np.array([l3, 0.0, 0.0])
        p_E_1 = np.array([l1, 0.0, 0.0]) + R12 @ p_E_2
        return R_B0 @ R01 @ p_E_1 + p0

    def foot_positions(self, q) -> np.ndarray:
        """^I p_E of every foot, (6, 3)."""
        p_B, R_IB = self.body_pose(q)
        return np.array([R_IB @ self.foot_position_body(k, q[7 + 3 * k : 10 + 3 * k]) + p_B for k in range(6)])

    def links(self, q):
        """Every link as (mass, inertia in link frame, ^I R_i, ^I p_ci, Jv_i, Jw_i).

        Jv_i and Jw_i (3 x nv) map v to the link's centre-of-mass velocity and angular
        velocity, in link-frame coordinates, by the recursion (3.19)-(3.21).
        """
        nv = self.nv
        p_B, R_IB = self.body_pose(q)
        # Body: ^B v_B = v[0:3], ^B omega_B = v[3:6] (the body twist), COM at the origin.
        Jv_B = np.zeros((3, nv))
        Jv_B[:, 0:3] = np.eye(3)
        Jw_B = np.zeros((3, nv))
        Jw_B[:, 3:6] = np.eye(3)
        result = [(self.p.body.mass, self.p.body.inertia, R_IB, p_B, Jv_B, Jw_B)]
        for leg in range(6):
            angles = q[7 + 3 * leg : 10 + 3 * leg]
            p0, R_B0, rotations, axes = self.leg_transforms(leg, angles)
            # frame "previous" starts as frame 0 (fixed to B, shares frame 1's origin)
            R_prev_in_B = R_B0
            origin_I = p_B + R_IB @ p0
            # ^0 omega_0 and ^0 v_0 (3.19, 3.20): B's velocities carried to frame 0's origin
            w_prev = R_B0.T @ Jw_B
            v_prev = R_B0.T @ (Jv_B - hat(p0) @ Jw_B)
            offset_prev = np.zeros(3)  # ^{0}p_1 = 0 (SPEC)
            for j in range(3):
                R, axis = rotations[j], axes[j]
                column = 6 + 3 * leg + j
                # translate to this frame's origin in the previous frame (3.15, 3.20)
                v_at = v_prev - hat(offset_prev) @ w_prev
                origin_I = origin_I + R_IB @ R_prev_in_B @ offset_prev
                # add the joint's relative angular velocity (3.14, 3.19), rotate into frame j
                w_rel = np.zeros((3, nv))
                w_rel[:, column] = axis
                w_new = R.T @ (w_prev + w_rel)
                v_new = R.T @ v_at
                R_new_in_B = R_prev_in_B @ R
                length = self.lengths[j]
                p_c = np.array([0.5 * length, 0.0, 0.0])
                Jv_c = v_new - hat(p_c) @ w_new  # (3.21)
                R_I = R_IB @ R_new_in_B
                com_I = origin_I + R_I @ p_c
                result.append((self.masses[j], self.inertias[j], R_I, com_I, Jv_c, w_new))
                w_prev, v_prev, R_prev_in_B = w_new, v_new, R_new_in_B
                offset_prev = np.array([length, 0.0, 0.0])
        return result

    def mass_matrix(self, q) -> np.ndarray:
        """(3.29): M = sum_i m_i Jv_i^T Jv_i + Jw_i^T I_ci Jw_i."""
        M = np.zeros((self.nv, self.nv))
        for mass, inertia, _, _, Jv, Jw in self.links(q):
            M += mass * Jv.T @ Jv + Jw.T @ inertia @ Jw
        return M

    def potential_energy(self, q) -> float:
        """(3.28): g sum_i m_i (^I p_ci)_3."""
        return self.p.gravity * sum(mass * com[2] for mass, _, _, com, _, _ in self.links(q))

    def center_of_mass(self, q) -> np.ndarray:
        links = self.links(q)
        total = sum(link[0] for link in links)
        return sum(link[0] * link[3] for link in links) / total


# ----------------------------------------------------------------------------- generic chain model
class ChainModel:
    """A free-flyer plus revolute joints, rebuilt in numpy from a Pinocchio model's
    joint placements and link inertias (none of Pinocchio's kinematic or dynamic algorithms)."""

    AXES = {"JointModelRX": E_X, "JointModelRY": E_Y, "JointModelRZ": E_Z}

    def __init__(self, model) -> None:
        self.model = model
        self.nv = model.nv
        self.joints = []
        for i in range(1, model.njoints):
            joint = model.joints[i]
            name = joint.shortname()
            if i == 1:
                assert name == "JointModelFreeFlyer", name
                axis = None
            elif name == "JointModelRevoluteUnaligned":
                axis = np.array(joint.extract().axis, dtype=float)
            else:
                assert name in self.AXES, f"unsupported joint type {name}"
                axis = self.AXES[name]
            placement = model.jointPlacements[i]
            inertia = model.inertias[i]
            self.joints.append(
                dict(
                    index=i,
                    parent=model.parents[i],
                    idx_q=joint.idx_q,
                    idx_v=joint.idx_v,
                    axis=axis,
                    R_place=placement.rotation.copy(),
                    p_place=placement.translation.copy(),
                    mass=inertia.mass,
                    lever=inertia.lever.copy(),
                    inertia=inertia.inertia.copy(),
                )
            )

    def placements(self, q):
        """World rotation and position of every joint frame, by index."""
        poses = {0: (np.eye(3), np.zeros(3))}
        for joint in self.joints:
            R_parent, p_parent = poses[joint["parent"]]
            R = R_parent @ joint["R_place"]
            p = p_parent + R_parent @ joint["p_place"]
            if joint["axis"] is None:
                R_ff = quaternion_rotation(q[3:7])
                p = p + R @ q[0:3]
                R = R @ R_ff
            else:
                R = R @ elementary_rotation(joint["axis"], q[joint["idx_q"]])
            poses[joint["index"]] = (R, p)
        return poses

    def ancestors(self, index):
        chain = []
        while index > 0:
            chain.append(index)
            index = self.model.parents[index]
        return chain

    def links(self, q):
        """(mass, inertia about COM in world axes, COM in world, Jv, Jw) in world axes."""
        poses = self.placements(q)
        by_index = {joint["index"]: joint for joint in self.joints}
        result = []
        for joint in self.joints:
            R, p = poses[joint["index"]]
            com = p + R @ joint["lever"]
            Jv = np.zeros((3, self.nv))
            Jw = np.zeros((3, self.nv))
            for a in self.ancestors(joint["index"]):
                Ra, pa = poses[a]
                ancestor = by_index[a]
                if ancestor["axis"] is None:
                    Jv[:, 0:3] = Ra  # body-frame linear velocity of the root origin
                    Jv[:, 3:6] = -hat(com - pa) @ Ra
                    Jw[:, 3:6] = Ra
                else:
                    axis = Ra @ ancestor["axis"]
                    Jv[:, ancestor["idx_v"]] = np.cross(axis, com - pa)
                    Jw[:, ancestor["idx_v"]] = axis
            result.append((joint["mass"], R @ joint["inertia"] @ R.T, com, Jv, Jw))
        return result

    def mass_matrix(self, q):
        M = np.zeros((self.nv, self.nv))
        for mass, inertia, _, Jv, Jw in self.links(q):
            M += mass * Jv.T @ Jv + Jw.T @ inertia @ Jw
        return M

    def potential_energy(self, q, gravity=9.81):
        return gravity * sum(mass * com[2] for mass, _, com, _, _ in self.links(q))

    def frame_position(self, q, frame_id):
        frame = self.model.frames[frame_id]
        R, p = self.placements(q)[frame.parentJoint]
        return p + R @ frame.placement.translation


# ----------------------------------------------------------------------------- Lagrangian route to V
def euler_rate_matrix(yaw, pitch, roll) -> np.ndarray:
    """E with omega_B = E (yaw', pitch', roll') for ^I R_B = Rz(yaw) Ry(pitch) Rx(roll)."""
    Rx_T, Ry_T = rx(roll).T, ry(pitch).T
    return np.column_stack([Rx_T @ Ry_T @ E_Z, Rx_T @ E_Y, E_X])


def thesis_to_pinocchio(s) -> np.ndarray:
    """Thesis coordinates (q1..q3, yaw q4, pitch q5, roll q6, joints) -> Pinocchio's q."""
    R = rz(s[3]) @ ry(s[4]) @ rx(s[5])
    return np.concatenate([s[:3], rotation_from_quaternion_of(R), s[6:]])


def velocity_map(s) -> np.ndarray:
    """T(s) with v = T sdot: v_lin = R^T pdot, omega_B = E phidot, joints unchanged."""
    n = len(s)
    T = np.eye(n)
    R = rz(s[3]) @ ry(s[4]) @ rx(s[5])
    T[0:3, 0:3] = R.T
    T[3:6, 3:6] = euler_rate_matrix(*s[3:6])
    return T


def lagrangian_coriolis(mass_matrix, s, sdot, step=1e-6):
    """V in Pinocchio's velocity coordinates from (3.25) applied in the thesis's coordinates.

    K(s, sdot) = 1/2 sdot^T T^T M T sdot; V_s = d/dt (dK/dsdot) - dK/ds at sddot = 0, by
    central differences; then V_pin = T^-T V_s - M Tdot sdot (from tau_s = T^T tau_pin
    and vdot = T sddot + Tdot sdot).
    """
    n = len(s)

    def M_s(point):
        T = velocity_map(point)
        return T.T @ mass_matrix(thesis_to_pinocchio(point)) @ T

    def kinetic(point):
        return 0.5 * sdot @ M_s(point) @ sdot

    momentum_rate = (M_s(s + step * sdot) @ sdot - M_s(s - step * sdot) @ sdot) / (2 * step)
    basis = np.eye(n)
    dK_ds = np.array([(kinetic(s + step * basis[j]) - kinetic(s - step * basis[j])) / (2 * step) for j in range(n)])
    V_s = momentum_rate - dK_ds
    T = velocity_map(s)
    T_dot_sdot = (velocity_map(s + step * sdot) - velocity_map(s - step * sdot)) @ sdot / (2 * step)
    M = mass_matrix(thesis_to_pinocchio(s))
    return np.linalg.solve(T.T, V_s) - M @ T_dot_sdot


def solo_standing(robot) -> np.ndarray:
    """Solo-12 standing on its four feet: knees bent, feet on the ground z = 0."""
    q = pin.neutral(robot.model)
    q[7:] = [0, 0.8, -1.6, 0, 0.8, -1.6, 0, -0.8, 1.6, 0, -0.8, 1.6]
    q[2] -= robot.foot_positions(q)[:, 2].min()
    return q


def standing_configuration(robot) -> np.ndarray:
    """A configuration with every foot on the ground: the thesis's initial condition (4.4)
    for the stick insect, :func:`solo_standing` for a quadruped."""
    if hasattr(robot, "parameters"):
        return robot.initial_configuration()
    return solo_standing(robot)
