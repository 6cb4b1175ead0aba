"""Central pattern generator: six coupled phase oscillators (thesis chapter 2).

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
(2.12) (``r/t_swing`` in stance, ``1/t_swing`` in swing) for the uncoupled oscillator. The
network is integrated in ``theta~`` (a smooth ODE; ``theta`` has a rate jump at every
lift-off and touch-down) with classical RK4, in plain Python floats for speed. Changing ``r``
keeps ``theta``, hence the desired foot position, continuous.

Phase differences are circular: the coupling uses ``psi = phi_d - phi`` wrapped to
``[-P/2, P/2)``; reported differences are wrapped to ``[0, P)``, where the desired pattern
(``phi_ipsi = r + (1-r)/8``, ``phi_contra = P/2``) lies away from the cut. See docs/cpg.md.
"""

from __future__ import annotations

import math
import timeit
import warnings
from collections.abc import Mapping
from typing import Union

import numpy as np

from stickinsect.insect.errors import InvalidInputError, NonFiniteError, TheoremWarning

__all__ = [
    "EDGES",
    "IPSILATERAL_EDGES",
    "CONTRALATERAL_EDGES",
    "LEG_NAMES",
    "DEFAULT_GAIN_RATIO",
    "DEFAULT_THETA0",
    "coupling_function",
    "coupling_function_integral",
    "default_gains",
    "validate_gains",
    "loop_condition_residuals",
    "coupling_matrix",
    "loop_matrix",
    "difference_matrix",
    "lemma_factors",
    "desired_phase_differences",
    "ipsilateral_difference",
    "transformed_phase",
    "period2_phase",
    "steady_state_phases",
    "wrap_difference",
    "oscillator_rates",
    "lyapunov_function",
    "PatternGenerator",
    "bench_step",
]

LEG_NAMES: tuple[str, ...] = ("L1", "L2", "L3", "R1", "R2", "R3")

#: Phase-difference order of (2.3): edge (i, j) is phi_ij = theta_i - theta_j.
EDGES: tuple[tuple[int, int], ...] = ((2, 1), (3, 2), (5, 4), (6, 5), (4, 1), (5, 2), (6, 3))
IPSILATERAL_EDGES: tuple[tuple[int, int], ...] = EDGES[:4]
CONTRALATERAL_EDGES: tuple[tuple[int, int], ...] = EDGES[4:]

#: Default gain as a fraction of the oscillator speed omega = r / t_swing. A leg has at most
#: three neighbours and |H| <= 1, so with 1/4 the coupling changes an oscillator's speed by
#: at most 75 %: no oscillator ever stops or runs backwards. With the default sigma_max the
#: slowest mode then decays by exp(-2 pi / 4) ~ 0.21 per cycle, at every r (docs/cpg.md).
DEFAULT_GAIN_RATIO: float = 0.25

#: Default initial period-2 phases (legs 1..6): every foot on the ground, L1 at mid-stance
#: (foot level with its attachment point, the thesis's 4.4 posture), the others spread over
#: the stance in quarter steps (L2 1/4, L3 0, R1 0, R2 3/4, R3 1/2). The start is generic
#: on purpose: equal phases on one side sit on an unstable equilibrium at r = 1 (the
#: ipsilateral error is exactly P/2 there) and equal left/right phases are an invariant
#: set. From this start the network converges within about 3 cycles at every r.
DEFAULT_THETA0: tuple[float, ...] = (0.5, 0.25, 0.0, 0.0, 0.75, 0.5)

Gains = Mapping[tuple[int, int], float]
GainsLike = Union[Gains, float, None]

_NEIGHBOUR_PAIRS = frozenset(EDGES) | frozenset((j, i) for i, j in EDGES)


# ---------------------------------------------------------------------------------------
# Validation helpers
# ---------------------------------------------------------------------------------------
def _finite_float(value: object, name: str) -> float:
    try:
        x = float(value)  # type: ignore[arg-type]
    except (TypeError, ValueError) as exc:
        raise InvalidInputError(f"{name} must be a real number, got {value!r}") from exc
    if not math.isfinite(x):
        raise NonFiniteError(f"{name} must be finite, got {x}")
    return x


