"""The leg pairs of the phase-plane diagrams (Figs 4.12-4.17), both sides, by leg name.

Ipsilateral pairs are neighbours on one side (front-middle, middle-hind), contralateral
ones the two legs of a segment. The recorder, its blueprint and the figures read these.
"""

from __future__ import annotations

from collections.abc import Sequence

from stickinsect.insect import parameters


def _by_name(pairs: tuple[tuple[int, int], ...]) -> tuple[tuple[str, str], ...]:
    """Thesis pairs (i, j) of phi_ij (1-based legs) as (leg j, leg i) names: front leg first."""
    return tuple((parameters.LEG_NAMES[j - 1], parameters.LEG_NAMES[i - 1]) for i, j in pairs)


#: Neighbouring legs on the same side, left then right (Figs 4.12-4.14), from
#: :data:`stickinsect.insect.parameters.IPSILATERAL_PAIRS`.
IPSILATERAL_PAIRS: tuple[tuple[str, str], ...] = _by_name(parameters.IPSILATERAL_PAIRS)
#: The two legs of each segment (Figs 4.15-4.17).
CONTRALATERAL_PAIRS: tuple[tuple[str, str], ...] = _by_name(parameters.CONTRALATERAL_PAIRS)
#: Pairs by kind, the names the diagrams use.
PHASE_PLANE_PAIRS: dict[str, tuple[tuple[str, str], ...]] = {
    "ipsilateral": IPSILATERAL_PAIRS,
    "contralateral": CONTRALATERAL_PAIRS,
}


def pair_indices(kind: str, leg_names: Sequence[str]) -> list[tuple[int, int]]:
    """The pairs of ``kind`` whose legs the robot has, as indices into ``leg_names``."""
    index = {name: k for k, name in enumerate(leg_names)}
    return [(index[a], index[b]) for a, b in PHASE_PLANE_PAIRS[kind] if a in index and b in index]


__all__ = ["CONTRALATERAL_PAIRS", "IPSILATERAL_PAIRS", "PHASE_PLANE_PAIRS", "pair_indices"]
