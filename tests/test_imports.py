"""Honest imports (issue 23, item 7): a room loads what it uses and nothing above it.

* ``import stickinsect.insect`` and ``import stickinsect.control`` (and the root's errors and
  schema) load no module of :mod:`stickinsect.sim`, so neither the compiled core: the root's
  front door and ``sim``'s name their parts without importing them (PEP 562).
* The lazy front doors give every name of their ``__all__``, the same objects as the modules
  that define them, and say to type checkers (``if TYPE_CHECKING``) what they give at run time.
* The exceptions and the schema live at the root; their former paths in ``insect`` are the
  same module objects, with a DeprecationWarning that nothing inside the package sets off.

Each import is checked in a fresh interpreter: the test process has long imported everything.
"""

from __future__ import annotations

import ast
import json
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

REPOSITORY = Path(__file__).resolve().parents[1]
#: The front doors that import their names on first use: package -> its ``__init__``.
LAZY_DOORS = {"stickinsect": REPOSITORY / "__init__.py", "stickinsect.sim": REPOSITORY / "sim" / "__init__.py"}


def _python(code: str, *options: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, *options, "-c", textwrap.dedent(code)], capture_output=True, text=True, timeout=120
    )


def _loaded_after(module: str) -> list[str]:
    """The stickinsect modules a fresh interpreter holds after ``import module``."""
    found = _python(
        f"import sys, json, {module}; print(json.dumps(sorted(m for m in sys.modules if m.startswith('stickinsect'))))"
    )
    assert found.returncode == 0, found.stderr
    return json.loads(found.stdout)


@pytest.mark.parametrize(
    "module", ["stickinsect", "stickinsect.errors", "stickinsect.schema", "stickinsect.insect", "stickinsect.control"]
)
def test_a_room_below_sim_loads_no_sim_module_nor_the_core(module):
    loaded = _loaded_after(module)
    assert module in loaded
    assert [name for name in loaded if name == "stickinsect.sim" or name.startswith("stickinsect.sim.")] == []


def test_the_root_and_its_shared_modules_load_no_room():
    for module in ("stickinsect", "stickinsect.errors", "stickinsect.schema"):
        rooms = [name for name in _loaded_after(module) if name.split(".")[1:2] in (["insect"], ["control"], ["sim"])]
        assert rooms == [], f"import {module} loads {rooms}"


def test_the_run_configuration_loads_without_the_core():
    """BACKENDS lives with the configuration: sim.config took it from sim.core, which loaded
    the compiled module (and needed BACKENDS defined above its imports to dodge the cycle)."""
    loaded = _loaded_after("stickinsect.sim.config")
    assert [name for name in loaded if name.startswith("stickinsect.sim.core")] == []
    found = _python(
        "from stickinsect.sim.config import BACKENDS, field_setting as s; print(s('backend').choices == BACKENDS)"
    )
    assert (found.returncode, found.stdout.strip()) == (0, "True"), found.stderr


def test_the_console_entry_loads_only_the_signal_handlers_before_running():
    """The console script's module (pyproject's [project.scripts]) imports no command before
    ``main`` installs the handlers (issue 26, D4)."""
    assert set(_loaded_after("stickinsect.__main__")) <= {
        "stickinsect",
        "stickinsect._modules",
        "stickinsect.errors",
        "stickinsect.__main__",
        "stickinsect.sim",
        "stickinsect.sim.signals",
    }


def _type_checking_imports(init: Path) -> dict[str, str]:
    """Name -> module of the ``if TYPE_CHECKING:`` imports of a front door."""
    names = {}
    for node in ast.parse(init.read_text(encoding="utf-8")).body:
        if isinstance(node, ast.If) and isinstance(node.test, ast.Name) and node.test.id == "TYPE_CHECKING":
            for statement in node.body:
                assert isinstance(statement, ast.ImportFrom) and statement.module
                names.update({alias.name: statement.module for alias in statement.names})
    return names


