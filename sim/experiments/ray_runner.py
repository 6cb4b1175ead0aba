"""Independent walks run as Ray tasks, each finished case kept in a results file as it ends.

``stickinsect sweep``, ``push-test`` and ``results`` give their cases (each a full
:class:`~stickinsect.sim.config.SimulationConfig`) to :func:`run_cases`. It starts a local Ray (``ray.init``:
nothing beyond ``pip install``, no dashboard, ``workers`` CPUs, listening on loopback
only) or joins a running cluster (``address``, e.g. one started by ``ray start --head``),
cuts the cases into batches and sends each batch to one Ray task, :func:`run_batch`.
Every finished case is appended to the results file (:class:`ResultsFile`) as its batch
returns, so a sweep that is interrupted or killed loses at most the batches in flight;
with ``resume`` the cases already in the file are not run again. SIGINT and SIGTERM stop
the sweep as they stop ``stickinsect run`` (:mod:`stickinsect.sim.signals`): the batches
in flight are cancelled, every finished case is kept and :class:`SweepStopped` carries
the signal's exit code (130, 143).

Every walk is deterministic, so a case's record is the same wherever and in whatever
batch it runs, bit for bit.
"""

from __future__ import annotations

import ipaddress
import logging
import math
import os
import socket
import sys
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any, TypeVar

from stickinsect.errors import InvalidInputError
from stickinsect.insect.extras import require
from stickinsect.sim.batch import simulate_many
from stickinsect.sim.config import SimulationConfig
from stickinsect.sim.experiments.results_file import ResultsFile, case_key
from stickinsect.sim.signals import stop_on_signals
from stickinsect.sim.simulation import SimulationResult

#: Batches per worker when the batch size is not given: enough to share the cases out
#: evenly, few enough that a task's overhead stays small against its walks.
BATCHES_PER_WORKER = 4
#: The largest default batch: bounds what a kill loses (the batches in flight).
MAX_DEFAULT_BATCH = 8
#: How often (s) the driver looks for a stop signal while it waits for a batch.
POLL_INTERVAL = 0.2
#: How long (s) a cluster's head has to accept a connection before joining it is given up.
CONNECT_TIMEOUT = 5.0

#: A condensed row of a case, from its result (a module-level function, so that it pickles).
Condense = Callable[[SimulationResult], dict[str, Any]]
Item = TypeVar("Item")
Outcome = TypeVar("Outcome")


@dataclass(frozen=True)
class RunOptions:
    """Where and how the cases of a sweep run.

    Attributes
    ----------
    workers : int
        CPUs of the local Ray that :func:`run_cases` starts (its ``num_cpus``), so the
        number of batches running at once; ignored when joining a cluster or when Ray is
        already initialised in this process.
    address : str or None
        A running Ray cluster to join (``HOST:PORT`` of its head, or any address
        ``ray.init`` takes); None starts a local one (unless ``RAY_ADDRESS`` is set, as for
        ``ray.init``).
    results : Path or None
        The JSON-lines results file (:mod:`~stickinsect.sim.experiments.results_file`);
        None keeps no file.
    resume : bool
        Skip the cases already in ``results`` (matched by their whole configuration).
    batch_size : int or None
        Cases per Ray task; None: ``ceil(cases / (BATCHES_PER_WORKER CPUs))`` with the CPUs
        of the Ray in use, at most ``MAX_DEFAULT_BATCH``.
    progress : bool
        Show a progress bar of the cases (tqdm, standard error).
    """

    workers: int = 2
    address: str | None = None
    results: Path | None = None
    resume: bool = False
    batch_size: int | None = None
    progress: bool = False

    def __post_init__(self) -> None:
        if self.workers < 1:
            raise InvalidInputError(f"workers must be >= 1, got {self.workers}")
        if self.batch_size is not None and self.batch_size < 1:
            raise InvalidInputError(f"the batch size must be >= 1 case, got {self.batch_size}")
        if self.resume and self.results is None:
            raise InvalidInputError("resume needs a results file to resume from, got none")


@dataclass(frozen=True)
class CaseOutcome:
    """A finished case.

    Attributes
    ----------
    record : dict
        Its line of the results file: ``config`` (as given), ``summary``, ``row``.
    result : SimulationResult or None
        The whole run, for the cases :func:`run_cases` was asked to keep and that ran now
        (None for those read back from the results file).
    """

    record: dict[str, Any]
    result: SimulationResult | None = None


