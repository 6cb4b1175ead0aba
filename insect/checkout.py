"""A room of the package imported under its bare folder name from a checkout.

The repository's root is the package ``stickinsect`` (``pyproject.toml``), so Python
started in that root finds the folders ``control/``, ``insect/`` and ``sim/`` as top-level
packages, ahead of the PyPI projects of those names (python-control's ``control``). Each
room refuses such an import (:func:`bare_import_error`) with the two ways out, rather than
half-working as a second copy of ``stickinsect.<room>``.
"""


def bare_import_error(name: str) -> ImportError:
    """The error a room imported as ``name`` (its ``__name__``, not ``stickinsect.<room>``)
    raises: naming the folder, ``stickinsect.<room>`` and ``python -P``."""
    return ImportError(
        f"{name!r} here is stickinsect's {name}/ folder, found because Python was started in the "
        f"repository's root: import stickinsect.{name}, or start Python with -P (python -P, or "
        f"PYTHONSAFEPATH=1) to leave the root off sys.path and import the installed {name!r}"
    )


__all__ = ["bare_import_error"]