def check_r(r: object) -> float:
    """``r`` as a float, after checking it lies in (0, 1].

    Raises
    ------
    InvalidInputError, NonFiniteError
    """
    x = _finite_float(r, "r")
    if not 0.0 < x <= 1.0:
        raise InvalidInputError(f"r = t_swing/t_stance must lie in (0, 1], got {x}")
    return x


def _check_positive(value: object, name: str) -> float:
    x = _finite_float(value, name)
    if x <= 0.0:
        raise InvalidInputError(f"{name} must be > 0, got {x}")
    return x


# ---------------------------------------------------------------------------------------
# Coupling function (2.8)
# ---------------------------------------------------------------------------------------
def coupling_function(s, sigma_max: float):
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
    sigma = _check_positive(sigma_max, "sigma_max")
    if np.ndim(s) == 0:
        return math.sin(0.5 * math.pi * float(s) / sigma)
    return np.sin(0.5 * np.pi * np.asarray(s, dtype=float) / sigma)


def coupling_function_integral(s, sigma_max: float):
    """Integral of H from 0 to ``s``: ``(2 sigma_max / pi) (1 - cos(pi s / (2 sigma_max)))``.

    It is even in ``s``, so the Lyapunov function built from it is continuous across the
    wrap of the phase error at ``+-P/2``.
    """
    sigma = _check_positive(sigma_max, "sigma_max")
    k = 0.5 * np.pi / sigma
    return (1.0 - np.cos(k * np.asarray(s, dtype=float))) / k


# ---------------------------------------------------------------------------------------
# Gains
# ---------------------------------------------------------------------------------------
def default_gains(g: float) -> dict[tuple[int, int], float]:
    """Symmetric gains ``g_ij = g_ji = g`` on every pair of Fig. 2.2c (14 directed pairs).

    Symmetric gains satisfy the loop conditions of Theorem 2.1 (end of 2.4.1).
    """
    gv = _check_positive(g, "gain g")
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
                f"gain key {key!r} is not a nearest-neighbour pair of Fig. 2.2c "
                f"(allowed: {sorted(_NEIGHBOUR_PAIRS)})"
            )
        out[pair] = _check_positive(value, f"gain g_{pair[0]}{pair[1]}")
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


def _warn_if_loop_broken(gains: Gains) -> None:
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
    """The 2x7 loop-consistency matrix L of (2.4): ``L phi = 0`` for ``phi = D theta``."""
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


def desired_phase_differences(r: float, current=None) -> np.ndarray:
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


def transformed_phase(theta, r: float):
    """Period-2 phase theta (2.12) -> period-(1+r) transformed phase theta~.

    ``theta~ = theta`` in stance, ``1 + r (theta - 1)`` in swing: the inverse of (2.13) as
    printed. ``theta`` is first wrapped into [0, 2).
    """
    rv = check_r(r)
    th = np.mod(np.asarray(theta, dtype=float), 2.0)
    out = np.where(th < 1.0, th, 1.0 + rv * (th - 1.0))
    return float(out) if out.ndim == 0 else out


def period2_phase(theta_tilde, r: float):
    """Transformed phase theta~ (period 1+r) -> period-2 phase theta; (2.13) as printed."""
    rv = check_r(r)
    tt = np.mod(np.asarray(theta_tilde, dtype=float), 1.0 + rv)
    out = np.where(tt < 1.0, tt, 1.0 + (tt - 1.0) / rv)
    out = np.minimum(out, np.nextafter(2.0, 0.0))  # rounding must not reach 2
    return float(out) if out.ndim == 0 else out


def wrap_difference(x, period: float, lower: float = 0.0):
    """Wrap ``x`` into ``[lower, lower + period)``."""
    return lower + np.mod(np.asarray(x, dtype=float) - lower, period)


