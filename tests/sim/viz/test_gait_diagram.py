"""The gait diagram's states and the changes a recording sends."""

from __future__ import annotations

import numpy as np

from stickinsect.sim.viz.gait_diagram import HELD, REACHING, STANCE, SWING, changes, gait_states, rises
from stickinsect.sim.viz.style import GAIT_STATES


def test_states_combine_contact_and_the_generators_stance():
    contact = np.array([[True, True, False, False]])
    stance = np.array([[True, False, True, False]])
    np.testing.assert_array_equal(gait_states(contact, stance), [[STANCE, HELD, REACHING, SWING]])
    assert [GAIT_STATES[s] for s in (STANCE, SWING, HELD, REACHING)] == ["stance", "swing", "held", "reaching"]


def test_changes_continue_across_chunks():
    values = np.array([[0, 1], [0, 1], [1, 1], [1, 0]])
    np.testing.assert_array_equal(changes(values, None)[:, 0], [True, False, True, False])
    np.testing.assert_array_equal(changes(values, np.array([0, 0]))[0], [False, True])
    # Split anywhere, the changes are those of the whole.
    whole = changes(values, None)
    parts = np.concatenate([changes(values[:2], None), changes(values[2:], values[1])])
    np.testing.assert_array_equal(parts, whole)


def test_rises_are_flags_turning_on_or_counts_growing():
    flags = np.array([[0.0], [1.0], [1.0], [0.0], [1.0]])
    np.testing.assert_array_equal(rises(flags, None)[:, 0], [False, True, False, False, True])
    np.testing.assert_array_equal(rises(flags[1:], np.array([1.0]))[:, 0], [False, False, False, True])
    counts = np.array([[0.0], [0.0], [1.0], [1.0], [2.0]])  # e.g. stumbles so far
    np.testing.assert_array_equal(rises(counts, None)[:, 0], [False, False, True, False, True])
