"""Force distribution of the body controller (4.5-4.7) and the joint torques that realise it (4.11).

The ground forces ``f_i`` on the feet that are on the ground must produce the desired
wrench on the body,

    [f^B; tau^B] = sum_i [f_i; p_i x f_i]                                  (4.5)-(4.7)

with ``p_i`` the foot's position in body coordinates relative to the body's centre of
mass. Two solvers:

``svd`` (the thesis's, the reference)
    Least squares, minimum norm, through the singular value decomposition (LAPACK
    ``dgelsd``, an SVD-based solver). A leg whose normal force comes out negative is
    dropped and the system solved again, until every normal force is >= 0 (4.2.3).
``qp``
    A quadratic programme: weighted wrench error plus a small force regularisation,
    normal forces >= 0 by constraint, optionally a friction pyramid ``|f_t| <= mu f_n``
    per tangent and a maximum normal force. Solved by OSQP, either through ``qpsolvers``
    (which rebuilds the problem on every call) or through a persistent ``osqp.OSQP``
    workspace with a fixed sparsity pattern that is updated and warm-started.

Units and scaling. Both methods measure the wrench error as ``||[df; dtau / l]||`` with a
length scale ``l`` (``DEFAULT_LENGTH_SCALE`` = 20 mm, about the feet's distance from the
centre of mass): a torque error of ``tau`` counts as much as a force error of
``tau / l``. Where the wrench can be met exactly (three or more feet not in a line) the
minimum-norm answer does not depend on ``l``; it only weighs force against torque where
the wrench cannot be met. The QP is solved in forces divided by a force scale (the body
weight in the controller, else the wrench's size) so that OSQP, a first-order method,
sees numbers of order one.

Ground frame. Forces and feet are in body coordinates. The ground's normal and tangents
are given as ``ground_frame`` = ``^B R_I`` (its columns are the inertial x, y, z axes in
body coordinates; flat ground, normal = inertial z). The default, the identity, is a
level body.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sparse
from scipy.linalg import lapack

from stickinsect.insect.errors import InvalidInputError, NonFiniteError, SolverError

#: Lever arm (m) that converts torque errors into force errors: about the feet's
#: root-mean-square distance from the centre of mass in the nominal stance (19.7 mm).
DEFAULT_LENGTH_SCALE = 0.02
#: A normal force below ``-NEGATIVE_TOLERANCE * force_scale`` counts as negative (4.2.3):
#: round-off of an exactly-zero force must not drop a leg.
NEGATIVE_TOLERANCE = 1e-12
#: Relative singular value below which ``dgelsd`` treats a direction as rank-deficient.
SVD_RCOND = 1e-10


_MINUS_LEVI_CIVITA = np.zeros((3, 3, 3))
for _a, _b, _j in ((0, 1, 2), (1, 2, 0), (2, 0, 1)):
    _MINUS_LEVI_CIVITA[_a, _b, _j] = -1.0
    _MINUS_LEVI_CIVITA[_b, _a, _j] = 1.0
_IDENTITY_ROWS = np.eye(3)[:, None, :]
_UNIT_Z = np.array([0.0, 0.0, 1.0])
_IDENTITY_FRAME = np.eye(3)  # the default ground frame (level body); read-only
_IDENTITY_FRAME.flags.writeable = False
_UNIT_Z.flags.writeable = False


# ---------------------------------------------------------------------- results
#: OSQP statuses whose answer the distribution uses (see QPForceDistributor).
USABLE_STATUSES = ("solved", "solved inaccurate")

@dataclass
class Distribution:
    """A force distribution with its diagnostics.

    Attributes
    ----------
    forces : ndarray, shape (N, 3)
        Ground forces on the feet, body coordinates; zero rows for feet not used.
    legs_dropped : int
        Legs the SVD method dropped for a negative normal force (0 for the QP).
    dropped_mask : ndarray of bool, shape (N,)
        Which legs were dropped.
    residual : float
        Wrench error ``||[df; dtau / l]||`` in N (see :func:`wrench_residual`).
    method : str
        ``"svd"`` or ``"qp"``.
    status : str
        ``"solved"`` or the solver's status.
    iterations : int
        Solver iterations (drop-and-resolve rounds for the SVD, ADMM iterations for OSQP).
    fallback_used : bool
        True when the QP failed and the SVD answer was returned instead.
    """

    forces: np.ndarray
    legs_dropped: int
    dropped_mask: np.ndarray
    residual: float
    method: str
    status: str = "solved"
    iterations: int = 0
    fallback_used: bool = False


# ---------------------------------------------------------------------- checks
def _check_inputs(feet, in_contact, wrench) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    feet = np.asarray(feet, dtype=float)
    in_contact = np.asarray(in_contact, dtype=bool)
    wrench = np.asarray(wrench, dtype=float)
    if feet.ndim != 2 or feet.shape[1] != 3:
        raise InvalidInputError(f"feet must have shape (N, 3), got {feet.shape}")
    if in_contact.shape != (feet.shape[0],):
        raise InvalidInputError(
            f"in_contact must have shape ({feet.shape[0]},) to match feet, got {in_contact.shape}"
        )
    if wrench.shape != (6,):
        raise InvalidInputError(f"wrench must have shape (6,), got {wrench.shape}")
    # One finite sum is finite exactly when no entry is NaN or inf (barring overflow,
    # which the exact check then clears): cheap on the hot path.
    if not math.isfinite(float(feet.sum()) + float(wrench.sum())) and not (
        np.isfinite(feet).all() and np.isfinite(wrench).all()
    ):
        raise NonFiniteError(f"feet or wrench hold non-finite values: feet {feet.tolist()}, wrench {wrench.tolist()}")
    return feet, in_contact, wrench


def _check_ground_frame(ground_frame) -> np.ndarray:
    if ground_frame is None:
        return _IDENTITY_FRAME
    frame = np.asarray(ground_frame, dtype=float)
    if frame.shape != (3, 3) or not np.isfinite(frame).all():
        raise InvalidInputError(f"ground_frame must be a finite 3x3 rotation, got {frame!r}")
    if not np.allclose(frame.T @ frame, np.eye(3), atol=1e-8):
        raise InvalidInputError(f"ground_frame must be a rotation matrix (orthonormal), got {frame.tolist()}")
    return frame


def _check_length_scale(length_scale: float) -> float:
    if not (math.isfinite(length_scale) and length_scale > 0.0):
        raise InvalidInputError(f"length_scale must be a positive length in m, got {length_scale!r}")
    return float(length_scale)


# ---------------------------------------------------------------------- (4.5)-(4.7)
def grasp_matrix(feet: np.ndarray, length_scale: float = 1.0) -> np.ndarray:
    """The matrix of (4.7) for the given feet, torque rows divided by ``length_scale``.

    Parameters
    ----------
    feet : ndarray, shape (k, 3)
        Positions ``p_i`` of the feet used, body coordinates, relative to the centre of mass.
    length_scale : float
        ``l``; 1 gives (4.7) itself.

    Returns
    -------
    ndarray, shape (6, 3k)
        ``[[I_3 ... I_3], [p_1^ ... p_k^] / l]`` with ``p^`` the cross-product matrix.
    """
    k = feet.shape[0]
    matrix = np.zeros((6, 3 * k))
    _fill_grasp(matrix, feet / length_scale)
    return matrix


def _fill_grasp(matrix: np.ndarray, scaled_feet: np.ndarray) -> None:
    """Write (4.7) for ``scaled_feet`` (k, 3) into ``matrix`` (6, 3k), in place."""
    k = scaled_feet.shape[0]
    blocks = matrix.reshape(6, k, 3)
    blocks[:3] = _IDENTITY_ROWS
    # p^[a, b] = -eps_abj p_j = [[0, -z, y], [z, 0, -x], [-y, x, 0]]
    blocks[3:] = np.einsum("abj,kj->akb", _MINUS_LEVI_CIVITA, scaled_feet)


def wrench_of_forces(feet, forces) -> np.ndarray:
    """The wrench ``[sum f_i; sum p_i x f_i]`` that ground forces put on the body (4.5-4.7)."""
    feet = np.asarray(feet, dtype=float)
    forces = np.asarray(forces, dtype=float)
    # sum_i p_i x f_i written out: np.cross costs ~20 us on these tiny arrays.
    x, y, z = feet.T
    fx, fy, fz = forces.T
    wrench = np.empty(6)
    wrench[:3] = forces.sum(axis=0)
    wrench[3] = y @ fz - z @ fy
    wrench[4] = z @ fx - x @ fz
    wrench[5] = x @ fy - y @ fx
    return wrench


def wrench_residual(feet, forces, wrench, length_scale: float = DEFAULT_LENGTH_SCALE) -> float:
    """``||[sum f - f^B; (sum p x f - tau^B) / l]||`` in N: how far the forces miss the wrench."""
    error = wrench_of_forces(feet, forces) - np.asarray(wrench, dtype=float)
    error[3:] /= length_scale
    return float(np.linalg.norm(error))


# ---------------------------------------------------------------------- SVD (the reference)
class SVDForceDistributor:
    """Minimum-norm least squares of (4.7) by SVD, dropping legs with negative normal force.

    The SVD is LAPACK's ``dgelsd`` (divide-and-conquer SVD, the routine behind
    ``numpy.linalg.lstsq``) called directly with cached workspace sizes, which is about
    three times faster than ``numpy.linalg.lstsq`` on these 6 x 3k problems.

    Parameters
    ----------
    length_scale : float
        ``l`` of the wrench error (see the module notes).
    drop : {"most_negative", "all_negative"}
        How many legs each round drops: only the leg with the most negative normal force
        (default: a leg whose force was negative only because of another leg's is then
        kept), or every leg whose normal force is negative at once. The thesis says only
        "resolving (4.7) as if that leg was not on the ground".
    """

    def __init__(self, length_scale: float = DEFAULT_LENGTH_SCALE, drop: str = "most_negative") -> None:
        self.length_scale = _check_length_scale(length_scale)
        if drop not in ("most_negative", "all_negative"):
            raise InvalidInputError(f"drop must be 'most_negative' or 'all_negative', got {drop!r}")
        self.drop = drop
        self._workspace: dict[int, tuple] = {}

    def _workspace_for(self, k: int) -> tuple:
        """(matrix, rhs, lwork, liwork, flat view, index of +p, index of -p) for k feet.

        ``matrix`` (6, 3k, Fortran order) holds (4.7) with its constant identity rows and
        zeros written once; each solve writes only the six cross-product entries of each
        foot, through the flat view: ``flat[plus] = p`` and ``flat[minus] = -p`` for the
        scaled feet ``p`` flattened (x1, y1, z1, x2, ...).
        """
        workspace = self._workspace.get(k)
        if workspace is None:
            lwork, liwork, _ = lapack.dgelsd_lwork(6, 3 * k, 1)
            matrix = np.zeros((6, 3 * k), order="F")
            matrix[:3] = np.tile(np.eye(3), k)
            flat = matrix.T.reshape(-1)  # a view: entry (a, c) at 6 c + a
            if not np.shares_memory(flat, matrix):  # pragma: no cover - numpy always gives a view here
                raise AssertionError("grasp workspace view")
            plus, minus = [], []
            for i in range(3 * k):
                c = i - i % 3  # first column of the foot
                # p^ = [[0, -z, y], [z, 0, -x], [-y, x, 0]] in rows 3..5:
                # +x at (5, c+1), +y at (3, c+2), +z at (4, c); -x at (4, c+2), -y at (5, c), -z at (3, c+1)
                plus.append((6 * (c + 1) + 5, 6 * (c + 2) + 3, 6 * c + 4)[i % 3])
                minus.append((6 * (c + 2) + 4, 6 * c + 5, 6 * (c + 1) + 3)[i % 3])
            workspace = (
                matrix,
                np.zeros((max(6, 3 * k), 1), order="F"),
                int(lwork),
                int(liwork),
                flat,
                np.array(plus, dtype=np.intp),
                np.array(minus, dtype=np.intp),
            )
            self._workspace[k] = workspace
        return workspace

    def distribute(self, feet, in_contact, wrench, ground_frame=None) -> Distribution:
        """Ground forces (N, 3) for the feet in contact that best produce ``wrench``.

        Parameters
        ----------
        feet : array_like, shape (N, 3)
            Foot positions, body coordinates, relative to the centre of mass.
        in_contact : array_like of bool, shape (N,)
            Feet on the ground: the only ones the body controller uses (4.2.3).
        wrench : array_like, shape (6,)
            Desired (force, torque) on the body, body coordinates (4.9, 4.10).
        ground_frame : array_like, shape (3, 3), optional
            ``^B R_I``; its last column is the ground normal in body coordinates.
        """
        feet, in_contact, wrench = _check_inputs(feet, in_contact, wrench)
        normal = _UNIT_Z if ground_frame is None else _check_ground_frame(ground_frame)[:, 2]
        return self._distribute(feet, in_contact, wrench, normal)

    def _distribute(self, feet, in_contact, wrench, normal) -> Distribution:
        """The distribution for checked inputs: ``feet`` (N, 3), ``in_contact`` (N,) bool,
        ``wrench`` (6,), ``normal`` (3,) the ground normal in body coordinates.

        The bookkeeping (scaling, drops) is in plain floats; the (4.7) matrix of each
        number of feet is kept and only its cross-product entries are rewritten.
        """
        n_feet = feet.shape[0]
        ell = self.length_scale
        w = wrench.tolist()
        scaled_wrench = w[:3] + [w[3] / ell, w[4] / ell, w[5] / ell]
        force_scale = max(map(abs, scaled_wrench))
        threshold = -NEGATIVE_TOLERANCE * force_scale
        active = [i for i, c in enumerate(in_contact.tolist()) if c]
        drop_all = self.drop == "all_negative"
        dropped: list[int] = []
        forces = None
        rounds = 0
        residual = None
        tiny = False
        while active:
            rounds += 1
            k = len(active)
            matrix, rhs, lwork, liwork, flat, plus, minus = self._workspace_for(k)
            scaled = (feet / ell if k == n_feet else feet[active] / ell).ravel()
            flat[plus] = scaled
            flat[minus] = -scaled
            rhs[:6, 0] = scaled_wrench
            solution, _, _, info = lapack.dgelsd(matrix, rhs, lwork, liwork, SVD_RCOND)
            if info != 0:
                raise SolverError(f"LAPACK dgelsd failed (info = {info}) on feet {scaled.reshape(k, 3).tolist()}")
            x = solution[: 3 * k, 0]
            per_foot = x.reshape(k, 3)
            normals = (per_foot @ normal).tolist()
            lowest = min(normals)
            if lowest >= threshold:
                if k == n_feet:
                    forces = per_foot
                else:
                    forces = np.zeros((n_feet, 3))
                    forces[active] = per_foot
                if lowest >= 0.0:
                    error = matrix @ x
                    error -= rhs[:6, 0]
                    residual = math.sqrt(float(error @ error))
                else:
                    tiny = True
                break
            if drop_all:
                gone = [i for i, n in zip(active, normals) if n < threshold]
            else:
                gone = [active[normals.index(lowest)]]
            dropped += gone
            active = [i for i in active if i not in gone]
        if forces is None:
            forces = np.zeros((n_feet, 3))
        elif tiny:
            # Exact zeros for round-off negatives above the threshold.
            normals = forces @ normal
            negative = normals < 0.0
            forces[negative] -= np.outer(normals[negative], normal)
        if residual is None:
            residual = wrench_residual(feet, forces, wrench, ell)
        dropped_mask = np.zeros(n_feet, dtype=bool)
        if dropped:
            dropped_mask[dropped] = True
        return Distribution(
            forces=forces,
            legs_dropped=len(dropped),
            dropped_mask=dropped_mask,
            residual=residual,
            method="svd",
            iterations=rounds,
        )


_DEFAULT_SVD = SVDForceDistributor()


def distribute_svd_detailed(
    feet,
    in_contact,
    wrench,
    ground_frame=None,
    length_scale: float = DEFAULT_LENGTH_SCALE,
    drop: str = "most_negative",
) -> Distribution:
    """:meth:`SVDForceDistributor.distribute` with its diagnostics (drops, residual)."""
    if length_scale == DEFAULT_LENGTH_SCALE and drop == "most_negative":
        distributor = _DEFAULT_SVD
    else:
        distributor = SVDForceDistributor(length_scale, drop)
    return distributor.distribute(feet, in_contact, wrench, ground_frame)


def distribute_svd(feet, in_contact, wrench) -> np.ndarray:
    """Ground forces (N, 3) by minimum-norm least squares with leg dropping (4.7, 4.2.3).

    ``feet`` (N, 3): foot positions in body coordinates relative to the body's centre of
    mass; ``in_contact`` (N,) bool; ``wrench`` (6,): desired force and torque on the body
    in body coordinates. Zero rows for feet in the air or dropped. Level ground normal
    (body z); see :func:`distribute_svd_detailed` for a tilted body and diagnostics.
    """
    return _DEFAULT_SVD.distribute(feet, in_contact, wrench).forces


# ---------------------------------------------------------------------- QP
@dataclass(frozen=True)
class QPSettings:
    """The force-distribution QP.

    minimise  1/2 ||w_W (A f - w) / F||^2 + 1/2 eps ||f / F||^2
    subject to  0 <= n . f_i <= f_max, |t_k . f_i| <= mu n . f_i (k = 1, 2) if mu is set,
                f_i = 0 for feet in the air,

    with ``A`` of (4.7) with torque rows over ``length_scale`` and ``F`` the force scale.

    Attributes
    ----------
    mu : float or None
        Friction coefficient of the pyramid; None: no friction constraint.
    max_normal_force : float or None
        Upper bound on each normal force (N); None: unbounded.
    wrench_weights : tuple of 6 floats
        ``w_W``, weights of the (scaled) wrench error's six components.
    force_regularisation : float
        ``eps``: a small weight on the forces that makes the answer unique (minimum norm
        where the wrench is met) without noticeably costing wrench accuracy.
    length_scale : float
        ``l`` (m).
    force_scale : float or None
        ``F`` (N); None: the size of the scaled wrench of each call.
    backend : {"osqp", "qpsolvers"}
        ``"osqp"``: a persistent OSQP workspace, updated and warm-started (fast);
        ``"qpsolvers"``: ``qpsolvers.solve_problem(..., solver="osqp")`` each call.
    eps_abs, eps_rel, max_iter, polishing :
        OSQP settings; polishing refines the ADMM answer on its active set, to about
        machine precision when it succeeds.
    """

    mu: float | None = None
    max_normal_force: float | None = None
    wrench_weights: tuple[float, float, float, float, float, float] = (1.0, 1.0, 1.0, 1.0, 1.0, 1.0)
    force_regularisation: float = 1e-5
    length_scale: float = DEFAULT_LENGTH_SCALE
    force_scale: float | None = None
    backend: str = "osqp"
    eps_abs: float = 1e-7
    eps_rel: float = 1e-7
    max_iter: int = 4000
    polishing: bool = True

    def __post_init__(self) -> None:
        if self.mu is not None and not (math.isfinite(self.mu) and self.mu > 0.0):
            raise InvalidInputError(f"mu must be positive or None, got {self.mu!r}")
        if self.max_normal_force is not None and not (
            math.isfinite(self.max_normal_force) and self.max_normal_force > 0.0
        ):
            raise InvalidInputError(f"max_normal_force must be positive or None, got {self.max_normal_force!r}")
        weights = np.asarray(self.wrench_weights, dtype=float)
        if weights.shape != (6,) or not np.isfinite(weights).all() or (weights < 0).any() or not (weights > 0).any():
            raise InvalidInputError(f"wrench_weights must be 6 non-negative numbers, not all zero; got {self.wrench_weights!r}")
        if not (math.isfinite(self.force_regularisation) and self.force_regularisation > 0.0):
            raise InvalidInputError(f"force_regularisation must be positive, got {self.force_regularisation!r}")
        _check_length_scale(self.length_scale)
        if self.force_scale is not None and not (math.isfinite(self.force_scale) and self.force_scale > 0.0):
            raise InvalidInputError(f"force_scale must be positive or None, got {self.force_scale!r}")
        if self.backend not in ("osqp", "qpsolvers"):
            raise InvalidInputError(f"backend must be 'osqp' or 'qpsolvers', got {self.backend!r}")
        if not self.max_iter >= 1:
            raise InvalidInputError(f"max_iter must be >= 1, got {self.max_iter!r}")


class QPForceDistributor:
    """The force-distribution QP of :class:`QPSettings`, with warm starts between calls.

    With ``backend="osqp"`` the OSQP problem is set up once for all ``n_feet`` feet, with a
    fixed sparsity pattern (feet in the air have their forces bounded to zero), and each
    call only updates ``P``, ``q``, the bounds and, when the ground frame or ``mu``
    changes, ``A``; OSQP then reuses its symbolic factorisation and starts from the
    previous answer. With ``backend="qpsolvers"`` every call builds a
    :class:`qpsolvers.Problem` over the feet in contact and warm-starts it with the
    previous forces through ``initvals``.

    Raises
    ------
    SolverError
        From :meth:`distribute`, when OSQP reports neither "solved" nor "solved
        inaccurate" (infeasible, maximum iterations, non-finite numbers).

    "solved inaccurate" (OSQP met its tolerances only loosely, typically on the
    ill-conditioned problems of two feet on a friction pyramid) is used, and counted in
    ``inaccurate_solves``: the forces are in units of the weight, so even loose
    tolerances leave them within about 1e-6 of it, while failing would end the walk.
    """

    def __init__(self, n_feet: int = 6, settings: QPSettings | None = None) -> None:
        if not n_feet >= 1:
            raise InvalidInputError(f"n_feet must be >= 1, got {n_feet!r}")
        self.n_feet = int(n_feet)
        self.settings = settings if settings is not None else QPSettings()
        self._weights_sq = np.asarray(self.settings.wrench_weights, dtype=float) ** 2
        self._grasp = np.zeros((6, 3 * self.n_feet))
        self._previous = np.zeros(3 * self.n_feet)  # scaled forces of the last answer
        self._previous_dual: np.ndarray | None = None
        self._solver = None
        self._ext = None  # OSQP's extension solver object, called directly when available
        self._ground_frame: np.ndarray | None = None
        self._bounds_key: tuple | None = None  # (in_contact bytes, force scale) of _bounds_value
        self._bounds_value: tuple[np.ndarray, np.ndarray] | None = None
        self._clipped_from: tuple[np.ndarray, np.ndarray] | None = None  # bounds that _clipped is of
        self._clipped: tuple[np.ndarray, np.ndarray] | None = None  # them, clipped to +-OSQP_INFTY
        self.solves = 0
        self.inaccurate_solves = 0

    # ------------------------------------------------------------------ problem data
    def _scaled_problem(self, feet, in_contact, wrench):
        """(P dense, q, force scale) of the QP over all feet, in scaled forces."""
        s = self.settings
        ell = s.length_scale
        scaled_wrench = wrench.copy()
        scaled_wrench[3:] /= ell
        if s.force_scale is not None:
            force_scale = s.force_scale
        else:
            force_scale = float(np.abs(scaled_wrench).max()) or 1.0
        scaled_wrench /= force_scale
        grasp = self._grasp
        _fill_grasp(grasp, feet / ell)
        grasp.reshape(6, self.n_feet, 3)[:, ~in_contact, :] = 0.0
        weighted = grasp.T * self._weights_sq
        P = weighted @ grasp
        P.flat[:: 3 * self.n_feet + 1] += s.force_regularisation
        q = -(weighted @ scaled_wrench)
        return P, q, force_scale

    def _constraint_rows(self, frame: np.ndarray) -> np.ndarray:
        """Per-foot constraint rows (5, 3): normal, then mu n -+ t1, mu n -+ t2."""
        t1, t2, n = frame[:, 0], frame[:, 1], frame[:, 2]
        mu = self.settings.mu if self.settings.mu is not None else 1.0
        return np.array([n, mu * n - t1, mu * n + t1, mu * n - t2, mu * n + t2])

    def _bounds(self, in_contact: np.ndarray, force_scale: float) -> tuple[np.ndarray, np.ndarray]:
        """(lower, upper) of the constraints; the same (read-only) arrays while the
        contact set and the force scale stay the same."""
        key = (in_contact.tobytes(), force_scale)
        if key == self._bounds_key:
            return self._bounds_value
        lower, upper = self._compute_bounds(in_contact, force_scale)
        lower.flags.writeable = False
        upper.flags.writeable = False
        self._bounds_key, self._bounds_value = key, (lower, upper)
        return lower, upper

    def _compute_bounds(self, in_contact: np.ndarray, force_scale: float) -> tuple[np.ndarray, np.ndarray]:
        s = self.settings
        N = self.n_feet
        lower = np.empty(8 * N)
        upper = np.empty(8 * N)
        box = np.repeat(in_contact, 3)
        lower[: 3 * N] = np.where(box, -np.inf, 0.0)
        upper[: 3 * N] = np.where(box, np.inf, 0.0)
        lower[3 * N : 4 * N] = 0.0
        upper[3 * N : 4 * N] = np.inf if s.max_normal_force is None else s.max_normal_force / force_scale
        lower[4 * N :] = 0.0 if s.mu is not None else -np.inf
        upper[4 * N :] = np.inf
        return lower, upper

    # ------------------------------------------------------------------ direct OSQP
    def _setup_osqp(self, P: np.ndarray, q, frame, lower, upper) -> None:
        import osqp

        N = self.n_feet
        n = 3 * N
        rows, cols = np.triu_indices(n)  # row-major upper triangle
        order = np.lexsort((rows, cols))  # CSC order: by column, then row
        self._P_rows, self._P_cols = rows[order], cols[order]
        indptr = np.concatenate([[0], np.cumsum(np.bincount(self._P_cols, minlength=n))])
        P_csc = sparse.csc_matrix((P[self._P_rows, self._P_cols], self._P_rows, indptr), shape=(n, n))
        A_csc = self._constraint_matrix(frame)
        s = self.settings
        self._solver = osqp.OSQP()
        self._solver.setup(
            P_csc,
            q,
            A_csc,
            lower,
            upper,
            verbose=False,
            eps_abs=s.eps_abs,
            eps_rel=s.eps_rel,
            max_iter=s.max_iter,
            polishing=s.polishing,
            warm_starting=True,
        )
        self._ground_frame = frame.copy()
        # The Python wrapper's update() and solve() cost about as much as OSQP's own work on
        # this small problem; call its extension object directly when it has the usual
        # methods (osqp 1.x), doing what the wrapper does (bounds clipped to OSQP_INFTY).
        ext = getattr(self._solver, "_solver", None)
        methods = ("update_data_vec", "update_data_mat", "warm_start", "solve", "info", "solution")
        self._ext = ext if ext is not None and all(hasattr(ext, name) for name in methods) else None
        if self._ext is not None:
            self._osqp_infinity = float(self._solver.constant("OSQP_INFTY"))

    def _dense_constraints(self, frame: np.ndarray) -> np.ndarray:
        """The constraint matrix (8N, 3N), dense: identity (box), normals, friction rows."""
        N = self.n_feet
        per_foot = self._constraint_rows(frame)  # (5, 3)
        dense = np.zeros((8 * N, 3 * N))
        dense[: 3 * N, : 3 * N] = np.eye(3 * N)
        for i in range(N):
            dense[3 * N + i, 3 * i : 3 * i + 3] = per_foot[0]
            dense[4 * N + 4 * i : 4 * N + 4 * i + 4, 3 * i : 3 * i + 3] = per_foot[1:]
        return dense

    def _constraint_matrix(self, frame: np.ndarray) -> sparse.csc_matrix:
        """Rows: identity (3N, box), normals (N), friction (4N); fixed pattern."""
        N = self.n_feet
        dense = self._dense_constraints(frame)
        pattern = dense != 0.0
        # Keep every entry of the constraint rows in the pattern, even if zero now.
        for i in range(N):
            pattern[3 * N + i, 3 * i : 3 * i + 3] = True
            pattern[4 * N + 4 * i : 4 * N + 4 * i + 4, 3 * i : 3 * i + 3] = True
        rows, cols = np.nonzero(pattern.T)  # column-major: (col, row) pairs
        cols, rows = rows, cols
        self._A_rows, self._A_cols = rows, cols
        indptr = np.concatenate([[0], np.cumsum(np.bincount(cols, minlength=3 * N))])
        return sparse.csc_matrix((dense[rows, cols], rows, indptr), shape=(8 * N, 3 * N))

    def _solve_osqp(self, P, q, frame, lower, upper) -> tuple[np.ndarray, str, int]:
        if self._solver is None:
            self._setup_osqp(P, q, frame, lower, upper)
        else:
            # The bounds are sent even when unchanged: OSQP's bound update also resets
            # internal state (its rho vector), and the answers must not depend on that.
            kwargs = {"q": q, "l": lower, "u": upper, "Px": P[self._P_rows, self._P_cols]}
            if not np.array_equal(frame, self._ground_frame):
                kwargs["Ax"] = self._dense_constraints(frame)[self._A_rows, self._A_cols]
                self._ground_frame = frame.copy()
            if self._ext is None:
                self._solver.update(**kwargs)
            else:
                ext = self._ext
                source = self._clipped_from
                if source is None or source[0] is not lower or source[1] is not upper:
                    infinity = self._osqp_infinity  # what the wrapper's update() does
                    self._clipped = (np.maximum(lower, -infinity), np.minimum(upper, infinity))
                    self._clipped_from = (lower, upper)
                ext.update_data_vec(q=q, l=self._clipped[0], u=self._clipped[1])
                ext.update_data_mat(P_x=kwargs["Px"], P_i=None, A_x=kwargs.get("Ax"), A_i=None)
        if self._ext is None:
            if self._previous_dual is not None:
                self._solver.warm_start(x=self._previous, y=self._previous_dual)
            else:
                self._solver.warm_start(x=self._previous)
            result = self._solver.solve(raise_error=False)  # status checked below
            info, x, y = result.info, result.x, result.y
        else:
            ext = self._ext
            ext.warm_start(self._previous, self._previous_dual)
            ext.solve()
            info, solution = ext.info, ext.solution
            x, y = solution.x, solution.y
        status = str(info.status)
        iterations = int(info.iter)
        if status not in USABLE_STATUSES or x is None or not np.isfinite(x).all():
            self._previous_dual = None
            return np.full(3 * self.n_feet, np.nan), status, iterations
        self._previous_dual = np.array(y, dtype=float)
        return np.array(x, dtype=float), status, iterations

    # ------------------------------------------------------------------ qpsolvers
    def _solve_qpsolvers(self, P, q, frame, in_contact, force_scale) -> tuple[np.ndarray, str, int]:
        import qpsolvers

        s = self.settings
        active = np.flatnonzero(in_contact)
        columns = (3 * active[:, None] + np.arange(3)).ravel()
        k = active.size
        per_foot = self._constraint_rows(frame)
        blocks = [per_foot[:1]]  # -n . f <= 0
        bounds = [np.zeros(1)]
        if s.max_normal_force is not None:
            blocks.append(-per_foot[:1])
            bounds.append(np.array([-s.max_normal_force / force_scale]))
        if s.mu is not None:
            blocks.append(per_foot[1:])
            bounds.append(np.zeros(4))
        rows_per_foot = -np.vstack(blocks)  # G f <= h, from rows . f >= b
        h_per_foot = -np.concatenate(bounds)
        G = sparse.block_diag([rows_per_foot] * k, format="csc")
        h = np.tile(h_per_foot, k)
        problem = qpsolvers.Problem(sparse.csc_matrix(P[np.ix_(columns, columns)]), q[columns], G, h)
        solution = qpsolvers.solve_problem(
            problem,
            solver="osqp",
            initvals=self._previous[columns],
            eps_abs=s.eps_abs,
            eps_rel=s.eps_rel,
            max_iter=s.max_iter,
            polishing=s.polishing,
        )
        x = np.zeros(3 * self.n_feet)
        status = "solved" if solution.found else "not solved"
        extras = getattr(solution, "extras", {}) or {}
        info = extras.get("info") if isinstance(extras, dict) else None
        if info is not None:
            status = str(getattr(info, "status", status))
        iterations = int(getattr(info, "iter", 0)) if info is not None else 0
        if not solution.found or solution.x is None or not np.isfinite(solution.x).all():
            return np.full(3 * self.n_feet, np.nan), status, iterations
        x[columns] = solution.x
        return x, "solved", iterations

    # ------------------------------------------------------------------ public
    def distribute(self, feet, in_contact, wrench, ground_frame=None) -> Distribution:
        """Ground forces (N, 3) for the feet in contact that best produce ``wrench``.

        Same arguments as :meth:`SVDForceDistributor.distribute`.

        Raises
        ------
        SolverError
            If OSQP does not solve the problem; the message carries its status and the
            problem (feet, contacts, wrench, settings).
        """
        feet, in_contact, wrench = _check_inputs(feet, in_contact, wrench)
        if feet.shape[0] != self.n_feet:
            raise InvalidInputError(f"this distributor was built for {self.n_feet} feet, got {feet.shape[0]}")
        frame = _check_ground_frame(ground_frame)
        return self._distribute(feet, in_contact, wrench, frame)

    def _distribute(self, feet, in_contact, wrench, frame) -> Distribution:
        N = self.n_feet
        if not in_contact.any():
            self._previous[:] = 0.0
            return Distribution(
                np.zeros((N, 3)), 0, np.zeros(N, dtype=bool),
                wrench_residual(feet, np.zeros((N, 3)), wrench, self.settings.length_scale), "qp",
            )
        P, q, force_scale = self._scaled_problem(feet, in_contact, wrench)
        x = self._unconstrained_optimum(P, q, in_contact, frame, force_scale)
        if x is not None:
            self._previous_dual = np.zeros(8 * N)  # no constraint active: zero multipliers
            return self._result(x, feet, in_contact, wrench, frame, force_scale, "solved", 0)  # 0 iterations: closed form
        if self.settings.backend == "osqp":
            lower, upper = self._bounds(in_contact, force_scale)
            x, status, iterations = self._solve_osqp(P, q, frame, lower, upper)
        else:
            x, status, iterations = self._solve_qpsolvers(P, q, frame, in_contact, force_scale)
        self.solves += 1
        if status == "solved inaccurate":
            self.inaccurate_solves += 1
        if status not in USABLE_STATUSES:
            self._previous[:] = 0.0
            raise SolverError(
                f"force-distribution QP not solved (OSQP status {status!r} after {iterations} iterations); "
                f"feet {feet.tolist()}, in_contact {in_contact.tolist()}, wrench {wrench.tolist()}, "
                f"settings {self.settings}"
            )
        return self._result(x, feet, in_contact, wrench, frame, force_scale, status, iterations)

    def _unconstrained_optimum(self, P, q, in_contact, frame, force_scale) -> np.ndarray | None:
        """The minimiser of the QP's objective without its inequalities, if it meets them.

        The objective is strictly convex (the force regularisation makes P positive
        definite), so a feasible unconstrained minimiser is *the* QP optimum, exactly: in
        most walking steps no normal-force, friction or load bound is active and one
        Cholesky solve replaces the iterative solver.
        """
        # Feet in the air have zero grasp columns, so their rows of P are the
        # regularisation alone and their q entries zero: the full solve gives them x = 0.
        _, x, info = lapack.dposv(P, -q)
        if info != 0:
            return None
        forces = x.reshape(self.n_feet, 3)[in_contact]
        normal = frame[:, 2]
        normal_forces = forces @ normal
        s = self.settings
        if normal_forces.min() < 0.0:
            return None
        if s.max_normal_force is not None and normal_forces.max() > s.max_normal_force / force_scale:
            return None
        if s.mu is not None:
            tangential = np.abs(forces @ frame[:, :2])  # pyramid: |t_k . f| <= mu n . f
            if (tangential > s.mu * normal_forces[:, None]).any():
                return None
        return x

    def _result(self, x, feet, in_contact, wrench, frame, force_scale, status, iterations) -> Distribution:
        """The distribution of the scaled solution ``x``; it becomes the next warm start."""
        N = self.n_feet
        self._previous[:] = x
        forces = x.reshape(N, 3) * force_scale
        forces[~in_contact] = 0.0
        # OSQP meets the constraints to its tolerance; remove what is left of a negative
        # normal force so that none is ever returned (the change is below the tolerance).
        normal = frame[:, 2]
        normals = forces @ normal
        tiny = normals < 0.0
        if tiny.any():
            forces[tiny] -= np.outer(normals[tiny], normal)
        return Distribution(
            forces=forces,
            legs_dropped=0,
            dropped_mask=np.zeros(N, dtype=bool),
            residual=wrench_residual(feet, forces, wrench, self.settings.length_scale),
            method="qp",
            status=status,
            iterations=iterations,
        )


_QP_CACHE: dict[tuple, QPForceDistributor] = {}
#: (number of feet, mu, max_normal_force) -> the _QP_CACHE entry of the default settings
#: with those two, so that repeated calls need not build and validate a QPSettings.
_QP_DEFAULT_CACHE: dict[tuple, QPForceDistributor] = {}


def distribute_qp_detailed(
    feet,
    in_contact,
    wrench,
    mu: float | None = None,
    *,
    max_normal_force: float | None = None,
    ground_frame=None,
    settings: QPSettings | None = None,
) -> Distribution:
    """The QP distribution with diagnostics, on a cached warm-started OSQP workspace.

    One :class:`QPForceDistributor` is kept per (number of feet, settings), so repeated
    calls reuse the factorisation pattern and warm-start from the previous answer.
    ``settings``, if given, overrides ``mu`` and ``max_normal_force``.
    """
    feet, in_contact, wrench = _check_inputs(feet, in_contact, wrench)
    distributor = None
    if settings is None:
        default_key = (feet.shape[0], mu, max_normal_force)
        distributor = _QP_DEFAULT_CACHE.get(default_key)
        if distributor is None:
            settings = QPSettings(mu=mu, max_normal_force=max_normal_force)
    if distributor is None:
        key = (feet.shape[0], settings)
        distributor = _QP_CACHE.get(key)
        if distributor is None:
            distributor = _QP_CACHE[key] = QPForceDistributor(feet.shape[0], settings)
        if settings == QPSettings(mu=settings.mu, max_normal_force=settings.max_normal_force):
            _QP_DEFAULT_CACHE[(feet.shape[0], settings.mu, settings.max_normal_force)] = distributor
    return distributor._distribute(feet, in_contact, wrench, _check_ground_frame(ground_frame))


def distribute_qp(feet, in_contact, wrench, mu: float | None = None) -> np.ndarray:
    """Ground forces (N, 3) by the QP: normal forces >= 0, optional friction pyramid ``mu``.

    Same arguments and result as :func:`distribute_svd`; level ground normal (body z).

    Raises
    ------
    SolverError
        If OSQP fails (see :class:`QPForceDistributor`).
    """
    return distribute_qp_detailed(feet, in_contact, wrench, mu).forces


# ---------------------------------------------------------------------- (4.11)
def torques_from_forces(leg_jacobians_body: np.ndarray, forces: np.ndarray) -> np.ndarray:
    """``tau_B_i = -J_l_i^T f_i`` (4.11): leg joint torques that press foot i on the ground
    with ``-f_i``, so that the ground pushes back with ``f_i``.

    Parameters
    ----------
    leg_jacobians_body : ndarray, shape (N, 3, 3)
        ``J_l_i`` (leg joint rates to foot velocity in body coordinates).
    forces : ndarray, shape (N, 3)
        Ground forces on the feet, body coordinates.

    Returns
    -------
    ndarray, shape (N, 3)
        Joint torques per leg, in the order of ``robot.leg_velocity_indices``.
    """
    return -np.einsum("kij,ki->kj", leg_jacobians_body, forces)
