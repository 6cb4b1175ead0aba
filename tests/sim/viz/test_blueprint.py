"""The default layout: the 3D view framed on the insect and tracking its body, the gait diagram,
the generator's signals and the event log."""

from __future__ import annotations

import numpy as np
import pytest

from stickinsect.sim.viz.blueprint import GAIT_DIAGRAM_WINDOW, default_blueprint
from stickinsect.sim.viz.geometry import RobotDrawing
from stickinsect.sim.viz.style import EYE_LOOK_TARGET, EYE_POSITION


def _views(container) -> list:
    """Every view of a blueprint's container tree, depth first."""
    views = []
    for part in container.contents:
        views += _views(part) if hasattr(part, "contents") and not hasattr(part, "class_identifier") else [part]
    return views


def _arrow(batch) -> list:
    return batch.as_arrow_array().to_pylist()


@pytest.fixture(scope="module")
def body_entity(stick_insect) -> str:
    return RobotDrawing(stick_insect).body_entity


@pytest.fixture(scope="module")
def views(stick_insect, body_entity):
    blueprint = default_blueprint(stick_insect.leg_names, "stick_insect", body_entity, ("pep_shift", "rule1"))
    return {view.name: view for view in _views(blueprint.root_container)}


def test_the_3d_view_opens_on_the_insect_and_tracks_its_body(views, body_entity):
    eye = views["Insect"].properties["EyeControls3D"]
    assert _arrow(eye.tracking_entity) == [body_entity] == ["/stick_insect/visual_geometries/body/body_visual"]
    position, target = np.array(_arrow(eye.position)[0]), np.array(_arrow(eye.look_target)[0])
    np.testing.assert_allclose(position, EYE_POSITION, atol=1e-7)
    np.testing.assert_allclose(target, EYE_LOOK_TARGET, atol=1e-7)
    # Close enough that the 72 mm body is not a few pixels tall: within 0.15 m of it.
    assert np.linalg.norm(position - target) < 0.15


def test_the_gait_diagram_is_a_state_timeline_of_the_gait_lanes(views):
    diagram = views["Gait diagram (stance / swing)"]
    assert diagram.class_identifier == "StateTimeline"
    assert str(diagram.origin) == "/gait"
    time_range = _arrow(diagram.properties["TimeAxis"].view_range)[0]
    before, after = GAIT_DIAGRAM_WINDOW
    assert time_range == {"start": -round(before * 1e9), "end": round(after * 1e9)}  # ns from the cursor


def test_signals_and_events_have_their_views(views):
    assert str(views["Signal pep_shift"].origin) == "/plots/signals/pep_shift"
    assert str(views["Signal rule1"].origin) == "/plots/signals/rule1"
    assert views["Events (block, stumbles)"].class_identifier == "TextLog"
    without = {view.name for view in _views(default_blueprint().root_container)}
    assert not any(name.startswith("Signal ") for name in without)
