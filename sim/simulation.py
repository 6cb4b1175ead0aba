"""The walk: a simulation object with the thesis's command set (Table 4.3).

:class:`Simulation` ties the model (``insect``), the controller (``control``) and the
contact integrator (``stickinsect.sim.physics.integrators``) into the run loop of 4.3. Its methods are the
commands the thesis's graphics client sent to the number-crunching server:

========  ==========================================================
RESET     :meth:`Simulation.reset` - back to the thesis's initial condition (4.4)
SIM       :meth:`Simulation.run` - integrate for a duration, or until stopped
STOP      :meth:`Simulation.stop` - end a run at the next step
STATE     :meth:`Simulation.set_state`, :meth:`Simulation.set_parameters`
EXIT      (the caller's; nothing to release here)
========  ==========================================================

A run returns a :class:`SimulationResult` with the time histories and the metrics of
the summary JSON. A fall is a result, not a crash: the run stops with the reason.
"""

from __future__ import annotations

import json
import math
import sys
import time
from dataclasses import dataclass, field
from typing import Any, Callable

import numpy as np

from stickinsect.control import WalkingController
from stickinsect.insect import StickInsect, load
from stickinsect.insect.errors import InvalidInputError, NonFiniteError, SingularJacobianError, SolverError
from stickinsect.sim.config import SimulationConfig
from stickinsect.sim.physics import CONTACT_MODELS, ContactModel, ContactState, body_wrench_force
from stickinsect.sim.physics.ground import Terrain
from stickinsect.sim.physics.terrain_spec import terrain_from_spec

def make_integrator(robot, config: SimulationConfig, ground: Terrain) -> ContactModel:
    """The contact model a configuration names (``config.contact_model``, from :data:`CONTACT_MODELS`)."""
    return CONTACT_MODELS[config.contact_model].from_config(robot, config, ground)


@dataclass
class SimulationResult:
    """Time histories of a run and its metrics.

    Arrays have a leading time axis, sampled every ``config.record_interval``. Forces
    and feet are in the inertial frame unless named ``_body``. ``min_legs_down`` and
    ``max_joint_torque`` (N m, the largest |tau| of any leg joint) and
    ``force_residual`` (N, the largest error of the force distribution's wrench,
    :func:`control.forces.wrench_residual`) are taken at every step of the run's second
    half (the steady state, like the metrics of
    :func:`run_metrics`); the start from the thesis's initial feet, which lie up to L/2
    from their desired positions, briefly unloads feet. ``slip_events`` counts, over
    the whole run, the times a grounded foot started to slide (finite friction).
    ``sliding`` marks sliding feet, ``push_force`` the push acting at each sample and
    ``r`` the speed ratio in force (it changes along a ramp).
    """

    config: SimulationConfig
    time: np.ndarray
    q: np.ndarray
    v: np.ndarray
    phases: np.ndarray
    in_stance: np.ndarray
    in_contact: np.ndarray
    contact_forces: np.ndarray
    foot_positions: np.ndarray
    foot_positions_body: np.ndarray
    desired_foot_positions_body: np.ndarray
    euler_zyx: np.ndarray
    sliding: np.ndarray
    push_force: np.ndarray
    r: np.ndarray
    desired_body_height: float
    path_speed: float
    attachment_points: np.ndarray
    fell: bool
    fall_reason: str | None
    steps: int
    wall_time_s: float
    legs_dropped: int
    fallbacks: int
    min_legs_down: int
    slip_events: int = 0
    max_joint_torque: float = 0.0
    force_residual: float = 0.0
    metrics: dict[str, Any] = field(default_factory=dict)

    @property
    def body_height(self) -> np.ndarray:
        """q3 over time: the body's height above the ground (m)."""
        return self.q[:, 2]

    def summary(self) -> dict[str, Any]:
        """The summary JSON's content (fixed keys, used by other tools)."""
        return {"config": self.config.to_dict(), **self.metrics}

    def write_summary(self, path) -> None:
        with open(path, "w", encoding="utf-8") as file:
            json.dump(self.summary(), file, indent=2, sort_keys=True)
            file.write("\n")


