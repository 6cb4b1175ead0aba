"""The configuration schema (stickinsect.schema, at the root): one declaration per field, read by every front end."""

from __future__ import annotations

from dataclasses import dataclass

import pytest

from stickinsect.errors import InvalidInputError
from stickinsect.schema import setting, settings, validate

REGISTRY = {"alpha": 1}


@dataclass(frozen=True)
class Example:
    gain: float = setting(2.0, unit="1/s", minimum=0.0, help="a gain")
    length: float = setting(0.01, unit="m", minimum=0.0, exclusive_minimum=True, help="a length")
    steps: int = setting(3, minimum=1, help="a count")
    limit: float | None = setting(None, kind=float, unit="N", minimum=0.0, help="a bound, None: none")
    name: str = setting("alpha", choices=lambda: tuple(REGISTRY), help="a registered part")
    flag: bool = setting(False, help="a switch")
    weights: tuple[float, ...] = setting((1.0, 1.0, 1.0), minimum=0.0, help="weights")

    def __post_init__(self) -> None:
        validate(self)


def meta(name):
    return dict((field.name, m) for field, m in settings(Example))[name]


def test_kinds_and_nullability_come_from_the_declaration():
    kinds = {field.name: (m.kind, m.nullable) for field, m in settings(Example)}
    assert kinds == {
        "gain": (float, False),
        "length": (float, False),
        "steps": (int, False),
        "limit": (float, True),
        "name": (str, False),
        "flag": (bool, False),
        "weights": (tuple, False),
    }
    assert meta("weights").length == 3


@pytest.mark.parametrize(
    "changes, message",
    [
        ({"gain": -1.0}, "gain must be >= 0 1/s, got -1.0"),
        ({"length": 0.0}, "length must be > 0 m, got 0.0"),
        ({"steps": 1.5}, "steps must be a whole number"),
        ({"gain": float("nan")}, "gain must be finite"),
        ({"name": "beta"}, "name must be one of ('alpha',), got 'beta'"),
        ({"flag": 1}, "flag must be true or false"),
        ({"weights": (1.0, 2.0)}, "weights must hold 3 numbers"),
        ({"weights": (1.0, -2.0, 1.0)}, "weights[1] must be >= 0"),
        ({"gain": None}, "gain must not be None"),
        ({"gain": True}, "gain must be a number"),
    ],
)
def test_bad_values_name_the_value_and_the_limit(changes, message):
    with pytest.raises(InvalidInputError, match=message.replace("(", r"\(").replace(")", r"\)").replace("[", r"\[")):
        Example(**changes)


def test_registry_choices_are_read_when_checked():
    REGISTRY["beta"] = 2
    try:
        assert Example(name="beta").name == "beta"
    finally:
        del REGISTRY["beta"]


def test_text_and_json_forms():
    assert meta("gain").parse("gain", "1/4") == 0.25
    assert meta("steps").parse("steps", "7") == 7
    assert meta("limit").parse("limit", "None") is None
    assert meta("flag").parse("flag", "yes") is True
    assert meta("weights").parse("weights", "1,2,3") == (1.0, 2.0, 3.0)
    assert meta("weights").coerce("weights", [1, 2, 3]) == (1.0, 2.0, 3.0)
    assert meta("gain").coerce("gain", 3) == 3.0
    with pytest.raises(InvalidInputError, match="steps must be a whole number"):
        meta("steps").parse("steps", "2.5")
    with pytest.raises(InvalidInputError, match="gain must be a number, got 'fast'"):
        meta("gain").parse("gain", "fast")
    with pytest.raises(InvalidInputError, match="flag must be true or false"):
        meta("flag").coerce("flag", "true")


def test_a_range_with_both_bounds_is_named_as_an_interval():
    from stickinsect.schema import Setting

    ratio = Setting(kind=float, help="r", minimum=0.0, maximum=1.0, exclusive_minimum=True)
    with pytest.raises(InvalidInputError, match=r"r must be in \(0, 1\], got 1.5"):
        ratio.check("r", 1.5)


def test_tuples_are_stored_as_floats():
    assert Example(weights=[1, 2, 3]).weights == (1.0, 2.0, 3.0)


def test_help_line_has_unit_range_choices_and_default():
    assert meta("length").describe(0.01) == "a length (unit m; > 0; default 0.01)"
    assert meta("name").describe("alpha") == "a registered part (one of alpha; default alpha)"
    assert meta("weights").describe((1.0, 1.0, 1.0)) == "weights (>= 0; 3 comma-separated numbers; default 1.0,1.0,1.0)"
