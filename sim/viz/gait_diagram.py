"""The gait diagram's data: each leg's state per sample, and the samples where it changes.

A leg's state (:data:`~stickinsect.sim.viz.style.GAIT_STATES`) combines the foot's ground
contact with the gait generator's stance (theta < 1, (2.12)): ``stance`` (on the ground, in
stance), ``swing`` (in the air, in swing), ``held`` (on the ground while the generator swings:
a block or a late lift-off) and ``reaching`` (in the air while the generator is in stance: a
late touchdown or a search). The recording sends only the changes (``StateChange``), which
the viewer draws as bars from one change to the next.
"""

from __future__ import annotations

import numpy as np

#: Indices into ``GAIT_STATES``: stance, swing, held (the foot down while the generator swings),
#: reaching (the foot up while the generator is in stance).
STANCE, SWING, HELD, REACHING = range(4)


def gait_states(in_contact: np.ndarray, in_stance: np.ndarray) -> np.ndarray:
    """Each leg's state index per sample, shape (T, N), from contact and stance flags (T, N)."""
    contact = np.asarray(in_contact, dtype=bool)
    stance = np.asarray(in_stance, dtype=bool)
    return np.where(contact, np.where(stance, STANCE, HELD), np.where(stance, REACHING, SWING))


def changes(values: np.ndarray, previous: np.ndarray | None) -> np.ndarray:
    """Mask (T, ...) of the samples whose value differs from the sample before; the first
    sample compares with ``previous`` (the last sample already sent; None: it is a change)."""
    values = np.asarray(values)
    changed = np.empty(values.shape, dtype=bool)
    changed[1:] = values[1:] != values[:-1]
    changed[0] = True if previous is None else values[0] != previous
    return changed


def rises(values: np.ndarray, previous: np.ndarray | None) -> np.ndarray:
    """Mask (T, ...) of the samples where a value goes up: a 0/1 flag turning on, or a count
    of events growing (``previous``: the value before the first sample; None: 0)."""
    values = np.asarray(values, dtype=float)
    before = np.empty(values.shape)
    before[1:] = values[:-1]
    before[0] = 0.0 if previous is None else previous
    return values > before


__all__ = ["HELD", "REACHING", "STANCE", "SWING", "changes", "gait_states", "rises"]