class _History:
    """Preallocated buffers of the recorded samples of one run."""

    def __init__(self, capacity: int, nq: int, nv: int, n_feet: int) -> None:
        self.count = 0
        self.time = np.empty(capacity)
        self.q = np.empty((capacity, nq))
        self.v = np.empty((capacity, nv))
        self.phases = np.empty((capacity, n_feet))
        self.in_stance = np.empty((capacity, n_feet), dtype=bool)
        self.in_contact = np.empty((capacity, n_feet), dtype=bool)
        self.contact_forces = np.empty((capacity, n_feet, 3))
        self.foot_positions = np.empty((capacity, n_feet, 3))
        self.foot_positions_body = np.empty((capacity, n_feet, 3))
        self.desired_foot_positions_body = np.empty((capacity, n_feet, 3))
        self.euler_zyx = np.empty((capacity, 3))
        self.sliding = np.empty((capacity, n_feet), dtype=bool)
        self.push_force = np.empty((capacity, 3))
        self.r = np.empty(capacity)

    def append(self, t, terms, output, contact, forces, euler, push, r) -> None:
        k = self.count
        self.time[k] = t
        self.r[k] = r
        self.q[k] = terms.q
        self.v[k] = terms.v
        self.phases[k] = output.phases
        self.in_stance[k] = output.in_stance
        self.in_contact[k] = contact.in_contact
        self.sliding[k] = contact.sliding
        self.push_force[k] = push
        self.contact_forces[k] = forces
        self.foot_positions[k] = terms.foot_positions
        self.foot_positions_body[k] = terms.foot_positions_body
        self.desired_foot_positions_body[k] = output.desired_feet_body
        self.euler_zyx[k] = euler
        self.count += 1

    def arrays(self) -> dict[str, np.ndarray]:
        n = self.count
        names = (
            "time", "q", "v", "phases", "in_stance", "in_contact", "contact_forces",
            "foot_positions", "foot_positions_body", "desired_foot_positions_body", "euler_zyx",
            "sliding", "push_force", "r",
        )
        return {name: getattr(self, name)[:n].copy() for name in names}


