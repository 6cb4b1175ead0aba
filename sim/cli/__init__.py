"""The ``stickinsect`` command line."""

from stickinsect.sim.cli.main import main

__all__ = ["main"]
