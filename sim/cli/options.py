"""The run's options on the command line, built from the configuration schema.

Every field of :class:`~stickinsect.sim.config.SimulationConfig` and of its
:class:`~stickinsect.control.ControllerConfig` is an option named after it
(``--qp-wrench-weights 1,1,1,2,2,2``), parsed by the field's
:meth:`~stickinsect.schema.Setting.parse` and described by its
:meth:`~stickinsect.schema.Setting.describe` (help, unit, range or choices,
default). ``--preset NAME`` starts from a named configuration
(:data:`~stickinsect.sim.config.PRESETS`); the options given beside it override its fields.
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import sys
from collections.abc import Callable, Mapping
from fractions import Fraction
from functools import partial
from pathlib import Path
from typing import Any

from stickinsect.errors import InvalidInputError, StickInsectError
from stickinsect.schema import Setting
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


#: The fields whose options ``--help`` shows (``--help-all`` shows every field's).
COMMON_FIELDS = ("r", "gait", "method", "dynamics", "backend", "duration")

#: Units the command line shows in place of the API's (SI, radians), with the conversions
#: to it and back: every table of the project gives angles in degrees, so the options take
#: and show them so.
CLI_UNITS: dict[str, tuple[str, Callable[[float], float], Callable[[float], float]]] = {
    "rad": ("deg", math.degrees, math.radians),
}


def cli_setting(name: str) -> tuple[Setting, Callable[[float], float], Callable[[float], float]]:
    """The field's :class:`~stickinsect.schema.Setting` as the command line has it,
    with the conversions from the API's unit to the command line's and back: an angle (unit
    rad) in degrees, its range too; any other field as it is (both conversions the identity).

    Raises
    ------
    InvalidInputError
        ``name`` is no field of the configuration; the message lists the fields.
    """
    meta = field_setting(name)
    if meta.unit not in CLI_UNITS or meta.kind is not float:
        return meta, _same, _same
    unit, shown, back = CLI_UNITS[meta.unit]
    cli_meta = dataclasses.replace(
        meta,
        unit=unit,
        minimum=None if meta.minimum is None else shown(meta.minimum),
        maximum=None if meta.maximum is None else shown(meta.maximum),
    )
    return cli_meta, shown, back


def _same(value: float) -> float:
    return value


def parse_field(name: str, text: str) -> Any:
    """The value of the field ``name`` written on the command line, in the API's unit (an
    angle given in degrees is returned in radians): parsed and range-checked by the field's
    :meth:`~stickinsect.schema.Setting.parse` in the command line's unit (:func:`cli_setting`).

    Raises
    ------
    InvalidInputError
        An unknown field or a bad value, naming it and the limit (in degrees for an angle).
    """
    meta, _, back = cli_setting(name)
    value = meta.parse(name, text)
    return back(value) if isinstance(value, float) else value


def readable(value: Any) -> str:
    """A default as the help shows it: numbers in ``%g`` (``0.25``, ``1e-06``), a simple
    fraction that no short decimal is as one (``1/3``, not ``0.3333333333333333``), a tuple
    comma-separated, None as ``none``, booleans as ``true``/``false``."""
    if value is None:
        return "none"
    if isinstance(value, bool):
        return str(value).lower()
    if isinstance(value, tuple):
        return ",".join(readable(item) for item in value)
    if isinstance(value, float):
        short = f"{value:g}"
        fraction = Fraction(value).limit_denominator(12)
        if float(short) != value and abs(float(fraction) - value) <= 1e-12 * abs(value):
            return str(fraction)  # 1/3: no short decimal is it
        return short
    return str(value)


def _metavar(meta: Setting) -> str:
    allowed = meta.allowed()
    if allowed is not None:
        return "{" + ",".join(allowed) + "}"
    if meta.kind is bool:
        return "{true,false}"
    if meta.kind is tuple:
        return "X,X,..." if meta.length is None else ",".join(["X"] * meta.length)
    return "NONE|" + meta.kind.__name__.upper() if meta.nullable else meta.kind.__name__.upper()


class HelpAll(argparse.Action):
    """``--help-all``: the help with every configuration field's option, which ``--help``
    leaves out (60 fields; the short help names ``--help-all`` instead)."""

    def __init__(self, option_strings: list[str], dest: str, **kwargs: Any) -> None:
        super().__init__(option_strings, dest, nargs=0, default=argparse.SUPPRESS, **kwargs)

    def __call__(self, parser: argparse.ArgumentParser, *args: Any, **kwargs: Any) -> None:
        for action in parser._actions:
            full = getattr(action, "full_help", None)
            if full is not None:
                action.help = full
        parser.print_help()
        parser.exit()


def _refused(command: str, name: str, setter: str) -> Callable[[str], Any]:
    """An option ``type`` that refuses the value: ``command`` sets the field ``name`` itself."""

    def refuse(text: str) -> Any:
        raise argparse.ArgumentTypeError(f"{command} sets {name} itself ({setter})")

    return refuse


def add_config_options(parser: argparse.ArgumentParser, set_by: Mapping[str, str] | None = None) -> None:
    """Add ``--preset``, ``--set NAME=VALUE``, one option per configuration field (``--help``
    shows those of :data:`COMMON_FIELDS`, ``--help-all`` every one) and ``--help-all`` to ``parser``.

    An option not given leaves no attribute (``argparse.SUPPRESS``), so
    :func:`config_from_arguments` can tell it from the preset's value. Angles are in degrees
    (:func:`cli_setting`); defaults are shown readably (:func:`readable`).

    Parameters
    ----------
    set_by : mapping, optional
        Fields the subcommand sets itself, each with what sets it (``{"duration": "--settle"}``):
        their options and ``--set`` are refused with that, not silently overridden. A field
        whose setter is its own option (sweep's ``--duration``) gets no second option here.
    """
    set_by = dict(set_by or {})
    command = parser.prog.split()[-1]
    parser.set_defaults(fields_set_by=set_by)
    parser.add_argument(
        "--preset",
        choices=sorted(PRESETS),
        default="default",
        help="the configuration the other options change (default: SimulationConfig(); thesis: "
        "SimulationConfig.thesis(), the walks before issue 22; beyond: SimulationConfig.beyond_thesis())",
    )
    defaults = SimulationConfig().to_dict()
    group = parser.add_argument_group(
        "configuration",
        "every field of SimulationConfig and ControllerConfig, as --NAME VALUE or --set NAME=VALUE; "
        "angles in degrees; the common ones here, every one with --help-all",
    )
    group.add_argument(
        "--set",
        dest="changes",
        action="append",
        type=argument_type(parse_assignment),
        default=[],
        metavar="NAME=VALUE",
        help="any configuration field, parsed as its --NAME option, e.g. --set qp_friction=0.5 (repeatable)",
    )
    group.add_argument("--help-all", action=HelpAll, help="show this help with every configuration field's option")
    for name in field_settings():
        flag = "--" + name.replace("_", "-")
        if set_by.get(name) == flag:
            continue  # the subcommand's own option of that name sets it
        meta, to_cli, _ = cli_setting(name)
        parse = _refused(command, name, set_by[name]) if name in set_by else partial(parse_field, name)
        default = to_cli(defaults[name]) if isinstance(defaults[name], float) else defaults[name]
        shown = f"set by {command}: {set_by[name]}" if name in set_by else meta.describe(readable(default))
        common = name in COMMON_FIELDS and name not in set_by
        action = group.add_argument(
            flag,
            dest=name,
            default=argparse.SUPPRESS,
            type=argument_type(parse),
            metavar=_metavar(meta),
            help=shown.replace("%", "%%") if common else argparse.SUPPRESS,
        )
        action.full_help = shown.replace("%", "%%")  # type: ignore[attr-defined]  # for --help-all


def config_changes(arguments: argparse.Namespace) -> dict[str, Any]:
    """The configuration fields given on the command line, by name: their options (an
    option not given is absent from ``arguments``, so ``--friction none`` is a change to
    None), then ``--set`` (the later wins).

    Raises
    ------
    InvalidInputError
        ``--set`` names a field the subcommand sets itself.
    """
    given = vars(arguments)
    set_by = given.get("fields_set_by", {})  # their options are the subcommand's own, or refused
    changes = {name: given[name] for name in field_settings() if name in given and name not in set_by}
    for name, value in given.get("changes", []):
        if name in set_by:
            raise InvalidInputError(f"--set {name}: {arguments.command} sets {name} itself ({set_by[name]})")
        changes[name] = value
    return changes


def changes_from_default(arguments: argparse.Namespace) -> dict[str, Any]:
    """The preset and the fields given on the command line as changes to ``SimulationConfig()``
    (for an API that takes changes, as :func:`~stickinsect.sim.experiments.sweep.sweep` does);
    the fields the subcommand sets itself are left out.

    Raises
    ------
    InvalidInputError
        As :func:`config_from_arguments`.
    """
    wanted, default = config_from_arguments(arguments).to_dict(), SimulationConfig().to_dict()
    set_by = getattr(arguments, "fields_set_by", {})
    return {name: wanted[name] for name in field_settings() if wanted[name] != default[name] and name not in set_by}


def config_from_arguments(arguments: argparse.Namespace) -> SimulationConfig:
    """The preset's configuration with the fields given on the command line replaced.

    Raises
    ------
    InvalidInputError
        The fields together are not a valid configuration (``record_interval`` below
        ``dt``, a compliant contact without the exact dynamics, ...).
    """
    return PRESETS[arguments.preset]().replace(**config_changes(arguments))


class DeprecatedAlias(argparse.Action):
    """A former spelling of an option (``coordination --processes``): hidden from the help,
    it still sets the option's value, and warns on standard error with the spelling to use."""

    def __init__(self, option_strings: list[str], dest: str, *, replacement: str, **kwargs: Any) -> None:
        self.replacement = replacement
        super().__init__(option_strings, dest, default=argparse.SUPPRESS, help=argparse.SUPPRESS, **kwargs)

    def __call__(
        self, parser: argparse.ArgumentParser, namespace: argparse.Namespace, values: Any, option: str | None = None
    ) -> None:
        print(f"{parser.prog}: warning: {option} is deprecated; use {self.replacement}", file=sys.stderr)
        setattr(namespace, self.dest, values)


def add_workers_option(parser: argparse.ArgumentParser, help: str, former: str | None = None) -> None:
    """Add ``--workers N`` (at least 1, default 2: this machine's cores), and ``former`` as
    its hidden deprecated alias (:class:`DeprecatedAlias`)."""
    parse = argument_type(partial(parse_count, "workers"))
    parser.add_argument("--workers", type=parse, default=2, metavar="N", help=help)
    if former is not None:
        parser.add_argument(former, dest="workers", type=parse, action=DeprecatedAlias, replacement="--workers")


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
    """``NAME=VALUE`` (``--set``) as ``(name, value)``, the value parsed as the field's
    option parses it (:func:`parse_field`: an angle in degrees).

    Raises
    ------
    InvalidInputError
        No ``=``, an unknown field (the message lists the fields), or a bad value.
    """
    name, equals, value = text.partition("=")
    name = name.strip().replace("-", "_")
    if not equals or not name:
        raise InvalidInputError(f"expected NAME=VALUE, got {text!r}")
    return name, parse_field(name, value)


__all__ = [
    "CLI_UNITS",
    "COMMON_FIELDS",
    "HelpAll",
    "add_config_options",
    "add_output_option",
    "add_workers_option",
    "DeprecatedAlias",
    "check_output_options",
    "argument_type",
    "changes_from_default",
    "cli_setting",
    "comma_separated",
    "config_changes",
    "config_from_arguments",
    "parse_assignment",
    "parse_count",
    "parse_field",
    "parse_number",
    "readable",
]
