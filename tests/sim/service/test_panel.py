"""The control panel (sim.service.panel) driven from Python against a real server process.

Widgets are set and buttons clicked as a user would (``slider.value = ...``,
``button.click()``); :meth:`ControlPanel.poll` stands in for the notebook's timer, so
every test is deterministic without an event loop. The simulation's state is checked
through the client, i.e. on the server.
"""

from __future__ import annotations

import asyncio
import math
import sys
import time

import numpy as np
import pytest

from stickinsect.sim.service.client import ServerError, SimulationClient
from stickinsect.sim.service.panel import ControlPanel, graphics_section
from stickinsect.sim.service.panel_fields import default_settings, degrees_of_freedom
from stickinsect.sim.service.processes import start_rerun_proxy, start_server

RUN = 0.2  # seconds of simulated time in a short run (about 1 s of wall time)


@pytest.fixture(scope="module")
def server():
    """One simulation server process on a free loopback port for the whole module."""
    service = start_server()
    yield service
    with SimulationClient(service.url) as client:
        client.exit()
    assert service.close() == 0


@pytest.fixture(scope="module")
def connection(server):
    client = SimulationClient(server.url)
    yield client
    client.close()


class Recorder:
    """Wraps a client and records every command sent through it (name, keywords)."""

    def __init__(self, client) -> None:
        self._client = client
        self.calls: list[tuple[str, dict]] = []

    def __getattr__(self, name):
        attribute = getattr(self._client, name)
        if name in ("reset", "sim", "stop", "state", "exit"):

            def recorded(*args, **kwargs):
                self.calls.append((name, dict(kwargs, args=args)))
                return attribute(*args, **kwargs)

            return recorded
        return attribute

    def poses_sent(self) -> int:
        return sum(1 for name, kwargs in self.calls if name == "state" and kwargs.get("state") is not None)


@pytest.fixture
def client(connection):
    """The module's client, after RESET and with the server stopped and its queue empty."""
    if connection.state().running:
        connection.stop()
    connection.reset()
    connection.state(r=1.0 / 3.0, leg_kp=1.0e4, leg_kd=100.0, method="svd", time_step=1.0e-4, time_interval=0.05)
    connection.updates()
    return Recorder(connection)


@pytest.fixture
def panel(client):
    return ControlPanel(client)


def index_of(label: str) -> int:
    return [dof.label for dof in degrees_of_freedom()].index(label)


def run_briefly(panel: ControlPanel, duration: float = RUN) -> None:
    panel.settings["duration"].value = duration
    panel.sim_button.click()
    assert panel.error is None
    assert panel.wait(timeout=60.0)


# --------------------------------------------------------------------------- Legs
def test_degrees_of_freedom_follow_the_state_and_the_model(stick_insect):
    dofs = degrees_of_freedom()
    assert [dof.index for dof in dofs] == list(range(24))
    assert [dof.label for dof in dofs[:6]] == ["body x", "body y", "body z", "yaw", "pitch", "roll"]
    assert dofs[6].label == "L1 coxa" and dofs[10].label == "L2 femur" and dofs[23].label == "R3 tibia"
    model = stick_insect.model
    np.testing.assert_allclose([dof.lower for dof in dofs[6:]], model.lowerPositionLimit[7:])
    np.testing.assert_allclose([dof.upper for dof in dofs[6:]], model.upperPositionLimit[7:])


def test_settings_come_from_the_schema_and_the_servers_constants(panel):
    from stickinsect.sim.config import SimulationConfig, field_setting
    from stickinsect.sim.service.protocol import DEFAULT_TIME_INTERVAL

    config = SimulationConfig()
    defaults = {setting.name: setting.default for setting in default_settings()}
    assert defaults == {
        "r": config.controller.r,
        "leg_kp": config.controller.leg_kp,
        "leg_kd": config.controller.leg_kd,
        "time_step": config.dt,
        "time_interval": DEFAULT_TIME_INTERVAL,
        "duration": config.duration,
    }
    assert tuple(panel.method.options) == field_setting("method").allowed()
    assert (panel.r_slider.min, panel.r_slider.max) == (0.0, 1.0)
    labels = {setting.name: setting.label for setting in default_settings()}
    assert labels["time_step"] == "time step (s)" and labels["leg_kp"] == "leg kp (1/s^2)"


