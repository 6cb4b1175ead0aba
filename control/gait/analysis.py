"""Gait analysis: exact counts of the legs down for the ideal pattern (2.10, 2.11), and statistics of recorded runs.

The ideal steady state of the pattern generator (2.10, 2.11) is a rigid rotation of the
transformed phases: at cycle time ``u`` (transformed-phase units, period ``P = 1 + r``) leg
``i`` has phase ``u + o_i`` with offsets ``o = (0, d, 2d, P/2, P/2 + d, P/2 + 2d)`` for legs
1..6, ``d = r + (1 - r)/8``. Leg i swings while that phase lies in ``[1, P)``. All swing
windows are piecewise-linear in r, so every statement here is computed exactly with
:class:`fractions.Fraction` (a float r is converted exactly, bit for bit). Cycle positions
are reported as fractions ``s = u / P`` of the cycle, in ``[0, 1)``, with s = 0 where leg 1
(L1) touches down.

Swing windows are half-open (stance is ``theta in [0, 1)``, swing ``[1, 2)``), so two legs
whose windows only touch (one lands as the other lifts) never swing together.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from fractions import Fraction
from itertools import pairwise
from typing import NamedTuple

import numpy as np
import numpy.typing as npt

from stickinsect.control.gait.theory import EDGES, LEG_NAMES
from stickinsect.errors import InvalidInputError, NonFiniteError
from stickinsect.schema import finite_float

__all__ = [
    "ADJACENT_PAIRS",
    "exact_r",
    "steady_state_offsets",
    "swing_windows",
    "gait_segments",
    "stance_pattern",
    "legs_in_stance_range",
    "duty_factor",
    "overlapping_pairs",
    "adjacent_swing_overlap",
    "speed_fractions",
    "critical_ratios",
    "legs_down_table",
    "Thresholds",
    "thresholds",
    "GaitStatistics",
    "circular_mean_fraction",
    "analyse_history",
]

#: Adjacent legs (ipsilateral and contralateral neighbours, Fig. 2.2c), thesis numbering.
ADJACENT_PAIRS: tuple[tuple[int, int], ...] = tuple(sorted((min(e), max(e)) for e in EDGES))

# Offsets o_i = alpha_i + beta_i r of the ideal pattern (phi_d with contralateral +P/2).
_OFFSET_FORMS: tuple[tuple[Fraction, Fraction], ...] = (
    (Fraction(0), Fraction(0)),
    (Fraction(1, 8), Fraction(7, 8)),
    (Fraction(1, 4), Fraction(7, 4)),
    (Fraction(1, 2), Fraction(1, 2)),
    (Fraction(5, 8), Fraction(11, 8)),
    (Fraction(3, 4), Fraction(9, 4)),
)


def exact_r(r: float | Fraction) -> Fraction:
    """r as an exact Fraction, checked to lie in (0, 1]."""
    if isinstance(r, Fraction):
        rv = r
    else:
        rv = Fraction(finite_float(r, "r"))
    if not 0 < rv <= 1:
        raise InvalidInputError(f"r = t_swing/t_stance must lie in (0, 1], got {float(rv)}")
    return rv


def steady_state_offsets(r: float | Fraction) -> tuple[Fraction, ...]:
    """Transformed-phase offsets o_i of the ideal pattern, legs 1..6 (exact)."""
    rv = exact_r(r)
    return tuple(a + b * rv for a, b in _OFFSET_FORMS)


def swing_windows(r: float | Fraction) -> tuple[tuple[tuple[Fraction, Fraction], ...], ...]:
    """Exact swing windows of each leg over one ideal cycle, in cycle fractions.

    Returns
    -------
    tuple of 6 tuples of (start, end)
        Half-open intervals ``[start, end)`` in ``[0, 1]``; a window crossing the cycle's
        end is split in two. Each leg's windows add up to ``r / (1 + r)``.
    """
    rv = exact_r(r)
    period = 1 + rv
    out: list[tuple[tuple[Fraction, Fraction], ...]] = []
    for o in steady_state_offsets(rv):
        start = ((1 - o) % period) / period
        end = start + rv / period
        if end <= 1:
            out.append(((start, end),))
        else:
            out.append(((start, Fraction(1)), (Fraction(0), end - 1)) if end - 1 > 0 else ((start, Fraction(1)),))
    return tuple(out)


def gait_segments(r: float | Fraction) -> list[tuple[Fraction, Fraction, tuple[bool, ...]]]:
    """The ideal cycle cut where any leg lifts or lands: ``(start, end, in_stance[6])``.

    Within each half-open segment the set of legs on the ground is constant.
    """
    windows = swing_windows(r)
    cuts = sorted({Fraction(0), Fraction(1)} | {x for w in windows for iv in w for x in iv})
    segments = []
    for a, b in pairwise(cuts):
        mid = (a + b) / 2
        stance = tuple(not any(s <= mid < e for s, e in w) for w in windows)
        segments.append((a, b, stance))
    return segments


def stance_pattern(r: float | Fraction, n: int = 400) -> tuple[np.ndarray, np.ndarray]:
    """Which legs are down over one ideal cycle, sampled at ``s_k = k / n``.

    Returns
    -------
    s : numpy.ndarray, shape (n,)
        Cycle fractions.
    in_stance : numpy.ndarray of bool, shape (n, 6)
    """
    if int(n) < 1:
        raise InvalidInputError(f"n must be >= 1, got {n}")
    n = int(n)
    segments = gait_segments(r)
    out = np.zeros((n, 6), dtype=bool)
    for k in range(n):
        s = Fraction(k, n)
        for a, b, stance in segments:
            if a <= s < b:
                out[k] = stance
                break
    return np.arange(n) / n, out


def legs_in_stance_range(r: float | Fraction) -> tuple[int, int]:
    """(min, max) number of legs on the ground over the ideal cycle at r (exact).

    The ideal cycle is the steady-state pattern of (2.2) at speed ratio r: every leg swings
    for a fraction r / (1 + r) of the cycle, at the phases of the thesis's wave gait
    (:func:`gait_segments`); counted in exact rational arithmetic, so the thresholds of 4.4
    (five legs down for r <= 1/9, four for r <= 3/7) come out exactly.

    Parameters
    ----------
    r : float or Fraction
        Speed ratio r = t_swing / t_stance (dimensionless), in (0, 1]; else
        :class:`~stickinsect.errors.InvalidInputError`.

    Returns
    -------
    tuple of int
        The fewest and the most legs in stance at any instant of the cycle.
    """
    counts = [sum(stance) for _, _, stance in gait_segments(r)]
    return min(counts), max(counts)


def duty_factor(r: float | Fraction) -> Fraction:
    """Fraction of the cycle a leg is in stance: ``t_stance / (t_stance + t_swing) = 1/(1+r)``."""
    return 1 / (1 + exact_r(r))


def overlapping_pairs(r: float | Fraction) -> list[tuple[int, int]]:
    """Leg pairs (thesis numbering, i < j) whose ideal swing windows overlap in time."""
    windows = swing_windows(r)
    pairs = []
    for i in range(6):
        for j in range(i + 1, 6):
            if any(a1 < b2 and a2 < b1 for a1, b1 in windows[i] for a2, b2 in windows[j]):
                pairs.append((i + 1, j + 1))
    return pairs


def adjacent_swing_overlap(r: float | Fraction) -> bool:
    """True if two adjacent legs (Fig. 2.2c neighbours) ever swing together at r."""
    return any(p in ADJACENT_PAIRS for p in overlapping_pairs(r))


def speed_fractions(r: float | Fraction) -> dict[str, Fraction]:
    """Speed at r as a fraction of full speed (r = 1), at fixed t_swing, two ways.

    ``"body"``: forward speed L / t_stance = L r / t_swing, fraction ``r``.
    ``"stride_frequency"``: cycles per second r / (t_swing (1 + r)), fraction ``2r / (1 + r)``
    (this is the definition that makes 4.4's 2/11, 1/2, 2/3 true).
    """
    rv = exact_r(r)
    return {"body": rv, "stride_frequency": 2 * rv / (1 + rv)}


# ---------------------------------------------------------------------------------------
# Exact thresholds in r
# ---------------------------------------------------------------------------------------
def critical_ratios() -> list[Fraction]:
    """All r in (0, 1) where two lift-off/touch-down events of the ideal pattern coincide.

    Event positions are linear in r (start ``1 - o_i``, end ``1 + r - o_i``) and taken
    modulo ``P = 1 + r``; two coincide where ``x_a - x_b = m (1 + r)`` for an integer m, a
    linear equation in r. Between consecutive critical ratios the order of all events, hence
    every count and overlap, is constant.
    """
    forms = []
    for a, b in _OFFSET_FORMS:
        forms.append((1 - a, -b))  # lift-off
        forms.append((1 - a, 1 - b))  # touch-down
    roots = set()
    for i in range(len(forms)):
        for j in range(i + 1, len(forms)):
            da = forms[i][0] - forms[j][0]
            db = forms[i][1] - forms[j][1]
            for m in range(-6, 7):
                if db != m:
                    root = (m - da) / (db - m)
                    if 0 < root < 1:
                        roots.add(root)
    return sorted(roots)


def legs_down_table() -> list[tuple[Fraction, Fraction, tuple[int, int], tuple[int, int]]]:
    """Piecewise table of the legs-down range over r in (0, 1].

    Returns
    -------
    list of (r_lo, r_hi, range_inside, range_at_r_hi)
        On the open interval ``(r_lo, r_hi)`` the ideal pattern has ``range_inside`` =
        (min, max) legs down; at ``r = r_hi`` itself, ``range_at_r_hi``.
    """
    cuts = [Fraction(0)] + critical_ratios() + [Fraction(1)]
    return [(lo, hi, legs_in_stance_range((lo + hi) / 2), legs_in_stance_range(hi)) for lo, hi in pairwise(cuts)]


class Thresholds(NamedTuple):
    """Largest r up to which at least k legs are always down, for k = 5 and 4 (exact).

    ``five`` / ``four``: the threshold; ``*_inclusive``: whether the property still holds at
    the threshold itself (the windows then only touch).
    """

    five: Fraction
    five_inclusive: bool
    four: Fraction
    four_inclusive: bool


def _threshold(k: int) -> tuple[Fraction, bool]:
    for lo, hi, inside, at_hi in legs_down_table():
        if inside[0] < k:
            return lo, legs_in_stance_range(lo)[0] >= k if lo > 0 else False
        if at_hi[0] < k:
            return hi, False
    return Fraction(1), True


def thresholds() -> Thresholds:
    """Exact r below which at least five, and at least four, legs are always on the ground.

    Computed from the swing windows of the ideal pattern at every critical ratio and
    between them (no sampling). See docs/cpg.md for the comparison with thesis 4.4.3.
    """
    five, five_inc = _threshold(5)
    four, four_inc = _threshold(4)
    return Thresholds(five, five_inc, four, four_inc)


# ---------------------------------------------------------------------------------------
# Recorded histories
# ---------------------------------------------------------------------------------------
@dataclass(frozen=True)
class GaitStatistics:
    """Gait measured from a sampled history (sample-and-hold between samples).

    Attributes
    ----------
    legs_down_min, legs_down_max : int
        Fewest and most legs in stance at any sample.
    duty_factor : numpy.ndarray, shape (6,)
        Time fraction each leg spent in stance.
    adjacent_overlap_time : dict[(i, j), float]
        Seconds during which adjacent legs i, j (thesis numbering) swung together.
    adjacent_swing_overlap : bool
        Whether any adjacent pair ever swung together.
    liftoff_times : tuple of 6 numpy arrays
        Times of the first sample in swing after stance.
    cycle_period : numpy.ndarray, shape (6,)
        Mean time between lift-offs of each leg (NaN if fewer than two).
    phase_differences : numpy.ndarray, shape (7,)
        Measured phi_ij / P as cycle fractions in [0, 1), order (21, 32, 54, 65, 41, 52, 63),
        from lift-off timing: leg i lifts off ``phi_ij / P`` of a cycle before leg j;
        circular mean over the last ``n_last_cycles`` cycles (NaN if not measurable).
    duration : float
        Time span analysed (s).
    """

    legs_down_min: int
    legs_down_max: int
    duty_factor: np.ndarray
    adjacent_overlap_time: dict[tuple[int, int], float]
    adjacent_swing_overlap: bool
    liftoff_times: tuple[np.ndarray, ...]
    cycle_period: np.ndarray
    phase_differences: np.ndarray
    duration: float
    legs: tuple[str, ...] = field(default=LEG_NAMES)


def circular_mean_fraction(x: np.ndarray) -> float:
    """Circular mean of cycle fractions ``x`` (period 1), in [0, 1)."""
    angle = 2 * np.pi * x
    mean = math.atan2(float(np.mean(np.sin(angle))), float(np.mean(np.cos(angle))))
    return (mean / (2 * np.pi)) % 1.0


def analyse_history(
    times: Sequence[float],
    phases: npt.ArrayLike | None = None,
    *,
    stance: npt.ArrayLike | None = None,
    t_start: float | None = None,
    n_last_cycles: int = 3,
) -> GaitStatistics:
    """Analyse a recorded run: legs down, duty factors, adjacent overlaps, phase lags.

    Works on any history: the pattern generator alone (period-2 phases) or a walk (contact
    flags).

    Parameters
    ----------
    times : array_like, shape (n,)
        Strictly increasing sample times (s).
    phases : array_like, shape (n, 6), optional
        Period-2 phases; a leg is in stance where ``theta mod 2 < 1``.
    stance : array_like of bool, shape (n, 6), optional
        Stance flags, instead of ``phases``.
    t_start : float, optional
        Ignore samples before this time (e.g. the transient).
    n_last_cycles : int
        Cycles averaged for the phase differences.
    """
    t = np.asarray(times, dtype=float)
    if (phases is None) == (stance is None):
        raise InvalidInputError("give exactly one of phases or stance")
    if phases is not None:
        ph = np.asarray(phases, dtype=float)
        if ph.shape != (t.size, 6):
            raise InvalidInputError(f"phases must have shape ({t.size}, 6), got {ph.shape}")
        if not np.all(np.isfinite(ph)):
            raise NonFiniteError("phases hold NaN or infinity")
        down = np.mod(ph, 2.0) < 1.0
    else:
        down = np.asarray(stance, dtype=bool)
        if down.shape != (t.size, 6):
            raise InvalidInputError(f"stance must have shape ({t.size}, 6), got {down.shape}")
    if t.ndim != 1 or t.size < 2:
        raise InvalidInputError("times must be a 1-D array of at least two samples")
    if not np.all(np.isfinite(t)):
        raise NonFiniteError("times hold NaN or infinity")
    if np.any(np.diff(t) <= 0):
        raise InvalidInputError("times must be strictly increasing")
    if t_start is not None:
        keep = t >= t_start
        if keep.sum() < 2:
            raise InvalidInputError(f"fewer than two samples after t_start = {t_start}")
        t, down = t[keep], down[keep]

    dt = np.diff(t)  # sample k holds until sample k+1
    held = down[:-1]
    duration = float(t[-1] - t[0])
    count = down.sum(axis=1)
    duty = (held * dt[:, None]).sum(axis=0) / duration

    overlap_time = {}
    for i, j in ADJACENT_PAIRS:
        both = ~held[:, i - 1] & ~held[:, j - 1]
        overlap_time[(i, j)] = float(dt[both].sum())

    lift = ~down[1:] & down[:-1]
    liftoffs = tuple(t[1:][lift[:, leg]] for leg in range(6))
    period = np.array([float(np.mean(np.diff(x))) if x.size >= 2 else math.nan for x in liftoffs])

    phase_diff = np.full(7, math.nan)
    for e, (i, j) in enumerate(EDGES):
        ti, tj = liftoffs[i - 1], liftoffs[j - 1]
        T = period[i - 1]
        if ti.size < 2 or tj.size < 1 or not math.isfinite(T):
            continue
        lags = []
        for t_i in ti:
            later = tj[tj >= t_i]
            if later.size and later[0] - t_i < 1.5 * T:
                lags.append((later[0] - t_i) / T)
        if lags:
            phase_diff[e] = circular_mean_fraction(np.array(lags[-n_last_cycles:]) % 1.0)

    return GaitStatistics(
        legs_down_min=int(count.min()),
        legs_down_max=int(count.max()),
        duty_factor=duty,
        adjacent_overlap_time=overlap_time,
        adjacent_swing_overlap=any(v > 0 for v in overlap_time.values()),
        liftoff_times=liftoffs,
        cycle_period=period,
        phase_differences=phase_diff,
        duration=duration,
    )
