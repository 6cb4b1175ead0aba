"""``stickinsect bench`` rows for the model: the terms one simulation step needs."""

from __future__ import annotations

import numpy as np

from stickinsect.sim.bench.timing import BenchRow, time_call


def bench_model(calls: int) -> list[BenchRow]:
    """The model terms one step needs: M, nonlinear effects, gravity, feet, J, Jdot v, J_ii^-1."""
    import stickinsect.insect as insect

    robot = insect.load()
    q = robot.initial_configuration()
    v = np.random.default_rng(0).normal(scale=0.05, size=robot.nv)
    terms = robot.compute_terms(q, v)
    rows = [
        BenchRow(
            "model", "compute_terms (M, nle, G, feet, J, Jdot v)", time_call(lambda: robot.compute_terms(q, v), calls)
        ),
        BenchRow(
            "model",
            "leg Jacobian inverses + singularity check",
            time_call(lambda: robot.leg_jacobian_inverses(terms), calls),
        ),
    ]
    total = rows[0].microseconds + rows[1].microseconds
    rows.append(BenchRow("model", "total per step", total, "target <= 40"))
    from stickinsect.sim.core import _core
    from stickinsect.sim.core.walk import core_robot

    workspace = _core.ModelTermsWorkspace(core_robot(robot))
    core = time_call(lambda: workspace.compute(q, v), calls)
    rows.append(
        BenchRow(
            "model",
            "core: compute_terms from Python (numpy views)",
            core,
            f"target <= 12; {rows[0].microseconds / core:.1f}x the Python one",
        )
    )
    return rows
