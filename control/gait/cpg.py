"""The central pattern generator: six coupled phase oscillators (2.2) on Fig. 2.2c's graph.

The network is integrated in the transformed phases ``theta~`` of period ``1 + r`` (a
smooth ODE; the period-2 phase ``theta`` has a rate jump at every lift-off and touch-down)
with classical RK4, in plain Python floats for speed. Changing ``r`` keeps ``theta``,
hence the desired foot position, continuous. The equations and the phase maps are in
:mod:`stickinsect.control.gait.theory`; docs/cpg.md discusses the choices.
Registered as the gait generator ``"cpg"``.

C++ twin: ``sim/core/src/control/gait/cpg.hpp``.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from typing import Any

import numpy as np
import numpy.typing as npt

from stickinsect.control.gait.interface import GaitGenerator, register_gait_generator
from stickinsect.control.gait.theory import (
    GainsLike,
    check_positive,
    check_r,
    default_gains,
    desired_phase_differences,
    difference_matrix,
    period2_phase,
    period2_phase_of_wrapped,
    steady_state_phases,
    transformed_phase,
    validate_gains,
    warn_if_loop_broken,
    wrap_difference,
)
from stickinsect.errors import InvalidInputError, NonFiniteError

__all__ = ["DEFAULT_GAIN_RATIO", "DEFAULT_THETA0", "PatternGenerator", "pattern_generator_from_config"]

#: Default gain as a fraction of the oscillator speed omega = r / t_swing. A leg has at most
#: three neighbours and ``|H| <= 1``, so with 1/4 the coupling changes an oscillator's speed by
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

#: The six oscillators of the thesis's coupling graph.
N_OSCILLATORS = len(DEFAULT_THETA0)


# ---------------------------------------------------------------------------------------
# Fast stepper
# ---------------------------------------------------------------------------------------
def _make_rk4(
    period: float, omega: float, sigma: float, g: Mapping[tuple[int, int], float], phid: np.ndarray
) -> tuple[Callable[..., Any], Callable[..., Any]]:
    """Build an unrolled RK4 step on the transformed phases, in plain floats.

    Constants are bound as default arguments (local-variable speed); one call is one step.
    """
    hp = 0.5 * period
    c21, c32, c54, c65, c41, c52, c63 = (float(x) + hp for x in phid)  # phi_d + P/2

    def rates(
        t1: float,
        t2: float,
        t3: float,
        t4: float,
        t5: float,
        t6: float,
        P: float = period,
        hp: float = hp,
        k: float = 0.5 * math.pi / sigma,
        w: float = omega,
        c21: float = c21,
        c32: float = c32,
        c54: float = c54,
        c65: float = c65,
        c41: float = c41,
        c52: float = c52,
        c63: float = c63,
        g12: float = g[1, 2],
        g21: float = g[2, 1],
        g23: float = g[2, 3],
        g32: float = g[3, 2],
        g45: float = g[4, 5],
        g54: float = g[5, 4],
        g56: float = g[5, 6],
        g65: float = g[6, 5],
        g14: float = g[1, 4],
        g41: float = g[4, 1],
        g25: float = g[2, 5],
        g52: float = g[5, 2],
        g36: float = g[3, 6],
        g63: float = g[6, 3],
        sin: Callable[[float], float] = math.sin,
    ) -> tuple[float, float, float, float, float, float]:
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

    def step(
        t: Sequence[float],
        dt: float,
        first_stage: Sequence[float] | None = None,
        P: float = period,
        f: Callable[..., tuple[float, ...]] = rates,
    ) -> list[float]:
        # first_stage: f(*t) if phases_and_rates() computed it already.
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
class PatternGenerator(GaitGenerator):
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
        theta0: npt.ArrayLike | None = None,
    ) -> None:
        self._r = check_r(r)
        self._t_swing = check_positive(t_swing, "t_swing")
        self._sigma_fixed = None if sigma_max is None else check_positive(sigma_max, "sigma_max")
        self._gains_spec: dict[tuple[int, int], float] | float | None = self._parse_gains(gains)
        self._time = 0.0
        self._tilde: list[float] = [0.0] * N_OSCILLATORS
        self._first_stage: tuple[float, ...] | None = None
        self._rebuild()
        self.reset(theta0)

    # -- parameters ----------------------------------------------------------------------
    @staticmethod
    def _parse_gains(gains: GainsLike) -> dict[tuple[int, int], float] | float | None:
        if gains is None:
            return None
        if isinstance(gains, Mapping):
            checked = validate_gains(gains)
            warn_if_loop_broken(checked)
            return checked
        if isinstance(gains, (bool, str)) or not np.isscalar(gains):
            raise InvalidInputError(f"gains must be a mapping, a number or None, got {gains!r}")
        return check_positive(gains, "gain g")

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
        self._first_stage = None

    @property
    def r(self) -> float:
        """Swing-to-stance ratio; setting it keeps theta (the foot position) continuous."""
        return self._r

    @r.setter
    def r(self, value: float) -> None:
        self.set_speed(value)

    def set_speed(self, r: float) -> None:
        """Set r (see :attr:`r`); theta, hence the desired feet, stays where it is."""
        new_r = check_r(r)
        theta = self.phases
        self._r = new_r
        self._rebuild()
        self._set_theta(theta)

    @property
    def t_swing(self) -> float:
        """Swing duration (s)."""
        return self._t_swing

    @t_swing.setter
    def t_swing(self, value: float) -> None:
        self._t_swing = check_positive(value, "t_swing")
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
    def n_legs(self) -> int:
        """Six: the thesis's coupling graph (Fig. 2.2c)."""
        return N_OSCILLATORS

    @property
    def phases(self) -> np.ndarray:
        """Period-2 phases theta in [0, 2): [0, 1) stance, [1, 2) swing, shape (6,)."""
        return period2_phase(np.array(self._tilde), self._r)

    @property
    def rates(self) -> np.ndarray:
        """d theta/dt (1/s) at the current phases: (2.12) plus coupling, shape (6,)."""
        return self.derivative(self.phases)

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

    def _set_theta(self, theta: npt.ArrayLike) -> None:
        self._tilde = [float(x) for x in transformed_phase(theta, self._r)]
        self._first_stage = None

    def reset(self, phases: npt.ArrayLike | None = None) -> None:
        """Set the period-2 phases (default :data:`DEFAULT_THETA0`) and the time to 0."""
        th = np.asarray(DEFAULT_THETA0 if phases is None else phases, dtype=float)
        if th.shape != (N_OSCILLATORS,):
            raise InvalidInputError(f"phases must have shape ({N_OSCILLATORS},), got {th.shape}")
        if not np.all(np.isfinite(th)):
            raise NonFiniteError(f"phases must be finite, got {th}")
        self._set_theta(th)
        self._time = 0.0

    def restore(self, transformed_phase: npt.ArrayLike, time: float) -> None:
        """Put the network back in a state read from :attr:`transformed_phase` and
        :attr:`time` (the compiled core hands its state back so)."""
        tilde = np.asarray(transformed_phase, dtype=float)
        if tilde.shape != (N_OSCILLATORS,) or not np.all(np.isfinite(tilde)):
            raise InvalidInputError(f"transformed phases must be {N_OSCILLATORS} finite numbers, got {tilde}")
        self._tilde = [float(x) for x in tilde]
        self._first_stage = None
        self._time = float(time)

    def steady_phases(self, cycle_fraction: np.ndarray) -> np.ndarray:
        """The steady pattern (phi = phi_d, 2.10, 2.11) at cycle fractions ``s``, shape
        ``(len(s), 6)``; leg 1 touches down at s = 0 (:func:`theory.steady_state_phases`)."""
        return steady_state_phases(self._r, cycle_fraction)

    def configure(self, config: Any) -> None:
        """Take a changed ``r``, ``t_swing`` or ``cpg_gain`` of ``config``; phases stay.

        Raises
        ------
        InvalidInputError
            If ``config.cpg_sigma_max`` differs from the one in use (fixed at construction).
        """
        sigma = None if self._sigma_fixed is None else self._sigma_fixed
        if config.cpg_sigma_max != sigma:
            raise InvalidInputError("cpg_sigma_max cannot change during a run; build a new controller")
        if config.r != self._r:
            self.set_speed(config.r)
        if config.t_swing != self._t_swing:
            self.t_swing = config.t_swing
        if config.cpg_gain != self._gains_spec:
            self.gains = config.cpg_gain

    def copy(self) -> PatternGenerator:
        """An independent generator with the same parameters, state and time."""
        other = object.__new__(PatternGenerator)
        other.__dict__.update(self.__dict__)
        other._g = dict(self._g)
        other._gains_spec = dict(self._gains_spec) if isinstance(self._gains_spec, dict) else self._gains_spec
        other._tilde = list(self._tilde)
        other._phid = self._phid.copy()
        return other

    # -- dynamics ------------------------------------------------------------------------
    def transformed_derivative(self, theta_tilde: npt.ArrayLike) -> np.ndarray:
        """d theta~/dt of (2.2) at transformed phases ``theta_tilde`` (6,)."""
        tt = np.asarray(theta_tilde, dtype=float)
        if tt.shape != (6,):
            raise InvalidInputError(f"theta_tilde must have shape (6,), got {tt.shape}")
        return np.array(self._rates(*(float(x) for x in tt)))

    def derivative(self, theta: npt.ArrayLike) -> np.ndarray:
        """d theta/dt for period-2 phases ``theta`` (6,): (2.12) plus coupling.

        ``d theta/dt = d theta~/dt`` in stance and ``(d theta~/dt)/r`` in swing.
        """
        th = np.mod(np.asarray(theta, dtype=float), 2.0)
        if th.shape != (6,):
            raise InvalidInputError(f"theta must have shape (6,), got {th.shape}")
        rates = self.transformed_derivative(transformed_phase(th, self._r))
        return np.where(th < 1.0, rates, rates / self._r)

    def phases_and_rates(self, nominal: bool = False) -> tuple[list[float], list[float]]:
        """:attr:`phases` and :attr:`rates` as float lists, computing (2.2) once.

        ``theta`` comes from ``theta~`` by (2.13) (:func:`theory.period2_phase`) and
        ``d theta/dt = d theta~/dt`` in stance, ``(d theta~/dt)/r`` in swing. With
        ``nominal=True`` the rates are the uncoupled ones, ``omega = r/t_swing`` for theta~
        (2.12 alone). Otherwise ``d theta~/dt`` is RK4's first stage at the current state:
        the next :meth:`step` reuses it instead of evaluating (2.2) there again.
        """
        tilde = np.array(self._tilde)
        if nominal:
            tilde_rates = np.full(N_OSCILLATORS, self._omega)
        else:
            self._first_stage = self._rates(*self._tilde)
            tilde_rates = np.array(self._first_stage)
        theta = period2_phase_of_wrapped(tilde, self._r)  # theta~ stays in [0, 1 + r)
        return theta.tolist(), np.where(tilde < 1.0, tilde_rates, tilde_rates / self._r).tolist()

    def step(self, dt: float, sensed: Any = None) -> None:
        """Advance one fixed step of ``dt`` seconds (classical RK4 on theta~).

        ``sensed`` is ignored: the oscillators run open loop (chapter 2). RK4's first
        stage is the one :meth:`phases_and_rates` computed, if it has since the last change.
        """
        if not 0.0 < dt < math.inf:  # also rejects NaN
            raise InvalidInputError(f"dt must be a finite number > 0, got {dt!r}")
        self._tilde = self._step(self._tilde, dt, self._first_stage)
        self._first_stage = None
        self._time += dt

    def record(self, duration: float, dt: float) -> tuple[np.ndarray, np.ndarray]:
        """Step for ``duration`` seconds; return times (n+1,) and period-2 phases (n+1, 6)."""
        n = int(round(check_positive(duration, "duration") / check_positive(dt, "dt")))
        tildes = np.empty((n + 1, 6))
        times = np.empty(n + 1)
        tildes[0] = self._tilde
        times[0] = self._time
        for k in range(1, n + 1):
            self.step(dt)
            tildes[k] = self._tilde
            times[k] = self._time
        return times, period2_phase(tildes, self._r)


def pattern_generator_from_config(config: Any, n_legs: int) -> PatternGenerator:
    """The ``"cpg"`` factory: the oscillators with ``config``'s r, t_swing, gain and sigma_max.

    Raises
    ------
    InvalidInputError
        If ``n_legs`` is not six (the coupling graph of Fig. 2.2c has six legs).
    """
    if n_legs != N_OSCILLATORS:
        raise InvalidInputError(
            f"the CPG couples {N_OSCILLATORS} legs (Fig. 2.2c), the robot has {n_legs}; "
            "register a gait generator for it (control.gait.register_gait_generator)"
        )
    return PatternGenerator(r=config.r, t_swing=config.t_swing, gains=config.cpg_gain, sigma_max=config.cpg_sigma_max)


register_gait_generator("cpg", pattern_generator_from_config)