@pytest.mark.parametrize("package", sorted(LAZY_DOORS))
def test_a_lazy_front_door_gives_what_it_declares(package):
    """Every name of ``__all__`` resolves in a fresh interpreter to the defining module's object,
    ``dir()`` lists ``__all__``, and the names type checkers see are those given at run time."""
    found = _python(
        f"""
        import importlib, json, {package} as door
        declared = {_type_checking_imports(LAZY_DOORS[package])!r}
        same = {{name: getattr(door, name) is getattr(importlib.import_module(module), name)
                 for name, module in declared.items()}}
        print(json.dumps({{"all": door.__all__, "dir": dir(door), "same": same,
                          "all_resolve": all(hasattr(door, name) for name in door.__all__)}}))
        """
    )
    assert found.returncode == 0, found.stderr
    seen = json.loads(found.stdout)
    assert seen["all_resolve"] and set(seen["all"]) <= set(seen["dir"])
    assert seen["same"] and all(seen["same"].values()), seen["same"]
    assert set(seen["same"]) <= set(seen["all"])


def test_a_lazy_front_door_refuses_an_unknown_name_and_still_gives_its_rooms():
    found = _python(
        """
        import stickinsect
        try:
            stickinsect.no_such_name
        except AttributeError as error:
            print(error)
        print(stickinsect.sim.SimulationConfig is stickinsect.SimulationConfig)
        """
    )
    assert found.returncode == 0, found.stderr
    assert found.stdout.splitlines() == ["module 'stickinsect' has no attribute 'no_such_name'", "True"]


@pytest.mark.parametrize("former, module", [("insect.errors", "errors"), ("insect.schema", "schema")])
def test_a_former_path_is_the_same_module_with_a_deprecation_warning(former, module):
    found = _python(
        f"""
        import warnings
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            import stickinsect.{former} as old
        import stickinsect.{module} as new, stickinsect.insect
        print(old is new, stickinsect.{former} is new)
        print([(w.category.__name__, str(w.message), w.filename) for w in caught])
        """
    )
    assert found.returncode == 0, found.stderr
    same, warned = found.stdout.splitlines()
    assert same == "True True"
    assert warned == str(
        [
            (
                "DeprecationWarning",
                f"stickinsect.{former} moved to stickinsect.{module}; the former path is an alias for one release",
                "<string>",
            )
        ]
    )


def test_an_error_of_the_former_path_is_caught_as_the_new_one():
    found = _python(
        """
        import warnings
        warnings.simplefilter("ignore", DeprecationWarning)
        from stickinsect.insect.errors import InvalidInputError as Former
        from stickinsect.errors import InvalidInputError
        from stickinsect.sim.core import _core
        try:
            _core.ContactState.airborne(-1)  # raised by the core's binding (sim/core/src/bind_errors.cpp)
        except Former as error:
            print(type(error) is InvalidInputError)
        """
    )
    assert found.returncode == 0, found.stderr
    assert found.stdout.strip() == "True"


def test_nothing_inside_the_package_imports_a_former_path():
    """Every module of the rooms, and the compiled core's error mapping (which imports the
    exceptions when it raises one), with the former paths' warning made an error."""
    modules = sorted(
        ".".join(["stickinsect", *path.relative_to(REPOSITORY).with_suffix("").parts]).removesuffix(".__init__")
        for room in ("insect", "control", "sim")
        for path in (REPOSITORY / room).rglob("*.py")
        if path.name != "__main__.py"
        and path.relative_to(REPOSITORY).as_posix() not in ("insect/errors.py", "insect/schema.py")
        and not path.is_relative_to(REPOSITORY / "sim" / "core" / "tests")  # the C++ tests' tools, not shipped
    )
    found = _python(
        f"""
        import importlib, warnings
        warnings.filterwarnings("error", message=".*the former path is an alias")
        for name in {modules!r}:
            try:
                importlib.import_module(name)
            except ModuleNotFoundError as missing:  # an optional extra's package
                if (missing.name or "").startswith("stickinsect"):
                    raise
        from stickinsect.errors import InvalidInputError
        from stickinsect.sim.core import _core
        try:
            _core.ContactState.airborne(-1)
        except InvalidInputError:
            print("core raised the root's error")
        """
    )
    assert found.returncode == 0, found.stderr
    assert found.stdout.strip() == "core raised the root's error"
