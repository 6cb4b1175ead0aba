"""Reaching a viewer: URLs checked, closes bounded when the viewer goes away mid-run."""

from __future__ import annotations

import socket
import time

import pytest

from stickinsect.errors import InvalidInputError
from stickinsect.sim.viz import RerunRecorder
from stickinsect.sim.viz.samples import result_arrays
from stickinsect.sim.viz.viewer import viewer_address


@pytest.mark.parametrize(
    "url, address",
    [
        ("rerun+http://127.0.0.1:9876/proxy", ("127.0.0.1", 9876)),
        ("rerun+https://viewer.example/proxy", ("viewer.example", 443)),
    ],
)
def test_viewer_address_of_a_rerun_url(url, address):
    assert viewer_address(url) == address


@pytest.mark.parametrize(
    "url", ["notaurl", "http://127.0.0.1:9876/proxy", "rerun+http://:9876/proxy", "rerun+http://127.0.0.1:99999/proxy"]
)
def test_a_malformed_url_is_refused_naming_it(url):
    with pytest.raises(InvalidInputError, match="expected a Rerun URL") as raised:
        viewer_address(url)
    assert repr(url) in str(raised.value)


def test_close_is_bounded_and_reports_a_viewer_gone_mid_run(stick_insect):
    from stickinsect.sim.service.processes import start_rerun_proxy
    from stickinsect.sim.simulation import simulate

    arrays = result_arrays(simulate(duration=0.05))
    proxy = start_rerun_proxy()
    try:
        recorder = RerunRecorder(stick_insect, connect_url=proxy.url, close_timeout=2.0, send_blueprint=False)
    finally:
        proxy.process.kill()
        proxy.close()
    for _ in range(5):
        recorder._send(arrays)
    start = time.monotonic()
    recorder.close()
    assert time.monotonic() - start < 15.0
    assert recorder.close_error is not None and proxy.url in recorder.close_error


def test_a_viewer_that_greets_and_takes_no_data_is_refused_in_bounded_time(stick_insect, mute_viewer):
    """Rerun's set_sinks waits for ever on the blueprint's flush (issue 16); the recorder
    gives it ``connect_timeout``."""
    url = mute_viewer(greeting=True)
    start = time.monotonic()
    with pytest.raises(InvalidInputError, match="accepted the connection but took no data within 1 s"):
        RerunRecorder(stick_insect, connect_url=url, connect_timeout=1.0)
    assert time.monotonic() - start < 15.0


def test_close_is_bounded_when_the_viewer_stops_reading(stick_insect, mute_viewer, tmp_path):
    """A viewer that holds the connection and reads nothing: close ends within its bound
    and names the viewer and the file beside it (whose footer Rerun may not have written:
    ``stickinsect replay`` repairs it)."""
    from stickinsect.sim.simulation import simulate

    url = mute_viewer(greeting=True)
    recorder = RerunRecorder(
        stick_insect, connect_url=url, save_path=tmp_path / "run.rrd", close_timeout=1.0, send_blueprint=False
    )
    arrays = result_arrays(simulate(duration=0.2))
    for _ in range(5):
        recorder._send(arrays)
    start = time.monotonic()
    recorder.close()
    assert time.monotonic() - start < 15.0
    assert recorder.close_error is not None and url in recorder.close_error
    assert "stickinsect replay" in recorder.close_error


def _free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


def _outward_address() -> str | None:
    """This machine's address on its default route (no packet is sent), or None."""
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as probe:
        try:
            probe.connect(("10.255.255.255", 9))
        except OSError:
            return None
        address = probe.getsockname()[0]
    return None if address.startswith("127.") or address == "0.0.0.0" else address


def test_serve_web_offers_the_recording_on_loopback_only(stick_insect):
    """The recording's gRPC server answers on 127.0.0.1 and refuses this machine's outward
    address (issue 16); the binds are stated for the user."""
    outward = _outward_address()
    if outward is None:
        pytest.skip("no address besides loopback to test against")
    grpc_port, web_port = _free_port(), _free_port()
    recorder = RerunRecorder(stick_insect, {}, serve_web=True, grpc_port=grpc_port, web_port=web_port)
    try:
        assert f"127.0.0.1:{grpc_port} (loopback only)" in recorder.web_binds
        socket.create_connection(("127.0.0.1", grpc_port), timeout=2.0).close()
        with pytest.raises(OSError):
            socket.create_connection((outward, grpc_port), timeout=2.0).close()
    finally:
        recorder.close()
