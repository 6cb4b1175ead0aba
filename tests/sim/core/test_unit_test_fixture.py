"""The C++ unit tests' default walk (sim/core/tests/default_walk.hpp) is Simulation()'s default
walk today: the header equals what its generator writes for the current defaults, so a changed
default fails here with the command that rewrites it, not as a silent drift of the C++ tests."""

from __future__ import annotations

import importlib.util
from pathlib import Path

TESTS = Path(__file__).resolve().parents[3] / "sim" / "core" / "tests"


def test_default_walk_header_is_up_to_date():
    spec = importlib.util.spec_from_file_location("make_default_walk", TESTS / "make_default_walk.py")
    assert spec is not None and spec.loader is not None
    generator = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(generator)
    written = (TESTS / "default_walk.hpp").read_text()
    assert written == generator.header_text(), "rerun: .venv/bin/python sim/core/tests/make_default_walk.py"