def test_panel_starts_with_the_servers_state_and_settings(panel, client):
    state = client.state().state
    np.testing.assert_allclose(panel.state, state)
    z, femur = index_of("body z"), index_of("L2 femur")
    assert panel.sliders[z].value == pytest.approx(state[z] * 1e3)
    assert panel.slider("L2 femur").value == pytest.approx(math.degrees(state[femur]))
    assert panel.settings["r"].value == pytest.approx(1.0 / 3.0)
    assert panel.settings["time_interval"].value == pytest.approx(0.05)
    assert "t = 0.000 s" in panel.status.value and "stopped" in panel.status.value


def test_moving_a_slider_while_stopped_poses_the_insect(panel, client):
    before = client.state().state
    panel.slider("L2 femur").value = 50.0
    after = client.state().state
    k = index_of("L2 femur")
    assert after[k] == pytest.approx(math.radians(50.0))
    np.testing.assert_allclose(np.delete(after, k), np.delete(before, k), atol=1e-12)
    assert panel.error is None and client.poses_sent() == 1


class RefusesPoses(Recorder):
    """A client whose server refuses every pose (as it refuses one with a singular leg)."""

    def state(self, state=None, **parameters):
        if state is not None:
            raise ServerError("SingularJacobianError", "leg L1: Jacobian is singular", {})
        return self._client.state(**parameters)


def test_a_refused_pose_is_shown_and_the_slider_restored(client):
    panel = ControlPanel(RefusesPoses(client))
    before = client.state().state
    panel.slider("L1 tibia").value = 150.0
    assert panel.error == "leg L1: Jacobian is singular"
    assert "error: leg L1" in panel.status.value
    assert panel.slider("L1 tibia").value == pytest.approx(math.degrees(before[index_of("L1 tibia")]))
    np.testing.assert_allclose(client.state().state, before)


def test_reset_returns_to_the_initial_condition(panel, client):
    initial = client.state().state
    panel.slider("R1 coxa").value = 20.0
    panel.reset_button.click()
    np.testing.assert_allclose(client.state().state, initial, atol=1e-12)
    np.testing.assert_allclose(panel.state, initial, atol=1e-12)


# --------------------------------------------------------------------------- SIM, STOP
def test_sim_runs_for_the_duration_and_the_body_walks_forward(panel, client):
    x0 = client.state().state[0]
    panel.settings["r"].value = 0.5
    run_briefly(panel)
    reply = client.state()
    assert reply.time == pytest.approx(RUN)
    assert panel.time == pytest.approx(RUN) and not panel.running
    assert f"t = {RUN:.3f} s" in panel.status.value and "stopped" in panel.status.value
    assert "last run: walked" in panel.status.value
    assert panel.settings["duration"].value == RUN  # a SIM's argument, not reset by the server's replies
    # 24 mm/s at r = 1/2 for 0.2 s, less the lurch of the thesis's start pose (with the
    # default foot path 3.5 mm back in the first 50 ms at r = 1/3, where the server reset).
    assert reply.state[0] > x0 + 0.3e-3
    np.testing.assert_allclose(panel.state, reply.state)
    assert reply.raw["parameters"]["r"] == pytest.approx(0.5)
    assert panel.last_run["fell"] is False


def test_sliders_show_the_run_without_echoing_it(panel, client):
    # 2 s: on the core that is 0.1-0.5 s of wall time, so poll often enough to see the run's
    # updates while it runs (a 0.5 s run could end between two polls).
    panel.settings["duration"].value = 2.0
    panel.sim_button.click()
    seen = []
    while panel.running:
        time.sleep(0.01)
        if any(message["command"] == "UPDATE" for message in panel.poll()) and panel.running:
            seen.append(panel.time)
            assert all(slider.disabled for slider in panel.sliders)
            x = panel.slider("body x").value
            assert x == pytest.approx(panel.state[0] * 1e3)
    assert len(seen) >= 2 and seen == sorted(seen)
    assert client.poses_sent() == 0
    assert not any(slider.disabled for slider in panel.sliders)


def test_a_slider_moved_while_running_sends_nothing(panel, client):
    panel.settings["duration"].value = 2.0
    panel.sim_button.click()
    live = panel.slider("L1 tibia").value
    panel.slider("L1 tibia").value = live + 10.0
    assert "only while the simulation is stopped" in panel.error
    assert panel.slider("L1 tibia").value == pytest.approx(live)
    assert client.poses_sent() == 0 and client.state().running
    panel.stop_button.click()


