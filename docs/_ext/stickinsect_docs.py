"""What the reference site needs beyond Sphinx's own extensions (a local Sphinx extension).

Checks, each a warning (so an error under ``-W``):

* a public function, class, method or property of ``stickinsect`` without a docstring, a module
  without one, and a name in an ``__all__`` with neither a docstring nor a ``#:`` comment
  (autodoc alone leaves them out silently).

Pages:

* ``stickinsect-exports`` (directive, in every module page): a package's ``__all__`` re-exports,
  each linked to the page where it is defined, so a name is documented once, where it lives,
  and the front doors (``stickinsect``, ``stickinsect.control``, ``stickinsect.sim``) still list
  what they offer;
* ``stickinsect-figures`` (directive): every image matching a pattern (``docs/figures``);
* a configuration class's page lists each field's help, unit, range and default from its
  ``setting(...)``.

Reading the docstrings as written: a short name that is unambiguous (``ControllerConfig``) and a
re-exported one (``stickinsect.control.ControllerConfig``) resolve to where the object is
defined; a private base class is not shown; napoleon does not read the first line of an
attribute's docstring as ``type: text``; nanobind's plain-text docstrings are not reST; a class
on a mocked base (an optional extra's, ``autodoc_mock_imports``) shows its own ``__init__``'s
signature.
"""

from __future__ import annotations

import dataclasses
import importlib
import inspect
import re
import sys
from functools import cached_property
from pathlib import Path
from typing import Any

from docutils import nodes
from docutils.statemachine import StringList
from sphinx.application import Sphinx
from sphinx.ext.napoleon.docstring import GoogleDocstring
from sphinx.pycode import ModuleAnalyzer
from sphinx.util import logging
from sphinx.util.docutils import SphinxDirective
from sphinx.util.inspect import signature, stringify_signature
from sphinx.util.nodes import make_refnode, nested_parse_with_titles

from stickinsect.schema import settings

LOGGER = logging.getLogger(__name__)
PACKAGE = "stickinsect"
# The compiled core is private and test-facing: each of its classes names the Python class it
# ports, whose page is the documentation; its page shows nanobind's signatures as they are.
EXEMPT_MODULES = ("stickinsect.sim.core._core",)
_ROLE = re.compile(r":[a-z:]+:`~?([^`<]*?)(?:\s*<[^>]*>)?`")


def _defining_module(package: str, name: str) -> str | None:
    """The module under ``package`` whose source assigns ``name`` with a ``#:`` doc comment."""
    candidates = sorted(
        (m for m in list(sys.modules) if m == package or m.startswith(package + ".")), key=lambda m: -m.count(".")
    )
    for modname in candidates:
        try:
            docs = ModuleAnalyzer.for_module(modname).find_attr_docs()
        except Exception:  # a module without source (the compiled core): nothing to find there
            continue
        if ("", name) in docs:
            return modname
    return None


def _target(package: str, name: str, obj: Any) -> str | None:
    """The documented full name of ``package.name``: where the object is defined."""
    if inspect.isclass(obj) or inspect.isfunction(obj):
        return f"{obj.__module__}.{obj.__qualname__}"
    modname = _defining_module(package.split(".")[0], name)
    return None if modname is None else f"{modname}.{name}"


def _summary(obj: Any, target: str) -> str:
    """The first paragraph of the docstring (or ``#:`` comment), roles made literals (they would
    resolve from another module)."""
    if inspect.isclass(obj) or inspect.isfunction(obj):
        doc = inspect.getdoc(obj) or ""
    else:
        modname, _, name = target.rpartition(".")
        doc = "\n".join(ModuleAnalyzer.for_module(modname).find_attr_docs().get(("", name), []))
    paragraph = " ".join(doc.strip().split("\n\n")[0].split())
    return _ROLE.sub(lambda m: f"``{m.group(1)}``", paragraph)