class SweepStopped(Exception):
    """A stop signal ended a sweep; the finished cases are in the results file.

    Attributes
    ----------
    signal_name : str
        ``"SIGINT"`` or ``"SIGTERM"``.
    exit_code : int
        128 + the signal's number (130, 143).
    finished, total : int
        Cases finished (including those resumed) and cases of the sweep.
    """

    def __init__(self, signal_name: str, exit_code: int, finished: int, total: int) -> None:
        super().__init__(f"stopped by {signal_name} after {finished} of {total} cases")
        self.signal_name, self.exit_code, self.finished, self.total = signal_name, exit_code, finished, total


def run_batch(configs: Sequence[SimulationConfig]) -> list[SimulationResult]:
    """The result of every configuration, in order: one Ray task's work.

    The batch's worlds run in the core's threads (:func:`~stickinsect.sim.simulate_many`);
    one thread, since the task holds one of Ray's CPUs and the other tasks the rest.
    """
    return simulate_many(configs, threads=1)


def case_record(config: SimulationConfig, result: SimulationResult, condense: Condense | None) -> dict[str, Any]:
    """The results file's line of a case: ``config`` as given, the run's ``summary`` and
    the command's ``row`` (``condense(result)``, or None)."""
    return {
        "config": config.to_dict(),
        "summary": result.summary(),
        "row": None if condense is None else condense(result),
    }


def _batch_outcomes(configs: list[SimulationConfig], condense: Condense | None, keep: list[bool]) -> list[CaseOutcome]:
    """A Ray task: run the batch and condense each run where it ran, so that only the
    records (and the runs asked for) travel back."""
    return [
        CaseOutcome(case_record(config, result, condense), result if kept else None)
        for config, result, kept in zip(configs, run_batch(configs), keep, strict=True)
    ]


@lru_cache(maxsize=1)
def _remote_batch() -> Any:
    import ray

    return ray.remote(num_cpus=1)(_batch_outcomes)


def connect(options: RunOptions) -> Any:
    """Ray, initialised: the running one of this process, the cluster at
    ``options.address``, or a new local one with ``options.workers`` CPUs.

    The local one is started quiet and small: no dashboard, warnings only, no worker
    output on the driver, no usage statistics sent, and bound to loopback (Ray's
    single-machine mode) so that nothing of it is reachable from the network.

    Raises
    ------
    InvalidInputError
        Nothing accepts a connection at a ``HOST:PORT`` address within ``CONNECT_TIMEOUT`` s.
    MissingExtraError
        Ray is not installed (the ``sweep`` extra).
    """
    require("ray")
    address = options.address or os.environ.get("RAY_ADDRESS")  # ray.init's own default, honoured here too
    os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")
    if (address is None or _on_loopback(address)) and "ray" not in sys.modules:
        # Single-machine mode (read when ray is imported): Ray keeps to loopback instead of
        # rewriting 127.0.0.1 to this machine's network address (where a head started on
        # loopback does not listen).
        os.environ.setdefault("RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER", "0")
    import ray

    if not ray.is_initialized():
        if address is not None:
            _check_answers(address)
        if address is None:  # "local": a new Ray, never one that `ray start` left running here
            ray.init(
                address="local",
                num_cpus=options.workers,
                include_dashboard=False,
                logging_level=logging.WARNING,
                log_to_driver=False,
            )
        else:
            ray.init(address=address, logging_level=logging.WARNING, log_to_driver=False)
    return ray


def _host_and_port(address: str) -> tuple[str, int] | None:
    """``(host, port)`` of a ``HOST:PORT`` address; None for ``"auto"``, ``ray://...`` and the like."""
    host, colon, port = address.rpartition(":")
    return (host.strip("[]"), int(port)) if colon and host and "/" not in host and port.isdigit() else None


def _on_loopback(address: str) -> bool:
    parts = _host_and_port(address)
    if parts is None:
        return False
    try:
        return parts[0] == "localhost" or ipaddress.ip_address(parts[0]).is_loopback
    except ValueError:  # a host name
        return False


def _check_answers(address: str) -> None:
    """Raise :class:`InvalidInputError` unless something accepts a connection at ``address``
    within ``CONNECT_TIMEOUT`` s: ``ray.init`` waits for an absent head for minutes, deaf
    to SIGTERM."""
    parts = _host_and_port(address)
    if parts is None:
        return
    try:
        socket.create_connection(parts, timeout=CONNECT_TIMEOUT).close()
    except OSError as error:
        reason = error.strerror or str(error) or type(error).__name__
        raise InvalidInputError(
            f"no Ray cluster answers at {address!r} within {CONNECT_TIMEOUT:g} s ({reason}); start one with "
            f"`ray start --head` or leave out --address for a local one"
        ) from None


