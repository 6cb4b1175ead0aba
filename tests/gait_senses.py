"""Constructed senses for the feedback gait generators' tests (a helper module, no tests)."""

from __future__ import annotations

import numpy as np

import stickinsect.insect as insect
from stickinsect.control.gait.sensed import Sensed

ROBOT = insect.load()
WIDTH, BODY_HEIGHT = 14e-3, 8e-3


def constructed(
    stroke, in_contact=None, obstructed=None, time: float = 0.0, centre_of_mass=(0.0, 0.0, 0.0), height=None
) -> Sensed:
    """Senses of feet at forward positions ``stroke`` (m, relative to the attachment points), ``height``
    above the stance line (default on it), a level body; all feet on the ground unless ``in_contact``
    says otherwise."""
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
        np.where(contact, 0.3e-3, 0.0),
        blocked,
        np.asarray(centre_of_mass, dtype=float),
        np.eye(3),
    )