class Simulation:
    """A stick insect walking on the ground under the thesis's controller.

    Parameters
    ----------
    config : SimulationConfig, optional
    robot : StickInsect, optional
        Defaults to ``insect.load()``.
    ground : Terrain, optional
        The ground; defaults to ``config.terrain``'s (an object given here is not part
        of the configuration, so name it in the terrain spec when you can).
    recorder : object, optional
        Anything with ``append(**sample)`` and ``flush()`` (e.g.
        :class:`sim.recording.RerunRecorder`): receives every recorded sample, and a
        flush about every half second of simulated time so live viewers follow the run.
    """

    def __init__(
        self,
        config: SimulationConfig | None = None,
        robot: StickInsect | None = None,
        recorder=None,
        ground: Terrain | None = None,
    ) -> None:
        self.robot = robot if robot is not None else load()
        config = config if config is not None else SimulationConfig()
        # The foot path's W and H_B default to the insect's own, and the QP's friction
        # pyramid to the ground's mu; name them, so that the summary and the recording
        # state every parameter of the run.
        parameters = self.robot.parameters
        self.config = config.replace(
            body_height=config.controller.body_height or parameters.body_height,
            stance_width=config.controller.stance_width or parameters.stance_width,
            qp_friction=config.controller.qp_friction if config.controller.qp_friction is not None else config.friction,
        )
        self.ground = ground if ground is not None else terrain_from_spec(self.config.terrain)
        self.recorder = recorder
        self._stop_requested = False
        self.reset()

    # ------------------------------------------------------------------ Table 4.3
    def reset(self) -> None:
        """RESET: the thesis's initial condition (4.4), oscillators at their start phases."""
        self.controller = WalkingController(self.robot, self.config.controller)
        self.integrator = make_integrator(self.robot, self.config, self.ground)
        theta0 = None
        if self.config.seed is not None:
            theta0 = np.random.default_rng(self.config.seed).uniform(0.0, 2.0, self.robot.n_feet)
        self.controller.reset(theta0)
        if self.config.start_pose == "gait":
            theta = self.controller.pattern_generator.theta
            feet, _ = self.controller.foot_path.desired(theta, np.zeros(self.robot.n_feet))
            self.q = self.robot.configuration_for_feet(feet, self.controller.foot_path.body_height)
        else:
            self.q = self.robot.initial_configuration()
        # On uneven ground the body is raised by the highest ground under the feet: feet
        # over lower ground start in the air and land.
        self.q[2] += float(self.ground.heights(self.robot.foot_positions(self.q)).max())
        self.v = np.zeros(self.robot.nv)
        self.time = 0.0
        self.contact = self.integrator.initial_state(self.q)

    def stop(self) -> None:
        """STOP: end the current run after the step in progress."""
        self._stop_requested = True

    def set_state(self, q, v=None) -> None:
        """STATE: put the insect in configuration ``q`` (and velocity ``v``, default zero).

        Feet within the ground's contact tolerance start on the ground.
        """
        q = self.robot.check_configuration(q).copy()
        v = np.zeros(self.robot.nv) if v is None else self.robot.check_velocity(v).copy()
        self.robot.compute_terms(q, v)  # rejects a singular leg now, not mid-run
        self.q, self.v = q, v
        self.contact = self.integrator.initial_state(self.q)

    def set_parameters(self, **changes: Any) -> None:
        """STATE: change parameters between or during runs (r, gains, method, dt, ...).

        Controller fields (``r``, ``method``, gains) act from the next step without
        resetting the oscillators' phases; ``dynamics`` and ``integrator`` swap the
        integrator; ``dt`` applies from the next step.
        """
        new_config = self.config.replace(**changes)
        if new_config.controller != self.config.controller:
            controller_changes = {
                name: value
                for name, value in new_config.controller.to_dict().items()
                if value != self.config.controller.to_dict()[name]
            }
            self.controller.set_gains(**controller_changes)
        if new_config.terrain != self.config.terrain:
            self.ground = terrain_from_spec(new_config.terrain)
        world = ("dynamics", "scheme", "contact_model", "friction", "contact_stiffness", "contact_damping", "terrain")
        if any(getattr(new_config, name) != getattr(self.config, name) for name in world):
            self.integrator = make_integrator(self.robot, new_config, self.ground)
            # The same feet stay down, sticking where they are.
            self.contact = ContactState(self.contact.in_contact.copy(), self.contact.anchors.copy())
        self.config = new_config


    def run(
        self,
        duration: float | None = None,
        progress: bool = False,
        callback: Callable[["Simulation"], None] | None = None,
    ) -> SimulationResult:
        """SIM: integrate for ``duration`` seconds (default ``config.duration``) or until
        :meth:`stop`, a fall, or a failure of the numerics.

        Parameters
        ----------
        duration : float, optional
        progress : bool
            Show a progress bar on standard error (only on a terminal).
        callback : callable, optional
            Called with the simulation after every recorded sample (a GUI's hook).
        """
        duration = self.config.duration if duration is None else float(duration)
        if not (math.isfinite(duration) and duration > 0.0):
            raise InvalidInputError(f"duration must be a finite positive number, got {duration!r}")
        self._stop_requested = False
        config = self.config
        n_steps = int(round(duration / config.dt))
        every = config.record_every
        history = _History(n_steps // every + 2, self.robot.nq, self.robot.nv, self.robot.n_feet)
        flush_every = max(1, int(round(0.5 / config.record_interval)))
        bar = _progress_bar(n_steps, enabled=progress)
        fall_reason = None
        legs_dropped = 0
        fallbacks = 0
        min_legs_down = self.robot.n_feet
        slip_events = 0
        max_joint_torque = 0.0
        max_force_residual = 0.0
        second_half = n_steps // 2
        forces = np.zeros((self.robot.n_feet, 3))
        no_push = np.zeros(3)
        start_time = self.time  # times are start + k dt, not a running sum that drifts
        start_wall = time.perf_counter()
        step = 0
        try:
            terms = self.robot.compute_terms(self.q, self.v)
            for step in range(n_steps + 1):
                if config.ramp_r_to is not None:
                    self.controller.set_r(config.r_at(self.time))
                output = self.controller.step(terms, self.contact.in_contact, config.dt)
                legs_dropped += output.legs_dropped
                fallbacks += int(output.fallback_used)
                if step >= second_half:  # steady state, as the other metrics
                    min_legs_down = min(min_legs_down, int(self.contact.in_contact.sum()))
                    max_joint_torque = max(max_joint_torque, float(np.abs(output.tau).max()))
                    max_force_residual = max(max_force_residual, output.distribution.residual)
                pushing = config.pushing(self.time)
                if step % every == 0:
                    euler = self.robot.body_euler_angles(self.q)
                    push = config.push_vector if pushing else no_push
                    history.append(self.time, terms, output, self.contact, forces, euler, push, self.controller.config.r)
                    fall_reason = self._fall_reason(terms.body_position[2], euler)
                    if self.recorder is not None:
                        self._record(history)
                        if history.count % flush_every == 0:
                            self.recorder.flush()
                    if callback is not None:
                        callback(self)
                    if bar is not None:
                        bar.update(every)
                if fall_reason is not None or self._stop_requested or step == n_steps:
                    break
                external = body_wrench_force(self.robot, self.q, config.push_vector) if pushing else None
                result = self.integrator.step(
                    self.q, self.v, output.tau, self.contact, config.dt, terms=terms, external_force=external
                )
                self.q, self.v, self.contact, forces = result.q, result.v, result.state, result.forces
                slip_events += int(np.count_nonzero(result.slips))
                terms = result.terms
                self.time = start_time + (step + 1) * config.dt
        except SingularJacobianError as error:
            fall_reason = f"leg {error.leg} singular: {error}"
        except NonFiniteError as error:
            fall_reason = f"state not finite: {error}"
        except SolverError as error:
            fall_reason = f"solver failed: {error}"
        finally:
            if bar is not None:
                bar.close()
            if self.recorder is not None:
                self.recorder.flush()
        wall = time.perf_counter() - start_wall
        arrays = history.arrays()
        result = SimulationResult(
            config=config,
            **arrays,
            desired_body_height=self.controller.foot_path.body_height,
            path_speed=self.controller.foot_path.stride_length * self.controller.config.r / self.controller.config.t_swing,
            attachment_points=np.array([self.robot.parameters.attachment_point(leg) for leg in range(self.robot.n_feet)]),
            fell=fall_reason is not None,
            fall_reason=fall_reason,
            steps=step,
            wall_time_s=wall,
            legs_dropped=legs_dropped,
            fallbacks=fallbacks,
            min_legs_down=min_legs_down,
            slip_events=slip_events,
            max_joint_torque=max_joint_torque,
            force_residual=max_force_residual,
        )
        result.metrics = run_metrics(result)
        return result

    # ------------------------------------------------------------------ helpers
    def _fall_reason(self, height: float, euler: np.ndarray) -> str | None:
        config = self.config
        if height < config.fall_height:
            return f"body too low: height {height * 1e3:.2f} mm below {config.fall_height * 1e3:.2f} mm"
        tilt = max(abs(euler[1]), abs(euler[2]))
        if tilt > config.fall_tilt:
            return (
                f"body too tilted: |pitch| or |roll| {math.degrees(tilt):.1f} deg above "
                f"{math.degrees(config.fall_tilt):.1f} deg"
            )
        return None

    def _record(self, history: _History) -> None:
        k = history.count - 1
        self.recorder.append(
            time=history.time[k],
            q=history.q[k],
            foot_positions=history.foot_positions[k],
            desired_foot_positions_body=history.desired_foot_positions_body[k],
            contact_forces=history.contact_forces[k],
            in_contact=history.in_contact[k],
            in_stance=history.in_stance[k],
            phases=history.phases[k],
            euler_zyx=history.euler_zyx[k],
            sliding=history.sliding[k],
            push_force=history.push_force[k],
        )


def run_metrics(result: SimulationResult) -> dict[str, Any]:
    """The summary's metrics, over the second half of the run where the issue says so."""
    t = result.time
    half = t >= 0.5 * t[-1] if t.size else np.zeros(0, dtype=bool)
    metrics: dict[str, Any] = {
        "fell": result.fell,
        "fall_reason": result.fall_reason,
        "duration_s": float(t[-1]) if t.size else 0.0,
        "path_speed": float(result.path_speed),
        "min_legs_down": int(result.min_legs_down),
        "slip_events": int(result.slip_events),
        "max_joint_torque": float(result.max_joint_torque),
        "force_residual": float(result.force_residual),
        "legs_dropped": int(result.legs_dropped),
        "fallbacks": int(result.fallbacks),
        "steps": int(result.steps),
        "wall_time_s": float(result.wall_time_s),
        "steps_per_second": float(result.steps / result.wall_time_s) if result.wall_time_s > 0 else 0.0,
    }
    if half.sum() >= 2:
        x = result.q[half, 0]
        th = t[half]
        metrics["mean_forward_speed"] = float((x[-1] - x[0]) / (th[-1] - th[0]))
        height_error = result.body_height[half] - result.desired_body_height
        metrics["height_rms_error"] = float(np.sqrt(np.mean(height_error**2)))
        angles = np.abs(result.euler_zyx[half])
        metrics["max_abs_yaw"], metrics["max_abs_pitch"], metrics["max_abs_roll"] = (
            float(value) for value in angles.max(axis=0)
        )
    else:
        for key in ("mean_forward_speed", "height_rms_error", "max_abs_yaw", "max_abs_pitch", "max_abs_roll"):
            metrics[key] = float("nan")
    return metrics


def _progress_bar(total: int, enabled: bool):
    """A tqdm bar on standard error when asked for and standard error is a terminal."""
    if not enabled or not sys.stderr.isatty():
        return None
    from tqdm import tqdm

    return tqdm(total=total, unit="step", unit_scale=True, file=sys.stderr, leave=False)


def simulate(config: SimulationConfig | None = None, duration: float | None = None, **kwargs) -> SimulationResult:
    """One run from the initial condition: ``Simulation(config).run(duration)``."""
    return Simulation(config, **kwargs).run(duration)


__all__ = ["Simulation", "SimulationConfig", "SimulationResult", "run_metrics", "simulate"]
