"""The compiled core: the whole walking step in C++ on Pinocchio (issue 13)."""

from __future__ import annotations

from stickinsect.sim.core import _core

__all__ = ["_core"]
