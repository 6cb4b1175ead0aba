"""Writes default_walk.hpp: the default walk's parts as the core receives them (the numbers
:class:`~stickinsect.sim.core.walk.CoreWalk` passes for ``Simulation()``'s default configuration),
so that the C++ unit tests build the same walk without Python. Rerun after a default changes:
``.venv/bin/python sim/core/tests/make_default_walk.py``."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from stickinsect.sim.simulation import Simulation


def _number(x: float) -> str:
    return repr(float(x)) if np.isfinite(x) else "INFINITY"


def _list(values: object) -> str:
    return ", ".join(_number(x) for x in np.asarray(values, dtype=float).ravel())


def _strings(names: tuple[str, ...]) -> str:
    return ", ".join(f'"{name}"' for name in names)


def header_text() -> str:
    """default_walk.hpp's text for the current defaults."""
    simulation = Simulation()
    robot, controller, feet = simulation.robot, simulation.controller, simulation.contact_model
    config = simulation.config
    path, legs, body = controller.foot_path, controller.leg_controller, controller.body_controller
    generator, gains, svd = controller.gait_generator, body.gains, controller.force_distributor
    lines = [
        "// Written by make_default_walk.py (do not edit): Simulation()'s default walk as CoreWalk",
        "// hands it to the core (sim/core/walk.py).",
        "// clang-format off",
        "#pragma once",
        "",
        "#include <cmath>",
        "",
        "namespace default_walk {",
        f"constexpr const char* FOOT_FRAMES[] = {{{_strings(robot.foot_frame_names)}}};",
        f"constexpr const char* LEG_NAMES[] = {{{_strings(robot.leg_names)}}};",
        f"constexpr double SINGULAR_TOLERANCE = {_number(robot.singular_tolerance)};",
        f"constexpr int N_LEGS = {generator.n_legs};",
        f"constexpr double R = {_number(generator.r)}, T_SWING = {_number(generator.t_swing)};",
        f"constexpr double TRANSFORMED_PHASES[] = {{{_list(generator.transformed_phase)}}};",
        f"constexpr double GENERATOR_TIME = {_number(generator.time)};",
        f"constexpr double STRIDE_LENGTH = {_number(path.stride_length)}, LIFT_HEIGHT = {_number(path.lift_height)};",
        f"constexpr double TOUCHDOWN_SLOPE = {_number(path.touchdown_slope)}, "
        f"TOUCHDOWN_DEPTH = {_number(path.touchdown_depth)};",
        f"constexpr double STANCE_WIDTH = {_number(path.stance_width)}, BODY_HEIGHT = {_number(path.body_height)};",
        f"constexpr double ATTACHMENT_POINTS[] = {{{_list(path.attachment_points)}}};  // 6 x 3, row-major",
        f"constexpr double SIDES[] = {{{_list(path.sides)}}};",
        f"constexpr double STROKE_SHIFTS[] = {{{_list(path.stroke_shifts)}}};",
        f"constexpr double KP = {_number(legs.kp)}, KD = {_number(legs.kd)};",
        f"constexpr double LEG_MASS = {_number(legs.leg_mass)}, BODY_MASS = {_number(legs.body_mass)};",
        f'constexpr const char* GRAVITY_COMPENSATION = "{legs.gravity_compensation}";',
        f"constexpr double TOTAL_MASS = {_number(body.total_mass)}, GRAVITY = {_number(body.gravity)};",
        f"constexpr double BODY_INERTIA[] = {{{_list(body.body_inertia)}}};  // 3 x 3, row-major",
        f'constexpr const char* FEEDFORWARD = "{body.feedforward}", *MASS_MODE = "{body.mass_mode}", '
        f'*INERTIA_MODE = "{body.inertia_mode}";',
        f"constexpr double LENGTH_SCALE = {_number(svd.length_scale)};",
        f'constexpr const char* SVD_DROP = "{svd.drop}";',
        f"constexpr double GROUND_HEIGHT = {_number(controller.ground_height)};",
        f'constexpr const char* SCHEME = "{feet.scheme}", *DYNAMICS = "{feet.dynamics}";',
        f"constexpr bool LOCATE_TOUCHDOWN = {str(feet.locate_touchdown).lower()};",
        f"constexpr double CONTACT_TOLERANCE = {_number(feet.contact_tolerance)};",
        f"constexpr double DT = {_number(config.dt)};",
        f"constexpr double Q[] = {{{_list(simulation.q)}}};",
        f"constexpr double V[] = {{{_list(simulation.v)}}};",
        f"constexpr bool IN_CONTACT[] = {{{', '.join(str(bool(x)).lower() for x in simulation.contact.in_contact)}}};",
        f"constexpr double ANCHORS[] = {{{_list(simulation.contact.anchors)}}};  // 6 x 3, row-major",
        "}  // namespace default_walk",
        "",
    ]
    # The test builds the parts these numbers do not name with their C++ defaults.
    defaults = controller.config.cpg_gain is None and controller.config.cpg_sigma_max is None
    defaults = defaults and body.height_integral == 0.0 and gains == type(gains)()
    assert defaults, "the defaults changed: adapt tests/test_allocations.cpp"
    assert type(svd).__name__ == "SVDForceDistributor" and feet.friction is None, "the defaults changed: adapt the test"
    return "\n".join(lines)


if __name__ == "__main__":
    Path(__file__).with_name("default_walk.hpp").write_text(header_text())
