"""The recording's default layout in the Rerun viewer (a blueprint)."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from stickinsect.sim.viz.pairs import PHASE_PLANE_PAIRS


def default_blueprint(
    leg_names: Sequence[str] = ("L1", "L2", "L3", "R1", "R2", "R3"), robot_name: str = "stick_insect"
) -> Any:  # rerun.blueprint.Blueprint
    """The default layout: 3D view and phase planes left, tabs of time series right
    (body, feet, legs, gait, slip and push, configuration)."""
    import rerun.blueprint as rrb

    legs = list(leg_names)
    view3d = rrb.Spatial3DView(
        name="Insect",
        origin="/",
        contents=["+ /world/**", "+ /transforms/**", "+ /tf_static", f"+ /{robot_name}/**"],
        line_grid=rrb.LineGrid3D(visible=True, spacing=0.01),
    )

    def plane(kind: str, a: str, b: str) -> Any:
        return rrb.Spatial2DView(
            name=f"{a} vs {b}",
            origin=f"/phase_planes/{kind}/{a}_{b}",
            visual_bounds=rrb.VisualBounds2D(x_range=[-8.0, 8.0], y_range=[-8.0, 8.0]),
        )

    ipsi, contra = (
        [plane(kind, a, b) for a, b in PHASE_PLANE_PAIRS[kind] if a in legs and b in legs]
        for kind in ("ipsilateral", "contralateral")
    )
    planes = rrb.Tabs(
        rrb.Horizontal(*ipsi, name="Ipsilateral (4.12-4.14)"),
        rrb.Horizontal(*contra, name="Contralateral (4.15-4.17)"),
    )
    body = rrb.Vertical(
        rrb.TimeSeriesView(name="Body height (mm)", origin="/plots/body/height"),
        rrb.TimeSeriesView(name="Yaw, pitch, roll (deg)", origin="/plots/body/euler"),
        name="Body (4.18-4.20)",
    )
    feet = rrb.Vertical(
        *[rrb.TimeSeriesView(name=f"{leg} forward (mm)", origin=f"/plots/feet/forward/{leg}") for leg in legs],
        name="Feet (4.8-4.10)",
    )
    joints = rrb.Grid(
        *[rrb.TimeSeriesView(name=f"{leg} joints (deg)", origin=f"/plots/joints/{leg}") for leg in legs],
        grid_columns=2,
        name="Legs",
    )
    gait = rrb.Vertical(
        rrb.Grid(
            *[rrb.TimeSeriesView(name=f"{leg} contact / stance", origin=f"/plots/gait/{leg}") for leg in legs],
            grid_columns=2,
        ),
        rrb.TimeSeriesView(name="CPG phases", origin="/plots/cpg/phase"),
        name="Gait",
    )
    disturbances = rrb.Vertical(
        rrb.TimeSeriesView(name="Sliding feet", origin="/plots/slipping_feet"),
        rrb.TimeSeriesView(name="Push (mN)", origin="/plots/push_force"),
        name="Slip / push",
    )
    config = rrb.TextDocumentView(name="Configuration", origin="/config")
    return rrb.Blueprint(
        rrb.Horizontal(
            rrb.Vertical(view3d, planes, row_shares=[3, 2]),
            rrb.Tabs(body, feet, joints, gait, disturbances, config),
            column_shares=[3, 2],
        ),
        collapse_panels=False,
    )



__all__ = ["default_blueprint"]
