"""Constructed senses for the feedback gait generators' tests (a helper module, no tests)."""

from __future__ import annotations

import numpy as np

import stickinsect.insect as insect
from stickinsect.control.gait.sensed import Sensed

ROBOT = insect.load()
WIDTH, BODY_HEIGHT = 14e-3, 8e-3


#: The load (N) from which a constructed foot carries: 5 % of the insect's weight.
LOAD_THRESHOLD = 0.05 * ROBOT.total_mass * ROBOT.gravity_magnitude
#: A constructed foot's load on the ground: the weight shared by six feet (carrying).
FOOT_LOAD = ROBOT.total_mass * ROBOT.gravity_magnitude / 6.0


def constructed(
    stroke,
    in_contact=None,
    obstructed=None,
    time: float = 0.0,
    centre_of_mass=(0.0, 0.0, 0.0),
    height=None,
    loads=None,
) -> Sensed:
    """Senses of feet at forward positions ``stroke`` (m, relative to the attachment points), ``height``
    above the stance line (default on it), a level body; all feet on the ground unless ``in_contact``
    says otherwise, each carrying :data:`FOOT_LOAD` unless ``loads`` (N) says otherwise."""
    stroke = np.asarray(stroke, dtype=float)
    height = np.zeros(6) if height is None else np.asarray(height, dtype=float)
    attach = ROBOT.attachment_points
    feet = np.column_stack(
        (attach[:, 0] + stroke, attach[:, 1] + ROBOT.side_signs * WIDTH, attach[:, 2] - BODY_HEIGHT + height)
    )
    contact = np.ones(6, bool) if in_contact is None else np.asarray(in_contact, dtype=bool)
    blocked = np.zeros(6, bool) if obstructed is None else np.asarray(obstructed, dtype=bool)
    return Sensed(
        time,
        feet,
        stroke,
        height,
        contact,
        np.where(contact, FOOT_LOAD, 0.0) if loads is None else np.asarray(loads, dtype=float),
        blocked,
        np.asarray(centre_of_mass, dtype=float),
        np.eye(3),
        LOAD_THRESHOLD,
    )
