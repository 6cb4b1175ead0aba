"""The force distribution as a quadratic programme (4.7 with normal forces >= 0 by constraint),
solved by OSQP. Registered as ``"qp"``.

Weighted wrench error plus a small force regularisation, normal forces >= 0, optionally a
friction pyramid ``|f_t| <= mu f_n`` per tangent and a maximum normal force. Solved by
OSQP, either through ``qpsolvers`` (which rebuilds the problem on every call) or through a
persistent ``osqp.OSQP`` workspace with a fixed sparsity pattern that is updated and
warm-started. The QP is solved in forces divided by a force scale (the body weight in the
controller, else the wrench's size) so that OSQP, a first-order method, sees numbers of
order one. The ground's normal and tangents are the columns of ``ground_frame`` = ``^B R_I``.

C++ twin: ``sim/core/src/control/forces/qp.hpp``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
import numpy.typing as npt
import scipy.sparse as sparse
from scipy.linalg import lapack

from stickinsect.control.forces.interface import Distribution, ForceDistributor, register_distributor
from stickinsect.control.forces.wrench import (
    DEFAULT_LENGTH_SCALE,
    check_ground_frame,
    check_inputs,
    check_length_scale,
    fill_grasp,
    wrench_residual,
)
from stickinsect.errors import InvalidInputError, SolverError

__all__ = [
    "QP_BACKENDS",
    "QPForceDistributor",
    "QPSettings",
    "USABLE_STATUSES",
    "distribute_qp",
    "distribute_qp_detailed",
    "qp_from_config",
]

#: OSQP statuses whose answer the distribution uses (see QPForceDistributor).
USABLE_STATUSES = ("solved", "solved inaccurate")
#: How the QP is solved: OSQP directly (set up once) or through qpsolvers.
QP_BACKENDS = ("osqp", "qpsolvers")


@dataclass(frozen=True)
class QPSettings:
    """The force-distribution QP.

    ::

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
            raise InvalidInputError(
                f"wrench_weights must be 6 non-negative numbers, not all zero; got {self.wrench_weights!r}"
            )
        if not (math.isfinite(self.force_regularisation) and self.force_regularisation > 0.0):
            raise InvalidInputError(f"force_regularisation must be positive, got {self.force_regularisation!r}")
        check_length_scale(self.length_scale)
        if self.force_scale is not None and not (math.isfinite(self.force_scale) and self.force_scale > 0.0):
            raise InvalidInputError(f"force_scale must be positive or None, got {self.force_scale!r}")
        if self.backend not in QP_BACKENDS:
            raise InvalidInputError(f"backend must be one of {QP_BACKENDS}, got {self.backend!r}")
        if not self.max_iter >= 1:
            raise InvalidInputError(f"max_iter must be >= 1, got {self.max_iter!r}")