def default_batch_size(cases: int, workers: int) -> int:
    """``ceil(cases / (BATCHES_PER_WORKER workers))``, between 1 and ``MAX_DEFAULT_BATCH``."""
    return max(1, min(MAX_DEFAULT_BATCH, math.ceil(cases / (BATCHES_PER_WORKER * workers))))


def run_cases(
    configs: Sequence[SimulationConfig],
    condense: Condense | None = None,
    options: RunOptions = RunOptions(),
    keep: Callable[[SimulationConfig], bool] | None = None,
) -> list[CaseOutcome]:
    """Run every case on Ray and return its outcome, in the order of ``configs``.

    Parameters
    ----------
    configs : sequence of SimulationConfig
        The cases; equal configurations are one case, run once.
    condense : callable, optional
        ``condense(result) -> dict``, the command's row of a run (JSON-serialisable; a
        module-level function). Runs in the Ray task.
    options : RunOptions
    keep : callable, optional
        ``keep(config)`` is True for the cases whose whole :class:`SimulationResult` the
        caller needs (e.g. to draw figures); the others return only their record.

    Returns
    -------
    list of CaseOutcome

    Raises
    ------
    SweepStopped
        SIGINT or SIGTERM came while the cases ran (the finished ones are in the file).
    """
    configs = list(configs)
    keys = [case_key(config) for config in configs]
    results = ResultsFile(options.results, options.resume) if options.results is not None else None
    try:
        outcomes = {key: CaseOutcome(results.records[key]) for key in keys if results and key in results.records}
        todo = list({key: config for key, config in zip(keys, configs, strict=True) if key not in outcomes}.items())
        if todo:
            _run_todo(todo, condense, options, keep, outcomes, results, len(set(keys)))
    finally:
        if results is not None:
            results.close()
    return [outcomes[key] for key in keys]


def map_tasks(
    function: Callable[[Item], Outcome], items: Sequence[Item], options: RunOptions = RunOptions()
) -> list[Outcome]:
    """``[function(item) for item in items]``, each call one Ray task, in the order of ``items``.

    For experiments whose unit of work is more than one walk (a bisection, a walk and its
    analysis); ``function`` must be a module-level function and the items picklable. With
    one worker and no address the calls run here, in order, without starting Ray.
    """
    items = list(items)
    if options.workers == 1 and options.address is None:
        return [function(item) for item in items]
    ray = connect(options)
    remote = ray.remote(num_cpus=1)(function)
    return list(ray.get([remote.remote(item) for item in items]))


def _run_todo(
    todo: list[tuple[str, SimulationConfig]],
    condense: Condense | None,
    options: RunOptions,
    keep: Callable[[SimulationConfig], bool] | None,
    outcomes: dict[str, CaseOutcome],
    results: ResultsFile | None,
    total: int,
) -> None:
    """Send the cases not done yet in batches, record each batch as it returns."""
    from tqdm import tqdm

    ray = connect(options)  # before the signal handlers: ray.init installs its own SIGTERM handler
    workers = max(1, int(ray.cluster_resources().get("CPU", options.workers)))  # a cluster's, or ours
    size = options.batch_size or default_batch_size(len(todo), workers)
    remote = _remote_batch()
    pending = {}
    for start in range(0, len(todo), size):
        batch = todo[start : start + size]
        configs = [config for _, config in batch]
        flags = [bool(keep and keep(config)) for config in configs]
        pending[remote.remote(configs, condense, flags)] = [key for key, _ in batch]
    bar = tqdm(total=total, initial=total - len(todo), unit="case", file=sys.stderr, disable=not options.progress)
    try:
        with stop_on_signals(lambda name: None) as stop:
            while pending and not stop.received:
                ready, _ = ray.wait(list(pending), num_returns=1, timeout=POLL_INTERVAL)
                for reference in ready:
                    keys = pending.pop(reference)
                    try:
                        batch = ray.get(reference)
                    except ray.exceptions.RayError:
                        if stop.received:  # a Ctrl-C reaches the workers too: their batch is lost, not an error
                            break
                        raise
                    for key, outcome in zip(keys, batch, strict=True):
                        if results is not None:
                            results.append(outcome.record)
                        outcomes[key] = outcome
                        bar.update()
        if stop.received:
            for reference in pending:
                ray.cancel(reference, force=True)
            raise SweepStopped(str(stop.name), stop.exit_code, len(outcomes), total)  # received: named
    finally:
        bar.close()


__all__ = [
    "BATCHES_PER_WORKER",
    "CaseOutcome",
    "MAX_DEFAULT_BATCH",
    "RunOptions",
    "SweepStopped",
    "case_record",
    "map_tasks",
    "connect",
    "default_batch_size",
    "run_batch",
    "run_cases",
]
