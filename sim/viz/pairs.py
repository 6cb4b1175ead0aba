"""The leg pairs of the phase-plane diagrams (Figs 4.12-4.17), both sides, by leg name.

Ipsilateral pairs are neighbours on one side (front-middle, middle-hind), contralateral
ones the two legs of a segment. The recorder, its blueprint and the figures read these.
"""

from __future__ import annotations

from typing import Sequence

#: Neighbouring legs on the same side, left then right (Figs 4.12-4.14).
IPSILATERAL_PAIRS: tuple[tuple[str, str], ...] = (("L1", "L2"), ("L2", "L3"), ("R1", "R2"), ("R2", "R3"))
#: The two legs of each segment (Figs 4.15-4.17).
CONTRALATERAL_PAIRS: tuple[tuple[str, str], ...] = (("L1", "R1"), ("L2", "R2"), ("L3", "R3"))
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
