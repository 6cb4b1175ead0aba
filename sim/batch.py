"""Many worlds at once: :class:`Batch` steps N independent simulations on the compiled core,
in a pool of C++ threads with the GIL released, and :func:`simulate_many` runs N
configurations to their results.

Each world is a :class:`~stickinsect.sim.simulation.Simulation` whose run the batch steps
itself (:meth:`Simulation.begin_run`, :meth:`Simulation.core_walk`, :meth:`Simulation.end_run`):
the same walk, the same buffers and the same tallies as :meth:`Simulation.run`, so a world's
result equals the configuration run alone, bit for bit (but for ``wall_time_s``). A world owns
its walk, its controller, its contact model and its ``pinocchio::Data``; the worlds share only
the robot's model, read-only. One task per world, taken by the next free thread: which thread
runs a world does not change its numbers.

A configuration the core does not cover (:func:`~stickinsect.sim.core.unsupported_reason`) runs
on the Python backend, whole, in the calling thread, after the core's worlds (its result's
``backend_reason`` says why). A world whose numerics fail (a singular leg, a state that is not
finite, a solver that failed) ends with that fall reason, as alone, and the others go on; any
other error of a world's step is a bug, raised as :class:`StickInsectError` naming the world's
index once every world's steps are done. A configuration that cannot start raises
:class:`InvalidInputError` naming its index.

C++ twin: ``sim/core/src/sim/batch.hpp``.
"""

from __future__ import annotations

import os
from collections.abc import Iterable, Sequence

import numpy as np

from stickinsect.errors import InvalidInputError, StickInsectError
from stickinsect.insect import StickInsect, load
from stickinsect.sim.config import SimulationConfig
from stickinsect.sim.core import CoreWalk, _core
from stickinsect.sim.metrics import second_half_start
from stickinsect.sim.results import SimulationResult
from stickinsect.sim.simulation import Run, Simulation, falls_recorded

#: The most samples one :meth:`Batch.advance` asks of a world (the core counts them in a C long);
#: a world stops at the end of its run before that anyway.
MAX_SAMPLES = int(np.iinfo(np.int64).max)


def default_threads() -> int:
    """The threads a batch uses by default: the cores this process may run on."""
    if hasattr(os, "sched_getaffinity"):  # Linux: the cores of this process's affinity mask
        return len(os.sched_getaffinity(0))
    return os.cpu_count() or 1


