"""Results files written before issue 25 (summaries that repeat five fields under their
former names) still read back: ``--resume`` skips their cases and the tables read them."""

from __future__ import annotations

import json

from stickinsect.sim import SimulationConfig, simulate
from stickinsect.sim.config import FORMER_NAMES
from stickinsect.sim.experiments.ray_runner import RunOptions, run_cases
from stickinsect.sim.experiments.walks import results_markdown


def test_an_old_style_results_file_resumes_and_tabulates(tmp_path):
    config = SimulationConfig(duration=0.05, backend="python")
    summary = simulate(config).summary()
    assert set(summary["config"]) & set(FORMER_NAMES) == set()  # written once now
    old_summary = dict(
        summary, config=dict(summary["config"], **{o: summary["config"][n] for o, n in FORMER_NAMES.items()})
    )
    path = tmp_path / "old.jsonl"
    path.write_text(json.dumps({"config": config.to_dict(), "summary": old_summary, "row": None}) + "\n")
    # Every case is in the file: resuming runs nothing (no Ray is started) and returns the old record.
    (outcome,) = run_cases([config], options=RunOptions(results=path, resume=True))
    read = outcome.record["summary"]
    assert outcome.result is None and read["config"] == json.loads(json.dumps(old_summary["config"]))
    assert read["mean_forward_speed"] == summary["mean_forward_speed"]
    assert SimulationConfig.from_dict(old_summary["config"]) == SimulationConfig.from_dict(summary["config"])
    table = results_markdown([outcome.record["summary"]])
    assert table.splitlines()[2].startswith("| 1/3 | svd | exact | ")
