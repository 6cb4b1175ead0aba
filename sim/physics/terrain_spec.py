"""Terrain specs: the ground of a run named by a short string, so that it is part of the
run's configuration (summary JSON, recording, CLI ``--terrain``).

========================================================  ==========================================
``flat`` / ``flat:height=H``                              :class:`FlatGround` at z = H (default 0)
``slope:angle=A[,angle_y=B]``                             :class:`Slope`, rising A rad along +x
``steps:height=H,depth=D[,n=N,start=X,width=W,bevel=B]``  :meth:`Blocks.staircase` (N steps
                                                          up along +x from X, W wide, faces bevelled
                                                          over B; defaults N=3, X=25 mm, W=100 mm,
                                                          B=0.2 mm)
``bumps:amplitude=A[,wavelength=L,seed=S]``               :meth:`HeightField.random` over x in [-50, 450]
                                                          mm, ``|y| <= 100`` mm (defaults L = 20 mm, S = 0)
``heightfield:path=F.npy,spacing=S``                      :class:`HeightField` of a saved (ny, nx)
                                                          array, ``origin_x``/``origin_y`` optional
========================================================  ==========================================

Lengths in metres, angles in radians. Every option has a range (:data:`OPTIONS`, one
place: the CLI, the API and the server's STATE all read a spec here), so no spec makes
unbounded work: at most :data:`MAX_STEPS` steps,
:data:`~stickinsect.sim.physics.heightfield.MAX_HEIGHTFIELD_NODES` height-field nodes,
lengths within :data:`MAX_TERRAIN_LENGTH`. An option given twice is refused, not overridden.
"""

from __future__ import annotations

import math
from functools import lru_cache
from typing import Any

from stickinsect.errors import InvalidInputError
from stickinsect.schema import Setting
from stickinsect.sim.physics.blocks import Blocks
from stickinsect.sim.physics.ground import FlatGround, Slope, Terrain
from stickinsect.sim.physics.heightfield import HeightField, load_height_file

#: Extent of generated height fields (m): a 10 s walk at r = 1 covers about 0.25 m.
_FIELD_X = (-0.05, 0.45)
_FIELD_Y = (-0.1, 0.1)
_FIELD_SPACING = 1e-3

#: The largest length (m) of a terrain option, a height, a position or a size: ten times
#: an hour's walk at r = 1 (about 90 m for the stick insect). A height of 1e308 would make
#: the start state itself overflow.
MAX_TERRAIN_LENGTH = 1000.0
#: The most steps a ``steps`` terrain has: each foot's height is a minimum over every step
#: at every time step, so the work of a step grows with them (1e9 steps were 23 GB).
MAX_STEPS = 1000
#: The largest seed of a ``bumps`` terrain (numpy's generators take any integer; 2**53 is
#: exact in a JSON summary).
MAX_TERRAIN_SEED = 2**53

_LENGTH = Setting(float, "a length", unit="m", minimum=-MAX_TERRAIN_LENGTH, maximum=MAX_TERRAIN_LENGTH)
_SIZE = Setting(float, "a size", unit="m", minimum=0.0, maximum=MAX_TERRAIN_LENGTH, exclusive_minimum=True)
_ANGLE = Setting(float, "an inclination", unit="rad", minimum=-math.pi / 2, maximum=math.pi / 2)

#: Each kind's options: the option's :class:`~stickinsect.schema.Setting` (its
#: range) and its default (None: required).
OPTIONS: dict[str, dict[str, tuple[Setting, Any]]] = {
    "flat": {"height": (_LENGTH, 0.0)},
    "slope": {"angle": (_ANGLE, None), "angle_y": (_ANGLE, 0.0)},
    "steps": {
        "height": (_SIZE, None),
        "depth": (_SIZE, None),
        "n": (Setting(int, "the number of steps", minimum=1, maximum=MAX_STEPS), 3),
        "start": (_LENGTH, 0.025),
        "width": (_SIZE, 0.1),
        "bevel": (_SIZE, 2e-4),
    },
    "bumps": {
        "amplitude": (_SIZE, None),
        # Below two grid spacings the waves alias on the grid's nodes.
        "wavelength": (
            Setting(float, "a wavelength", unit="m", minimum=2 * _FIELD_SPACING, maximum=MAX_TERRAIN_LENGTH),
            0.02,
        ),
        "seed": (Setting(int, "a seed", minimum=0, maximum=MAX_TERRAIN_SEED), 0),
    },
    "heightfield": {
        "path": (Setting(str, "a .npy file"), None),
        "spacing": (_SIZE, None),
        "origin_x": (_LENGTH, 0.0),
        "origin_y": (_LENGTH, 0.0),
    },
}
_KINDS = tuple(OPTIONS)


