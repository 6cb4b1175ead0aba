"""CI (.ci/run) runs the README's commands as a newcomer would: command 2 verbatim, and command 3
(the docs build) in a fresh venv that has the docs extra alone."""

from __future__ import annotations

import re
from pathlib import Path

REPOSITORY = Path(__file__).resolve().parent.parent


def readme_command(number: int) -> str:
    """The command under ``# <number>.`` in the README's set-up block."""
    readme = (REPOSITORY / "README.md").read_text()
    match = re.search(rf"^# {number}\. .*\n(.+)$", readme, flags=re.MULTILINE)
    assert match, f"README.md has no command {number}"
    return match.group(1)


def ci_lines() -> list[str]:
    """The commands of .ci/run, comments left out."""
    lines = (REPOSITORY / ".ci" / "run").read_text().splitlines()
    return [line for line in lines if line.strip() and not line.lstrip().startswith("#")]


def test_ci_runs_readme_command_2_verbatim() -> None:
    assert readme_command(2) in ci_lines()


def test_ci_builds_the_docs_as_readme_command_3_in_a_venv_of_its_own() -> None:
    """The same command, only in .venv-docs (removed first), so the test extra of command 2's
    .venv cannot supply a package the docs extra lacks."""
    command = readme_command(3)
    assert "pip install '.[docs]'" in command and "sphinx-build -W" in command
    lines = ci_lines()
    docs_line = command.replace(".venv", ".venv-docs")
    assert docs_line in lines
    assert lines.index("rm -rf .venv-docs") == lines.index(docs_line) - 1
