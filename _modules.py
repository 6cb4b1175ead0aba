"""The package's import plumbing: front doors that name their parts without importing them
(PEP 562), and modules kept under a former path.

``import stickinsect.insect`` runs the root ``__init__`` first, so a root that imported
:mod:`stickinsect.sim` would load the compiled core and all of :mod:`stickinsect.control`
for any room (issue 23, item 7). The root and :mod:`stickinsect.sim` therefore import a
public name's module when the name is first used (:func:`lazy_exports`).
"""

from __future__ import annotations

import importlib
import sys
import warnings
from collections.abc import Callable
from types import ModuleType
from typing import Any


def lazy_exports(package: str, exports: dict[str, str]) -> tuple[Callable[[str], Any], Callable[[], list[str]]]:
    """The module-level ``__getattr__`` and ``__dir__`` (PEP 562) of a package that
    re-exports names without importing their modules.

    Parameters
    ----------
    package : str
        The package's name (its ``__name__``); its ``__all__`` must be set.
    exports : dict of str to str
        Each public name, and the module that defines it. The module is imported on the
        name's first use, and the value kept in the package's namespace.

    Returns
    -------
    getattr, dir : callable
        ``__getattr__`` gives an exported name, or imports the package's submodule of that
        name (``stickinsect.sim`` after ``import stickinsect``, as an eager front door did);
        any other name raises AttributeError. ``__dir__`` is ``__all__``, the dunders and the
        submodules imported so far: what an eager front door listed.
    """
    namespace = vars(sys.modules[package])

    def __getattr__(name: str) -> Any:
        if name in exports:
            value = getattr(importlib.import_module(exports[name]), name)
        elif name.startswith("_"):
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        else:
            try:
                value = importlib.import_module(f"{package}.{name}")
            except ModuleNotFoundError as missing:
                if missing.name != f"{package}.{name}":  # the submodule exists and needs an absent module
                    raise
                raise AttributeError(f"module {package!r} has no attribute {name!r}") from None
        namespace[name] = value
        return value

    def __dir__() -> list[str]:
        loaded = {
            name
            for name, value in namespace.items()
            if (name.startswith("__") and name.endswith("__"))
            or (isinstance(value, ModuleType) and value.__name__ == f"{package}.{name}")
        }
        return sorted(loaded | set(namespace["__all__"]))

    return __getattr__, __dir__


def moved_module(former: str, module: ModuleType) -> None:
    """Make the module being imported as ``former`` the module object ``module``, with a
    DeprecationWarning to the importer: ``except`` clauses, ``isinstance`` and pickles keep
    working through the former path for a release.

    Called last in the former module's file; the import system then binds ``module``
    wherever ``former`` is imported.
    """
    warnings.warn(
        f"{former} moved to {module.__name__}; the former path is an alias for one release",
        DeprecationWarning,
        stacklevel=3,
    )
    sys.modules[former] = module


__all__ = ["lazy_exports", "moved_module"]