class ExportsDirective(SphinxDirective):
    """``.. stickinsect-exports:: package``: a table of the package's re-exported names."""

    required_arguments = 1

    def run(self) -> list[nodes.Node]:
        package = self.arguments[0]
        module = importlib.import_module(package)
        rows = []
        for name in getattr(module, "__all__", ()):
            obj = getattr(module, name)
            target = _target(package, name, obj)
            if target is None:
                LOGGER.warning(
                    "%s.%s is in __all__ but has no docstring or #: comment anywhere",
                    package,
                    name,
                    location=self.get_location(),
                    type="stickinsect",
                    subtype="docstring",
                )
                continue
            if target.rsplit(".", 1)[0] == package:
                continue  # defined here: the automodule above documents it
            rows.append(f"   * - :py:obj:`{package}.{name} <{target}>`\n     - {_summary(obj, target)}")
        if not rows:
            return []
        text = ".. rubric:: Re-exported names\n\n.. list-table::\n   :widths: 35 65\n\n" + "\n".join(rows)
        container = nodes.container()
        nested_parse_with_titles(self.state, StringList(text.splitlines(), source=package), container)
        return container.children


class FiguresDirective(SphinxDirective):
    """``.. stickinsect-figures:: figures/walk_*.png``: every matching image, named by its file, so
    that a figure ``stickinsect results --figures docs/figures`` adds appears by itself."""

    required_arguments = 1

    def run(self) -> list[nodes.Node]:
        folder = Path(self.env.doc2path(self.env.docname)).parent
        figures: list[nodes.Node] = []
        for path in sorted(folder.glob(self.arguments[0])):
            self.env.note_dependency(str(path))
            figure = nodes.figure("", nodes.image(uri=path.relative_to(folder).as_posix(), width="100%"))
            figure += nodes.caption("", "", nodes.literal(text=path.name))
            figures.append(figure)
        if not figures:
            LOGGER.warning("no figure matches %s", self.arguments[0], location=self.get_location())
        return figures


def _is_code(obj: Any) -> bool:
    return (
        inspect.isclass(obj)
        or inspect.isfunction(obj)
        or inspect.ismethod(obj)
        or isinstance(obj, (property, cached_property, classmethod, staticmethod))
    )


def _function_of(obj: Any) -> Any:
    """The function behind a property, cached property, classmethod or staticmethod."""
    return getattr(obj, "fget", None) or getattr(obj, "func", None) or getattr(obj, "__func__", None) or obj


def _warn_undocumented(app: Sphinx, what: str, name: str, obj: Any, skip: bool, options: Any) -> None:
    """autodoc-skip-member: autodoc skips a public member without a docstring; say so."""
    if not skip or name.startswith("_") or not _is_code(obj):
        return None
    module = getattr(_function_of(obj), "__module__", "") or ""
    if not module.startswith(PACKAGE) or module.startswith(EXEMPT_MODULES):
        return None
    if inspect.getdoc(obj) or (isinstance(obj, (property, cached_property)) and (obj.__doc__ or "").strip()):
        return None
    LOGGER.warning(
        "%s.%s has no docstring",
        module,
        getattr(_function_of(obj), "__qualname__", name),
        type="stickinsect",
        subtype="docstring",
    )
    return None


def _warn_undocumented_module(app: Sphinx, what: str, name: str, obj: Any, options: Any, lines: list[str]) -> None:
    if what == "module" and not any(line.strip() for line in lines) and not name.startswith(EXEMPT_MODULES):
        LOGGER.warning("module %s has no docstring", name, type="stickinsect", subtype="docstring")


def _canonical(target: str) -> str | None:
    """``stickinsect.control.ControllerConfig`` -> where that object is defined, if it imports."""
    modname, _, attr = target.rpartition(".")
    if not modname.startswith(PACKAGE):
        return None
    try:
        obj = getattr(importlib.import_module(modname), attr)
    except (ImportError, AttributeError):
        return None
    if inspect.isclass(obj) or inspect.isfunction(obj):
        return f"{obj.__module__}.{obj.__qualname__}"
    return None


