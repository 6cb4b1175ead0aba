"""The compiled core's tree mirrors the package, and its files and the Python modules they port
name each other: every C++ header outside ``bind/`` and ``common/`` opens with
``// Python twin: <module path>.``, that module exists and its docstring names the header back
(``C++ twin: ``sim/core/src/<header>``.``, or ``C++ twins:`` for a module ported in several
headers), and every C++ file a module's docstring names exists. The bindings (``bind/``) and
what every part shares (``common/``: aliases, errors, Python's arithmetic and number text) port no
module and say so (``// No Python twin``). Reads sources only: no build needed."""

from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[3]
SRC = ROOT / "sim" / "core" / "src"
NO_TWIN_FOLDERS = ("bind", "common")
TWIN_LINE = re.compile(r"^// Python twin: (\S+\.py)\.$")
NO_TWIN_LINE = re.compile(r"^// No Python twin \(.+\)\.$")
CXX_NAMES = re.compile(r"C\+\+ twins?: (.+?)\.\n", re.DOTALL)
CXX_PATH = re.compile(r"``(sim/core/src/[^`]+\.hpp)``")


def _headers() -> list[str]:
    return sorted(path.relative_to(SRC).as_posix() for path in SRC.rglob("*.hpp"))


def _claimed_twin(header: str) -> str | None:
    first = (SRC / header).read_text().split("\n", 1)[0]
    match = TWIN_LINE.match(first)
    return match.group(1) if match else None


def _named_cxx(module: Path) -> list[str]:
    """The C++ headers a module's docstring names as its twins (paths from the repository root)."""
    docstring = ast.get_docstring(ast.parse(module.read_text())) or ""
    match = CXX_NAMES.search(docstring + "\n")
    return CXX_PATH.findall(match.group(1)) if match else []


def _python_modules() -> list[Path]:
    """The package's modules: the root's and those of insect/, control/ and sim/."""
    modules = list(ROOT.glob("*.py"))
    for package in ("insect", "control", "sim"):
        modules += (ROOT / package).rglob("*.py")
    return sorted(modules)


def test_tree_mirrors_the_package():
    """The folders under src are the package's (plus bind/ and common/), and no file lies flat."""
    folders = {path.relative_to(SRC).as_posix() for path in SRC.rglob("*") if path.is_dir()}
    assert folders == {
        "bind",
        "common",
        "control",
        "control/forces",
        "control/gait",
        "insect",
        "sim",
        "sim/physics",
    }
    assert not [path.name for path in SRC.iterdir() if path.is_file()]
    for folder in folders - set(NO_TWIN_FOLDERS):
        assert (ROOT / folder).is_dir(), f"src/{folder} mirrors no package folder"


@pytest.mark.parametrize("header", _headers())
def test_header_and_its_twin_point_at_each_other(header):
    """A ported header's first line names an existing module, whose docstring names it back; a
    binding or shared header says it has no twin."""
    if header.split("/")[0] in NO_TWIN_FOLDERS:
        first = (SRC / header).read_text().split("\n", 1)[0]
        assert NO_TWIN_LINE.match(first), f"{header}: first line {first!r} should say '// No Python twin (...).'"
        return
    twin = _claimed_twin(header)
    assert twin is not None, f"{header}: its first line does not name its Python twin"
    module = ROOT / twin
    assert module.is_file(), f"{header} names {twin}, which does not exist"
    assert f"sim/core/src/{header}" in _named_cxx(module), f"{twin}'s docstring does not name {header} back"


@pytest.mark.parametrize("module", _python_modules(), ids=lambda path: path.relative_to(ROOT).as_posix())
def test_module_names_only_existing_twins_that_name_it_back(module):
    """Every C++ header a module names exists and names that module as its twin."""
    rel = module.relative_to(ROOT).as_posix()
    for path in _named_cxx(module):
        header = path.removeprefix("sim/core/src/")
        assert (SRC / header).is_file(), f"{rel} names {path}, which does not exist"
        assert _claimed_twin(header) == rel, f"{path} does not name {rel} as its twin"


def test_the_checks_can_fail(tmp_path):
    """The parsers see a missing back-reference and a wrong first line (so the tests above can fail)."""
    module = tmp_path / "m.py"
    module.write_text('"""A module.\n\nC++ twins: ``sim/core/src/a/b.hpp``, ``sim/core/src/c.hpp``.\n"""\n')
    assert _named_cxx(module) == ["sim/core/src/a/b.hpp", "sim/core/src/c.hpp"]
    module.write_text('"""A module without a twin."""\n')
    assert _named_cxx(module) == []
    assert TWIN_LINE.match("// Python twin: control/footpath.py.")
    assert not TWIN_LINE.match("// The desired foot path (control/footpath.py).")
