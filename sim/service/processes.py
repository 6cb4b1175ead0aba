"""The local processes a session talks to: the simulation server and a Rerun proxy.

:func:`start_server` runs ``stickinsect serve --port 0`` (as ``python -m stickinsect
serve``) and reads its URL from the first line it prints; :func:`start_rerun_proxy` runs
the ``rerun`` binary of rerun-sdk as a gRPC proxy. The notebook panel and the server's
tests both start their servers here.
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
import tempfile
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from stickinsect.errors import StickInsectError


@dataclass
class LocalService:
    """A child process serving at ``url`` (the simulation server, a Rerun proxy).

    Attributes
    ----------
    process : subprocess.Popen
    url : str
    log : Path or None
        File the process logs to, removed by :meth:`close`.
    """

    process: subprocess.Popen
    url: str
    log: Path | None = None

    def close(self, grace: float = 10.0) -> int:
        """End the process and return its exit code.

        Parameters
        ----------
        grace : float
            Seconds it may take to exit by itself (the simulation server after EXIT)
            before it is terminated; 0 terminates it at once (the Rerun proxy).
        """
        try:
            code = self.process.wait(timeout=grace)
        except subprocess.TimeoutExpired:
            self.process.terminate()
            code = self.process.wait(timeout=10.0)
        if self.process.stdout is not None:
            self.process.stdout.close()
        if self.log is not None:
            self.log.unlink(missing_ok=True)
        return code

    def exit(self, grace: float = 20.0) -> int:
        """Send EXIT if the server still runs (else terminate it), then :meth:`close`."""
        from stickinsect.sim.service.client import SimulationClient

        if self.process.poll() is None:
            try:
                with SimulationClient(self.url, timeout=5.0) as client:
                    client.exit()
            except (OSError, StickInsectError):
                self.process.terminate()
        return self.close(grace)


def start_server(
    connect_url: str | None = None,
    save_path: str | Path | None = None,
    time_interval: float | None = None,
    arguments: Sequence[str] = (),
) -> LocalService:
    """Start ``stickinsect serve`` on a free loopback port.

    Parameters
    ----------
    connect_url : str, optional
        Rerun gRPC URL the server streams its runs to (its ``--connect``).
    save_path : str or Path, optional
        ``.rrd`` file the server records its runs to (its ``--save``).
    time_interval : float, optional
        Its ``--time-interval``; the server's default when None.
    arguments : sequence of str
        More of its options, e.g. ``["--data-dir", "maps", "--token", TOKEN]``.

    Returns
    -------
    LocalService
        The process and its ``ws://127.0.0.1:PORT`` URL, read from the first line it prints.

    Raises
    ------
    StickInsectError
        The first line is not ``serving ws://...`` (the process is killed).
    """
    command = [sys.executable, "-m", "stickinsect", "serve", "--port", "0"]
    if connect_url is not None:
        command += ["--connect", connect_url]
    if save_path is not None:
        command += ["--save", str(save_path)]
    if time_interval is not None:
        command += ["--time-interval", repr(float(time_interval))]
    command += list(arguments)
    process = subprocess.Popen(command, stdout=subprocess.PIPE, text=True)
    assert process.stdout is not None  # stdout=PIPE
    line = process.stdout.readline()
    if not line.startswith("serving ws://"):
        process.kill()
        process.wait()
        process.stdout.close()
        raise StickInsectError(f"the simulation server did not start (it printed {line!r})")
    return LocalService(process, line.split()[1])


def start_rerun_proxy(timeout: float = 20.0) -> LocalService:
    """Start a Rerun gRPC proxy (``rerun --serve-grpc``) on a free loopback port.

    The simulation server streams to it (:func:`start_server` with ``connect_url``) and
    any number of viewers connect to it: the embedded one, ``rerun --connect URL``.

    Returns
    -------
    LocalService
        The process and its ``rerun+http://127.0.0.1:PORT/proxy`` URL, read from its log.
    """
    import rerun_cli  # the viewer binary shipped in rerun-sdk; run it directly, not through its Python wrapper

    binary = Path(rerun_cli.__file__).parent / "rerun"
    command = [str(binary), "--serve-grpc", "--port", "0", "--bind", "127.0.0.1"]
    descriptor, name = tempfile.mkstemp(prefix="rerun-proxy-", suffix=".log")
    log = Path(name)
    with os.fdopen(descriptor, "w") as stream:
        process = subprocess.Popen(command, stdout=stream, stderr=subprocess.STDOUT)
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline and process.poll() is None:
        found = re.search(r"rerun\+http://[0-9.]+:[0-9]+/proxy", log.read_text())
        if found:
            return LocalService(process, found.group(0), log)
        time.sleep(0.05)
    process.kill()
    process.wait()
    raise StickInsectError(f"the Rerun proxy did not report its address within {timeout} s (log: {log})")


__all__ = ["LocalService", "start_rerun_proxy", "start_server"]
