"""Deprecated: the configuration schema moved to :mod:`stickinsect.schema` (issue 23);
this path is the same module object for one release."""

from stickinsect import _modules, schema

_modules.moved_module(__name__, schema)
