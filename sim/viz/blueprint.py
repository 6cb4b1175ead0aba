"""The recording's default layout in the Rerun viewer (a blueprint)."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from stickinsect.sim.viz.pairs import PHASE_PLANE_PAIRS
from stickinsect.sim.viz.style import EYE_LOOK_TARGET, EYE_POSITION, PHASE_PLANE_EXTENT

#: Characters of a view's title that a cell of a 2-column grid in the tabs shows in a window 1600
#: pixels wide (about: the font is proportional; measured in the web viewer, where longer titles
#: were cut off, as "L1 vs L" once was).
GRID_TITLE_CHARACTERS = 35
#: Seconds of the run the gait diagram shows: this much before the time cursor, a little after.
GAIT_DIAGRAM_WINDOW = (4.0, 0.5)


def default_blueprint(
    leg_names: Sequence[str] = ("L1", "L2", "L3", "R1", "R2", "R3"),
    robot_name: str = "stick_insect",
    body_entity: str = "/stick_insect/visual_geometries/body/body_visual",
    signal_names: Sequence[str] = (),
    events: bool = False,
) -> Any:  # rerun.blueprint.Blueprint
    """The default layout: the 3D view over the gait diagram left, tabs right (coordination,
    body, feet, phase planes, legs, gait, slip and push, configuration).

    The 3D view opens on the insect (``stickinsect.sim.viz.style.EYE_POSITION``) and
    its eye tracks ``body_entity``, the body's visual (``RobotDrawing.body_entity``: an entity
    drawn in the body's frame; its parent entity has none and stays at the origin). The gait
    diagram is a state timeline, one lane per leg (``/gait/<leg>``) and one for a block (``/gait/block``), of the last
    :data:`GAIT_DIAGRAM_WINDOW` seconds. ``signal_names``: the gait generator's signals
    (``/plots/signals/<name>``), one time series each in the Coordination tab, above the
    event log (``/events``) if ``events`` (the run can have some: a block, a generator's stumble
    signal; an empty log took half the tab).

    The plots show no legend (drawn over the curves, it hid them): their names say which
    series is which (hovering a curve names it too). The phase planes are two columns of
    square views, each titled with its axes' legs.
    """
    import rerun.blueprint as rrb

    legs = list(leg_names)
    view3d = rrb.Spatial3DView(
        name="Insect",
        origin="/",
        contents=["+ /world/**", "+ /transforms/**", "+ /tf_static", f"+ /{robot_name}/**"],
        line_grid=rrb.LineGrid3D(visible=True, spacing=0.01),
        eye_controls=rrb.EyeControls3D(
            position=EYE_POSITION,
            look_target=EYE_LOOK_TARGET,
            eye_up=(0.0, 0.0, 1.0),
            tracking_entity=body_entity,
        ),
    )
    before, after = GAIT_DIAGRAM_WINDOW
    diagram = rrb.StateTimelineView(
        name="Gait diagram (stance / swing)",
        origin="/gait",
        time_view=rrb.TimeAxis(view_range=_cursor_window(before, after)),
    )

    def plane(kind: str, a: str, b: str) -> Any:
        return rrb.Spatial2DView(
            name=f"{a} (x) vs {b} (y)",
            origin=f"/phase_planes/{kind}/{a}_{b}",
            visual_bounds=rrb.VisualBounds2D(
                x_range=[-PHASE_PLANE_EXTENT, PHASE_PLANE_EXTENT], y_range=[-PHASE_PLANE_EXTENT, PHASE_PLANE_EXTENT]
            ),
        )

    ipsi, contra = (
        [plane(kind, a, b) for a, b in PHASE_PLANE_PAIRS[kind] if a in legs and b in legs]
        for kind in ("ipsilateral", "contralateral")
    )
    planes = rrb.Tabs(
        rrb.Grid(*ipsi, grid_columns=2, name="Ipsilateral (4.12-4.14)"),
        rrb.Grid(*contra, grid_columns=2, name="Contralateral (4.15-4.17)"),
        name="Phase planes",
    )
    body = rrb.Vertical(
        _plot("Body height (mm): actual blue, desired grey", "/plots/body/height"),
        _plot("Yaw red, pitch green, roll blue (deg)", "/plots/body/euler"),
        name="Body (4.18-4.20)",
    )
    feet = rrb.Vertical(
        *[_plot(f"{leg} forward (mm): actual, desired grey", f"/plots/feet/forward/{leg}") for leg in legs],
        name="Feet (4.8-4.10)",
    )
    # A grid cell's title shows about GRID_TITLE_CHARACTERS characters in a 1600-pixel window.
    joints = rrb.Grid(
        *[_plot(f"{leg} (deg): 1 red, 2 green, 3 blue", f"/plots/joints/{leg}") for leg in legs],
        grid_columns=2,
        name="Legs",
    )
    log = [rrb.TextLogView(name="Events (block, stumbles)", origin="/events")] if events else []
    plots = [_plot(f"Signal {name} (legs' colours)", f"/plots/signals/{name}") for name in signal_names]
    plots.append(_plot("CPG phases (legs' colours, as in the gait diagram)", "/plots/cpg/phase"))
    coordination = rrb.Vertical(
        *plots,
        *log,
        # The log's rows are a few lines: a quarter of the tab, however many plots share the rest.
        row_shares=[3] * len(plots) + [len(plots)] * len(log),
        name="Coordination",
    )
    gait = rrb.Vertical(
        rrb.Grid(
            *[_plot(f"{leg} in contact, in stance grey (0/1)", f"/plots/gait/{leg}") for leg in legs],
            grid_columns=2,
        ),
        name="Gait",
    )
    disturbances = rrb.Vertical(
        _plot("Sliding feet", "/plots/slipping_feet"),
        _plot("Push (mN)", "/plots/push_force"),
        name="Slip / push",
    )
    config = rrb.TextDocumentView(name="Configuration", origin="/config")
    return rrb.Blueprint(
        rrb.Horizontal(
            rrb.Vertical(view3d, diagram, row_shares=[3, 2]),
            rrb.Tabs(coordination, body, feet, planes, joints, gait, disturbances, config),
            column_shares=[3, 2],
        ),
        # The views get the window: the blueprint and selection panels start folded.
        rrb.BlueprintPanel(state="collapsed"),
        rrb.SelectionPanel(state="collapsed"),
        rrb.TimePanel(state="collapsed"),
    )


def _plot(name: str, origin: str) -> Any:  # rerun.blueprint.TimeSeriesView
    """A time series view without a legend (its name says which series is which)."""
    import rerun.blueprint as rrb

    return rrb.TimeSeriesView(name=name, origin=origin, plot_legend=rrb.PlotLegend(visible=False))


def _cursor_window(before: float, after: float) -> Any:  # rerun.TimeRange
    """The time-axis range from ``before`` seconds before the time cursor to ``after`` after it."""
    import rerun as rr

    return rr.TimeRange(
        start=rr.TimeRangeBoundary.cursor_relative(seconds=-before),
        end=rr.TimeRangeBoundary.cursor_relative(seconds=after),
    )


__all__ = ["GAIT_DIAGRAM_WINDOW", "GRID_TITLE_CHARACTERS", "default_blueprint"]
