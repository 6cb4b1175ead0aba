"""The cartesian coordinates of thesis 3.2.1 and the factorisations of one state.

The cartesian coordinates are ``x = (body pose, 6; the N feet in I, 3N)``, with
``xdot = J v`` (3.5) and ``xddot = J vdot + Jdot v`` (3.6). The body block of ``J`` is the
identity on Pinocchio's free-flyer velocity (the body twist), so

    J = [[I, 0], [J_b, D]],   J^-1 = [[I, 0], [-D^-1 J_b, D^-1]],

applied through the 3x3 leg blocks (``insect.robot``). A foot on the ground is a constant
coordinate (3.4); its rows of ``x`` are the *constrained* rows ``c``, every other row
(body, feet in the air) is *free*, ``f``.

:class:`CartesianSystem` holds, per state, one Cholesky factorisation of ``M`` and one of
the Delassus matrix ``G_c = J_c M^-1 J_c^T`` per contact set; the dense ``J^-1`` and
``Lambda = J^-T M J^-1`` are built on demand (:mod:`.rigid` explains their use).

C++ twins: ``sim/core/src/sim/physics/cartesian.hpp``, ``sim/core/src/sim/physics/mass_factor.hpp``.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
from scipy.linalg.lapack import dpotrf, dpotrs

from stickinsect.errors import SolverError
from stickinsect.insect.robot import LeggedRobot, ModelTerms

_UP = np.array([0.0, 0.0, 1.0])
_layout_up: dict[int, np.ndarray] = {}  # the default (+z) normals array per foot count


# ---------------------------------------------------------------------------- index layout
class Layout:
    """Index arrays and constants of one robot (computed once per robot).

    The mass and gravity of the model are read here once: they only scale the
    unilateral tolerances.
    """

    def __init__(self, robot: LeggedRobot) -> None:
        n, nv = robot.n_feet, robot.nv
        self.n_feet, self.nv = n, nv
        x_columns = 6 + 3 * np.arange(n)[:, None] + np.arange(3)[None, :]  # (N, 3)
        self.foot_rows = x_columns  # rows of x holding foot k
        self.up = _layout_up.setdefault(n, np.broadcast_to(_UP, (n, 3)))
        self.gravity = robot.gravity_magnitude
        self.weight = robot.total_mass * self.gravity
        self.singular_tolerance = robot.singular_tolerance
        self._partitions: dict[bytes, tuple] = {}
        self._contact_rows: dict[bytes, np.ndarray] = {}

    def partition(self, mask: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(free rows, constrained rows) of ``x`` for a contact mask."""
        free, constrained = self.blocks(mask)[:2]
        return free, constrained

    def blocks(self, mask: np.ndarray) -> tuple[np.ndarray, ...]:
        """(free, constrained, and broadcast index pairs of the ff, cf, fc, cc blocks)."""
        key = mask.tobytes()
        found = self._partitions.get(key)
        if found is None:
            constrained = self.foot_rows[mask].ravel()
            free = np.setdiff1d(np.arange(self.nv), constrained)
            found = (
                free,
                constrained,
                (free[:, None], free[None, :]),
                (constrained[:, None], free[None, :]),
                (free[:, None], constrained[None, :]),
                (constrained[:, None], constrained[None, :]),
            )
            self._partitions[key] = found
        return found

    def contact_rows(self, mask: np.ndarray) -> np.ndarray:
        """Rows of the stacked foot Jacobian ``(3N, nv)`` (and of ``xdot[6:]``) held by ``mask``."""
        key = mask.tobytes()
        rows = self._contact_rows.get(key)
        if rows is None:
            rows = self._contact_rows[key] = self.foot_rows[mask].ravel() - 6
        return rows


@lru_cache(maxsize=16)
def layout_of(robot: LeggedRobot) -> Layout:
    """The robot's :class:`Layout` (cached: one per robot)."""
    return Layout(robot)


def up_normals(n_feet: int) -> np.ndarray | None:
    """The shared (+z) normals array of a robot with ``n_feet`` feet, if one was laid out.

    The unilateral tests compare against it by identity to take the flat-ground shortcut.
    """
    return _layout_up.get(n_feet)


# ---------------------------------------------------------------------------- J^-1 and Lambda
def _check_legs_regular(robot: LeggedRobot, layout: Layout, terms: ModelTerms) -> None:
    """Raise :class:`SingularJacobianError` if a leg block ``D`` is singular (``J^-1`` undefined).

    Cheap sufficient test first: ``sigma_min >= |det| / (sigma_1 sigma_2)`` and
    ``sigma_1 sigma_2 <= |D|_F^2 / 2``; only a leg that fails it gets the SVD test of
    :meth:`LeggedRobot.check_legs_regular` (the same criterion as ``J^-1``'s).
    """
    blocks = terms.leg_jacobians
    ratio = np.abs(np.linalg.det(blocks)) / np.einsum("kij,kij->k", blocks, blocks)
    if not 2.0 * min(ratio.tolist()) >= layout.singular_tolerance:  # also catches NaN
        robot.check_legs_regular(blocks)