def parse_spec(spec: str) -> tuple[str, dict[str, str]]:
    """``"kind:key=value,..."`` as (kind, {key: value}).

    Raises
    ------
    InvalidInputError
        Not a string, an unknown kind, an option without ``=``, or an option given twice.
    """
    if not isinstance(spec, str):
        raise InvalidInputError(f"terrain spec must be a string, got {spec!r}")
    kind, _, rest = spec.strip().partition(":")
    if kind not in _KINDS:
        raise InvalidInputError(f"terrain kind must be one of {_KINDS}, got {kind!r} in {spec!r}")
    options: dict[str, str] = {}
    for item in filter(None, (part.strip() for part in rest.split(","))):
        key, equals, value = item.partition("=")
        key = key.strip()
        if not equals or not key:
            raise InvalidInputError(f"terrain option {item!r} in {spec!r} is not key=value")
        if key in options:
            raise InvalidInputError(f"terrain option {key} is given twice in {spec!r}; give it once")
        options[key] = value.strip()
    return kind, options


def spec_values(spec: str) -> tuple[str, dict[str, Any]]:
    """The kind of ``spec`` and the value of each of its kind's options (defaults filled in),
    each checked against its range in :data:`OPTIONS`.

    Raises
    ------
    InvalidInputError
        As :func:`parse_spec`; an unknown or missing option, a value that is not a number
        or out of its range (naming the option, the value and the range), an empty path.
    """
    kind, options = parse_spec(spec)
    unknown = sorted(set(options) - set(OPTIONS[kind]))
    if unknown:
        raise InvalidInputError(f"terrain spec {spec!r} has unknown option(s) {unknown}")
    values = {}
    for name, (meta, default) in OPTIONS[kind].items():
        if name not in options:
            if default is None:
                raise InvalidInputError(f"terrain spec {spec!r} needs {name}=...")
            values[name] = default
            continue
        text = options[name]
        if meta.kind is str and not text:
            raise InvalidInputError(f"terrain option {name} in {spec!r} is empty; give {name}=...")
        try:
            values[name] = meta.parse(name, text)
        except InvalidInputError as error:
            raise type(error)(f"terrain option {name}={text!r} in {spec!r}: {error}") from None
    return kind, values


def terrain_from_spec(spec: str) -> Terrain:
    """The :class:`stickinsect.sim.physics.ground.Terrain` a spec names (see the module docstring).

    Terrains do not change once built, so a generated one is built once per spec and
    shared (a ``bumps`` field takes about 30 ms, and every configuration checks its
    spec); a ``heightfield`` file is read at every call, as it may have changed.

    Raises
    ------
    InvalidInputError
        A malformed spec, a missing or unknown option, or a value out of its range
        (:func:`spec_values`; the terrain classes check the rest and name the value).
    ModelFileError
        ``heightfield`` names a file that cannot be read as a numpy array
        (:func:`~stickinsect.sim.physics.heightfield.load_height_file`).
    """
    kind, _ = parse_spec(spec)
    return _build(spec) if kind == "heightfield" else _generated(spec)


@lru_cache(maxsize=16)
def _generated(spec: str) -> Terrain:
    return _build(spec)


def _build(spec: str) -> Terrain:
    kind, values = spec_values(spec)
    if kind == "flat":
        return FlatGround(values["height"])
    if kind == "slope":
        return Slope(values["angle"], values["angle_y"])
    if kind == "steps":
        return Blocks.staircase(
            step_height=values["height"],
            step_depth=values["depth"],
            n_steps=values["n"],
            start_x=values["start"],
            width=values["width"],
            bevel=values["bevel"],
        )
    if kind == "bumps":
        return HeightField.random(
            amplitude=values["amplitude"],
            wavelength=values["wavelength"],
            x_range=_FIELD_X,
            y_range=_FIELD_Y,
            spacing=_FIELD_SPACING,
            seed=values["seed"],
        )
    path = values["path"]
    heights = load_height_file(path)
    try:
        return HeightField(heights, values["spacing"], origin=(values["origin_x"], values["origin_y"]))
    except InvalidInputError as error:  # NaN heights: name the file
        raise type(error)(f"terrain height field {path!r}: {error}") from None
