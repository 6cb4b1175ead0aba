"""``stickinsect coordination`` (sim.cli.commands.coordination): a tiny experiment end to end."""

from __future__ import annotations

from stickinsect.sim.cli.main import main


def test_a_tiny_speed_experiment_prints_and_writes_its_table_and_figure(tmp_path, capsys):
    table, figure = tmp_path / "speed.md", tmp_path / "figures" / "speed.png"
    code = main(
        [
            "coordination",
            "speed",
            "--gaits",
            "cpg",
            "--ratios",
            "1",
            "--cycles",
            "0.1",
            "--min-duration",
            "0.2",
            "--workers",
            "1",
            "--output",
            str(table),
            "--figure",
            str(figure),
        ]
    )
    assert code == 0
    printed = capsys.readouterr().out
    assert "| cpg | 1 | yes |" in printed
    assert table.read_text(encoding="utf-8") == printed
    assert figure.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_an_unknown_gait_is_an_error_that_names_it(capsys):
    assert main(["coordination", "speed", "--gaits", "legs"]) != 0
    assert "unknown gait generator 'legs'" in capsys.readouterr().err
