"""``stickinsect compare-dynamics``: how far the thesis's scheme (3.7) is from the exact one.

The same states and torques go through both modes of :func:`stickinsect.sim.physics.rigid.contact_dynamics`.
States are drawn near the thesis's initial stance (configuration and velocity perturbed),
contact sets at random with at least three feet down, and the torque is the static holding
torque (:func:`holding_torque`, minimum-norm weight support), under which the
exact body is close to rest. The table gives, per number of feet down, the difference of the
body's linear and angular accelerations between the modes.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from stickinsect.insect.robot import LeggedRobot
from stickinsect.sim.experiments.standing import holding_torque
from stickinsect.sim.physics import contact_dynamics


@dataclass(frozen=True)
class ModeDifference:
    feet_down: int
    linear: np.ndarray  # |a_thesis - a_exact| of the body's linear acceleration, m/s^2, per sample
    angular: np.ndarray  # the same for the angular acceleration, rad/s^2
    thesis_releases: np.ndarray  # feet the thesis's rule lifts off, per sample


def compare_thesis_and_exact(
    robot: LeggedRobot, q0: np.ndarray, samples: int = 200, seed: int = 0, spread: float = 0.02
) -> list[ModeDifference]:
    """Body-acceleration differences between the ``thesis`` and ``exact`` modes."""
    rng = np.random.default_rng(seed)
    reference = q0[robot.leg_configuration_indices.ravel()]
    by_count: dict[int, list[tuple[float, float, int]]] = {}
    for _ in range(samples):
        mask = rng.random(robot.n_feet) < 0.6
        if mask.sum() < 3:
            continue
        q = pin.integrate(robot.model, q0, rng.normal(scale=spread, size=robot.nv))
        v = rng.normal(scale=0.01, size=robot.nv)
        terms = robot.compute_terms(q, v)
        tau = holding_torque(robot, terms, reference, mask, 0.0, 0.0)
        exact = contact_dynamics(robot, terms, tau, mask, "exact")
        thesis = contact_dynamics(robot, terms, tau, mask, "thesis")
        difference = thesis.a[:6] - exact.a[:6]
        by_count.setdefault(int(mask.sum()), []).append(
            (float(np.linalg.norm(difference[:3])), float(np.linalg.norm(difference[3:])), int(thesis.released.sum()))
        )
    return [
        ModeDifference(count, *(np.array(column) for column in zip(*rows, strict=True)))
        for count, rows in sorted(by_count.items())
    ]


def differences_markdown(differences: list[ModeDifference]) -> str:
    """A markdown table of the thesis-vs-exact body accelerations (m/s^2, rad/s^2), one row per number of feet down."""
    lines = [
        "| feet down | samples | linear, median (m/s^2) | linear, max | angular, median (rad/s^2) | angular, max "
        "| thesis lift-offs per sample |",
        "| --- | ---: | ---: | ---: | ---: | ---: | ---: |",
    ]
    for d in differences:
        lines.append(
            f"| {d.feet_down} | {d.linear.size} | {np.median(d.linear):.3g} | {d.linear.max():.3g} | "
            f"{np.median(d.angular):.3g} | {d.angular.max():.3g} | {d.thesis_releases.mean():.2f} |"
        )
    return "\n".join(lines)
