"""The result of a run: its recorded arrays (one per :data:`~stickinsect.sim.history.RECORDED`
row), its step-wise tallies and its metrics, and the summary JSON made from them."""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from stickinsect.sim.config import SimulationConfig
from stickinsect.sim.history import RECORDED
from stickinsect.sim.output_files import strict_json, write_text_atomic


class _ResultMethods:
    """What a :class:`SimulationResult` offers beyond its fields."""

    if TYPE_CHECKING:
        # The fields are made at run time, one per RECORDED row and tally: a type checker
        # sees the run's config as what it is and the others as Any, through these.
        config: SimulationConfig
        metrics: dict[str, Any]

        def __init__(self, **fields: Any) -> None: ...

        def __getattr__(self, name: str) -> Any: ...

    @property
    def body_height(self) -> np.ndarray:
        """q3 over time: the body's height above the ground (m)."""
        return self.q[:, 2]

    def summary(self) -> dict[str, Any]:
        """The summary JSON's content (fixed keys, used by other tools): every parameter
        of the run (``config``, defaults resolved, each field once under its name;
        :meth:`~stickinsect.sim.config.SimulationConfig.from_dict` reads it back) and the metrics (among them
        ``stopped`` and ``stop_reason``)."""
        return {"config": self.config.to_dict(), **self.metrics}

    def write_summary(self, path: str | Path) -> None:
        """Write :meth:`summary` as indented JSON with sorted keys, atomically
        (:func:`~stickinsect.sim.output_files.write_text_atomic`); strict JSON, an undefined
        metric ``null`` (:func:`~stickinsect.sim.output_files.strict_json`)."""
        write_text_atomic(path, strict_json(self.summary(), indent=2, sort_keys=True) + "\n")


def _docstring() -> str:
    rows = "\n".join(
        f"    {q.name} : ndarray (T{''.join(', ' + str(d) for d in q.shape)}) of {q.dtype.__name__}\n"
        f"        {q.description} ({q.unit}{', ' + q.frame + ' frame' if q.frame != '-' else ''})."
        for q in RECORDED
    )
    return f"""Time histories of a run, its tallies and its metrics.

    The arrays have a leading time axis T, sampled every ``config.record_interval``; they
    are the rows of :data:`stickinsect.sim.history.RECORDED`. ``config`` states every
    parameter of the run, the robot's and the ground's defaults resolved (H_B, W and the
    QP's friction; :attr:`Simulation.resolved_config`). ``min_legs_down``,
    ``max_joint_torque`` (N m, the largest ``|tau|`` of any leg joint) and ``force_residual``
    (N, the largest error of the force distribution's wrench,
    :func:`stickinsect.control.forces.wrench.wrench_residual`) are taken at every step of the run's second
    half (the steady state, :func:`stickinsect.sim.metrics.second_half_start`); the start
    from the thesis's initial feet, which lie up to L/2 from their desired positions,
    briefly unloads feet. ``slip_events`` counts, over the whole run, the times a
    grounded foot started to slide (finite friction). ``stopped`` and ``stop_reason`` say
    whether :meth:`Simulation.stop` ended the run early and why (``"STOP"``,
    ``"SIGINT"``, ``"SIGTERM"``). ``config.backend`` names the backend that ran, and
    ``backend_reason`` why it was Python (None: the compiled core ran). ``block_held_from_s`` and
    ``block_held_until_s`` (s) are when the block (``config.block_leg``) held its foot (None: no
    block, or the foot never touched down in its window). ``metrics`` are those of
    :data:`stickinsect.sim.metrics.METRICS`.

    ``fell`` and ``fall_reason`` say whether the run ended in a fall and why (a fall is a
    result, never an exception); ``steps`` counts the time steps taken and ``wall_time_s``
    is the wall-clock time (s) they took. ``legs_dropped`` sums, over every step, the legs
    the force distribution dropped (4.2.3), and ``fallbacks`` counts the steps on which the
    fallback distribution was used. ``desired_body_height`` is the foot path's H_B (m),
    ``body_weight`` the robot's weight m g (N, body and legs; the support metrics' scale),
    ``path_speed`` its ground speed L r / t_swing (m/s), and ``attachment_points`` (N, 3) the
    legs' attachment points (m, body frame).

    Attributes
    ----------
{rows}
    """


_TALLIES: list[tuple[str, Any] | tuple[str, Any, Any]] = [  # (name, type or its text, field)
    ("desired_body_height", float),
    ("body_weight", float),
    ("path_speed", float),
    ("attachment_points", np.ndarray),
    ("fell", bool),
    ("fall_reason", "str | None"),
    ("steps", int),
    ("wall_time_s", float),
    ("legs_dropped", int),
    ("fallbacks", int),
    ("min_legs_down", int),
    ("slip_events", int, dataclasses.field(default=0)),
    ("max_joint_torque", float, dataclasses.field(default=0.0)),
    ("force_residual", float, dataclasses.field(default=0.0)),
    ("stopped", bool, dataclasses.field(default=False)),
    ("stop_reason", "str | None", dataclasses.field(default=None)),
    ("backend_reason", "str | None", dataclasses.field(default=None)),
    ("block_held_from_s", "float | None", dataclasses.field(default=None)),
    ("block_held_until_s", "float | None", dataclasses.field(default=None)),
    ("metrics", dict, dataclasses.field(default_factory=dict)),
]

if TYPE_CHECKING:
    SimulationResult = _ResultMethods
else:
    SimulationResult = dataclasses.make_dataclass(
        "SimulationResult",
        [("config", SimulationConfig), *((q.name, np.ndarray) for q in RECORDED), *_TALLIES],
        bases=(_ResultMethods,),
        namespace={"__doc__": _docstring()},
    )
    SimulationResult.__module__ = __name__

__all__ = ["SimulationResult"]
