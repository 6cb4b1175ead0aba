"""``stickinsect bench`` rows for the controller: force distribution and one controller step."""

from __future__ import annotations

from functools import partial

import numpy as np

from stickinsect.sim.bench.timing import BenchRow, time_call

CONTACT_SETS = {
    3: np.array([1, 0, 1, 0, 1, 0], bool),
    4: np.array([1, 1, 0, 0, 1, 1], bool),
    5: np.array([1, 1, 1, 0, 1, 1], bool),
    6: np.ones(6, bool),
}


def bench_control(calls: int) -> list[BenchRow]:
    """us per call of distribute_svd / distribute_qp (3-6 feet down), the qpsolvers path,
    and one full controller step (svd and qp)."""
    import stickinsect.insect as insect
    from stickinsect.control import (
        ControllerConfig,
        QPForceDistributor,
        QPSettings,
        WalkingController,
        distribute_qp,
        distribute_svd,
    )

    robot = insect.load()
    q = robot.initial_configuration()
    v = np.random.default_rng(0).normal(scale=0.01, size=robot.nv)
    terms = robot.compute_terms(q, v)
    feet = terms.foot_positions_body
    wrench = terms.gravity[:6].copy()
    rows = []
    for n, contact in CONTACT_SETS.items():
        rows.append(
            BenchRow(
                "control",
                f"distribute_svd, {n} feet",
                time_call(partial(distribute_svd, feet, contact, wrench), calls),
                "target <= 30",
            )
        )
    for n, contact in CONTACT_SETS.items():
        rows.append(
            BenchRow(
                "control",
                f"distribute_qp, {n} feet (closed form: nothing binds)",
                time_call(partial(distribute_qp, feet, contact, wrench), calls),
                "target <= 150",
            )
        )
    # One side down with the body held level needs a pulling foot: the normal-force
    # constraints bind, so OSQP iterates (the cases above are solved in closed form).
    left_side = np.array([1, 1, 1, 0, 0, 0], bool)
    left_feet = feet.copy()
    left_feet[1, 1] += 1e-3  # the middle foot 1 mm out: the least-squares answer pulls
    rows.append(
        BenchRow(
            "control",
            "distribute_qp, 3 feet on one side (constraints bind)",
            time_call(lambda: distribute_qp(left_feet, left_side, wrench), calls),
            "target <= 150",
        )
    )
    slow = QPForceDistributor(6, QPSettings(backend="qpsolvers"))
    for n in (3, 6):
        contact = CONTACT_SETS[n]
        rows.append(
            BenchRow(
                "control",
                f"QP via qpsolvers.solve_problem, {n} feet",
                time_call(partial(slow.distribute, feet, contact, wrench), max(50, calls // 10)),
                "closed form when nothing binds",
            )
        )
    rows.append(
        BenchRow(
            "control",
            "QP via qpsolvers.solve_problem, 3 feet on one side (binds)",
            time_call(lambda: slow.distribute(left_feet, left_side, wrench), max(50, calls // 10)),
            "rebuilds OSQP each call",
        )
    )
    for method, target in (("svd", "target <= 60"), ("qp", "")):
        controller = WalkingController(robot, ControllerConfig(method=method))
        contact = CONTACT_SETS[6]
        rows.append(
            BenchRow(
                "control",
                f"controller step ({method}, 6 feet)",
                time_call(partial(controller.step, terms, contact, 1e-4), calls),
                target,
            )
        )
    return rows
