"""The environment's configuration (:class:`EnvConfig`): the control period, the time limit,
the action's ranges and the reward's weights, each declared once (:mod:`stickinsect.schema`).

The defaults and why (docs/envs.md has the whole design):

* ``control_period`` 10 ms: a hundred 0.1 ms steps of the thesis's integrator per action, a
  tenth of a swing (t_swing 0.25 s), so a policy can shape a step cycle, while most of the
  time stays in the compiled core (one call a period) rather than in Python.
* ``time_limit`` 5 s: about 6.7 stride periods at r = 1/3 (T = t_swing / r = 0.75 s), long
  enough to see whether a gait holds.
* ``r_range`` 0.2 around the base configuration's r (1/3): r in [0.13, 0.53], the thesis's
  tripod-to-wave range of speeds the CPG runs stably (chapter 2).
* ``force_fraction`` 0.25: the correction's force per axis is at most a quarter of the
  insect's weight m g, and its torque per axis the same force at the distribution's
  length scale (4.7): enough to steer the body, small beside what the stance legs carry.
* Reward weights: one per metre of forward progress per path length d_ref (the foot path's
  speed at r = 1 over a period, L / t_swing * period), so walking at r = 1/3 earns about 1/3
  a step; ``energy_weight`` 0.05 charges the joints' positive and negative mechanical work
  as the height it would lift the insect, also per d_ref.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Any

from stickinsect.errors import InvalidInputError
from stickinsect.schema import setting, validate
from stickinsect.sim.config import MAX_DURATION, SimulationConfig

#: The largest force fraction: a correction of ten times the insect's weight per axis
#: already swamps the thesis's controller.
MAX_FORCE_FRACTION = 10.0
#: The largest reward weight.
MAX_REWARD_WEIGHT = 1.0e6


@dataclass(frozen=True)
class EnvConfig:
    """What defines the environment StickInsect-v0 (beside the seed)."""

    simulation: SimulationConfig = field(default_factory=SimulationConfig)
    control_period: float = setting(
        0.01,
        unit="s",
        minimum=0.0,
        maximum=MAX_DURATION,
        exclusive_minimum=True,
        help="time between actions (the run's record_interval: one sample per action)",
    )
    time_limit: float = setting(
        5.0,
        unit="s",
        minimum=0.0,
        maximum=MAX_DURATION,
        exclusive_minimum=True,
        help="an episode is truncated after this long (the run's duration)",
    )
    r_range: float = setting(
        0.2,
        minimum=0.0,
        maximum=1.0,
        help="action[0] = +-1 commands r = r0 +- r_range (r0: the simulation's r); r0 +- r_range must lie in (0, 1]",
    )
    force_fraction: float = setting(
        0.25,
        minimum=0.0,
        maximum=MAX_FORCE_FRACTION,
        help="action[1:7] = +-1 adds +-fraction m g per force axis and +-fraction m g "
        "length_scale per torque axis to the body wrench (4.9, 4.10)",
    )
    progress_weight: float = setting(
        1.0, minimum=0.0, maximum=MAX_REWARD_WEIGHT, help="reward per path length d_ref of forward progress"
    )
    energy_weight: float = setting(
        0.05,
        minimum=0.0,
        maximum=MAX_REWARD_WEIGHT,
        help="reward per path length d_ref of the joints' |work| / (m g), subtracted",
    )

    def __post_init__(self) -> None:
        validate(self)
        # Every action of the action space commands a valid r: checked here, not at a step.
        r0 = self.simulation.controller.r
        if not (r0 - self.r_range > 0.0 and r0 + self.r_range <= 1.0):
            raise InvalidInputError(
                f"r_range {self.r_range!r} around r0 {r0:.6g} commands r in [{r0 - self.r_range:.6g}, "
                f"{r0 + self.r_range:.6g}]; r must stay in (0, 1], so r_range must be below {min(r0, 1.0 - r0):.6g}"
            )

    def replace(self, **changes: Any) -> EnvConfig:
        """A copy with ``changes``; SimulationConfig's fields go to ``simulation``."""
        own = {f.name for f in dataclasses.fields(self)}
        mine = {k: v for k, v in changes.items() if k in own}
        rest = {k: v for k, v in changes.items() if k not in own}
        if rest:
            mine["simulation"] = mine.get("simulation", self.simulation).replace(**rest)
        return dataclasses.replace(self, **mine)

    def run_config(self, seed: int) -> SimulationConfig:
        """The simulation of an episode: one sample per control period, the time limit as its
        duration, and random start phases drawn from ``seed``."""
        return self.simulation.replace(record_interval=self.control_period, duration=self.time_limit, seed=seed)


__all__ = ["EnvConfig"]
