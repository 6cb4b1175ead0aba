"""The walking controller of chapter 4.2: pattern generator -> foot paths -> leg and body
control -> joint torques (4.1-4.12), one call per simulation step.

:class:`WalkingController.step` takes the model terms at the current state and the
contact set the simulation reports, and returns the joint torques

    tau_i = tau_l_i + tau_B_i                                                        (4.12)

with ``tau_l`` the leg controller's PD plus gravity (4.2-4.4) towards the foot path (4.1)
at the current phase, and ``tau_B = -J_l^T f`` (4.11) for the ground forces ``f`` that the
body controller distributes (4.7) to produce its desired wrench (4.9, 4.10). It then
advances the pattern generator by ``dt``.

Every gain and choice is a field of :class:`ControllerConfig`; ``docs/control.md`` gives
the reasons for the defaults. :meth:`ControllerConfig.thesis` is the thesis's literal
reading (body mass and inertia, weight feed-forward, gravity compensation in swing only).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from stickinsect.control.body import BodyController
from stickinsect.control.config import ControllerConfig
from stickinsect.control.cpg import PatternGenerator, steady_state_phases
from stickinsect.control.footpath import FootPath
from stickinsect.control.forces import (
    Distribution,
    QPForceDistributor,
    SVDForceDistributor,
)
from stickinsect.control.legs import LegController
from stickinsect.control.stability import stability_margin
from stickinsect.insect.errors import InvalidInputError, NonFiniteError, SolverError
from stickinsect.insect.robot import ModelTerms

_ZEROS6 = np.zeros(6)


@dataclass
class ControlOutput:
    """What one controller step computed.

    Attributes
    ----------
    tau : ndarray, shape (nv,)
        Generalized forces; the six body entries are zero (the body has no actuators).
    leg_torques, body_torques : ndarray, shape (6, 3)
        ``tau_l`` (4.3) and ``tau_B`` (4.11) per leg.
    desired_feet_body, desired_feet_velocity_body : ndarray, shape (6, 3)
        The foot path (4.1): positions relative to the body frame's origin, body axes.
    wrench : ndarray, shape (6,)
        Desired (force, torque) on the body, body coordinates (4.9, 4.10).
    forces : ndarray, shape (6, 3)
        Planned ground forces on the feet, body coordinates (4.7).
    legs_dropped : int
        Legs the SVD dropped this step (4.2.3).
    fallback_used : bool
        The QP failed and the SVD answer was used.
    phases : ndarray, shape (6,)
        The pattern generator's period-2 phases at which the torques were computed.
    in_stance : ndarray of bool, shape (6,)
        Legs in the generator's stance phase.
    distribution : Distribution
        The force distribution's diagnostics.
    """

    tau: np.ndarray
    leg_torques: np.ndarray
    body_torques: np.ndarray
    desired_feet_body: np.ndarray
    desired_feet_velocity_body: np.ndarray
    wrench: np.ndarray
    forces: np.ndarray
    legs_dropped: int
    fallback_used: bool
    phases: np.ndarray
    in_stance: np.ndarray
    distribution: Distribution


class WalkingController:
    """Chapter 4.2's controller for the stick insect.

    Parameters
    ----------
    robot : insect.StickInsect
        The model (its ``parameters`` give the attachment points, W and H_B).
    config : ControllerConfig, optional
        Defaults to ``ControllerConfig()``.

    Attributes
    ----------
    pattern_generator : control.cpg.PatternGenerator
    total_legs_dropped, total_fallbacks, steps : int
        Counters since construction or :meth:`reset`.
    """

    def __init__(self, robot, config: ControllerConfig | None = None, theta0=None) -> None:
        if not hasattr(robot, "parameters"):
            raise InvalidInputError("WalkingController needs a StickInsect (a robot with .parameters)")
        if robot.n_feet != 6:
            raise InvalidInputError(f"WalkingController drives six legs, the robot has {robot.n_feet}")
        self.robot = robot
        self.config = config if config is not None else ControllerConfig()
        parameters = robot.parameters
        self.total_mass = robot.total_mass
        self.body_mass = robot.body_mass
        self.leg_mass = (self.total_mass - self.body_mass) / robot.n_feet
        self.gravity = robot.gravity_magnitude
        self.weight = self.total_mass * self.gravity
        self._leg_indices = robot.leg_velocity_indices
        self._leg_indices_flat = robot.leg_velocity_indices.ravel()
        self._nv = int(robot.nv)
        # The legs' velocities are usually v[6:] in leg order: then slices, not fancy indexing.
        self._legs_are_tail = bool(
            np.array_equal(self._leg_indices_flat, np.arange(6, 6 + self._leg_indices_flat.size))
            and 6 + self._leg_indices_flat.size == self._nv
        )
        self._body_inertia = np.array(robot.model.inertias[1].inertia)
        self.pattern_generator = PatternGenerator(
            r=self.config.r,
            t_swing=self.config.t_swing,
            gains=self.config.cpg_gain,
            sigma_max=self.config.cpg_sigma_max,
        )
        self.body_controller: BodyController
        self._build(parameters)
        self.reset(theta0)

    # ------------------------------------------------------------------ set-up
    def _build(self, parameters) -> None:
        """(Re)build the parts from ``self.config``; keeps the CPG and the height integral."""
        c = self.config
        slope = -c.stride_length * c.r if c.swing_profile == "matched" else 0.0
        self.foot_path = FootPath.from_parameters(
            parameters, c.stride_length, c.lift_height, c.stance_width, c.body_height, slope, c.touchdown_depth
        )
        self.leg_controller = LegController(c.leg_kp, c.leg_kd, self.leg_mass, self.body_mass, c.leg_gravity_compensation)
        integral = getattr(self, "body_controller", None)
        self.body_controller = BodyController(
            body_height=self.foot_path.body_height,
            body_mass=self.body_mass,
            total_mass=self.total_mass,
            body_inertia=self._body_inertia,
            gravity=self.gravity,
            gains=c.body_gains(),
            feedforward=c.body_feedforward,
            mass=c.body_mass_model,
            inertia=c.body_inertia_model,
        )
        if integral is not None:
            self.body_controller.height_integral = integral.height_integral
        self.svd = SVDForceDistributor(c.length_scale, c.svd_drop)
        self.qp = QPForceDistributor(6, c.qp_settings(self.weight)) if c.method == "qp" else None

    def start_phases(self) -> np.ndarray | None:
        """The period-2 phases a walk starts from when none are given (``config.phase_start``).

        ``"steady"``: the point of the steady pattern's cycle that minimises the summed
        squared distance of the desired feet (4.1) from the thesis's initial feet, which
        sit on the ground level with their attachment points (forward 0, vertical 0
        relative to the stance line), searched on a fixed grid of 2000 cycle points.
        """
        if self.config.phase_start == "generator":
            return None
        c = self.config
        theta = steady_state_phases(c.r, np.arange(2000) / 2000.0)
        swing = theta >= 1.0
        forward = np.where(swing, -0.5 * c.stride_length * np.cos(np.pi * (theta - 1.0)), c.stride_length * (0.5 - theta))
        lift = np.where(swing, c.lift_height * np.sin(np.pi * (theta - 1.0)), 0.0)
        return theta[int(np.argmin((forward**2 + lift**2).sum(axis=1)))]

    def reset(self, theta0=None) -> None:
        """Restart: phases to ``theta0`` (default :meth:`start_phases`), integral and counters to 0."""
        self.pattern_generator.reset(self.start_phases() if theta0 is None else theta0)
        self.body_controller.reset()
        if self.config.method == "qp":
            self.qp = QPForceDistributor(6, self.config.qp_settings(self.weight))
        self.total_legs_dropped = 0
        self.total_fallbacks = 0
        self.steps = 0
        self.ground_height = 0.0

    def set_r(self, r: float) -> None:
        """Change the speed ratio r; the phases (hence the desired feet) do not jump.

        With ``swing_profile="matched"`` the swing path's end slopes follow r, so a step
        in r moves swinging feet's targets by at most 0.096 L |dr|; a ramp moves them
        continuously.

        Cheap enough to call every step (a speed ramp): only the pattern generator and
        the foot path's touchdown slope change.
        """
        r = float(r)
        if r == self.config.r:
            return
        self.pattern_generator.r = r  # validates r
        self.config = replace(self.config, r=r)
        if self.config.swing_profile == "matched":
            self.foot_path = replace(self.foot_path, touchdown_slope=-self.config.stride_length * r)

    def set_gains(self, **changes) -> None:
        """Change any :class:`ControllerConfig` fields between or during runs.

        The phases and the height integral are kept; a changed ``r``, ``t_swing`` or CPG
        gain goes to the pattern generator.
        """
        config = self.config.with_changes(**changes)
        generator = self.pattern_generator
        if config.r != self.config.r:
            generator.r = config.r
        if config.t_swing != self.config.t_swing:
            generator.t_swing = config.t_swing
        if config.cpg_gain != self.config.cpg_gain:
            generator.gains = config.cpg_gain
        if config.cpg_sigma_max != self.config.cpg_sigma_max:
            raise InvalidInputError("cpg_sigma_max cannot change during a run; build a new controller")
        self.config = config
        self._build(self.robot.parameters)

    # ------------------------------------------------------------------ the step
    def _distribute(self, feet, in_contact, wrench, rotation) -> tuple[Distribution, bool]:
        """The force distribution (4.7); ``rotation`` is ``^I R_B``: the ground frame
        ``^B R_I`` is its transpose, the ground normal in body axes its last row."""
        if self.qp is None:
            return self.svd._distribute(feet, in_contact, wrench, rotation[2]), False
        try:
            return self.qp._distribute(feet, in_contact, wrench, rotation.T), False
        except SolverError:
            if not self.config.fallback_to_svd:
                raise
            return self.svd._distribute(feet, in_contact, wrench, rotation[2]), True

    def _support(self, terms: ModelTerms, in_contact: np.ndarray, in_stance: np.ndarray) -> np.ndarray:
        """The feet that carry the body (``config.support_legs``)."""
        rule = self.config.support_legs
        if rule == "contact":
            return in_contact
        stance = in_contact & in_stance
        if rule == "stance" or stance.all() or not (in_contact & ~stance).any():
            return stance
        # "stable": feet still down after their swing began keep carrying the body while
        # the stance feet alone leave the centre of mass near or outside their polygon.
        margin = stability_margin(terms.centre_of_mass[:2], terms.foot_positions[stance, :2])
        return in_contact if margin < self.config.support_margin else stance

    def _phases_and_rates(self) -> tuple[list[float], list[float], tuple[float, ...] | None]:
        """Period-2 phases theta (2.12) and their rates, from the generator's transformed
        phases: ``theta = theta~`` and ``theta' = theta~'`` in stance, ``1 + (theta~ - 1)/r``
        and ``theta~'/r`` in swing (what ``PatternGenerator.theta`` / ``.derivative`` give,
        in plain floats). The third item is ``d theta~/dt`` from (2.2) (None for
        ``phase_rate="nominal"``), the first RK4 stage of the generator's next step."""
        generator = self.pattern_generator
        r = generator.r
        if self.config.phase_rate == "cpg":
            first_stage = generator._current_rates()
            rates = first_stage
        else:
            first_stage = None
            rates = (generator.omega,) * 6
        theta, theta_rate = [], []
        for t, rate in zip(generator._tilde, rates):
            if t < 1.0:
                theta.append(t)
                theta_rate.append(rate)
            else:
                theta.append(min(1.0 + (t - 1.0) / r, 1.9999999999999998))
                theta_rate.append(rate / r)
        return theta, theta_rate, first_stage

    def step(self, terms: ModelTerms, in_contact, dt: float) -> ControlOutput:
        """Torques for the state of ``terms`` at the current phase; then advance the CPG.

        Parameters
        ----------
        terms : insect.ModelTerms
            The model terms at the current state (``robot.compute_terms(q, v)``).
        in_contact : array_like of bool, shape (6,)
            Feet on the ground now (from the simulation).
        dt : float
            Time step (s) by which the pattern generator then advances.

        Raises
        ------
        SolverError
            If the QP fails and ``fallback_to_svd`` is off.
        NonFiniteError
            If the torques come out non-finite.
        """
        in_contact = np.asarray(in_contact, dtype=bool)
        if in_contact.shape != (6,):
            raise InvalidInputError(f"in_contact must have shape (6,), got {in_contact.shape}")
        if not (dt > 0.0 and math.isfinite(dt)):
            raise InvalidInputError(f"dt must be a finite number > 0, got {dt!r}")
        generator = self.pattern_generator
        theta_list, rate_list, first_stage = self._phases_and_rates()
        theta = np.array(theta_list)
        in_stance = theta < 1.0
        desired, desired_velocity = self.foot_path.desired_scalar(theta_list, rate_list)

        rotation = terms.body_rotation
        feet = terms.foot_positions_body
        jacobians = terms.leg_jacobians_body  # J_l (4.3)
        if self._legs_are_tail:
            leg_rates = terms.v[6:].reshape(6, 3)
            gravity_legs = terms.gravity[6:].reshape(6, 3)
        else:
            leg_rates = terms.v[self._leg_indices]
            gravity_legs = terms.gravity[self._leg_indices]
        feet_velocity = (jacobians @ leg_rates[:, :, None])[:, :, 0]  # J_l qdot_l
        leg_torques = self.leg_controller.torques(
            desired, desired_velocity, feet, feet_velocity, jacobians, gravity_legs, in_contact, in_stance
        )

        support = self._support(terms, in_contact, in_stance)
        if self.config.body_height_reference == "feet" and support.any():
            self.ground_height = float(terms.foot_positions[support, 2].mean())
        wrench = self.body_controller.wrench(terms, dt, self.ground_height)
        distribution, fallback = self._distribute(feet, support, wrench, rotation)
        forces = distribution.forces
        body_torques = (forces[:, None, :] @ jacobians)[:, 0, :]
        body_torques *= -1.0  # -J_l^T f (4.11)

        leg_total = leg_torques + body_torques  # (4.12)
        if self._legs_are_tail:
            tau = np.concatenate((_ZEROS6, leg_total.ravel()))
        else:
            tau = np.zeros(self._nv)
            tau[self._leg_indices_flat] = leg_total.ravel()
        if not math.isfinite(float(tau @ tau)):
            raise NonFiniteError(f"controller torques are not finite: {tau.tolist()}")

        if first_stage is None:
            generator.step(dt)
        else:
            generator._step_from(dt, first_stage)
        self.steps += 1
        self.total_legs_dropped += distribution.legs_dropped
        if fallback:
            self.total_fallbacks += 1
            distribution.fallback_used = True
        return ControlOutput(
            tau=tau,
            leg_torques=leg_torques,
            body_torques=body_torques,
            desired_feet_body=desired,
            desired_feet_velocity_body=desired_velocity,
            wrench=wrench,
            forces=forces,
            legs_dropped=distribution.legs_dropped,
            fallback_used=fallback,
            phases=theta,
            in_stance=in_stance,
            distribution=distribution,
        )
