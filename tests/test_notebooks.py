"""Every notebook in notebooks/ runs clean (the figures are redrawn from our own runs)."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

NOTEBOOKS = sorted((Path(__file__).resolve().parent.parent / "notebooks").glob("*.ipynb"))


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[path.name for path in NOTEBOOKS])
def test_notebook_runs_clean(path: Path, tmp_path: Path) -> None:
    """Executing the notebook top to bottom raises no error in any cell."""
    nbformat = pytest.importorskip("nbformat")
    nbclient = pytest.importorskip("nbclient")
    notebook = nbformat.read(path, as_version=4)
    env_before = os.environ.get("STICKINSECT_QUICK")
    os.environ["STICKINSECT_QUICK"] = "1"  # notebooks shorten their runs in CI
    try:
        client = nbclient.NotebookClient(
            notebook, timeout=600, kernel_name="python3", resources={"metadata": {"path": str(tmp_path)}}
        )
        client.execute()
    finally:
        if env_before is None:
            os.environ.pop("STICKINSECT_QUICK", None)
        else:
            os.environ["STICKINSECT_QUICK"] = env_before