class QPForceDistributor(ForceDistributor):
    """The force-distribution QP of :class:`QPSettings`, with warm starts between calls.

    With ``backend="osqp"`` the OSQP problem is set up once for all ``n_feet`` feet, with a
    fixed sparsity pattern (feet in the air have their forces bounded to zero), and each
    call only updates ``P``, ``q``, the bounds and, when the ground frame or ``mu``
    changes, ``A``; OSQP then reuses its symbolic factorisation and starts from the
    previous answer. With ``backend="qpsolvers"`` every call builds a
    :class:`qpsolvers.Problem` over the feet in contact and warm-starts it with the
    previous forces through ``initvals``.

    "solved inaccurate" (OSQP met its tolerances only loosely, typically on the
    ill-conditioned problems of two feet on a friction pyramid) is used, and counted in
    ``inaccurate_solves``: the forces are in units of the weight, so even loose
    tolerances leave them within about 1e-6 of it, while failing would end the walk.

    Parameters
    ----------
    n_feet : int
        Number of feet N (>= 1); every call's ``feet`` is (N, 3), body coordinates (m).
    settings : QPSettings, optional
        The problem: friction pyramid ``mu``, force bound (N), wrench weights, regularisation,
        length and force scales, backend; default ``QPSettings()``.

    Raises
    ------
    SolverError
        From :meth:`distribute`, when OSQP reports neither "solved" nor "solved
        inaccurate" (infeasible, maximum iterations, non-finite numbers).
    """

    def __init__(self, n_feet: int, settings: QPSettings | None = None) -> None:
        if not n_feet >= 1:
            raise InvalidInputError(f"n_feet must be >= 1, got {n_feet!r}")
        self.n_feet = int(n_feet)
        self.settings = settings if settings is not None else QPSettings()
        self._weights_sq = np.asarray(self.settings.wrench_weights, dtype=float) ** 2
        self._grasp = np.zeros((6, 3 * self.n_feet))
        self._previous = np.zeros(3 * self.n_feet)  # scaled forces of the last answer
        self._previous_dual: np.ndarray | None = None
        self._solver: Any = None  # osqp.OSQP (untyped), made on the first solve
        self._ext = None  # OSQP's extension solver object, called directly when available
        self._ground_frame: np.ndarray | None = None
        self._bounds_key: tuple | None = None  # (in_contact bytes, force scale) of _bounds_value
        self._bounds_value: tuple[np.ndarray, np.ndarray] | None = None
        self._clipped_from: tuple[np.ndarray, np.ndarray] | None = None  # bounds that _clipped is of
        self._clipped: tuple[np.ndarray, np.ndarray] | None = None  # them, clipped to +-OSQP_INFTY
        self.solves = 0
        self.inaccurate_solves = 0

    # ------------------------------------------------------------------ problem data
    def _scaled_problem(
        self, feet: np.ndarray, in_contact: np.ndarray, wrench: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray, float]:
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
        fill_grasp(grasp, feet / ell)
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
        if key == self._bounds_key and self._bounds_value is not None:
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
    def _setup_osqp(
        self, P: np.ndarray, q: np.ndarray, frame: np.ndarray, lower: np.ndarray, upper: np.ndarray
    ) -> None:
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

    def _solve_osqp(
        self, P: np.ndarray, q: np.ndarray, frame: np.ndarray, lower: np.ndarray, upper: np.ndarray
    ) -> tuple[np.ndarray, str, int]:
        if self._solver is None:
            self._setup_osqp(P, q, frame, lower, upper)
        else:
            # The bounds are sent even when unchanged: OSQP's bound update also resets
            # internal state (its rho vector), and the answers must not depend on that.
            kwargs = {"q": q, "l": lower, "u": upper, "Px": P[self._P_rows, self._P_cols]}
            if self._ground_frame is None or not np.array_equal(frame, self._ground_frame):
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
    def _solve_qpsolvers(
        self, P: np.ndarray, q: np.ndarray, frame: np.ndarray, in_contact: np.ndarray, force_scale: float
    ) -> tuple[np.ndarray, str, int]:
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
    def distribute(
        self,
        feet: npt.ArrayLike,
        in_contact: npt.ArrayLike,
        wrench: npt.ArrayLike,
        ground_frame: npt.ArrayLike | None = None,
    ) -> Distribution:
        """Ground forces (N, 3) for the feet in contact that best produce ``wrench``.

        Same arguments as :meth:`SVDForceDistributor.distribute`.

        Raises
        ------
        SolverError
            If OSQP does not solve the problem; the message carries its status and the
            problem (feet, contacts, wrench, settings).
        """
        feet, in_contact, wrench = check_inputs(feet, in_contact, wrench)
        if feet.shape[0] != self.n_feet:
            raise InvalidInputError(f"this distributor was built for {self.n_feet} feet, got {feet.shape[0]}")
        frame = check_ground_frame(ground_frame)
        return self._distribute(feet, in_contact, wrench, frame)

    def _distribute(
        self, feet: np.ndarray, in_contact: np.ndarray, wrench: np.ndarray, frame: np.ndarray
    ) -> Distribution:
        N = self.n_feet
        if not in_contact.any():
            self._previous[:] = 0.0
            return Distribution(
                np.zeros((N, 3)),
                0,
                np.zeros(N, dtype=bool),
                wrench_residual(feet, np.zeros((N, 3)), wrench, self.settings.length_scale),
                "qp",
            )
        P, q, force_scale = self._scaled_problem(feet, in_contact, wrench)
        x = self._unconstrained_optimum(P, q, in_contact, frame, force_scale)
        if x is not None:
            self._previous_dual = np.zeros(8 * N)  # no constraint active: zero multipliers
            return self._result(
                x, feet, in_contact, wrench, frame, force_scale, "solved", 0
            )  # 0 iterations: closed form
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

    def _unconstrained_optimum(
        self, P: np.ndarray, q: np.ndarray, in_contact: np.ndarray, frame: np.ndarray, force_scale: float
    ) -> np.ndarray | None:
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

    def _result(
        self,
        x: np.ndarray,
        feet: np.ndarray,
        in_contact: np.ndarray,
        wrench: np.ndarray,
        frame: np.ndarray,
        force_scale: float,
        status: str,
        iterations: int,
    ) -> Distribution:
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
    feet: npt.ArrayLike,
    in_contact: npt.ArrayLike,
    wrench: npt.ArrayLike,
    mu: float | None = None,
    *,
    max_normal_force: float | None = None,
    ground_frame: npt.ArrayLike | None = None,
    settings: QPSettings | None = None,
) -> Distribution:
    """The QP distribution with diagnostics, on a cached warm-started OSQP workspace.

    One :class:`QPForceDistributor` is kept per (number of feet, settings), so repeated
    calls reuse the factorisation pattern and warm-start from the previous answer.
    ``settings``, if given, overrides ``mu`` and ``max_normal_force``.
    """
    feet, in_contact, wrench = check_inputs(feet, in_contact, wrench)
    distributor = None
    if settings is None:
        default_key = (feet.shape[0], mu, max_normal_force)
        distributor = _QP_DEFAULT_CACHE.get(default_key)
        if distributor is None:
            settings = QPSettings(mu=mu, max_normal_force=max_normal_force)
    if distributor is None:
        settings = settings if settings is not None else QPSettings(mu=mu, max_normal_force=max_normal_force)
        key = (feet.shape[0], settings)
        distributor = _QP_CACHE.get(key)
        if distributor is None:
            distributor = _QP_CACHE[key] = QPForceDistributor(feet.shape[0], settings)
        if settings == QPSettings(mu=settings.mu, max_normal_force=settings.max_normal_force):
            _QP_DEFAULT_CACHE[(feet.shape[0], settings.mu, settings.max_normal_force)] = distributor
    return distributor._distribute(feet, in_contact, wrench, check_ground_frame(ground_frame))


