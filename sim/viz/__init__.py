"""Seeing runs: Rerun recordings (live or of a finished run), their replay, and the thesis's figures."""

from stickinsect.sim.viz.recorder import RerunRecorder, record_run
from stickinsect.sim.viz.replay import replay, replay_command
from stickinsect.sim.viz.samples import Sample

__all__ = ["RerunRecorder", "Sample", "record_run", "replay", "replay_command"]
