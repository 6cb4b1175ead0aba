"""The theory of chapter 2: G (2.3), L (2.4, 2.5), Lemma 2.2's factors, the coupling (2.8),
the desired differences (2.10, 2.11) and the phase maps (2.12, 2.13), the single copy.

Legs are numbered as in the thesis, 1..6 = L1, L2, L3, R1, R2, R3 (array index 0..5).
Each leg has a period-2 phase ``theta`` (2.12): ``[0, 1)`` stance, ``[1, 2)`` swing. The
coupling (2.2) acts on the *transformed phase* ``theta~`` of period ``P = 1 + r``::

    theta~ = theta               in stance (0 <= theta < 1)
    theta~ = 1 + r (theta - 1)   in swing  (1 <= theta < 2)

This is the inverse of (2.13) as printed, which maps a period-(1+r) phase to period 2; the
coupling needs the period-(1+r) phase, so that the desired differences (2.10, 2.11) hold.
The transformed phases obey (2.2) exactly::

    d theta~_i/dt = omega + sum_j g_ij H(phi_ij_d - (theta~_i - theta~_j)),  omega = r / t_swing

and ``d theta/dt = d theta~/dt`` in stance, ``(d theta~/dt) / r`` in swing, which reproduces
(2.12) (``r/t_swing`` in stance, ``1/t_swing`` in swing) for the uncoupled oscillator.

Phase differences are circular: the coupling uses ``psi = phi_d - phi`` wrapped to
``[-P/2, P/2)``; reported differences are wrapped to ``[0, P)``, where the desired pattern
(``phi_ipsi = r + (1-r)/8``, ``phi_contra = P/2``) lies away from the cut. See docs/cpg.md.
The network itself (the integrator) is :mod:`stickinsect.control.gait.cpg`.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Mapping
from typing import Any

import numpy as np
import numpy.typing as npt

from stickinsect.errors import InvalidInputError, NonFiniteError, TheoremWarning
from stickinsect.insect.parameters import CONTRALATERAL_PAIRS, IPSILATERAL_PAIRS, LEG_NAMES, NEIGHBOUR_PAIRS
from stickinsect.schema import finite_float

__all__ = [
    "EDGES",
    "IPSILATERAL_EDGES",
    "CONTRALATERAL_EDGES",
    "LEG_NAMES",
    "check_r",
    "check_positive",
    "coupling_function",
    "coupling_function_integral",
    "default_gains",
    "validate_gains",
    "loop_condition_residuals",
    "warn_if_loop_broken",
    "coupling_matrix",
    "loop_matrix",
    "difference_matrix",
    "lemma_factors",
    "desired_phase_differences",
    "ipsilateral_difference",
    "transformed_phase",
    "period2_phase",
    "period2_phase_of_wrapped",
    "steady_state_phases",
    "wrap_difference",
    "oscillator_rates",
    "lyapunov_function",
]

#: Phase-difference order of (2.3): edge (i, j) is phi_ij = theta_i - theta_j
#: (:data:`stickinsect.insect.parameters.NEIGHBOUR_PAIRS`).
EDGES: tuple[tuple[int, int], ...] = NEIGHBOUR_PAIRS
#: The ipsilateral edges of :data:`EDGES`, 21, 32, 54, 65 (:data:`~stickinsect.insect.parameters.IPSILATERAL_PAIRS`).
IPSILATERAL_EDGES: tuple[tuple[int, int], ...] = IPSILATERAL_PAIRS
#: The contralateral edges, 41, 52, 63 (:data:`~stickinsect.insect.parameters.CONTRALATERAL_PAIRS`).
CONTRALATERAL_EDGES: tuple[tuple[int, int], ...] = CONTRALATERAL_PAIRS

Gains = Mapping[tuple[int, int], float]
GainsLike = Gains | float | None

_NEIGHBOUR_PAIRS = frozenset(EDGES) | frozenset((j, i) for i, j in EDGES)


# ---------------------------------------------------------------------------------------
# Validation helpers
# ---------------------------------------------------------------------------------------
def check_r(r: object) -> float:
    """``r`` as a float, after checking it lies in (0, 1].

    Raises
    ------
    InvalidInputError, NonFiniteError
    """
    x = finite_float(r, "r")
    if not 0.0 < x <= 1.0:
        raise InvalidInputError(f"r = t_swing/t_stance must lie in (0, 1], got {x}")
    return x


def check_positive(value: object, name: str) -> float:
    """``value`` as a float > 0 (see :func:`finite_float`), named ``name`` in errors."""
    x = finite_float(value, name)
    if x <= 0.0:
        raise InvalidInputError(f"{name} must be > 0, got {x}")
    return x


# ---------------------------------------------------------------------------------------
# Coupling function (2.8)
# ---------------------------------------------------------------------------------------
def coupling_function(s: float | np.ndarray, sigma_max: float) -> Any:
    """Coupling function H of (2.8), ``H(s) = sin(pi/2 * s / sigma_max)``.

    Parameters
    ----------
    s : float or array_like
        Phase error ``phi_d - phi`` (transformed-phase units).
    sigma_max : float
        Error at which H reaches its maximum 1; must be > 0.

    Returns
    -------
    float or numpy.ndarray
        H(s), same shape as ``s``.
    """
    sigma = check_positive(sigma_max, "sigma_max")
    if np.ndim(s) == 0:
        return math.sin(0.5 * math.pi * float(s) / sigma)
    return np.sin(0.5 * np.pi * np.asarray(s, dtype=float) / sigma)


def coupling_function_integral(s: float | np.ndarray, sigma_max: float) -> Any:
    """Integral of H from 0 to ``s``: ``(2 sigma_max / pi) (1 - cos(pi s / (2 sigma_max)))``.

    It is even in ``s``, so the Lyapunov function built from it is continuous across the
    wrap of the phase error at ``+-P/2``.
    """
    sigma = check_positive(sigma_max, "sigma_max")
    k = 0.5 * np.pi / sigma
    return (1.0 - np.cos(k * np.asarray(s, dtype=float))) / k


# ---------------------------------------------------------------------------------------
# Gains
# ---------------------------------------------------------------------------------------
def default_gains(g: float) -> dict[tuple[int, int], float]:
    """Symmetric gains ``g_ij = g_ji = g`` on every pair of Fig. 2.2c (14 directed pairs).

    Symmetric gains satisfy the loop conditions of Theorem 2.1 (end of 2.4.1).
    """
    gv = check_positive(g, "gain g")
    return {pair: gv for e in EDGES for pair in (e, (e[1], e[0]))}


def validate_gains(gains: Gains) -> dict[tuple[int, int], float]:
    """Check and complete a gain mapping.

    Every neighbour pair of Fig. 2.2c needs a gain; a pair given in one direction only gets
    the same gain the other way (the thesis's symmetric choice).

    Raises
    ------
    InvalidInputError
        Unknown pair (not nearest neighbours), missing pair, or a gain <= 0.
    NonFiniteError
        A gain is NaN or infinite.
    """
    if not isinstance(gains, Mapping):
        raise InvalidInputError(f"gains must be a mapping (i, j) -> g_ij or a number, got {type(gains).__name__}")
    out: dict[tuple[int, int], float] = {}
    for key, value in gains.items():
        try:
            pair = (int(key[0]), int(key[1]))
        except (TypeError, ValueError, IndexError) as exc:
            raise InvalidInputError(f"gain key {key!r} is not a leg pair (i, j)") from exc
        if len(key) != 2 or pair not in _NEIGHBOUR_PAIRS:
            raise InvalidInputError(
                f"gain key {key!r} is not a nearest-neighbour pair of Fig. 2.2c (allowed: {sorted(_NEIGHBOUR_PAIRS)})"
            )
        out[pair] = check_positive(value, f"gain g_{pair[0]}{pair[1]}")
    for i, j in EDGES:
        if (i, j) not in out and (j, i) not in out:
            raise InvalidInputError(f"no gain given for legs {i} and {j} (g_{i}{j} or g_{j}{i})")
        out.setdefault((i, j), out.get((j, i), 0.0))
        out.setdefault((j, i), out[(i, j)])
    return out


def loop_condition_residuals(gains: Gains) -> tuple[float, float]:
    """Relative residuals of the two loop conditions of Theorem 2.1.

    ``g14 g45 g52 g21 = g12 g25 g54 g41`` and ``g23 g36 g65 g52 = g25 g56 g63 g32``; each
    residual is ``|lhs - rhs| / max(lhs, rhs)`` (0 when the condition holds).
    """
    g = validate_gains(gains)

    def rel(a: float, b: float) -> float:
        return abs(a - b) / max(a, b)

    first = rel(g[1, 4] * g[4, 5] * g[5, 2] * g[2, 1], g[1, 2] * g[2, 5] * g[5, 4] * g[4, 1])
    second = rel(g[2, 3] * g[3, 6] * g[6, 5] * g[5, 2], g[2, 5] * g[5, 6] * g[6, 3] * g[3, 2])
    return first, second


_LOOP_TOLERANCE = 1e-9


def warn_if_loop_broken(gains: Gains) -> None:
    """Warn (:class:`TheoremWarning`) when ``gains`` break the loop conditions of Theorem 2.1."""
    first, second = loop_condition_residuals(gains)
    if max(first, second) > _LOOP_TOLERANCE:
        warnings.warn(
            "gains break the loop conditions of Theorem 2.1 (relative residuals "
            f"{first:.3g}, {second:.3g}): A of Lemma 2.2 is not symmetric and the Lyapunov "
            "proof no longer holds; the desired pattern is still an equilibrium and is "
            "locally stable (positive gains), but global convergence is not guaranteed",
            TheoremWarning,
            stacklevel=3,
        )


# ---------------------------------------------------------------------------------------
# The theory: G (2.3), L (2.4), A and Lambda (2.6, 2.7)
# ---------------------------------------------------------------------------------------
def coupling_matrix(gains: Gains) -> np.ndarray:
    """The 7x7 matrix G of (2.3), ``phi' = xi + G H(phi_d - phi)``.

    Rows and columns in the order (21, 32, 54, 65, 41, 52, 63).

    Parameters
    ----------
    gains : Mapping[tuple[int, int], float]
        ``(i, j) -> g_ij``, legs numbered 1..6 as in the thesis.
    """
    g = validate_gains(gains)
    return np.array(
        [
            [g[1, 2] + g[2, 1], -g[2, 3], 0, 0, g[1, 4], -g[2, 5], 0],
            [-g[2, 1], g[2, 3] + g[3, 2], 0, 0, 0, g[2, 5], -g[3, 6]],
            [0, 0, g[4, 5] + g[5, 4], -g[5, 6], -g[4, 1], g[5, 2], 0],
            [0, 0, -g[5, 4], g[5, 6] + g[6, 5], 0, -g[5, 2], g[6, 3]],
            [g[1, 2], 0, -g[4, 5], 0, g[1, 4] + g[4, 1], 0, 0],
            [-g[2, 1], g[2, 3], g[5, 4], -g[5, 6], 0, g[2, 5] + g[5, 2], 0],
            [0, -g[3, 2], 0, g[6, 5], 0, 0, g[3, 6] + g[6, 3]],
        ],
        dtype=float,
    )


def loop_matrix() -> np.ndarray:
    """The 2x7 loop-consistency matrix L of (2.4): ``L phi = 0`` for ``phi = D theta``.

    The seven phase differences ``phi`` (rad, in the edge order of :data:`EDGES`) of any six
    phases ``theta`` add up to zero around the network's two independent loops (Fig. 2.2):
    21-52-54-41 (first row) and the outer loop 21-32-63-65-54-41 (second row), so only five
    of them are independent.

    Returns
    -------
    numpy.ndarray, shape (2, 7)
        Integer entries 0, 1, -1, as floats.
    """
    return np.array(
        [[1, 0, -1, 0, -1, 1, 0], [1, 1, -1, -1, -1, 0, 1]],
        dtype=float,
    )


def difference_matrix() -> np.ndarray:
    """The 7x6 matrix D with ``phi = D theta`` in the order of (2.3); ``L D = 0``."""
    D = np.zeros((7, 6))
    for row, (i, j) in enumerate(EDGES):
        D[row, i - 1] = 1.0
        D[row, j - 1] = -1.0
    return D


def lemma_factors(gains: Gains) -> tuple[np.ndarray, np.ndarray]:
    """The factors A (2.6) and Lambda (2.7) of Lemma 2.2, as printed in the thesis.

    ``G = A Lambda`` holds for any positive gains. When the loop conditions of Theorem 2.1
    hold, A is symmetric positive semi-definite with exactly two zero eigenvalues; when they
    are broken, A is not symmetric and the Lyapunov argument fails.

    Returns
    -------
    A : numpy.ndarray, shape (7, 7)
    Lambda : numpy.ndarray, shape (7, 7), diagonal
    """
    g = validate_gains(gains)
    a = g[1, 2] / g[2, 1]  # g12/g21
    b = g[3, 2] / g[2, 3]  # g32/g23
    c = g[5, 2] / g[2, 5]  # g52/g25
    A = np.array(
        [
            [1 + a, -1, 0, 0, a, -1, 0],
            [-1, 1 + b, 0, 0, 0, 1, -b],
            [0, 0, c * (1 + g[4, 5] / g[5, 4]), -c, -a * g[4, 1] / g[1, 4], c, 0],
            [0, 0, -c, c * (1 + g[6, 5] / g[5, 6]), 0, -c, b * g[6, 3] / g[3, 6]],
            [a, 0, -c * g[4, 5] / g[5, 4], 0, a * (1 + g[4, 1] / g[1, 4]), 0, 0],
            [-1, 1, c, -c, 0, 1 + c, 0],
            [0, -b, 0, c * g[6, 5] / g[5, 6], 0, 0, b * (1 + g[6, 3] / g[3, 6])],
        ],
        dtype=float,
    )
    Lambda = np.diag(
        [
            g[2, 1],
            g[2, 3],
            g[5, 4] / c,
            g[5, 6] / c,
            g[1, 4] / a,
            g[2, 5],
            g[3, 6] / b,
        ]
    )
    return A, Lambda


# ---------------------------------------------------------------------------------------
# Desired phase differences (2.10, 2.11) and phase maps (2.12, 2.13)
# ---------------------------------------------------------------------------------------
def ipsilateral_difference(r: float) -> float:
    """Desired ipsilateral difference (2.10), ``r + (1 - r)/8``: swing r plus a margin."""
    rv = check_r(r)
    return rv + (1.0 - rv) / 8.0


def desired_phase_differences(r: float, current: npt.ArrayLike | None = None) -> np.ndarray:
    """Desired phase differences phi_d (2.10, 2.11) in the order (21, 32, 54, 65, 41, 52, 63).

    Parameters
    ----------
    r : float
        Swing-to-stance time ratio, in (0, 1].
    current : array_like of 7 floats, optional
        Current phase differences. The contralateral entries take the sign of +-(1+r)/2
        nearer to them (2.11), i.e. the sign of ``current``; without ``current``, +(1+r)/2.

    Notes
    -----
    The two signs differ by exactly one period P = 1 + r, so on the circle they are the same
    point: the wrapped coupling does not depend on the choice. With all three contralateral
    signs equal, ``L phi_d = 0`` exactly; mixed signs give ``L phi_d = +-P`` per loop,
    which is 0 modulo P (consistent on the circle, not in the lifted phases).
    """
    rv = check_r(r)
    ipsi = rv + (1.0 - rv) / 8.0
    half = 0.5 * (1.0 + rv)
    out = np.array([ipsi, ipsi, ipsi, ipsi, half, half, half])
    if current is not None:
        cur = np.asarray(current, dtype=float)
        if cur.shape != (7,):
            raise InvalidInputError(f"current phase differences must have shape (7,), got {cur.shape}")
        if not np.all(np.isfinite(cur)):
            raise NonFiniteError(f"current phase differences must be finite, got {cur}")
        out[4:] = np.where(cur[4:] < 0.0, -half, half)
    return out


def transformed_phase(theta: npt.ArrayLike, r: float) -> Any:  # an array for an array, a float for a float
    """Period-2 phase theta (2.12) -> period-(1+r) transformed phase theta~.

    ``theta~ = theta`` in stance, ``1 + r (theta - 1)`` in swing: the inverse of (2.13) as
    printed. ``theta`` is first wrapped into [0, 2).
    """
    rv = check_r(r)
    th = np.mod(np.asarray(theta, dtype=float), 2.0)
    out = np.where(th < 1.0, th, 1.0 + rv * (th - 1.0))
    return float(out) if out.ndim == 0 else out


def period2_phase(theta_tilde: npt.ArrayLike, r: float) -> Any:  # likewise
    """Transformed phase theta~ (period 1+r) -> period-2 phase theta; (2.13) as printed."""
    rv = check_r(r)
    out = period2_phase_of_wrapped(np.mod(np.asarray(theta_tilde, dtype=float), 1.0 + rv), rv)
    return float(out) if out.ndim == 0 else out


_BELOW_TWO = np.nextafter(2.0, 0.0)


def period2_phase_of_wrapped(theta_tilde: np.ndarray, r: float) -> np.ndarray:
    """:func:`period2_phase` without its checks, for ``theta_tilde`` already in [0, 1 + r)
    and ``r`` already checked (a generator's hot path)."""
    out = np.where(theta_tilde < 1.0, theta_tilde, 1.0 + (theta_tilde - 1.0) / r)
    return np.minimum(out, _BELOW_TWO)  # rounding must not reach 2


def wrap_difference(x: npt.ArrayLike, period: float, lower: float = 0.0) -> Any:
    """Wrap ``x`` into ``[lower, lower + period)``."""
    return lower + np.mod(np.asarray(x, dtype=float) - lower, period)


# ---------------------------------------------------------------------------------------
# The oscillator equations (2.2), reference implementation
# ---------------------------------------------------------------------------------------
def steady_state_phases(r: float, cycle_fraction: npt.ArrayLike) -> np.ndarray:
    """Period-2 phases of the ideal steady pattern (phi = phi_d, 2.10, 2.11) at cycle
    fractions ``s`` in [0, 1); leg 1 touches down at s = 0. Returns shape ``(len(s), 6)``."""
    phid = desired_phase_differences(r)
    d21, d32, d54, d65, d41 = phid[:5]
    offsets = np.array([0.0, d21, d21 + d32, d41, d41 + d54, d41 + d54 + d65])
    s = np.atleast_1d(np.asarray(cycle_fraction, dtype=float))
    tilde = np.mod(s[:, None] * (1.0 + r) + offsets[None, :], 1.0 + r)
    return period2_phase(tilde, r)


def oscillator_rates(
    phi: npt.ArrayLike,
    r: float,
    t_swing: float,
    gains: Gains,
    sigma_max: float | None = None,
) -> np.ndarray:
    """Right-hand side of (2.2) for the transformed phases, from the seven differences.

    Each coupling term of (2.2) depends on one neighbour pair's difference, so the rates
    are a function of the seven ``phi_ij = theta~_i - theta~_j`` treated as independent
    inputs; ``D @ oscillator_rates(phi, ...)`` is then the phase-difference field (2.3).

    Parameters
    ----------
    phi : array_like, shape (7,)
        Phase differences in the order (21, 32, 54, 65, 41, 52, 63).
    r, t_swing : float
        Speed ratio and swing time; omega = r / t_swing.
    gains : Mapping
        ``(i, j) -> g_ij``.
    sigma_max : float, optional
        Of (2.8); default ``(1 + r)/4`` (see :class:`PatternGenerator`).

    Returns
    -------
    numpy.ndarray, shape (6,)
        ``d theta~_i / dt``.
    """
    rv = check_r(r)
    omega = rv / check_positive(t_swing, "t_swing")
    period = 1.0 + rv
    sigma = period / 4.0 if sigma_max is None else check_positive(sigma_max, "sigma_max")
    g = validate_gains(gains)
    psi = wrap_difference(desired_phase_differences(rv) - np.asarray(phi, dtype=float), period, -0.5 * period)
    h = coupling_function(psi, sigma)
    rates = np.full(6, omega)
    for e, (i, j) in enumerate(EDGES):
        # theta_i gets g_ij H(phi_ij_d - phi_ij); theta_j gets g_ji H(-(...)) = -g_ji H(.)
        rates[i - 1] += g[i, j] * h[e]
        rates[j - 1] -= g[j, i] * h[e]
    return rates


def lyapunov_function(phi: npt.ArrayLike, r: float, gains: Gains, sigma_max: float | None = None) -> float:
    """V(psi) of the proof of Theorem 2.1: ``sum_e Lambda_ee * integral_0^psi_e H``.

    ``psi = phi_d - phi`` wrapped to [-P/2, P/2). Along trajectories
    ``dV/dt = -(Lambda H)^T A (Lambda H) <= 0`` when the loop conditions hold.
    """
    rv = check_r(r)
    period = 1.0 + rv
    sigma = period / 4.0 if sigma_max is None else check_positive(sigma_max, "sigma_max")
    psi = wrap_difference(desired_phase_differences(rv) - np.asarray(phi, dtype=float), period, -0.5 * period)
    _, Lambda = lemma_factors(gains)
    return float(np.diag(Lambda) @ coupling_function_integral(psi, sigma))
