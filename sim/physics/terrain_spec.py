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

Lengths in metres, angles in radians.
"""

from __future__ import annotations

from collections.abc import Callable
from functools import lru_cache
from pathlib import Path
from typing import Any

import numpy as np

from stickinsect.insect.errors import InvalidInputError, ModelFileError
from stickinsect.sim.physics.blocks import Blocks
from stickinsect.sim.physics.ground import FlatGround, Slope, Terrain
from stickinsect.sim.physics.heightfield import HeightField

_KINDS = ("flat", "slope", "steps", "bumps", "heightfield")
#: Extent of generated height fields (m): a 10 s walk at r = 1 covers about 0.25 m.
_FIELD_X = (-0.05, 0.45)
_FIELD_Y = (-0.1, 0.1)
_FIELD_SPACING = 1e-3


def parse_spec(spec: str) -> tuple[str, dict[str, str]]:
    """``"kind:key=value,..."`` as (kind, {key: value}).

    Raises
    ------
    InvalidInputError
        Not a string, an unknown kind, or an option without ``=``.
    """
    if not isinstance(spec, str):
        raise InvalidInputError(f"terrain spec must be a string, got {spec!r}")
    kind, _, rest = spec.strip().partition(":")
    if kind not in _KINDS:
        raise InvalidInputError(f"terrain kind must be one of {_KINDS}, got {kind!r} in {spec!r}")
    options: dict[str, str] = {}
    for item in filter(None, (part.strip() for part in rest.split(","))):
        key, equals, value = item.partition("=")
        if not equals or not key:
            raise InvalidInputError(f"terrain option {item!r} in {spec!r} is not key=value")
        options[key.strip()] = value.strip()
    return kind, options


def _take(
    options: dict[str, str], spec: str, name: str, default: float | None = None, kind: Callable[[str], Any] = float
) -> Any:
    if name not in options:
        if default is None:
            raise InvalidInputError(f"terrain spec {spec!r} needs {name}=...")
        return default
    text = options.pop(name)
    try:
        return kind(text)
    except ValueError:
        raise InvalidInputError(f"terrain option {name}={text!r} in {spec!r} is not a {kind.__name__}") from None


def terrain_from_spec(spec: str) -> Terrain:
    """The :class:`stickinsect.sim.physics.ground.Terrain` a spec names (see the module docstring).

    Terrains do not change once built, so a generated one is built once per spec and
    shared (a ``bumps`` field takes about 30 ms, and every configuration checks its
    spec); a ``heightfield`` file is read at every call, as it may have changed.

    Raises
    ------
    InvalidInputError
        A malformed spec, a missing or unknown option, or a bad value (the terrain
        classes check ranges and name the value).
    ModelFileError
        ``heightfield`` names a file that cannot be read as a numpy array.
    """
    kind, _ = parse_spec(spec)
    return _build(spec) if kind == "heightfield" else _generated(spec)


@lru_cache(maxsize=16)
def _generated(spec: str) -> Terrain:
    return _build(spec)


def _build(spec: str) -> Terrain:
    kind, options = parse_spec(spec)
    if kind == "flat":
        terrain: Terrain = FlatGround(_take(options, spec, "height", 0.0))
    elif kind == "slope":
        terrain = Slope(_take(options, spec, "angle"), _take(options, spec, "angle_y", 0.0))
    elif kind == "steps":
        terrain = Blocks.staircase(
            step_height=_take(options, spec, "height"),
            step_depth=_take(options, spec, "depth"),
            n_steps=_take(options, spec, "n", 3, int),
            start_x=_take(options, spec, "start", 0.025),
            width=_take(options, spec, "width", 0.1),
            bevel=_take(options, spec, "bevel", 2e-4),
        )
    elif kind == "bumps":
        seed = _take(options, spec, "seed", 0, int)
        if seed < 0:
            raise InvalidInputError(f"terrain option seed={seed} in {spec!r} must be >= 0")
        terrain = HeightField.random(
            amplitude=_take(options, spec, "amplitude"),
            wavelength=_take(options, spec, "wavelength", 0.02),
            x_range=_FIELD_X,
            y_range=_FIELD_Y,
            spacing=_FIELD_SPACING,
            seed=seed,
        )
    else:
        path = Path(options.pop("path", ""))
        try:
            heights = np.load(path, allow_pickle=False)
        except (OSError, ValueError, EOFError) as error:  # EOFError: an empty or truncated file
            raise ModelFileError(
                f"terrain height field {str(path)!r} cannot be read: {error or 'empty file'}"
            ) from None
        if not isinstance(heights, np.ndarray):  # an .npz archive
            raise ModelFileError(f"terrain height field {str(path)!r} is not a .npy array")
        spacing = _take(options, spec, "spacing")
        origin = (_take(options, spec, "origin_x", 0.0), _take(options, spec, "origin_y", 0.0))
        try:
            terrain = HeightField(heights, spacing, origin=origin)
        except InvalidInputError as error:  # a wrong shape, NaN heights: name the file
            raise type(error)(f"terrain height field {str(path)!r}: {error}") from None
    if options:
        raise InvalidInputError(f"terrain spec {spec!r} has unknown option(s) {sorted(options)}")
    return terrain
