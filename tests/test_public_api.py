"""The Python API as a user meets it (issue 25, item 7): flat configuration fields in the
constructor, ``replace`` and ``simulate``; did-you-mean for a mistyped name; namespaces
that list only what they export; readable signatures; the checkout's folders not mistaken
for other projects' packages."""

from __future__ import annotations

import dataclasses
import importlib
import inspect
import pickle
import pkgutil
import pydoc
import re
import subprocess
import sys
import types
from pathlib import Path

import pytest

import stickinsect
from stickinsect import InvalidInputError, Simulation, SimulationConfig, simulate
from stickinsect.control import ControllerConfig
from stickinsect.errors import UnknownFieldError
from stickinsect.sim.config import FORMER_NAMES, route_fields

REPOSITORY = Path(__file__).resolve().parents[1]


def test_the_constructor_takes_controller_fields_flat():
    config = SimulationConfig(r=0.5, duration=1.0, method="qp")
    assert (config.controller.r, config.duration, config.controller.method) == (0.5, 1.0, "qp")
    assert config == SimulationConfig(controller=ControllerConfig(r=0.5, method="qp"), duration=1.0)
    assert config == SimulationConfig().replace(r=0.5, duration=1.0, method="qp")
    # Flat fields apply on top of a controller given beside them.
    over = SimulationConfig(controller=ControllerConfig(r=0.5, t_swing=0.3), r=0.25)
    assert (over.controller.r, over.controller.t_swing) == (0.25, 0.3)


def test_the_config_stays_frozen_validated_and_equal_to_itself_round_tripped():
    config = SimulationConfig(r=0.5, duration=1.0, friction=0.4)
    with pytest.raises(dataclasses.FrozenInstanceError):
        config.duration = 2.0  # type: ignore[misc]
    with pytest.raises(InvalidInputError, match="r must be"):
        SimulationConfig(r=1.5)
    with pytest.raises(InvalidInputError, match="duration"):
        SimulationConfig(r=0.5, duration=-1.0)
    assert Simulation(config).config == config
    assert SimulationConfig.from_dict(config.to_dict()) == config
    assert pickle.loads(pickle.dumps(config)) == config
    assert dataclasses.replace(config) == config and hash(dataclasses.replace(config)) == hash(config)
    assert repr(config).startswith("SimulationConfig(controller=ControllerConfig(")


def test_no_field_is_in_both_configurations_so_the_routing_is_unambiguous():
    controller = {f.name for f in dataclasses.fields(ControllerConfig)}
    own = {f.name for f in dataclasses.fields(SimulationConfig)}
    assert controller & own == set()
    assert route_fields({"r": 0.5, "dt": 1e-4}) == ({"r": 0.5}, {"dt": 1e-4})


@pytest.mark.parametrize(
    ("make", "message"),
    [
        (
            lambda: SimulationConfig(duraton=1.0),
            "SimulationConfig has no field 'duraton'; did you mean 'duration', 'ramp_duration' or 'push_duration'?",
        ),
        (lambda: SimulationConfig().replace(t_swig=0.2), "no field 't_swig'; did you mean 't_swing'?"),
        (lambda: simulate(frction=0.5), "no field 'frction'; did you mean 'friction', 'qp_friction'"),
        (lambda: ControllerConfig().with_changes(leg_pk=1.0), "ControllerConfig has no field 'leg_pk'; did you mean"),
        (lambda: SimulationConfig(mu=0.5), "no field 'mu'; it was renamed 'qp_friction'"),
        (lambda: SimulationConfig(zzz=1), "SimulationConfig has no field 'zzz'$"),
    ],
)
def test_an_unknown_name_gets_a_did_you_mean(make, message):
    with pytest.raises(UnknownFieldError, match=re.escape(message).replace(r"\$", "$")) as caught:
        make()
    # The project's error, and a TypeError as Python's own unexpected keyword is.
    assert isinstance(caught.value, InvalidInputError) and isinstance(caught.value, TypeError)


def test_simulate_takes_config_fields_and_runs_them():
    result = simulate(r=0.5, duration=0.02, backend="python")
    assert (result.config.controller.r, result.config.duration, result.config.backend) == (0.5, 0.02, "python")
    base = SimulationConfig(duration=0.02, backend="python")
    assert simulate(base, r=0.5).config == result.config
    assert result.time[-1] == pytest.approx(0.02)


def _public_packages() -> list:
    names = ["stickinsect"]
    for info in pkgutil.walk_packages(stickinsect.__path__, "stickinsect."):
        if info.ispkg and not any(part.startswith("_") for part in info.name.split(".")):
            names.append(info.name)
    return names


@pytest.mark.parametrize("name", _public_packages())
def test_namespaces_list_only_what_they_export(name):
    """dir() of every public package is its __all__, its dunders and its own submodules:
    no import leftovers (``annotations``, ``Path``, ``TYPE_CHECKING`` ...)."""
    try:
        package = importlib.import_module(name)
    except ModuleNotFoundError as missing:  # an optional extra's package (envs: gymnasium)
        pytest.skip(f"{name} needs {missing.name}")
    exported = set(getattr(package, "__all__", ()))
    submodules = {
        attribute
        for attribute, value in vars(package).items()
        if isinstance(value, types.ModuleType) and value.__name__ == f"{name}.{attribute}"
    }
    leftovers = {n for n in dir(package) if not (n.startswith("__") and n.endswith("__"))} - exported - submodules
    assert leftovers == set(), f"{name} lists {sorted(leftovers)} beside its __all__"
    assert exported <= set(dir(package))


def test_help_of_load_shows_short_defaults():
    """help(load) showed the 600-character repr of DEFAULT_PARAMETERS as the default."""
    for function in (stickinsect.load, stickinsect.insect.StickInsect):
        assert inspect.signature(function).parameters["parameters"].default is None
        text = pydoc.plain(pydoc.render_doc(function))
        signature_line = next(line for line in text.splitlines() if "(parameters:" in line)
        assert len(signature_line) < 200, signature_line
    assert stickinsect.load().parameters == stickinsect.insect.DEFAULT_PARAMETERS


@pytest.mark.parametrize("room", ["control", "insect", "sim"])
def test_a_room_imported_by_its_bare_name_from_the_checkout_says_how_to_run(room):
    """From the repository's root Python finds ``control/`` before python-control: the
    import fails with the fix (``python -P``, or stickinsect.<room>), never half-works."""
    found = subprocess.run(
        [sys.executable, "-c", f"import {room}"], cwd=REPOSITORY, capture_output=True, text=True, timeout=120
    )
    assert found.returncode == 1
    last = found.stderr.strip().splitlines()[-1]
    assert last.startswith("ImportError: ") and f"stickinsect.{room}" in last and "python -P" in last, last
    safe = subprocess.run(
        [sys.executable, "-P", "-c", f"import {room}"], cwd=REPOSITORY, capture_output=True, text=True, timeout=120
    )
    assert f"stickinsect.{room}" not in safe.stderr  # -P: the folder is not on the path


def test_former_names_stay_read_only():
    assert set(FORMER_NAMES) & {f.name for f in dataclasses.fields(SimulationConfig)} == set()
    assert SimulationConfig.from_dict({"mu": 0.3}).controller.qp_friction == 0.3
