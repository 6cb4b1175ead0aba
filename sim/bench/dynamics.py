"""``stickinsect bench --stage dynamics``: exact contact dynamics vs ``pinocchio.constraintDynamics``.

For the stick insect standing with 3 (tripod L1 R2 L3), 4 (L1 L3 R1 R3) and 6 feet down,
at a slightly perturbed state with the standing torque of
:func:`stickinsect.sim.experiments.standing.holding_torque` (every normal force positive, so the unilateral
loop takes one pass), the rows give microseconds per call of

- ``exact`` dynamics alone (:func:`stickinsect.sim.physics.rigid.contact_dynamics` on precomputed terms),
- ``exact`` including the model terms (``robot.compute_terms`` + the above),
- ``pinocchio.constraintDynamics`` on the same state (3D point contacts at the feet,
  LOCAL_WORLD_ALIGNED, contact models built once),

and the ratio of the second to the third, the issue's figure (target <= 3).
"""

from __future__ import annotations

from functools import partial

import numpy as np
import pinocchio as pin

from stickinsect.sim.bench.timing import BenchRow, time_call

#: Contact sets of the benchmark, by name.
STANCES = {
    3: ("L1", "R2", "L3"),
    4: ("L1", "L3", "R1", "R3"),
    6: ("L1", "L2", "L3", "R1", "R2", "R3"),
}


def bench_dynamics(calls: int) -> list[BenchRow]:
    """Rows for 3, 4 and 6 feet down (see the module docstring)."""
    import stickinsect.insect as insect
    from stickinsect.sim.experiments.standing import holding_torque
    from stickinsect.sim.physics import contact_dynamics
    from stickinsect.sim.physics.inputs import contact_mask
    from stickinsect.sim.physics.reference import pinocchio_contacts

    robot = insect.load()
    model = robot.model
    data = model.createData()
    settings = pin.ProximalSettings(1e-12, 0.0, 1)
    q0 = robot.initial_configuration()
    rng = np.random.default_rng(0)
    q = pin.integrate(model, q0, rng.normal(scale=0.01, size=robot.nv))
    v = rng.normal(scale=0.01, size=robot.nv)
    rows: list[BenchRow] = []
    for count, legs in STANCES.items():
        mask = contact_mask(robot, legs)
        terms = robot.compute_terms(q, v)
        tau = holding_torque(robot, terms, q0[robot.leg_configuration_indices.ravel()], mask, 0.0, 0.0)
        models, datas = pinocchio_contacts(robot, mask)
        pin.initConstraintDynamics(model, data, models, datas)

        def exact_with_terms(tau: np.ndarray = tau, mask: np.ndarray = mask) -> object:  # this stance's, bound now
            return contact_dynamics(robot, robot.compute_terms(q, v), tau, mask)

        dynamics_only = time_call(partial(contact_dynamics, robot, terms, tau, mask), calls)
        with_terms = time_call(exact_with_terms, calls)
        reference = time_call(partial(pin.constraintDynamics, model, data, q, v, tau, models, datas, settings), calls)
        case = f"{count} feet down"
        rows += [
            BenchRow("dynamics", f"exact, {case} (terms given)", dynamics_only),
            BenchRow("dynamics", f"exact + compute_terms, {case}", with_terms),
            BenchRow("dynamics", f"pinocchio.constraintDynamics, {case}", reference),
            BenchRow(
                "dynamics", f"ratio exact+terms / constraintDynamics, {case}", with_terms / reference, "x, target <= 3"
            ),
        ]
    return rows
