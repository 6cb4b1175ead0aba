"""The worlds behind StickInsect-v0: N episodes on a :class:`~stickinsect.sim.batch.Batch`,
the action put into each world's controller, the observation and the reward read from each
world's last sample. The single environment is N = 1 of this, the vector environment N: so
the two are the same computation, bit for bit.

Action (7, in [-1, 1], clipped): ``a[0]`` commands the speed ratio r = r0 + a[0] r_range
(WalkingController.set_r: the phases do not jump); ``a[1:4]`` a force and ``a[4:7]`` a torque
added to the body controller's wrench (4.9, 4.10; body frame) before the distribution (4.7),
at most ``force_fraction`` m g per axis (torques: times the distribution's length scale).
Zero is the thesis's controller at r0. It acts from the control step after the observation.

Observation (float64): q (nq: body position m, quaternion, joint angles rad), v (nv: body
twist in the free flyer's frame, joint rates rad/s), contact flags (N: 1 a foot on the ground),
loads (3N: the ground's force on each foot over the last step, N, inertial frame), oscillator
phases (N, in [0, 2): stance below 1, 2.3). Bounded where the quantity is (quaternion, flags,
phases); the rest unbounded, the state being finite (a failed step ends the episode at the last
finite one).

Reward: ``(Delta x - energy_weight |W| / (m g)) / d_ref`` per period, Delta x the body's forward
progress (m, inertial x), ``|W|`` the joints' absolute mechanical work ``sum |tau_j qdot_j|`` over the
period (the sample's rates held, J), d_ref = L / t_swing * period (the foot path's travel at
r = 1). Terminated on a fall (or failed numerics), truncated at the time limit.
"""

from __future__ import annotations

import numpy as np

from stickinsect.errors import InvalidInputError
from stickinsect.sim.batch import Batch
from stickinsect.sim.core import CoreWalk
from stickinsect.sim.envs.config import EnvConfig

#: Action entries: r, the force (3) and the torque (3) of the wrench correction.
ACTION_SIZE = 7


def observation_bounds(nq: int, nv: int, n_feet: int) -> tuple[np.ndarray, np.ndarray]:
    """Lower and upper bounds of the observation (its layout in the module's docstring)."""
    size = nq + nv + 5 * n_feet
    low, high = np.full(size, -np.inf), np.full(size, np.inf)
    low[3:7], high[3:7] = -1.0, 1.0  # the unit quaternion
    flags = slice(nq + nv, nq + nv + n_feet)
    low[flags], high[flags] = 0.0, 1.0
    phases = slice(size - n_feet, size)
    low[phases], high[phases] = 0.0, 2.0
    return low, high


def checked_actions(actions: object, leading: tuple[int, ...]) -> np.ndarray:
    """``actions`` as a float array of shape ``leading + (7,)``, all of it checked before any
    is used: real numbers (a complex action is refused, not cut to its real part), finite.

    Raises
    ------
    InvalidInputError
        Naming the shape expected and the one given, or the first entry that is not finite.
    """
    expected = (*leading, ACTION_SIZE)
    array = np.asarray(actions)
    if array.dtype.kind not in "biuf":
        raise InvalidInputError(f"actions must be real numbers, got dtype {array.dtype} (shape {array.shape})")
    if array.shape != expected:
        raise InvalidInputError(f"actions must have shape {expected}, got {array.shape}")
    array = array.astype(float)
    bad = ~np.isfinite(array)
    if bad.any():
        where = tuple(int(k) for k in np.argwhere(bad)[0])
        raise InvalidInputError(f"actions must be finite, got {array[where]} at index {where}")
    return array


