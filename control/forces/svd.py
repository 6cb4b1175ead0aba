"""The thesis's force distribution (4.7), the reference: minimum-norm least squares by SVD,
dropping legs whose normal force comes out negative (4.2.3). Registered as ``"svd"``.

Least squares, minimum norm, through the singular value decomposition (LAPACK ``dgelsd``,
an SVD-based solver). A leg whose normal force comes out negative is dropped and the
system solved again, until every normal force is >= 0 (4.2.3). The wrench error is
``||[df; dtau / l]||`` (:mod:`.wrench`); where the wrench can be met exactly (three or
more feet not in a line) the minimum-norm answer does not depend on ``l``.

C++ twin: ``sim/core/src/control/forces/svd.hpp``.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import numpy.typing as npt
from scipy.linalg import lapack

from stickinsect.control.forces.interface import Distribution, ForceDistributor, register_distributor
from stickinsect.control.forces.wrench import (
    DEFAULT_LENGTH_SCALE,
    check_ground_frame,
    check_inputs,
    check_length_scale,
    wrench_residual,
)
from stickinsect.errors import InvalidInputError, SolverError

__all__ = [
    "NEGATIVE_TOLERANCE",
    "SVD_DROPS",
    "SVD_RCOND",
    "SVDForceDistributor",
    "distribute_svd",
    "distribute_svd_detailed",
    "svd_from_config",
]

#: A normal force below ``-NEGATIVE_TOLERANCE * force_scale`` counts as negative (4.2.3):
#: round-off of an exactly-zero force must not drop a leg.
NEGATIVE_TOLERANCE = 1e-12
#: Relative singular value below which ``dgelsd`` treats a direction as rank-deficient.
SVD_RCOND = 1e-10
#: Drop rules (4.2.3): which foot with a negative normal force leaves first.
SVD_DROPS = ("most_negative", "all_negative")

_UNIT_Z = np.array([0.0, 0.0, 1.0])  # the ground normal of a level body; read-only
_UNIT_Z.flags.writeable = False


class SVDForceDistributor(ForceDistributor):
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
        self.length_scale = check_length_scale(length_scale)
        if drop not in SVD_DROPS:
            raise InvalidInputError(f"drop must be one of {SVD_DROPS}, got {drop!r}")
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

    def distribute(
        self,
        feet: npt.ArrayLike,
        in_contact: npt.ArrayLike,
        wrench: npt.ArrayLike,
        ground_frame: npt.ArrayLike | None = None,
    ) -> Distribution:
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
            ``^B R_I``; its last column is the ground normal in body coordinates
            (None: a level body, normal = body z).
        """
        feet, in_contact, wrench = check_inputs(feet, in_contact, wrench)
        normal = _UNIT_Z if ground_frame is None else check_ground_frame(ground_frame)[:, 2]
        return self._distribute(feet, in_contact, wrench, normal)

    def _distribute(
        self, feet: np.ndarray, in_contact: np.ndarray, wrench: np.ndarray, normal: np.ndarray
    ) -> Distribution:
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
                gone = [i for i, n in zip(active, normals, strict=True) if n < threshold]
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
    feet: npt.ArrayLike,
    in_contact: npt.ArrayLike,
    wrench: npt.ArrayLike,
    ground_frame: npt.ArrayLike | None = None,
    length_scale: float = DEFAULT_LENGTH_SCALE,
    drop: str = "most_negative",
) -> Distribution:
    """:meth:`SVDForceDistributor.distribute` with its diagnostics (drops, residual).

    Minimum-norm least squares of (4.7), dropping legs whose normal force would be negative
    (4.2.3) and solving again.

    Parameters
    ----------
    feet : array_like, shape (N, 3)
        Foot positions (m), body coordinates, relative to the centre of mass.
    in_contact : array_like of bool, shape (N,)
        Feet on the ground.
    wrench : array_like, shape (6,)
        Desired force (N) and torque (N m) on the body, body coordinates (4.9, 4.10).
    ground_frame : array_like, shape (3, 3), optional
        ``^B R_I``; its last column is the ground normal in body coordinates (None: a level
        body, normal = body z).
    length_scale : float
        Lever arm ``l`` (m) that weighs torque errors against force errors.
    drop : {"most_negative", "all_negative"}
        Drop one leg per round (the most negative) or all negative ones at once.

    Returns
    -------
    Distribution
        ``forces`` (N, 3) in newtons, body coordinates (zero rows for feet in the air or
        dropped), with ``legs_dropped`` and the wrench ``residual``.
    """
    if length_scale == DEFAULT_LENGTH_SCALE and drop == "most_negative":
        distributor = _DEFAULT_SVD
    else:
        distributor = SVDForceDistributor(length_scale, drop)
    return distributor.distribute(feet, in_contact, wrench, ground_frame)


def distribute_svd(feet: npt.ArrayLike, in_contact: npt.ArrayLike, wrench: npt.ArrayLike) -> np.ndarray:
    """Ground forces (N, 3) by minimum-norm least squares with leg dropping (4.7, 4.2.3).

    ``feet`` (N, 3): foot positions in body coordinates relative to the body's centre of
    mass; ``in_contact`` (N,) bool; ``wrench`` (6,): desired force and torque on the body
    in body coordinates. Zero rows for feet in the air or dropped. Level ground normal
    (body z); see :func:`distribute_svd_detailed` for a tilted body and diagnostics.
    """
    return _DEFAULT_SVD.distribute(feet, in_contact, wrench).forces


def svd_from_config(config: Any, n_feet: int, weight: float) -> SVDForceDistributor:
    """The ``"svd"`` factory: ``config.length_scale`` and ``config.svd_drop`` (any number of feet)."""
    return SVDForceDistributor(config.length_scale, config.svd_drop)


register_distributor("svd", svd_from_config)