class CartesianSystem:
    """The factorisations of one state, shared by dynamics, impacts and projection.

    Holds the Cholesky factor of ``M`` and, per contact set, the Delassus matrix
    ``G_c = J_c M^-1 J_c^T`` with its factor and ``M^-1 J_c^T``: everything the exact
    dynamics needs (see the module docstring). ``J^-1`` and ``Lambda = J^-T M J^-1`` of the
    cartesian form are built on first use (the thesis dynamics uses ``J^-1``).

    Parameters
    ----------
    robot, terms
        The model and its terms at (q, v).
    with_inertia : bool
        Exact dynamics (``Lambda`` available); the thesis dynamics builds ``J^-1`` at once.

    Raises
    ------
    SingularJacobianError
        A leg Jacobian is singular (``x`` is not a coordinate system there).
    """

    def __init__(self, robot: LeggedRobot, terms: ModelTerms, with_inertia: bool = True) -> None:
        self.robot = robot
        self.layout = layout = layout_of(robot)
        self.terms = terms
        self.with_inertia = with_inertia
        #: Stacked foot Jacobians ``(3N, nv)``: the rows of ``J`` below the body block.
        self.foot_jacobian = terms.foot_jacobians.reshape(3 * layout.n_feet, layout.nv)
        self._mass_factor: np.ndarray | None = None
        self._J_inverse: np.ndarray | None = None
        self._Lambda: np.ndarray | None = None
        self._contacts: dict[bytes, tuple] = {}
        self._factors: dict[bytes, tuple[np.ndarray, np.ndarray, np.ndarray]] = {}
        if with_inertia:
            _check_legs_regular(robot, layout, terms)
        else:
            self._J_inverse = robot.jacobian_inverse(terms)

    # -- v-space factorisations
    def solve_mass(self, rhs: np.ndarray) -> np.ndarray:
        """``M^-1 rhs`` by Cholesky (factor computed once per state)."""
        factor = self._mass_factor
        if factor is None:
            factor, info = dpotrf(self.terms.M, lower=1, clean=0)
            if info != 0:
                raise SolverError(f"mass matrix is not positive definite (LAPACK dpotrf info {info})")
            self._mass_factor = factor
        return dpotrs(factor, rhs, lower=1)[0]

    def contact_factor(self, mask: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """(rows, ``J_c``, ``M^-1 J_c^T``, Cholesky factor of ``G_c = J_c M^-1 J_c^T``).

        ``rows`` index the stacked foot Jacobian (and ``xdot[6:]``) held by ``mask``.
        """
        key = mask.tobytes()
        found = self._contacts.get(key)
        if found is None:
            rows = self.layout.contact_rows(mask)
            J_c = self.foot_jacobian[rows]
            M_inverse_J_cT = self.solve_mass(J_c.T)
            factor, info = dpotrf(J_c @ M_inverse_J_cT, lower=1, clean=0)
            if info != 0:
                raise SolverError(f"Delassus matrix is not positive definite (LAPACK dpotrf info {info})")
            found = self._contacts[key] = (rows, J_c, M_inverse_J_cT, factor)
        return found

    def solve_delassus(self, factor: np.ndarray, rhs: np.ndarray) -> np.ndarray:
        """``G_c^-1 rhs`` from the factor of :meth:`contact_factor`."""
        return dpotrs(factor, rhs, lower=1)[0]

    # -- cartesian form
    @property
    def J_inverse(self) -> np.ndarray:
        """``J^-1`` of (3.5) (built on first use)."""
        if self._J_inverse is None:
            self._J_inverse = self.robot.jacobian_inverse(self.terms)
        return self._J_inverse

    @property
    def Lambda(self) -> np.ndarray | None:
        """``Lambda = J^-T M J^-1`` (exact dynamics, built on first use; None in thesis dynamics)."""
        if self._Lambda is None and self.with_inertia:
            P = self.J_inverse
            self._Lambda = P.T @ self.terms.M @ P
        return self._Lambda

    def free_factor(self, mask: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(free rows, constrained rows, Cholesky factor of ``Lambda_ff``) for a mask."""
        key = mask.tobytes()
        found = self._factors.get(key)
        if found is None:
            free, constrained, ff, *_ = self.layout.blocks(mask)
            Lambda = self.Lambda
            if Lambda is None:
                raise SolverError("the free block's factor needs Lambda, which thesis dynamics does not build")
            factor, info = dpotrf(Lambda[ff], lower=1, clean=0)
            if info != 0:
                raise SolverError(f"Lambda_ff is not positive definite (LAPACK dpotrf info {info})")
            found = (free, constrained, factor)
            self._factors[key] = found
        return found

    def solve_free(self, factor: np.ndarray, rhs: np.ndarray) -> np.ndarray:
        """``Lambda_ff^-1 rhs`` from the factor of :meth:`free_factor`."""
        solution, _ = dpotrs(factor, rhs, lower=1)
        return solution

    def cartesian_velocity(self, v: np.ndarray) -> np.ndarray:
        """``xdot = J v`` (3.5)."""
        xdot = np.empty(self.layout.nv)
        xdot[:6] = v[:6]
        np.matmul(self.foot_jacobian, v, out=xdot[6:])
        return xdot


def cartesian_acceleration(system: CartesianSystem, a: np.ndarray, drift: np.ndarray, rows: np.ndarray) -> np.ndarray:
    """``xddot`` (3.6) for ``vdot = a``: the body twist rate, then ``J a + Jdot v`` on the
    feet, exactly zero on the rows held by the (sticking) contacts."""
    xddot = np.empty(system.layout.nv)
    xddot[:6] = a[:6]
    feet = xddot[6:]
    np.matmul(system.foot_jacobian, a, out=feet)
    feet += drift
    feet[rows] = 0.0
    return xddot


def scatter_feet(mask: np.ndarray, rows: np.ndarray) -> np.ndarray:
    """An (N, 3) array holding ``rows`` (3 per foot in ``mask``) and zeros elsewhere."""
    out = np.zeros((mask.size, 3))
    out[mask] = rows.reshape(-1, 3)
    return out
