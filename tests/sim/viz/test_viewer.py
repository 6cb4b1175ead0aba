"""Reaching a viewer: URLs checked, closes bounded when the viewer goes away mid-run."""

from __future__ import annotations

import time

import pytest

from stickinsect.insect.errors import InvalidInputError
from stickinsect.sim.viz import RerunRecorder
from stickinsect.sim.viz.samples import result_arrays
from stickinsect.sim.viz.viewer import viewer_address


@pytest.mark.parametrize("url, address", [
    ("rerun+http://127.0.0.1:9876/proxy", ("127.0.0.1", 9876)),
    ("rerun+https://viewer.example/proxy", ("viewer.example", 443)),
])
def test_viewer_address_of_a_rerun_url(url, address):
    assert viewer_address(url) == address


@pytest.mark.parametrize("url", ["notaurl", "http://127.0.0.1:9876/proxy", "rerun+http://:9876/proxy",
                                 "rerun+http://127.0.0.1:99999/proxy"])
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
