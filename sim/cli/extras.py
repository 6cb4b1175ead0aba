"""Which extra of the ``stickinsect`` distribution installs a missing optional module, read
from the installed package's own metadata (its ``Requires-Dist`` lines), so that an error can
say ``pip install 'stickinsect[envs]'`` without a second list of the extras to keep in step
with ``pyproject.toml``."""

from __future__ import annotations

import importlib.metadata
import re
from collections import defaultdict

#: ``name<2,>=1.4; extra == "envs"``: the requirement's name and the extra of its marker.
_REQUIREMENT = re.compile(r"^\s*([A-Za-z0-9][A-Za-z0-9._-]*)[^;]*(?:;.*\bextra\s*==\s*['\"]([^'\"]+)['\"])?")


def _normalised(name: str) -> str:
    return re.sub(r"[-_.]+", "_", name).lower()


def extra_providing(module: str, distribution: str = "stickinsect") -> str | None:
    """The extra of ``distribution`` that installs the top-level ``module`` (a distribution of
    the same name), the smallest one when several do (``bench`` rather than ``test`` for
    mujoco); None when no extra does (a core dependency, or not installed as a distribution)."""
    try:
        requirements = importlib.metadata.metadata(distribution).get_all("Requires-Dist") or []
    except importlib.metadata.PackageNotFoundError:
        return None
    extras: dict[str, set[str]] = defaultdict(set)
    for requirement in requirements:
        match = _REQUIREMENT.match(requirement)
        if match and match.group(2):
            extras[match.group(2)].add(_normalised(match.group(1)))
    wanted = _normalised(module.split(".")[0])
    providing = [extra for extra, names in extras.items() if wanted in names]
    return min(providing, key=lambda extra: (len(extras[extra]), extra)) if providing else None


__all__ = ["extra_providing"]