# ---------------------------------------------------------------------------------------
# The oscillator equations (2.2), reference implementation
# ---------------------------------------------------------------------------------------
def steady_state_phases(r: float, cycle_fraction) -> np.ndarray:
    """Period-2 phases of the ideal steady pattern (phi = phi_d, 2.10, 2.11) at cycle
    fractions ``s`` in [0, 1); leg 1 touches down at s = 0. Returns shape ``(len(s), 6)``."""
    phid = desired_phase_differences(r)
    d21, d32, d54, d65, d41 = phid[:5]
    offsets = np.array([0.0, d21, d21 + d32, d41, d41 + d54, d41 + d54 + d65])
    s = np.atleast_1d(np.asarray(cycle_fraction, dtype=float))
    tilde = np.mod(s[:, None] * (1.0 + r) + offsets[None, :], 1.0 + r)
    return period2_phase(tilde, r)


def oscillator_rates(
    phi,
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
    omega = rv / _check_positive(t_swing, "t_swing")
    period = 1.0 + rv
    sigma = period / 4.0 if sigma_max is None else _check_positive(sigma_max, "sigma_max")
    g = validate_gains(gains)
    psi = wrap_difference(desired_phase_differences(rv) - np.asarray(phi, dtype=float), period, -0.5 * period)
    h = coupling_function(psi, sigma)
    rates = np.full(6, omega)
    for e, (i, j) in enumerate(EDGES):
        # theta_i gets g_ij H(phi_ij_d - phi_ij); theta_j gets g_ji H(-(...)) = -g_ji H(.)
        rates[i - 1] += g[i, j] * h[e]
        rates[j - 1] -= g[j, i] * h[e]
    return rates


def lyapunov_function(phi, r: float, gains: Gains, sigma_max: float | None = None) -> float:
    """V(psi) of the proof of Theorem 2.1: ``sum_e Lambda_ee * integral_0^psi_e H``.

    ``psi = phi_d - phi`` wrapped to [-P/2, P/2). Along trajectories
    ``dV/dt = -(Lambda H)^T A (Lambda H) <= 0`` when the loop conditions hold.
    """
    rv = check_r(r)
    period = 1.0 + rv
    sigma = period / 4.0 if sigma_max is None else _check_positive(sigma_max, "sigma_max")
    psi = wrap_difference(desired_phase_differences(rv) - np.asarray(phi, dtype=float), period, -0.5 * period)
    _, Lambda = lemma_factors(gains)
    return float(np.diag(Lambda) @ coupling_function_integral(psi, sigma))


# ---------------------------------------------------------------------------------------
# Fast stepper
# ---------------------------------------------------------------------------------------
def _make_rk4(period: float, omega: float, sigma: float, g: Mapping[tuple[int, int], float], phid: np.ndarray):
    """Build an unrolled RK4 step on the transformed phases, in plain floats.

    Constants are bound as default arguments (local-variable speed); one call is one step.
    """
    hp = 0.5 * period
    c21, c32, c54, c65, c41, c52, c63 = (float(x) + hp for x in phid)  # phi_d + P/2

    def rates(t1, t2, t3, t4, t5, t6, P=period, hp=hp, k=0.5 * math.pi / sigma, w=omega,
              c21=c21, c32=c32, c54=c54, c65=c65, c41=c41, c52=c52, c63=c63,
              g12=g[1, 2], g21=g[2, 1], g23=g[2, 3], g32=g[3, 2], g45=g[4, 5], g54=g[5, 4],
              g56=g[5, 6], g65=g[6, 5], g14=g[1, 4], g41=g[4, 1], g25=g[2, 5], g52=g[5, 2],
              g36=g[3, 6], g63=g[6, 3], sin=math.sin):
        # psi_ij = wrap(phi_ij_d - (t_i - t_j)) into [-P/2, P/2), then H(psi_ij)
        h21 = sin(k * ((c21 - t2 + t1) % P - hp))
        h32 = sin(k * ((c32 - t3 + t2) % P - hp))
        h54 = sin(k * ((c54 - t5 + t4) % P - hp))
        h65 = sin(k * ((c65 - t6 + t5) % P - hp))
        h41 = sin(k * ((c41 - t4 + t1) % P - hp))
        h52 = sin(k * ((c52 - t5 + t2) % P - hp))
        h63 = sin(k * ((c63 - t6 + t3) % P - hp))
        return (
            w - g12 * h21 - g14 * h41,
            w + g21 * h21 - g23 * h32 - g25 * h52,
            w + g32 * h32 - g36 * h63,
            w - g45 * h54 + g41 * h41,
            w + g54 * h54 - g56 * h65 + g52 * h52,
            w + g65 * h65 + g63 * h63,
        )

    def step(t, dt, first_stage=None, P=period, f=rates):
        # first_stage: f(*t) if the caller has it already (the controller does).
        t1, t2, t3, t4, t5, t6 = t
        h2 = 0.5 * dt
        a1, a2, a3, a4, a5, a6 = f(t1, t2, t3, t4, t5, t6) if first_stage is None else first_stage
        b1, b2, b3, b4, b5, b6 = f(t1 + h2 * a1, t2 + h2 * a2, t3 + h2 * a3, t4 + h2 * a4, t5 + h2 * a5, t6 + h2 * a6)
        c1, c2, c3, c4, c5, c6 = f(t1 + h2 * b1, t2 + h2 * b2, t3 + h2 * b3, t4 + h2 * b4, t5 + h2 * b5, t6 + h2 * b6)
        d1, d2, d3, d4, d5, d6 = f(t1 + dt * c1, t2 + dt * c2, t3 + dt * c3, t4 + dt * c4, t5 + dt * c5, t6 + dt * c6)
        s = dt / 6.0
        return [
            (t1 + s * (a1 + 2.0 * (b1 + c1) + d1)) % P,
            (t2 + s * (a2 + 2.0 * (b2 + c2) + d2)) % P,
            (t3 + s * (a3 + 2.0 * (b3 + c3) + d3)) % P,
            (t4 + s * (a4 + 2.0 * (b4 + c4) + d4)) % P,
            (t5 + s * (a5 + 2.0 * (b5 + c5) + d5)) % P,
            (t6 + s * (a6 + 2.0 * (b6 + c6) + d6)) % P,
        ]

    return rates, step


# ---------------------------------------------------------------------------------------
# The network
# ---------------------------------------------------------------------------------------
class PatternGenerator:
    """The six-oscillator network of (2.2) with nearest-neighbour coupling (Fig. 2.2c).

    Parameters
    ----------
    r : float
        Swing-to-stance time ratio ``t_swing / t_stance`` in (0, 1]; settable at any time.
    t_swing : float
        Swing duration in seconds (> 0); settable.
    gains : Mapping, float or None
        ``(i, j) -> g_ij`` (1/s, legs 1..6), a single symmetric gain, or None for the default
        ``g = DEFAULT_GAIN_RATIO * r / t_swing`` which follows later changes of r and t_swing.
    sigma_max : float or None
        Of (2.8). None (default) uses ``(1 + r)/4``, so that ``H(psi) = sin(2 pi psi / P)``
        is continuous on the circle of phase differences; with any sigma_max > P/4 the
        network has stable "twisted" equilibria besides the desired gait (docs/cpg.md).
    theta0 : array_like of 6 floats, optional
        Initial period-2 phases (wrapped into [0, 2)); default :data:`DEFAULT_THETA0`.

    Raises
    ------
    InvalidInputError, NonFiniteError
        On r outside (0, 1], non-positive t_swing/sigma_max/gains, bad shapes, NaN/inf.

    Warns
    -----
    TheoremWarning
        When the gains break the loop conditions of Theorem 2.1.
    """

    def __init__(
        self,
        r: float = 1 / 3,
        t_swing: float = 0.25,
        gains: GainsLike = None,
        sigma_max: float | None = None,
        theta0=None,
    ) -> None:
        self._r = check_r(r)
        self._t_swing = _check_positive(t_swing, "t_swing")
        self._sigma_fixed = None if sigma_max is None else _check_positive(sigma_max, "sigma_max")
        self._gains_spec: dict[tuple[int, int], float] | float | None = self._parse_gains(gains)
        self._time = 0.0
        self._tilde: list[float] = [0.0] * 6
        self._rebuild()
        self.reset(theta0)

    # -- parameters ----------------------------------------------------------------------
    @staticmethod
    def _parse_gains(gains: GainsLike):
        if gains is None:
            return None
        if isinstance(gains, Mapping):
            checked = validate_gains(gains)
            _warn_if_loop_broken(checked)
            return checked
        if isinstance(gains, (bool, str)) or not np.isscalar(gains):
            raise InvalidInputError(f"gains must be a mapping, a number or None, got {gains!r}")
        return _check_positive(gains, "gain g")

    def _rebuild(self) -> None:
        """Recompute the constants of the stepper after a parameter change."""
        self._period = 1.0 + self._r
        self._omega = self._r / self._t_swing
        self._sigma = self._period / 4.0 if self._sigma_fixed is None else self._sigma_fixed
        spec = self._gains_spec
        if spec is None:
            self._g = default_gains(DEFAULT_GAIN_RATIO * self._omega)
        elif isinstance(spec, float):
            self._g = default_gains(spec)
        else:
            self._g = dict(spec)
        self._phid = desired_phase_differences(self._r)
        self._rates, self._step = _make_rk4(self._period, self._omega, self._sigma, self._g, self._phid)

    @property
    def r(self) -> float:
        """Swing-to-stance ratio; setting it keeps theta (the foot position) continuous."""
        return self._r

    @r.setter
    def r(self, value: float) -> None:
        new_r = check_r(value)
        theta = self.theta
        self._r = new_r
        self._rebuild()
        self._set_theta(theta)

    @property
    def t_swing(self) -> float:
        """Swing duration (s)."""
        return self._t_swing

    @t_swing.setter
    def t_swing(self, value: float) -> None:
        self._t_swing = _check_positive(value, "t_swing")
        self._rebuild()

    @property
    def gains(self) -> dict[tuple[int, int], float]:
        """The 14 gains g_ij now in use (a copy). Set a mapping, a number, or None (default)."""
        return dict(self._g)

    @gains.setter
    def gains(self, value: GainsLike) -> None:
        self._gains_spec = self._parse_gains(value)
        self._rebuild()

    @property
    def sigma_max(self) -> float:
        """sigma_max of (2.8) now in use."""
        return self._sigma

    @property
    def omega(self) -> float:
        """Uncoupled speed of the transformed phase, r / t_swing (2.9)."""
        return self._omega

    @property
    def period(self) -> float:
        """Period of the transformed phase, 1 + r."""
        return self._period

    @property
    def cycle_time(self) -> float:
        """Duration of one uncoupled cycle, t_stance + t_swing = t_swing (1 + r) / r (s)."""
        return self._period / self._omega

    # -- state ---------------------------------------------------------------------------
    @property
    def time(self) -> float:
        """Time since the last reset (s)."""
        return self._time

    @property
    def transformed_phase(self) -> np.ndarray:
        """theta~, the period-(1+r) phases the coupling acts on, shape (6,)."""
        return np.array(self._tilde)

    @property
    def theta(self) -> np.ndarray:
        """Period-2 phases in [0, 2): [0, 1) stance, [1, 2) swing, shape (6,)."""
        return period2_phase(np.array(self._tilde), self._r)

    @property
    def in_stance(self) -> np.ndarray:
        """True where a leg is in stance (theta < 1), shape (6,)."""
        return np.array([t < 1.0 for t in self._tilde])

    @property
    def phase_differences(self) -> np.ndarray:
        """phi = D theta~ in the order (21, 32, 54, 65, 41, 52, 63), wrapped to [0, 1+r)."""
        t = np.array(self._tilde)
        return wrap_difference(difference_matrix() @ t, self._period)

    @property
    def phase_errors(self) -> np.ndarray:
        """psi = phi_d - phi wrapped to [-P/2, P/2), shape (7,)."""
        return wrap_difference(self._phid - self.phase_differences, self._period, -0.5 * self._period)

    @property
    def desired_differences(self) -> np.ndarray:
        """phi_d at the current r (contralateral sign +), shape (7,)."""
        return self._phid.copy()

    def _set_theta(self, theta) -> None:
        self._tilde = [float(x) for x in transformed_phase(theta, self._r)]

    def reset(self, theta0=None) -> None:
        """Set the period-2 phases (default :data:`DEFAULT_THETA0`) and the time to 0."""
        th = np.asarray(DEFAULT_THETA0 if theta0 is None else theta0, dtype=float)
        if th.shape != (6,):
            raise InvalidInputError(f"theta0 must have shape (6,), got {th.shape}")
        if not np.all(np.isfinite(th)):
            raise NonFiniteError(f"theta0 must be finite, got {th}")
        self._set_theta(th)
        self._time = 0.0

    def copy(self) -> "PatternGenerator":
        """An independent generator with the same parameters, state and time."""
        other = object.__new__(PatternGenerator)
        other.__dict__.update(self.__dict__)
        other._g = dict(self._g)
        other._gains_spec = dict(self._gains_spec) if isinstance(self._gains_spec, dict) else self._gains_spec
        other._tilde = list(self._tilde)
        other._phid = self._phid.copy()
        return other

    # -- dynamics ------------------------------------------------------------------------
    def transformed_derivative(self, theta_tilde) -> np.ndarray:
        """d theta~/dt of (2.2) at transformed phases ``theta_tilde`` (6,)."""
        tt = np.asarray(theta_tilde, dtype=float)
        if tt.shape != (6,):
            raise InvalidInputError(f"theta_tilde must have shape (6,), got {tt.shape}")
        return np.array(self._rates(*(float(x) for x in tt)))

    def derivative(self, theta) -> np.ndarray:
        """d theta/dt for period-2 phases ``theta`` (6,): (2.12) plus coupling.

        ``d theta/dt = d theta~/dt`` in stance and ``(d theta~/dt)/r`` in swing.
        """
        th = np.mod(np.asarray(theta, dtype=float), 2.0)
        if th.shape != (6,):
            raise InvalidInputError(f"theta must have shape (6,), got {th.shape}")
        rates = self.transformed_derivative(transformed_phase(th, self._r))
        return np.where(th < 1.0, rates, rates / self._r)

    def step(self, dt: float) -> None:
        """Advance one fixed step of ``dt`` seconds (classical RK4 on theta~)."""
        if not 0.0 < dt < math.inf:  # also rejects NaN
            raise InvalidInputError(f"dt must be a finite number > 0, got {dt!r}")
        self._tilde = self._step(self._tilde, dt)
        self._time += dt

    def _current_rates(self) -> tuple[float, ...]:
        """d theta~/dt at the current phases, in plain floats (what
        :meth:`transformed_derivative` gives for :attr:`transformed_phase`)."""
        return self._rates(*self._tilde)

    def _step_from(self, dt: float, first_stage: tuple[float, ...]) -> None:
        """:meth:`step`, given ``first_stage = self._current_rates()`` computed since the
        last change of the state or the parameters (RK4's first stage: no recomputation)."""
        if not 0.0 < dt < math.inf:  # also rejects NaN
            raise InvalidInputError(f"dt must be a finite number > 0, got {dt!r}")
        self._tilde = self._step(self._tilde, dt, first_stage)
        self._time += dt

    def record(self, duration: float, dt: float) -> tuple[np.ndarray, np.ndarray]:
        """Step for ``duration`` seconds; return times (n+1,) and period-2 phases (n+1, 6)."""
        n = int(round(_check_positive(duration, "duration") / _check_positive(dt, "dt")))
        tildes = np.empty((n + 1, 6))
        times = np.empty(n + 1)
        tildes[0] = self._tilde
        times[0] = self._time
        for k in range(1, n + 1):
            self.step(dt)
            tildes[k] = self._tilde
            times[k] = self._time
        return times, period2_phase(tildes, self._r)


def bench_step(n: int = 20000) -> float:
    """Microseconds per :meth:`PatternGenerator.step` (best of 5 runs of ``n`` steps)."""
    pg = PatternGenerator()
    dt = 1e-3
    runs = timeit.repeat(lambda: pg.step(dt), number=int(n), repeat=5)
    return min(runs) / int(n) * 1e6
