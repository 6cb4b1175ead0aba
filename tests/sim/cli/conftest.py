"""Fixtures of the command-line tests that start real processes: the commands, and a
headless environment."""

from __future__ import annotations

import os
import sys
from pathlib import Path

import pytest


def _console_script(name: str, module: str) -> list[str]:
    executable = Path(sys.executable).with_name(name)
    return [str(executable)] if executable.exists() else [sys.executable, "-m", module]


@pytest.fixture(scope="session")
def stickinsect_command() -> list[str]:
    """The ``stickinsect`` command of this environment."""
    return _console_script("stickinsect", "stickinsect")


@pytest.fixture(scope="session")
def rerun_command() -> list[str]:
    """The ``rerun`` command of this environment."""
    return _console_script("rerun", "rerun")


@pytest.fixture
def headless_environment() -> dict[str, str]:
    """The environment without a display (no DISPLAY, no WAYLAND_DISPLAY)."""
    environment = dict(os.environ)
    for name in ("DISPLAY", "WAYLAND_DISPLAY"):
        environment.pop(name, None)
    return environment