def distribute_qp(
    feet: npt.ArrayLike, in_contact: npt.ArrayLike, wrench: npt.ArrayLike, mu: float | None = None
) -> np.ndarray:
    """Ground forces (N, 3) by the QP: normal forces >= 0, optional friction pyramid ``mu``.

    Same arguments and result as :func:`distribute_svd`; level ground normal (body z).

    Parameters
    ----------
    feet : array_like, shape (N, 3)
        Foot positions (m), body coordinates, relative to the centre of mass.
    in_contact : array_like of bool, shape (N,)
        Feet on the ground; the others get zero force.
    wrench : array_like, shape (6,)
        Desired force (N) and torque (N m) on the body, body coordinates (4.9, 4.10).
    mu : float, optional
        Friction coefficient of the pyramid ``|t_k . f_i| <= mu n . f_i``; None: no
        friction constraint.

    Returns
    -------
    numpy.ndarray, shape (N, 3)
        The forces (N) the ground exerts on the feet, body coordinates.

    Raises
    ------
    SolverError
        If OSQP fails (see :class:`QPForceDistributor`).
    """
    return distribute_qp_detailed(feet, in_contact, wrench, mu).forces


def qp_from_config(config: Any, n_feet: int, weight: float) -> QPForceDistributor:
    """The ``"qp"`` factory: ``config.qp_settings(weight)`` for ``n_feet`` feet, forces in
    units of the body ``weight`` (N); the friction pyramid is ``config.qp_friction``."""
    return QPForceDistributor(n_feet, config.qp_settings(weight))


register_distributor("qp", qp_from_config)
