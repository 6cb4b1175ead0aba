"""Fixtures shared by the tests: one name per robot, and a derandomized generator.

The independent reference models the tests compare against live in the package
``reference`` (``tests/reference/``, on the path through pytest's ``pythonpath``).
"""

from __future__ import annotations

import numpy as np
import pytest
from reference import SEED, ThesisInsect

import stickinsect.insect as insect
from stickinsect.insect.parameters import DEFAULT_PARAMETERS


@pytest.fixture(scope="session")
def stick_insect():
    """The stick insect loaded from the committed URDF."""
    return insect.load()


@pytest.fixture(scope="session")
def solo12():
    return insect.load_quadruped("solo12")


@pytest.fixture(scope="session")
def anymal():
    return insect.load_quadruped("anymal")


@pytest.fixture(scope="session")
def thesis_insect():
    return ThesisInsect(DEFAULT_PARAMETERS)


@pytest.fixture
def rng():
    """A derandomized generator: every test sees the same numbers on every run."""
    return np.random.default_rng(SEED)


@pytest.fixture(scope="session")
def ray_cluster() -> str:
    """A local Ray with two CPUs for the whole test session (the sweeps run on it, and
    command-line sweeps in subprocesses join it by ``--address``): its address."""
    from stickinsect.sim.experiments.ray_runner import RunOptions, connect

    ray = connect(RunOptions(workers=2))
    yield ray.get_runtime_context().gcs_address
    ray.shutdown()