def test_stop_ends_the_run_early(panel, client):
    panel.settings["duration"].value = 5.0
    panel.sim_button.click()
    time.sleep(0.3)
    panel.poll()
    panel.stop_button.click()
    assert not panel.running and panel.error is None
    assert not client.state().running
    panel.poll()  # the DONE message, sent before STOP's reply
    assert panel.last_run["stopped"] is True
    assert 0.0 < panel.time < 5.0
    assert panel.time == pytest.approx(client.state().time)
    assert "stopped" in panel.status.value


def test_live_settings_change_a_run_in_progress(panel, client):
    panel.settings["duration"].value = 2.0
    panel.sim_button.click()
    panel.r_slider.value = 0.25
    assert panel.settings["r"].value == pytest.approx(0.25)
    assert client.state().raw["parameters"]["r"] == pytest.approx(0.25)
    panel.stop_button.click()


# --------------------------------------------------------------------------- settings, errors
def test_an_out_of_range_r_is_refused_and_the_server_untouched(panel, client):
    before = client.state()
    panel.settings["r"].value = 1.5
    assert "r must be in (0, 1], got 1.5" in panel.error
    assert "error: r must be in (0, 1], got 1.5" in panel.status.value
    assert panel.settings["r"].value == pytest.approx(1.0 / 3.0)
    after = client.state()
    assert after.raw["parameters"] == before.raw["parameters"]
    np.testing.assert_allclose(after.state, before.state)
    panel.r_slider.value = 0.5  # a good value clears the error
    assert panel.error is None and client.state().raw["parameters"]["r"] == pytest.approx(0.5)


def test_method_and_gains_reach_the_server(panel, client):
    panel.method.value = "qp"
    panel.settings["leg_kp"].value = 2.0e4
    panel.settings["leg_kd"].value = 150.0
    parameters = client.state().raw["parameters"]
    assert (parameters["method"], parameters["leg_kp"], parameters["leg_kd"]) == ("qp", 2.0e4, 150.0)


def test_a_server_error_is_shown_not_raised(panel, client):
    panel.stop_button.click()  # STOP without a run: the server refuses
    assert "STOP without a run" in panel.error
    assert "error:" in panel.status.value
    panel.settings["time_step"].value = 1.0e-2  # longer than the 5 ms recording interval
    panel.sim_button.click()
    assert "record_interval" in panel.error
    assert not client.state().running and not panel.running
    assert client.state().raw["parameters"]["dt"] == pytest.approx(1.0e-4)


class FailedRun(Recorder):
    """A client that has just received the DONE of a run that failed on the server."""

    def updates(self):
        error = {"type": "SolverError", "message": "OSQP failed to solve the force distribution"}
        return [{"command": "DONE", "ok": False, "fell": False, "fall_reason": None, "metrics": {}, "error": error}]


def test_a_failed_run_is_shown_in_the_status_line(client):
    panel = ControlPanel(FailedRun(client))
    panel.poll()
    assert panel.error == "OSQP failed to solve the force distribution"
    assert "last run: failed" in panel.status_text and "error: OSQP failed" in panel.status.value
    assert not panel.running


def test_polling_from_an_event_loop(panel):
    async def drive() -> None:
        panel.start_polling(period=0.02)
        panel.settings["duration"].value = RUN
        panel.sim_button.click()
        for _ in range(500):
            await asyncio.sleep(0.02)
            if not panel.running:
                break
        panel.stop_polling()

    asyncio.run(drive())
    assert not panel.running and panel.time == pytest.approx(RUN)


# --------------------------------------------------------------------------- Graphics
def test_graphics_without_a_stream_explains_itself():
    assert "viewer_url" in graphics_section(None).value


def test_graphics_without_rerun_notebook_degrades_to_instructions(monkeypatch):
    monkeypatch.setitem(sys.modules, "rerun_notebook", None)  # import rerun_notebook fails
    url = "rerun+http://127.0.0.1:9876/proxy"
    note = graphics_section(url).value
    assert "pip install rerun-notebook==0.41.0" in note and f"rerun --connect {url}" in note


def test_graphics_embeds_the_viewer_when_rerun_notebook_is_installed():
    pytest.importorskip("rerun_notebook")
    viewer = graphics_section("rerun+http://127.0.0.1:9876/proxy")
    assert type(viewer).__name__ == "Viewer"


def test_a_rerun_proxy_starts_on_a_free_loopback_port():
    proxy = start_rerun_proxy()
    try:
        assert proxy.url.startswith("rerun+http://127.0.0.1:") and proxy.url.endswith("/proxy")
        assert proxy.process.poll() is None
    finally:
        proxy.close(grace=0)
    assert not proxy.log.exists()
