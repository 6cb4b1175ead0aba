"""Where the robot description files live, in a checkout and in an installed wheel."""

from __future__ import annotations

from pathlib import Path

from stickinsect.errors import ModelFileError

STICK_INSECT_URDF_NAME = "stick_insect.urdf"

#: example-robot-data URDFs of quadrupeds, relative to its ``robots`` folder, with the
#: foot frames in the order front-left, front-right, hind-left, hind-right.
QUADRUPEDS: dict[str, tuple[str, tuple[str, ...]]] = {
    "solo12": (
        "solo_description/robots/solo12.urdf",
        ("FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"),
    ),
    "anymal": (
        "anymal_b_simple_description/robots/anymal.urdf",
        ("LF_FOOT", "RF_FOOT", "LH_FOOT", "RH_FOOT"),
    ),
}


def urdf_directory() -> Path:
    """The folder that holds ``stick_insect.urdf``: the repository's ``urdf/``, which is
    ``stickinsect/urdf/`` beside ``stickinsect/insect/`` in a checkout, an editable
    install and a wheel alike (``pyproject.toml`` installs it as package data)."""
    return Path(__file__).resolve().parent.parent / "urdf"


def stick_insect_urdf() -> Path:
    """Path of the stick insect's URDF, ``urdf/stick_insect.urdf``."""
    return urdf_directory() / STICK_INSECT_URDF_NAME


def example_robot_urdf(name: str) -> Path:
    """Path of a quadruped URDF shipped by example-robot-data (6.x ships no loader module).

    Raises
    ------
    ModelFileError
        If the robot is unknown or the package's files cannot be found.
    """
    if name not in QUADRUPEDS:
        raise ModelFileError(f"unknown example robot {name!r}; known: {sorted(QUADRUPEDS)}")
    from importlib import metadata

    relative = QUADRUPEDS[name][0]
    try:
        files = metadata.files("example-robot-data") or []
    except metadata.PackageNotFoundError as error:
        raise ModelFileError("example-robot-data is not installed") from error
    for file in files:
        if file.as_posix().endswith("robots/" + relative):
            return Path(str(file.locate())).resolve()
    raise ModelFileError(f"example-robot-data ships no file ending in robots/{relative}")
