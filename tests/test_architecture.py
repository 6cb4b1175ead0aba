"""The package's shape: one import name, and imports that flow one way.

* The installed distribution puts exactly one top-level name, ``stickinsect``, into
  site-packages (read from ``importlib.metadata``, so it checks what pip installed).
* Every package folder of the source tree is installed.
* Imports flow sim -> control -> insect -> the root's shared modules (errors, schema and
  the import plumbing, which import no room); inside sim, physics <- core <- simulation <-
  {viz, service, experiments} <- {bench, cli}, and nothing but the CLI imports bench,
  nothing imports the CLI. Every import counts, including those inside functions, and the
  module graph has no cycle.
"""

from __future__ import annotations

import ast
import importlib.util
import re
import tomllib
from importlib import metadata
from pathlib import Path

import pytest

REPOSITORY = Path(__file__).resolve().parents[1]
SUBPACKAGES = ("insect", "control", "sim")
#: The root's modules that every room may import (the front doors ``__init__`` and
#: ``__main__`` and the envs entry are above the rooms, not checked here).
ROOT_MODULES = ("errors", "schema", "_modules")

#: Rank of each part; a module may import parts of lower rank and its own part only.
RANKS = {
    "root": -1,
    "insect": 0,
    "control": 1,
    "sim.physics": 2,
    "sim.core": 3,
    "sim.simulation": 4,
    "sim.viz": 5,
    "sim.service": 6,
    "sim.experiments": 6,
    "sim.envs": 6,
    "sim.bench": 7,
    "sim.cli": 8,
}
#: Modules of ``sim`` outside its subpackages belong to the simulation layer.
SIM_FOLDERS = ("physics", "core", "viz", "service", "experiments", "envs", "bench", "cli")


def _module_name(path: Path) -> str:
    parts = list(path.relative_to(REPOSITORY).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(["stickinsect", *parts])


#: The folder of tools beside the package's code, not shipped (pyproject's wheel.exclude): the
#: core's C++ unit tests and the script that writes their fixture from a Simulation.
NOT_PACKAGE = REPOSITORY / "sim" / "core" / "tests"


def _sources() -> dict[str, Path]:
    modules = {f"stickinsect.{name}": REPOSITORY / f"{name}.py" for name in ROOT_MODULES}
    for top in SUBPACKAGES:
        for path in sorted((REPOSITORY / top).rglob("*.py")):
            if not path.is_relative_to(NOT_PACKAGE):
                modules[_module_name(path)] = path
    return modules


def _part(module: str) -> str:
    """The layer of a module: ``root``, ``insect``, ``control`` or ``sim.<layer>``."""
    parts = module.split(".")[1:]
    if parts[0] in ROOT_MODULES:
        return "root"
    if parts[-1] == "__main__":  # ``python -m``: an entry point, like the CLI
        return "sim.cli"
    if parts[0] != "sim":
        return parts[0]
    if len(parts) > 1 and parts[1] in SIM_FOLDERS:
        return "sim." + parts[1]
    return "sim.simulation"


def _imports(module: str, path: Path) -> set[str]:
    """Every stickinsect module ``module`` imports, anywhere in its body."""
    package = module if path.name == "__init__.py" else module.rsplit(".", 1)[0]
    found = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            found.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.rsplit(".", node.level - 1)[0] if node.level > 1 else package
                name = f"{base}.{node.module}" if node.module else base
            else:
                name = node.module or ""
            found.add(name)
            found.update(f"{name}.{alias.name}" for alias in node.names)
    return {name for name in found if name.startswith("stickinsect.")}


MODULES = _sources()
GRAPH = {
    module: {name for name in _imports(module, path) if name in MODULES and name != module}
    for module, path in MODULES.items()
}


def test_installed_distribution_has_one_top_level_name():
    # The install pip made has a RECORD; a stickinsect.egg-info left in the source tree by
    # the build does not, and is not what site-packages holds.
    installed = [d for d in metadata.distributions(name="stickinsect") if d.read_text("RECORD") is not None]
    assert installed, "stickinsect is not installed by pip"
    files = installed[0].files or []
    top_level = set()
    for file in files:
        first = file.parts[0]
        if first.endswith(".dist-info") or first in ("..", "__pycache__"):
            continue
        if first.startswith("_editable_skbc_"):  # scikit-build-core's editable redirect
            if first.endswith(".py"):
                call = re.search(r"^install\((\{[^}]*\})", Path(file.locate()).read_text(), re.MULTILINE)
                assert call, "editable redirect without its module map"
                top_level.update(name.split(".")[0] for name in ast.literal_eval(call.group(1)))
            continue
        if first.startswith("__editable__"):
            if first.endswith("_finder.py"):  # an editable install: the names its finder maps
                mapping = re.search(r"MAPPING[^=]*=\s*(\{[^}]*\})", Path(file.locate()).read_text())
                assert mapping, "editable finder without a MAPPING"
                top_level.update(ast.literal_eval(mapping.group(1)))
            continue
        top_level.add(first.removesuffix(".py").removesuffix(".pth"))
    assert top_level == {"stickinsect"}, f"the distribution installs {sorted(top_level)}"


def test_every_source_package_is_installed():
    # scikit-build-core copies the root's parts under stickinsect/ (pyproject's force-include).
    included = tomllib.loads((REPOSITORY / "pyproject.toml").read_text())["tool"]["scikit-build"]["wheel"][
        "force-include"
    ]
    for part in (*SUBPACKAGES, "urdf", "__init__.py", "__main__.py", "envs.py", *(f"{m}.py" for m in ROOT_MODULES)):
        assert included.get(part) == f"stickinsect/{part}", f"{part} is not installed as stickinsect/{part}"
    folders = {_module_name(init) for top in SUBPACKAGES for init in (REPOSITORY / top).rglob("__init__.py")}
    missing = sorted(name for name in folders if importlib.util.find_spec(name) is None)
    assert not missing, f"package folders not installed: {missing}"


@pytest.mark.parametrize("module", sorted(MODULES))
def test_imports_flow_one_way(module):
    part = _part(module)
    for imported in sorted(GRAPH[module]):
        other = _part(imported)
        if other == part:
            continue
        allowed = RANKS[other] < RANKS[part] and not (other == "sim.bench" and part != "sim.cli")
        assert allowed, f"{module} ({part}) imports {imported} ({other})"
    assert (
        "stickinsect.sim" not in _imports(module, MODULES[module])
        or part == "sim.cli"
        or not module.startswith("stickinsect.sim.")
    ), f"{module} imports the package stickinsect.sim (its front door) from inside it"


def test_module_graph_has_no_cycle():
    # Tarjan's strongly connected components over every import, in-function ones included.
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    cycles = []

    def visit(node: str) -> None:
        index[node] = low[node] = len(index)
        stack.append(node)
        on_stack.add(node)
        for neighbour in GRAPH[node]:
            if neighbour not in index:
                visit(neighbour)
                low[node] = min(low[node], low[neighbour])
            elif neighbour in on_stack:
                low[node] = min(low[node], index[neighbour])
        if low[node] == index[node]:
            component = []
            while True:
                member = stack.pop()
                on_stack.discard(member)
                component.append(member)
                if member == node:
                    break
            # A package's __init__ re-exporting its modules is not a cycle of jobs.
            real = [m for m in component if MODULES[m].name != "__init__.py"]
            if len(real) > 1:
                cycles.append(sorted(component))

    for module in sorted(GRAPH):
        if module not in index:
            visit(module)
    assert not cycles, f"import cycles: {cycles}"
