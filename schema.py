"""The configuration schema: each field of a config dataclass says its type, unit, range,
choices and a one-line help, once.

A config field is declared with :func:`setting` instead of :func:`dataclasses.field`::

    @dataclass(frozen=True)
    class LegGains:
        kp: float = setting(1.0e4, unit="1/s^2", minimum=0.0, help="foot position gain K_p (4.2)")

        def __post_init__(self):
            validate(self)

Everything that reads or writes a configuration from outside Python - the command line,
the server's STATE parameters, ``sweep --set``, the panel - goes through the field's
:class:`Setting`: :meth:`Setting.parse` for text, :meth:`Setting.coerce` for JSON values,
:meth:`Setting.describe` for help. None of them re-derives types from annotation strings
or copies a default. Choices that come from a registry (gait generators, force
distributions, contact models) are given as a function, read when asked for, so a part
registered later is a valid choice.

This module sits at the package's root beside :mod:`~stickinsect.errors` because all
three rooms declare configurations with it; it imports nothing of the package but the
errors, so every room may import it (imports flow sim -> control -> insect -> the root's
errors and schema).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from fractions import Fraction
from typing import Any

from stickinsect.errors import InvalidInputError, NonFiniteError

_KEY = "stickinsect"
_KINDS = (bool, int, float, str, tuple)


@dataclass(frozen=True)
class Setting:
    """What a configuration field is, beside its name and default.

    Attributes
    ----------
    kind : type
        ``bool``, ``int``, ``float``, ``str`` or ``tuple`` (a tuple of floats).
    help : str
        One line: what the field means, citing the thesis's equation where there is one.
    unit : str
        SI unit (``"m"``, ``"s"``, ``"1/s^2"``, ``"N"``); ``""`` for a pure number or a name.
    choices : tuple of str, or a function returning one, or None
        The allowed values of a ``str`` field.
    nullable : bool
        Whether None is allowed (it then means what ``help`` says).
    minimum, maximum : float or None
        Inclusive bounds of a number, or of every item of a tuple.
    exclusive_minimum : bool
        The minimum itself is not allowed (a length that must be positive).
    length : int or None
        The number of items of a tuple.
    """

    kind: type
    help: str
    unit: str = ""
    choices: tuple[str, ...] | Callable[[], tuple[str, ...]] | None = None
    nullable: bool = False
    minimum: float | None = None
    maximum: float | None = None
    exclusive_minimum: bool = False
    length: int | None = None

    def allowed(self) -> tuple[str, ...] | None:
        """The choices now (a registry's current entries)."""
        return tuple(self.choices()) if callable(self.choices) else self.choices

    # ------------------------------------------------------------------ checks
    def check(self, name: str, value: Any) -> Any:
        """``value`` if it is allowed, else :class:`InvalidInputError` naming it and the limit."""
        if value is None:
            if self.nullable:
                return None
            raise InvalidInputError(f"{name} must not be None")
        if self.kind is tuple:
            items = tuple(value)
            if self.length is not None and len(items) != self.length:
                raise InvalidInputError(f"{name} must hold {self.length} numbers, got {len(items)}: {items!r}")
            for k, item in enumerate(items):
                self._check_number(f"{name}[{k}]", item)
            return items
        if self.kind is str:
            allowed = self.allowed()
            if not isinstance(value, str) or (allowed is not None and value not in allowed):
                raise InvalidInputError(f"{name} must be one of {allowed}, got {value!r}")
            return value
        if self.kind is bool:
            if not isinstance(value, bool):
                raise InvalidInputError(f"{name} must be true or false, got {value!r}")
            return value
        return self._check_number(name, value)

    def _check_number(self, name: str, value: Any) -> Any:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise InvalidInputError(f"{name} must be a number, got {value!r}")
        if self.kind is int and not isinstance(value, int):
            raise InvalidInputError(f"{name} must be a whole number, got {value!r}")
        if not math.isfinite(value):
            raise NonFiniteError(f"{name} must be finite, got {value!r}")
        unit = f" {self.unit}" if self.unit else ""
        low_ok = self.minimum is None or value > self.minimum or (value == self.minimum and not self.exclusive_minimum)
        high_ok = self.maximum is None or value <= self.maximum
        if not (low_ok and high_ok):
            raise InvalidInputError(f"{name} must be {self._range()}{unit}, got {value!r}")
        return value

    def _range(self) -> str:
        """The allowed range as text: ``in (0, 1]``, ``> 0``, ``>= 0``, ``<= 1``."""
        if self.minimum is not None and self.maximum is not None:
            return f"in {'(' if self.exclusive_minimum else '['}{self.minimum:g}, {self.maximum:g}]"
        if self.minimum is not None:
            return f"{'>' if self.exclusive_minimum else '>='} {self.minimum:g}"
        return f"<= {self.maximum:g}"

    # ------------------------------------------------------------------ outside forms
    def parse(self, name: str, text: str) -> Any:
        """The value of a field written as text (the command line, ``sweep --set``).

        ``none`` is None, booleans are ``true``/``false`` (or ``yes``/``no``, ``1``/``0``),
        numbers may be fractions (``1/3``), tuples are comma-separated numbers.
        """
        stripped = text.strip()
        lowered = stripped.lower()
        if lowered == "none" and self.nullable:
            return None
        if self.kind is bool:
            if lowered not in ("true", "false", "yes", "no", "1", "0"):
                raise InvalidInputError(f"{name} must be true or false, got {text!r}")
            return lowered in ("true", "yes", "1")
        if self.kind is str:
            return self.check(name, stripped)
        if self.kind is tuple:
            return self.check(name, tuple(_number(name, item) for item in stripped.split(",")))
        number = _number(name, stripped)
        if self.kind is int:
            if not math.isfinite(number) or number != int(number):  # int(inf) would raise OverflowError
                raise InvalidInputError(f"{name} must be a whole number, got {text!r}")
            number = int(number)
        return self.check(name, number)

    def coerce(self, name: str, value: Any) -> Any:
        """The value of a field given as JSON (the server's STATE parameters): the JSON
        types as they come (a whole number is also a float; a list is a tuple)."""
        if self.kind is float and isinstance(value, int) and not isinstance(value, bool):
            value = float(value)
        if self.kind is tuple and isinstance(value, list):
            value = tuple(
                float(item) if isinstance(item, int) and not isinstance(item, bool) else item for item in value
            )
        return self.check(name, value)

    def describe(self, default: Any) -> str:
        """The field's help line: help, unit, range or choices, default."""
        parts = [self.help]
        details = []
        if self.unit:
            details.append(f"unit {self.unit}")
        allowed = self.allowed()
        if allowed is not None:
            details.append("one of " + ", ".join(allowed))
        if self.minimum is not None or self.maximum is not None:
            details.append(self._range())
        if self.kind is tuple and self.length:
            details.append(f"{self.length} comma-separated numbers")
        shown = ",".join(str(item) for item in default) if isinstance(default, tuple) else default
        details.append(f"default {shown}")
        return f"{' '.join(parts)} ({'; '.join(details)})"


def finite_float(value: object, name: str) -> float:
    """``value`` as a float; InvalidInputError if not a number, NonFiniteError if NaN/inf."""
    try:
        x = float(value)  # type: ignore[arg-type]
    except (TypeError, ValueError) as exc:
        raise InvalidInputError(f"{name} must be a real number, got {value!r}") from exc
    if not math.isfinite(x):
        raise NonFiniteError(f"{name} must be finite, got {x}")
    return x


def _number(name: str, text: str) -> float:
    try:
        return float(Fraction(text.strip())) if "/" in text else float(text)
    except (ValueError, ZeroDivisionError):
        raise InvalidInputError(f"{name} must be a number, got {text!r}") from None


def setting(
    default: Any = dataclasses.MISSING,
    *,
    help: str,
    unit: str = "",
    kind: type | None = None,
    choices: tuple[str, ...] | Callable[[], tuple[str, ...]] | None = None,
    nullable: bool | None = None,
    minimum: float | None = None,
    maximum: float | None = None,
    exclusive_minimum: bool = False,
    length: int | None = None,
) -> Any:
    """A dataclass field with its :class:`Setting` in the field's metadata.

    ``kind`` defaults to the default's type; ``nullable`` to whether the default is None.
    """
    if kind is None:
        if default is None or default is dataclasses.MISSING:
            raise TypeError("setting() needs kind= when the default is None or missing")
        kind = next(k for k in _KINDS if isinstance(default, k))
    if kind not in _KINDS:
        raise TypeError(f"setting kind must be one of {_KINDS}, got {kind!r}")
    if kind is tuple and length is None and isinstance(default, tuple):
        length = len(default)
    meta = Setting(
        kind=kind,
        help=help,
        unit=unit,
        choices=choices,
        nullable=default is None if nullable is None else nullable,
        minimum=minimum,
        maximum=maximum,
        exclusive_minimum=exclusive_minimum,
        length=length,
    )
    return dataclasses.field(default=default, metadata={_KEY: meta})


def setting_of(field: dataclasses.Field) -> Setting | None:
    """The :class:`Setting` of a dataclass field, or None for a plain field."""
    return field.metadata.get(_KEY)


def settings(config_class: type) -> Iterator[tuple[dataclasses.Field, Setting]]:
    """The fields of a config dataclass that carry a :class:`Setting`, in order."""
    for field in dataclasses.fields(config_class):
        meta = setting_of(field)
        if meta is not None:
            yield field, meta


def validate(config: Any) -> None:
    """Check every :func:`setting` field of a config instance (from ``__post_init__``).

    Tuples are normalised to tuples of floats in place (frozen dataclasses included).
    """
    for field, meta in settings(type(config)):
        value = meta.check(field.name, getattr(config, field.name))
        if meta.kind is tuple and value is not None:
            object.__setattr__(config, field.name, tuple(float(item) for item in value))


__all__ = ["Setting", "finite_float", "setting", "setting_of", "settings", "validate"]
