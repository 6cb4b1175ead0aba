"""The ``stickinsect`` command line."""

from __future__ import annotations

from stickinsect.sim.cli.main import main

__all__ = ["main"]
