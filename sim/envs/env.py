"""StickInsect-v0: the stick insect walking under the thesis's controller, with a learned
correction on top (:mod:`~stickinsect.sim.envs.worlds` defines the action, the observation and
the reward; docs/envs.md explains them)."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import gymnasium as gym
import numpy as np

from stickinsect.sim.envs.config import EnvConfig
from stickinsect.sim.envs.worlds import ACTION_SIZE, Worlds, observation_bounds

if TYPE_CHECKING:  # annotations only
    from stickinsect.sim.results import SimulationResult

#: The largest seed a reset draws for the simulation's start phases (SimulationConfig.seed).
SEED_BOUND = 2**31 - 1


def action_space() -> gym.spaces.Box:
    """[-1, 1]^7: r, the wrench correction's force (3) and torque (3)."""
    return gym.spaces.Box(-1.0, 1.0, shape=(ACTION_SIZE,), dtype=np.float64)


def observation_space(worlds: Worlds) -> gym.spaces.Box:
    """q, v, contact flags, loads and phases (bounded where the quantity is)."""
    low, high = observation_bounds(worlds.nq, worlds.nv, worlds.n_feet)
    return gym.spaces.Box(low, high, dtype=np.float64)


def draw_seed(rng: np.random.Generator) -> int:
    """The simulation seed of an episode, drawn from the environment's generator."""
    return int(rng.integers(SEED_BOUND))


class StickInsectEnv(gym.Env):
    """One stick insect; ``gymnasium.make("StickInsect-v0", config=EnvConfig(...))``.

    Parameters
    ----------
    config : EnvConfig, optional
    **changes
        Fields of EnvConfig or SimulationConfig (e.g. ``time_limit=2.0, method="qp"``).
    """

    metadata = {"render_modes": []}

    def __init__(self, config: EnvConfig | None = None, **changes: Any) -> None:
        self.config = (config or EnvConfig()).replace(**changes)
        self._worlds = Worlds(self.config, 1, threads=1)
        self.action_space = action_space()
        self.observation_space = observation_space(self._worlds)

    def reset(self, *, seed: int | None = None, options: dict | None = None) -> tuple[np.ndarray, dict]:
        """Start an episode: a new world from random oscillator phases drawn from the seeded generator.

        ``seed`` reseeds the environment's generator (Gymnasium's convention); ``options`` is unused.
        Returns the first observation (module :mod:`~stickinsect.sim.envs.worlds`) and the info dict.
        """
        super().reset(seed=seed)
        observation = self._worlds.reset(0, draw_seed(self.np_random))
        return observation, self._worlds.info(0)

    def step(self, action: np.ndarray) -> tuple[np.ndarray, float, bool, bool, dict]:
        """Apply ``action`` (7 numbers in [-1, 1]) for one control period and return
        ``(observation, reward, terminated, truncated, info)``: terminated on a fall, truncated at
        the time limit (the action, observation and reward: :mod:`~stickinsect.sim.envs.worlds`)."""
        self._worlds.act(0, action)
        self._worlds.advance([0])
        terminated, truncated = self._worlds.ended(0)
        return self._worlds.observation(0), self._worlds.reward(0), terminated, truncated, self._worlds.info(0)

    def result(self) -> SimulationResult:
        """The episode so far as a :class:`~stickinsect.sim.results.SimulationResult`."""
        return self._worlds.batch.result(0)


__all__ = ["StickInsectEnv", "action_space", "draw_seed", "observation_space"]
