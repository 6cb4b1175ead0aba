"""Every public name of the three front doors is documented (issue 17).

For each name in the ``__all__`` of :mod:`stickinsect`, :mod:`stickinsect.control` and
:mod:`stickinsect.sim`: a class or function has a docstring; where it takes parameters, the
docstring is more than a title line and names every parameter (a field of a configuration
class, declared with ``setting(...)``, is named by its schema help instead, which is where the
CLI, the server and the reference site read it); a constant has a ``#:`` comment where it is
assigned, which is what Sphinx shows. The reference site's build (``docs/``, ``-W -n``) checks
every other module; this test needs no Sphinx.
"""

from __future__ import annotations

import ast
import dataclasses
import importlib
import inspect
import re
import sys
from typing import Any

import pytest

from stickinsect.schema import setting, settings

FRONT_DOORS = ("stickinsect", "stickinsect.control", "stickinsect.sim")


def public_names() -> list[tuple[str, str, Any]]:
    return [
        (package, name, getattr(importlib.import_module(package), name))
        for package in FRONT_DOORS
        for name in importlib.import_module(package).__all__
    ]


def parameters(obj: Any) -> list[str]:
    """The named parameters a caller passes (no self, no ``*args`` or ``**kwargs``)."""
    try:
        signature = inspect.signature(obj)
    except (TypeError, ValueError):  # a builtin without a signature: nothing to name
        return []
    variadic = (inspect.Parameter.VAR_POSITIONAL, inspect.Parameter.VAR_KEYWORD)
    return [name for name, p in signature.parameters.items() if p.kind not in variadic and name != "self"]


def schema_documented(obj: Any) -> set[str]:
    """Fields of a configuration class whose ``setting(...)`` carries a help line."""
    if not (inspect.isclass(obj) and dataclasses.is_dataclass(obj)):
        return set()
    return {field.name for field, setting in settings(obj) if setting.help.strip()}


def problems(obj: Any) -> list[str]:
    """What a class's or function's docstring lacks; empty when it is complete."""
    doc = inspect.getdoc(obj) if inspect.isclass(obj) else obj.__doc__
    doc = inspect.cleandoc(doc or "")
    if not doc.strip():
        return ["no docstring"]
    named = parameters(obj)
    if not named:
        return []
    found = []
    if len([line for line in doc.splitlines() if line.strip()]) < 2:
        found.append(f"a title line only, for parameters {named}")
    in_schema = schema_documented(obj)
    unnamed = [name for name in named if name not in in_schema and not re.search(rf"\b{name}\b", doc)]
    if unnamed:
        found.append(f"parameters not named in the docstring: {unnamed}")
    return found


def doc_comment_sites(name: str, value: Any) -> list[str]:
    """Modules of the package that assign ``name`` (to this very object) after a ``#:`` comment."""
    sites = []
    for modname, module in sorted(sys.modules.items()):
        in_package = modname == "stickinsect" or modname.startswith("stickinsect.")
        if not in_package or getattr(module, name, None) is not value:
            continue
        try:
            source = inspect.getsource(module)
        except (OSError, TypeError):  # the compiled core has no source
            continue
        lines = source.splitlines()
        for node in ast.parse(source).body:
            targets = [node.target] if isinstance(node, ast.AnnAssign) else getattr(node, "targets", [])
            if any(isinstance(t, ast.Name) and t.id == name for t in targets):
                if node.lineno >= 2 and lines[node.lineno - 2].lstrip().startswith("#:"):
                    sites.append(modname)
    return sites


NAMES = public_names()


def is_code(obj: Any) -> bool:
    return inspect.isclass(obj) or inspect.isroutine(obj)


CODE = [(f"{package}.{name}", obj) for package, name, obj in NAMES if is_code(obj)]
DATA = [(f"{package}.{name}", name, obj) for package, name, obj in NAMES if not is_code(obj)]


def test_the_front_doors_export_names():
    assert len(CODE) > 30 and {"__version__", "DISTRIBUTORS", "GAIT_GENERATORS"} <= {name for _, name, _ in DATA}


@pytest.mark.parametrize(("qualified", "obj"), CODE, ids=[q for q, _ in CODE])
def test_every_class_and_function_says_what_it_takes(qualified, obj):
    assert problems(obj) == [], qualified


@pytest.mark.parametrize(("qualified", "name", "value"), DATA, ids=[q for q, _, _ in DATA])
def test_every_constant_has_a_doc_comment_where_it_is_assigned(qualified, name, value):
    assert doc_comment_sites(name, value), f"{qualified}: no '#:' comment above its assignment"


# The checks themselves: each must catch what it is for.


def _undocumented(x):
    return x


def _title_only(length, mass):
    """Something of two quantities."""
    return length * mass


def _partly_named(length, mass):
    """Something of two quantities.

    length : float
        In metres.
    """
    return length * mass


def _complete(length):
    """Something of a length.

    length : float
        In metres.
    """
    return length


@dataclasses.dataclass
class _PlainConfig:
    """A configuration of plain fields.

    Nothing here says what its field is.
    """

    gain: float = 1.0


@dataclasses.dataclass
class _SchemaConfig:
    """A configuration whose fields the schema documents.

    Each field's help is in its setting.
    """

    gain: float = setting(1.0, unit="1/s", minimum=0.0, help="a gain")


def test_the_check_catches_a_missing_docstring_a_title_line_and_an_unnamed_parameter():
    assert problems(_undocumented) == ["no docstring"]
    assert problems(_title_only) == [
        "a title line only, for parameters ['length', 'mass']",
        "parameters not named in the docstring: ['length', 'mass']",
    ]
    assert problems(_partly_named) == ["parameters not named in the docstring: ['mass']"]
    assert problems(_complete) == []
    assert problems(_PlainConfig) == ["parameters not named in the docstring: ['gain']"]
    assert problems(_SchemaConfig) == []


def test_a_schema_field_counts_as_documented():
    from stickinsect.control import ControllerConfig

    assert "r" in schema_documented(ControllerConfig) and "t_swing" in schema_documented(ControllerConfig)


def test_the_doc_comment_check_finds_the_commented_assignment_and_not_a_bare_one(tmp_path, monkeypatch):
    import importlib.util

    source = tmp_path / "probe.py"
    source.write_text("#: Documented (m).\nDOCUMENTED = (1.0,)\nBARE = (2.0,)\n")
    spec = importlib.util.spec_from_file_location("stickinsect._docstring_probe", source)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    monkeypatch.setitem(sys.modules, spec.name, module)
    assert doc_comment_sites("DOCUMENTED", module.DOCUMENTED) == [spec.name]
    assert doc_comment_sites("BARE", module.BARE) == []