class Worlds:
    """N episodes of StickInsect-v0 stepped together.

    Parameters
    ----------
    config : EnvConfig
    n : int
        Number of worlds.
    threads : int, optional
        The batch's threads (default: the cores this process may use).

    Raises
    ------
    InvalidInputError
        If the configuration does not run on the core (the action acts on the core's controller).
    """

    def __init__(self, config: EnvConfig, n: int, threads: int | None = None) -> None:
        self.config = config
        self.batch = Batch([config.run_config(seed=0)] * n, threads=threads)
        simulation = self.batch.simulations[0]
        if not self.batch.on_core(0):
            raise InvalidInputError(
                f"StickInsect-v0 needs the core backend; this configuration runs on Python: {simulation.backend_reason}"
            )
        robot = simulation.robot
        self.nq, self.nv, self.n_feet = robot.nq, robot.nv, robot.n_feet
        self.r0 = config.simulation.controller.r
        weight = robot.total_mass * robot.gravity_magnitude  # m g (N)
        self.wrench_scale = (
            config.force_fraction * weight * np.repeat([1.0, config.simulation.controller.length_scale], 3)
        )
        self.weight = weight
        self.d_ref = (
            config.simulation.controller.stride_length / config.simulation.controller.t_swing * config.control_period
        )
        self._x = np.zeros(n)

    def __len__(self) -> int:
        return len(self.batch)

    def reset(self, index: int, seed: int) -> np.ndarray:
        """A new episode in world ``index``, its start phases drawn from ``seed``: its observation."""
        self.batch.reset(index, self.config.run_config(seed))
        sample = self._first_sample(index)
        self._x[index] = sample["q"][0]
        return self.observation(index)

    def _first_sample(self, index: int) -> dict[str, np.ndarray]:
        self.batch.advance(1, [index])  # the run's sample 0: the initial state, nothing integrated yet
        return self.batch.latest(index)

    def act(self, index: int, action: np.ndarray) -> None:
        """Put ``action`` (checked by :func:`checked_actions`, clipped to [-1, 1]) into world
        ``index``'s controller. Every r it commands is in (0, 1] (EnvConfig checks r_range)."""
        a = np.clip(checked_actions(action, ()), -1.0, 1.0)
        self._walk(index).command(self.r0 + a[0] * self.config.r_range, a[1:] * self.wrench_scale)

    def _walk(self, index: int) -> CoreWalk:
        """World ``index``'s core walk (every world runs on the core: :meth:`__init__` checks)."""
        walk = self.batch.walk(index)
        if walk is None:
            raise InvalidInputError(f"world {index} runs on the Python backend; StickInsect-v0 needs the core")
        return walk

    def advance(self, indices: list[int]) -> None:
        """One control period of the worlds ``indices`` (on the batch's threads)."""
        self.batch.advance(1, indices)

    def observation(self, index: int) -> np.ndarray:
        """World ``index``'s observation at its last sample (layout in the module's docstring)."""
        s = self.batch.latest(index)
        return np.concatenate([s["q"], s["v"], s["in_contact"].astype(float), s["contact_forces"].ravel(), s["phases"]])

    def reward(self, index: int) -> float:
        """World ``index``'s reward for the period that ended at its last sample (and the new x)."""
        s = self.batch.latest(index)
        x = float(s["q"][0])
        progress, self._x[index] = x - self._x[index], x
        work = float(np.abs(self._walk(index).tau[6:] * s["v"][6:]).sum()) * self.config.control_period
        c = self.config
        return (c.progress_weight * progress - c.energy_weight * work / self.weight) / self.d_ref

    def ended(self, index: int) -> tuple[bool, bool]:
        """(terminated: fell or failed, truncated: the time limit) of world ``index``."""
        if not self.batch.finished(index):
            return False, False
        fell = self.batch.fall_reason(index) is not None
        return fell, not fell

    def info(self, index: int) -> dict:
        """World ``index``'s time (s), speed ratio and fall reason (None while it stands)."""
        s = self.batch.latest(index)
        return {"time": float(s["time"]), "r": float(s["r"]), "fall_reason": self.batch.fall_reason(index)}


__all__ = ["ACTION_SIZE", "Worlds", "checked_actions", "observation_bounds"]
