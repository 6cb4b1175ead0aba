"""The run's options on the command line, built from the configuration schema.

Every field of :class:`~stickinsect.sim.config.SimulationConfig` and of its
:class:`~stickinsect.control.ControllerConfig` is an option named after it
(``--qp-wrench-weights 1,1,1,2,2,2``), parsed by the field's
:meth:`~stickinsect.insect.schema.Setting.parse` and described by its
:meth:`~stickinsect.insect.schema.Setting.describe` (help, unit, range or choices,
default). ``--preset NAME`` starts from a named configuration
(:data:`~stickinsect.sim.config.PRESETS`); the options given beside it override its fields.
"""

from __future__ import annotations

import argparse
from collections.abc import Callable
from fractions import Fraction
from functools import partial
from pathlib import Path
from typing import Any

from stickinsect.insect.errors import InvalidInputError, StickInsectError
from stickinsect.insect.schema import Setting
from stickinsect.sim.config import PRESETS, SimulationConfig, field_setting, field_settings
from stickinsect.sim.output_files import check_output_file


def argument_type(parse: Callable[[str], Any]) -> Callable[[str], Any]:
    """``parse`` as an argparse ``type``: the project's error message becomes argparse's,
    so a bad value is a one-line usage error (exit code 2) that names the value and the limit."""

    def parse_argument(text: str) -> Any:
        try:
            return parse(text)
        except StickInsectError as error:
            raise argparse.ArgumentTypeError(str(error)) from None

    parse_argument.__name__ = getattr(parse, "__name__", "value")
    return parse_argument


def comma_separated(parse_item: Callable[[str], Any]) -> Callable[[str], list[Any]]:
    """A parser of ``"a,b,c"`` into ``[parse_item("a"), ...]`` (empty items skipped)."""

    def parse(text: str) -> list[Any]:
        return [parse_item(item.strip()) for item in text.split(",") if item.strip()]

    return parse


def parse_number(text: str) -> float:
    """A number from text, fractions allowed (``"1/3"``); ranges are checked by its user.

    Raises
    ------
    InvalidInputError
        ``text`` is no number.
    """
    try:
        return float(Fraction(text.strip()))
    except (ValueError, ZeroDivisionError):
        raise InvalidInputError(f"expected a number or a fraction like 1/3, got {text!r}") from None


def parse_count(name: str, text: str) -> int:
    """A whole number of at least 1 (``--calls``, ``--workers``) from text.

    Raises
    ------
    InvalidInputError
        ``text`` is no whole number, or below 1; the message names ``name``.
    """
    try:
        count = int(text.strip())
    except ValueError:
        raise InvalidInputError(f"{name} must be a whole number, got {text!r}") from None
    if count < 1:
        raise InvalidInputError(f"{name} must be at least 1, got {count}")
    return count


def _metavar(meta: Setting) -> str:
    allowed = meta.allowed()
    if allowed is not None:
        return "{" + ",".join(allowed) + "}"
    if meta.kind is bool:
        return "{true,false}"
    if meta.kind is tuple:
        return "X,X,..." if meta.length is None else ",".join(["X"] * meta.length)
    return "NONE|" + meta.kind.__name__.upper() if meta.nullable else meta.kind.__name__.upper()


def add_config_options(parser: argparse.ArgumentParser) -> None:
    """Add ``--preset`` and one option per configuration field to ``parser``.

    An option not given leaves no attribute (``argparse.SUPPRESS``), so
    :func:`config_from_arguments` can tell it from the preset's value.
    """
    parser.add_argument(
        "--preset",
        choices=sorted(PRESETS),
        default="thesis",
        help="the configuration the other options change (default thesis: SimulationConfig(); "
        "beyond: SimulationConfig.beyond_thesis())",
    )
    defaults = SimulationConfig().to_dict()
    group = parser.add_argument_group("configuration (every field of SimulationConfig and ControllerConfig)")
    for name, meta in field_settings().items():
        group.add_argument(
            "--" + name.replace("_", "-"),
            dest=name,
            default=argparse.SUPPRESS,
            type=argument_type(partial(meta.parse, name)),
            metavar=_metavar(meta),
            help=meta.describe(defaults[name]).replace("%", "%%"),
        )


def config_changes(arguments: argparse.Namespace) -> dict[str, Any]:
    """The configuration fields given on the command line, by name (an option not given
    is absent from ``arguments``, so ``--friction none`` is a change to None)."""
    given = vars(arguments)
    return {name: given[name] for name in field_settings() if name in given}


def config_from_arguments(arguments: argparse.Namespace) -> SimulationConfig:
    """The preset's configuration with the fields given on the command line replaced.

    Raises
    ------
    InvalidInputError
        The fields together are not a valid configuration (``record_interval`` below
        ``dt``, a compliant contact without the exact dynamics, ...).
    """
    return PRESETS[arguments.preset]().replace(**config_changes(arguments))


def add_methods_option(parser: argparse.ArgumentParser) -> None:
    """Add ``--methods``: the force distributions (4.7) to compare, a comma list of the
    registered ones (all of them by default)."""
    methods = field_setting("method").allowed() or ()  # a registry: never None
    parser.add_argument(
        "--methods",
        type=comma_separated(str),
        default=list(methods),
        help=f"comma-separated force distributions (default {','.join(methods)})",
    )


def add_output_option(parser: argparse.ArgumentParser, flag: str, what: str) -> None:
    """Add an output path option (``--summary``); its help says that it is checked before
    any walk and that a missing directory is created (:func:`check_output_options`)."""
    parser.add_argument(
        flag,
        type=Path,
        default=None,
        metavar="PATH",
        help=f"{what} (checked before any walk; a missing directory is created)",
    )


def check_output_options(arguments: argparse.Namespace, *flags: str) -> None:
    """Check the output files the given options name, before any walk
    (:func:`~stickinsect.sim.output_files.check_output_file`).

    Raises
    ------
    InvalidInputError
        Naming the option, the path and why it cannot be written.
    """
    for flag in flags:
        path = getattr(arguments, flag.lstrip("-").replace("-", "_"))
        if path is not None:
            check_output_file(path, flag)


def parse_assignment(text: str) -> tuple[str, Any]:
    """``NAME=VALUE`` (``sweep --set``) as ``(name, value)``, the value parsed by the
    field's :meth:`~stickinsect.insect.schema.Setting.parse`.

    Raises
    ------
    InvalidInputError
        No ``=``, an unknown field (the message lists the fields), or a bad value.
    """
    name, equals, value = text.partition("=")
    name = name.strip().replace("-", "_")
    if not equals or not name:
        raise InvalidInputError(f"expected NAME=VALUE, got {text!r}")
    return name, field_setting(name).parse(name, value)


__all__ = [
    "add_config_options",
    "add_output_option",
    "check_output_options",
    "argument_type",
    "comma_separated",
    "config_changes",
    "config_from_arguments",
    "parse_assignment",
    "parse_count",
    "parse_number",
]
