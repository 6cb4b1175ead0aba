"""The default layout: the 3D view framed on the insect and tracking its body, the gait diagram,
the generator's signals and the event log."""

from __future__ import annotations

import numpy as np
import pytest

from stickinsect.sim.viz.blueprint import GAIT_DIAGRAM_WINDOW, GRID_TITLE_CHARACTERS, default_blueprint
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
    blueprint = default_blueprint(
        stick_insect.leg_names, "stick_insect", body_entity, ("pep_shift", "rule1"), events=True
    )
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
    assert str(views["Signal pep_shift (legs' colours)"].origin) == "/plots/signals/pep_shift"
    assert str(views["Signal rule1 (legs' colours)"].origin) == "/plots/signals/rule1"
    assert views["Events (block, stumbles)"].class_identifier == "TextLog"
    without = [view.class_identifier for view in _views(default_blueprint().root_container)]
    assert "TextLog" not in without  # no events expected: no empty log
    assert len(without) == len(views) - 3  # the two signals and the log


def _container(blueprint, name: str):
    """The container called ``name`` in a blueprint's tree (depth first)."""
    stack = [blueprint.root_container]
    while stack:
        part = stack.pop()
        if getattr(part, "name", None) == name and hasattr(part, "kind"):
            return part
        stack += [child for child in getattr(part, "contents", []) if hasattr(child, "contents")]
    raise KeyError(name)


@pytest.mark.parametrize("signals", [(), ("rule1",), ("pep_shift", "rule1", "rule2", "rule3", "searching")])
def test_the_event_log_takes_a_quarter_of_its_tab(signals):
    coordination = _container(default_blueprint(signal_names=signals, events=True), "Coordination")
    assert [view.class_identifier for view in coordination.contents] == ["TimeSeries"] * (len(signals) + 1) + [
        "TextLog"
    ]
    assert coordination.row_shares[-1] / sum(coordination.row_shares) == pytest.approx(0.25)


def test_no_plot_draws_its_legend_over_the_curves(views):
    plots = [view for view in views.values() if view.class_identifier == "TimeSeries"]
    assert len(plots) == 2 + 2 + 6 + 6 + 1 + 6 + 2  # signals, body, feet, joints, CPG, gait, slip/push
    for view in plots:
        assert _arrow(view.properties["PlotLegend"].visible) == [False], view.name
    # With the legend gone, the names say which series is which.
    assert "desired grey" in views["L1 forward (mm): actual, desired grey"].name


def test_phase_planes_are_two_columns_titled_with_their_axes(views):
    blueprint = default_blueprint()
    for name, count in (("Ipsilateral (4.12-4.14)", 4), ("Contralateral (4.15-4.17)", 3)):
        grid = _container(blueprint, name)
        assert str(grid.kind) == "Grid" and grid.grid_columns == 2
        assert len(grid.contents) == count
    plane = views["L1 (x) vs L2 (y)"]
    assert str(plane.origin) == "/phase_planes/ipsilateral/L1_L2"
    assert str(views["L3 (x) vs R3 (y)"].origin) == "/phase_planes/contralateral/L3_R3"


def test_titles_in_grids_are_not_cut_off():
    """A 2-column grid's cells are narrow: their titles must fit (the phase planes' were cut
    off when four stood abreast)."""
    blueprint = default_blueprint(signal_names=("pep_shift",), events=True)
    grids = [_container(blueprint, name) for name in ("Ipsilateral (4.12-4.14)", "Contralateral (4.15-4.17)", "Legs")]
    grids.append(_container(blueprint, "Gait").contents[0])
    titles = [view.name for grid in grids for view in grid.contents]
    assert len(titles) == 4 + 3 + 6 + 6
    assert max(map(len, titles)) <= GRID_TITLE_CHARACTERS, max(titles, key=len)
