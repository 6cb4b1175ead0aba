"""A missing optional dependency on the command line (sim/cli/extras.py, main): one line naming
the extra that installs it, read from the installed package's metadata."""

from __future__ import annotations

import pytest

from stickinsect.sim.cli.commands import urdf
from stickinsect.sim.cli.extras import extra_providing
from stickinsect.sim.cli.main import main


@pytest.mark.parametrize(
    ("module", "extra"),
    [("mujoco", "bench"), ("gymnasium", "envs"), ("ipywidgets", "panel"), ("rerun_notebook", "panel")],
)
def test_the_smallest_extra_that_installs_a_module_is_named(module, extra):
    assert extra_providing(module) == extra  # mujoco and gymnasium are in the test extra too


@pytest.mark.parametrize("module", ["numpy", "no_such_module"])
def test_a_core_dependency_or_an_unknown_module_has_no_extra(module):
    assert extra_providing(module) is None


def _missing(name: str):
    def handle(arguments) -> int:
        raise ModuleNotFoundError(f"No module named {name!r}", name=name)

    return handle


def test_a_missing_optional_module_is_one_line_naming_its_extra(monkeypatch, capsys):
    monkeypatch.setattr(urdf, "handle", _missing("gymnasium"))
    assert main(["urdf"]) == 2
    assert capsys.readouterr().err == (
        "stickinsect urdf: error: this needs gymnasium, which is not installed: pip install 'stickinsect[envs]'\n"
    )


def test_a_missing_module_no_extra_installs_is_a_bug_and_not_hidden(monkeypatch):
    monkeypatch.setattr(urdf, "handle", _missing("numpy"))
    with pytest.raises(ModuleNotFoundError):
        main(["urdf"])