class Batch:
    """N independent worlds stepped together on the core.

    Parameters
    ----------
    configs : iterable of SimulationConfig
        One world each, in order; each runs for its ``duration``.
    threads : int, optional
        Threads of the pool, the calling one included (default :func:`default_threads`), at most
        ``_core.MAX_THREADS``.
    robot : StickInsect, optional
        The robot every world uses (default ``insect.load()``, loaded once for all).

    Raises
    ------
    InvalidInputError
        If ``threads`` is outside [1, ``_core.MAX_THREADS``], or naming the index of a
        configuration that cannot start.
    StickInsectError
        If a thread cannot be started (the system's limit on threads or memory); the threads
        already started are stopped first.
    """

    def __init__(
        self, configs: Iterable[SimulationConfig], threads: int | None = None, robot: StickInsect | None = None
    ) -> None:
        threads = default_threads() if threads is None else threads
        if not (isinstance(threads, int) and 1 <= threads <= _core.MAX_THREADS):
            raise InvalidInputError(f"threads must be an integer in [1, {_core.MAX_THREADS}], got {threads!r}")
        self.robot = robot if robot is not None else load()
        self._pool = _core.Batch(threads)
        self.simulations: list[Simulation] = []
        self._runs: list[Run] = []
        self._walks: list[CoreWalk | None] = []  # None: the world runs on the Python backend
        self._failed: set[int] = set()  # worlds whose numerics failed: their fall reason is in their tally
        self._ran: set[int] = set()  # Python-backend worlds whose run is done
        for config in configs:
            self._add(config)

    @property
    def threads(self) -> int:
        """The pool's threads, the calling one included."""
        return self._pool.threads

    def __len__(self) -> int:
        return len(self.simulations)

    def _add(self, config: SimulationConfig) -> None:
        simulation, run, walk = self._start(len(self.simulations), config)
        self.simulations.append(simulation)
        self._runs.append(run)
        self._walks.append(walk)

    def _world(self, index: object) -> int:
        """``index`` checked: a world of this batch."""
        if not (isinstance(index, (int, np.integer)) and not isinstance(index, bool) and 0 <= index < len(self)):
            raise InvalidInputError(f"world index must be an integer in [0, {len(self) - 1}], got {index!r}")
        return int(index)

    def reset(self, index: int, config: SimulationConfig) -> None:
        """Replace world ``index`` by a new run of ``config`` from its initial condition."""
        index = self._world(index)
        self.simulations[index], self._runs[index], self._walks[index] = self._start(index, config)
        self._failed.discard(index)
        self._ran.discard(index)

    def _start(self, index: int, config: SimulationConfig) -> tuple[Simulation, Run, CoreWalk | None]:
        """World ``index``'s simulation of ``config``, its run begun, and its core walk (None
        on the Python backend)."""
        if not isinstance(config, SimulationConfig):
            raise InvalidInputError(f"configuration {index} must be a SimulationConfig, got {type(config).__name__}")
        try:
            simulation = Simulation(config, robot=self.robot)
            run = simulation.begin_run()
        except InvalidInputError as error:
            raise InvalidInputError(f"configuration {index}: {error}") from error
        on_core = simulation.backend_reason is None
        return simulation, run, simulation.core_walk(run) if on_core else None

    def on_core(self, index: int) -> bool:
        """World ``index`` runs on the core (else on the Python backend, in :meth:`results`)."""
        return self._walks[self._world(index)] is not None

    def finished(self, index: int) -> bool:
        """World ``index``'s run is over: its last step is recorded, or it fell (on the Python
        backend: its run is done, in :meth:`results`)."""
        index = self._world(index)
        walk = self._walks[index]
        if walk is None:
            return index in self._ran
        return walk.finished or index in self._failed

    def advance(self, samples: int, indices: Sequence[int] | None = None) -> dict[int, dict[str, np.ndarray]]:
        """Step the unfinished core worlds (of ``indices``, default all) until each has recorded
        ``samples`` more samples (``record_every`` steps each), or its run is over.

        Returns the worlds stepped, index -> its last sample (:meth:`latest`; empty when every
        world's run is over). A world's samples go to its history; its
        state and tallies stay in its walk until :meth:`result` hands them to its simulation's
        objects (a world whose step failed hands them over at once). Python-backend worlds are
        not stepped here (see :meth:`results`).
        """
        if not (isinstance(samples, (int, np.integer)) and 1 <= samples <= MAX_SAMPLES):
            raise InvalidInputError(f"samples must be an integer in [1, {MAX_SAMPLES}], got {samples!r}")
        chosen = range(len(self)) if indices is None else [self._world(i) for i in indices]
        if len(set(chosen)) != len(chosen):
            raise InvalidInputError(f"indices must be distinct, got {list(chosen)}")
        stepped: list[int] = []  # the unfinished core worlds, and their walks
        walks: list[CoreWalk] = []
        for i in chosen:
            walk = self._walks[i]
            if walk is not None and not self.finished(i):
                stepped.append(i)
                walks.append(walk)
        runs = [self._runs[i] for i in stepped]
        failed = self._pool.run(
            [walk.native for walk in walks],
            [run.history.buffers for run in runs],
            int(samples),
            [run.n_steps for run in runs],
            [second_half_start(run.n_steps) for run in runs],
        )
        for k in range(len(stepped)):
            runs[k].history.count = walks[k].row
        for k in failed:  # the world's state and tallies as the failed step left them
            walks[k].store(self.simulations[stepped[k]], runs[k].tally)
            self._failed.add(stepped[k])
        for k in failed:  # its error as its fall, as alone
            try:
                with falls_recorded(runs[k].tally):
                    self._pool.raise_error(k)
            except StickInsectError as error:  # not a fall (a bug): raised, naming the world
                raise StickInsectError(f"configuration {stepped[k]}: {error}") from error
        return {i: self.latest(i) for i in stepped}

    def latest(self, index: int) -> dict[str, np.ndarray]:
        """World ``index``'s last recorded sample: every recorded quantity
        (:data:`~stickinsect.sim.history.RECORDED_NAMES`), views into its history's buffers.

        Raises
        ------
        InvalidInputError
            If ``index`` is no world's, or the world has recorded no sample yet (before its
            first :meth:`advance`: its buffers hold no sample).
        """
        index = self._world(index)
        history = self._runs[index].history
        if history.count == 0:
            raise InvalidInputError(f"world {index} has recorded no sample yet: advance() first")
        return {name: buffer[history.count - 1] for name, buffer in history.buffers.items()}

    def walk(self, index: int) -> CoreWalk | None:
        """World ``index``'s core walk (:class:`~stickinsect.sim.core.CoreWalk`; None on Python)."""
        return self._walks[self._world(index)]

    def fall_reason(self, index: int) -> str | None:
        """Why world ``index`` fell (None while it stands)."""
        index = self._world(index)
        walk = self._walks[index]
        if walk is None or index in self._failed:
            return self._runs[index].tally.fall_reason
        return walk.fall_reason

    def result(self, index: int) -> SimulationResult:
        """World ``index``'s result so far (the samples recorded up to now)."""
        index = self._world(index)
        simulation, run, walk = self.simulations[index], self._runs[index], self._walks[index]
        if walk is not None and index not in self._failed:
            walk.store(simulation, run.tally)  # the Python objects take the walk's state and tallies
        return simulation.end_run(run)

    def results(self) -> list[SimulationResult]:
        """Every world run to its end, the results in order: the core's worlds on the pool,
        then the Python-backend worlds one after the other in the calling thread."""
        capacity = max((run.history.buffers["time"].shape[0] for run in self._runs), default=1)
        while self.advance(capacity):
            pass
        for i, simulation in enumerate(self.simulations):
            if self._walks[i] is None and not self.finished(i):
                simulation.run_steps(self._runs[i])
                self._ran.add(i)
        return [self.result(i) for i in range(len(self))]


def simulate_many(configs: Iterable[SimulationConfig], threads: int | None = None) -> list[SimulationResult]:
    """Run every configuration from its initial condition, many at once (:class:`Batch`).

    Returns one result per configuration, in order, each equal bit for bit to
    ``simulate(config)`` (but for ``wall_time_s``: here the batch's). Configurations the core
    does not cover run on the Python backend in the calling thread. A world that fails
    numerically ends as a fall with the reason, the others finish.

    Parameters
    ----------
    configs : iterable of SimulationConfig
        One world each, run for its ``duration`` (s) from its initial condition.
    threads : int, optional
        The core's threads (None: :func:`default_threads`, the cores this process may use).

    Returns
    -------
    list of SimulationResult
        In the order of ``configs``.
    """
    return Batch(configs, threads=threads).results()


__all__ = ["MAX_SAMPLES", "Batch", "default_threads", "simulate_many"]
