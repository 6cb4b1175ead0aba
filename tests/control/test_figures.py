"""Tests of the chapter-2 figures (phase planes 2.2.1 / Figs. 2.3, 2.4; gaits Fig. 2.5)."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

from stickinsect.control import figures
from stickinsect.errors import InvalidInputError


def line_by_gid(fig, gid):
    for ax in fig.axes:
        for line in ax.get_lines():
            if line.get_gid() == gid:
                return line
    raise AssertionError(f"no line {gid!r}")


@pytest.mark.parametrize("r", [0.1, 0.33, 0.5, 1.0])
@pytest.mark.parametrize("kind", ["ipsilateral", "contralateral"])
def test_phase_plane_slopes_are_1_minus_r_and_minus_1_over_r(r, kind):
    """2.2.1: with constant swing speed, both-stance and both-swing segments have slope 1,
    x-leg swinging over a standing y-leg -r, the reverse -1/r."""
    from matplotlib.figure import Figure

    fig = figures.phase_plane_figure(r, kind, n_cycles=10, foot_motion="linear", steps_per_cycle=1000)
    assert isinstance(fig, Figure)
    actual = line_by_gid(fig, "actual")
    assert actual.get_linestyle() == "-" and line_by_gid(fig, "desired").get_linestyle() == ":"
    x, y = (np.asarray(a)[-4000:] for a in actual.get_data())  # the converged last 4 cycles
    dx, dy = np.diff(x), np.diff(y)
    found = set()
    for sx, sy, expected in ((-1, -1, 1.0), (1, 1, 1.0), (1, -1, -r), (-1, 1, -1 / r)):
        sel = (np.sign(dx) == sx) & (np.sign(dy) == sy) & (np.abs(dx) > 1e-9) & (np.abs(dy) > 1e-9)
        if sel.sum() < 5:
            continue
        slopes = dy[sel] / dx[sel]
        # samples spanning a lift-off or touch-down are a few; the rest are exact
        assert np.mean(np.isclose(slopes, expected, rtol=1e-3)) > 0.9, (sx, sy, expected)
        found.add(expected)
    assert {-r, -1 / r} <= found


@pytest.mark.parametrize("r", [0.1, 0.5])
def test_actual_phase_plane_converges_onto_the_desired_cycle(r):
    fig = figures.phase_plane_figure(r, "contralateral", n_cycles=10)
    x, y = (np.asarray(a)[-400:] for a in line_by_gid(fig, "actual").get_data())
    xd, yd = (np.asarray(a) for a in line_by_gid(fig, "desired").get_data())
    dist = np.min(np.hypot(x[:, None] - xd[None, :], y[:, None] - yd[None, :]), axis=1)
    assert dist.max() < 5e-3
    # while the first cycle (200 steps) is well off it: the figure shows the convergence
    x0, y0 = (np.asarray(a)[:200] for a in line_by_gid(fig, "actual").get_data())
    first = np.min(np.hypot(x0[:, None] - xd[None, :], y0[:, None] - yd[None, :]), axis=1)
    assert first.max() > 10 * dist.max()


def test_foot_position_profiles():
    theta = np.array([0.0, 0.5, 1.0, 1.5, np.nextafter(2.0, 0)])
    np.testing.assert_allclose(figures.foot_position(theta), [0.5, 0.0, -0.5, 0.0, 0.5], atol=1e-12)
    np.testing.assert_allclose(figures.foot_position(theta, L=2.0, foot_motion="linear"), [1, 0, -1, 0, 1], atol=1e-12)
    with pytest.raises(InvalidInputError):
        figures.foot_position(theta, foot_motion="square")


def test_gait_figure_bars_are_the_swings():
    r = 1 / 3
    fig = figures.gait_figure(r, n_cycles=6)
    bars = [c for ax in fig.axes for c in ax.collections if str(c.get_gid()).startswith("swing")]
    assert len(bars) == 6
    for c in bars:
        spans = c.get_paths()
        assert 5 <= len(spans) <= 7  # about one swing per cycle
    assert len([ln for ln in fig.axes[0].get_lines() if str(ln.get_gid()).startswith("position")]) == 6


def test_grids_have_one_panel_per_ratio():
    assert len(figures.phase_plane_grid("ipsilateral", n_cycles=3).axes) == 4
    assert len(figures.gait_grid((0.1, 1.0), n_cycles=3).axes) == 2
    with pytest.raises(InvalidInputError):
        figures.phase_plane_figure(0.5, "diagonal")
    with pytest.raises(InvalidInputError):
        figures.phase_plane_figure(0.5, pair=(1, 1))


def test_figures_render_to_png(tmp_path):
    fig = figures.gait_figure(0.5, n_cycles=3)
    out = tmp_path / "gait.png"
    fig.savefig(out, dpi=50)
    assert out.stat().st_size > 1000


def test_controller_modules_do_not_import_matplotlib():
    code = (
        "import sys, stickinsect.control.gait.cpg, stickinsect.control.gait.analysis, stickinsect.control.figures; "
        "print('matplotlib' in sys.modules)"
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert result.stdout.strip() == "False"
