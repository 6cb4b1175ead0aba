"""A missing optional dependency on the command line (main): one line naming the extra that
installs it, from the one table of extras (insect/extras.py)."""

from __future__ import annotations

import pytest

from stickinsect.sim.cli.commands import urdf
from stickinsect.sim.cli.main import main


def _missing(name: str):
    def handle(arguments) -> int:
        raise ModuleNotFoundError(f"No module named {name!r}", name=name)

    return handle


def test_a_missing_optional_module_is_one_line_naming_its_extra(monkeypatch, capsys):
    monkeypatch.setattr(urdf, "handle", _missing("gymnasium"))
    assert main(["urdf"]) == 2
    assert capsys.readouterr().err == (
        "stickinsect urdf: error: the Gymnasium environments (stickinsect.envs, bench --stage env) need gymnasium, "
        "which is not installed: pip install 'stickinsect[envs]'\n"
    )


def test_a_missing_module_no_extra_installs_is_a_bug_and_not_hidden(monkeypatch):
    monkeypatch.setattr(urdf, "handle", _missing("numpy"))
    with pytest.raises(ModuleNotFoundError):
        main(["urdf"])