def _resolve_short_name(app: Sphinx, env: Any, node: Any, contnode: nodes.Node) -> nodes.Node | None:
    """missing-reference: a re-exported name (``stickinsect.control.ControllerConfig``) resolves to
    where it is defined, and a short name (``ControllerConfig``, ``Simulation.run``) that is the
    tail of exactly one documented object to that object, as a reader of the module would take it;
    an ambiguous or unknown name stays a warning."""
    if node.get("refdomain") != "py":
        return None
    target = node["reftarget"].lstrip("~.")
    domain = env.get_domain("py")
    canonical = _canonical(target)
    if canonical in domain.objects:
        matches = [canonical]
    else:
        matches = [name for name in domain.objects if name == target or name.endswith("." + target)]
    if len(matches) != 1:
        return None
    entry = domain.objects[matches[0]]
    return make_refnode(app.builder, node["refdoc"], entry.docname, entry.node_id, contnode, matches[0])


def _prose_attribute(self: GoogleDocstring) -> tuple[str, list[str]]:
    """napoleon reads an attribute docstring's first line ``type: text`` as a type; here the types
    are the annotations, and the colon in ``Mass of the whole insect (kg): 960 mg`` is prose."""
    lines = [self._lines.next(), *self._dedent(self._consume_to_end())]
    return "", self.__class__(lines, self._config).lines()


def _public_bases(app: Sphinx, name: str, obj: Any, options: Any, bases: list[type]) -> None:
    """autodoc-process-bases: a private base (``_ResultMethods``) is an implementation detail."""
    bases[:] = [base for base in bases if not base.__name__.startswith("_")]


def _signature_past_mocked_base(
    app: Sphinx, what: str, name: str, obj: Any, options: Any, sig: str | None, return_annotation: str | None
) -> tuple[str, str | None] | None:
    """autodoc-process-signature: a class whose base is mocked (conf.py's ``autodoc_mock_imports``,
    e.g. ``gymnasium.Env``) shows its own ``__init__``'s parameters, not the mock's
    ``(*args, **kwargs)``, which autodoc finds first as the mock's ``__new__``."""
    if what != "class" or not getattr(obj, "__sphinx_mock__", False) or "__init__" not in vars(obj):
        return None
    own = signature(obj.__init__, bound_method=True)
    return stringify_signature(own, show_return_annotation=False, unqualified_typehints=True), return_annotation


def _plain_text(app: Sphinx, what: str, name: str, obj: Any, options: Any, lines: list[str]) -> None:
    """nanobind's docstrings are plain text, not reST: ``(N, 3) array*`` is no emphasis."""
    if name.startswith(EXEMPT_MODULES):
        lines[:] = [line.replace("*", r"\*").replace("|", r"\|") for line in lines]


def _schema_fields(app: Sphinx, what: str, name: str, obj: Any, options: Any, lines: list[str]) -> None:
    """After napoleon: a configuration class lists each field's help, unit, range and default
    from its :func:`~stickinsect.schema.setting`, the one place they are declared."""
    if what != "class" or not dataclasses.is_dataclass(obj):
        return
    rows = list(settings(obj))
    if not rows:
        return
    lines += ["", ".. rubric:: Fields (from the configuration schema)", ""]
    for field, setting in rows:
        default = field.default if field.default is not dataclasses.MISSING else None
        text = setting.describe(default).replace("\\", "\\\\").replace("*", r"\*").replace("|", r"\|")
        lines += [f"``{field.name}``", f"   {text.replace('`', '')}", ""]


def setup(app: Sphinx) -> dict[str, Any]:
    app.connect("autodoc-process-docstring", _schema_fields, priority=600)
    app.connect("autodoc-process-bases", _public_bases)
    app.connect("autodoc-process-signature", _signature_past_mocked_base)
    app.connect("autodoc-process-docstring", _plain_text)
    GoogleDocstring._consume_inline_attribute = _prose_attribute  # type: ignore[method-assign]
    app.connect("missing-reference", _resolve_short_name)
    app.add_directive("stickinsect-exports", ExportsDirective)
    app.add_directive("stickinsect-figures", FiguresDirective)
    app.connect("autodoc-skip-member", _warn_undocumented)
    app.connect("autodoc-process-docstring", _warn_undocumented_module)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
