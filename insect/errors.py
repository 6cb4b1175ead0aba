"""Deprecated: the exceptions moved to :mod:`stickinsect.errors` (issue 23); this path is
the same module object for one release."""

from stickinsect import _modules, errors

_modules.moved_module(__name__, errors)
