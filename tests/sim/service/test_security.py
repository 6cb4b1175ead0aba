"""The server's security model (docs/server.md, Security): client-named files only from
the data directory, a token off loopback, and the Origin allow-list."""

from __future__ import annotations

import json
import time

import pytest
from websockets.exceptions import InvalidStatus
from websockets.sync.client import connect

from stickinsect.errors import InvalidInputError
from stickinsect.sim.service.access import TOKEN_ENVIRONMENT, access_policy, is_loopback
from stickinsect.sim.service.client import SimulationClient
from stickinsect.sim.service.data_files import DataDirectory, served_terrain
from stickinsect.sim.service.processes import start_server
from stickinsect.sim.service.protocol import encode
from stickinsect.sim.service.server import SimulationServer

TOKEN = "a-test-token-0123456789"
LAB_ORIGIN = "https://lab.example.org"


# ----------------------------------------------------------------------------- data directory
def test_heightfields_are_off_without_a_data_directory():
    with pytest.raises(InvalidInputError, match="--data-dir"):
        served_terrain("heightfield:path=/etc/passwd,spacing=0.001", None)
    assert served_terrain("bumps:amplitude=0.001", None) == "bumps:amplitude=0.001"


def test_files_inside_the_data_directory_are_served(data_dir):
    directory = DataDirectory(data_dir)
    spec = served_terrain("heightfield:path=flat.npy,spacing=0.001", directory)
    assert spec == f"heightfield:path={data_dir / 'flat.npy'},spacing=0.001"
    assert directory.resolve("link_in.npy") == data_dir / "flat.npy"


@pytest.mark.parametrize(
    "name",
    [
        "",
        "/etc/passwd",
        "../outside.npy",
        "link_out.npy",
        "notes.txt",
        "empty.npy",
        "missing.npy",
        "fifo.npy",
        ".",
        "maps/../../outside.npy",
        "/dev/zero",
        "flat\0.npy",  # issue 26, D9: was an InternalError
    ],
)
def test_anything_else_is_refused_with_one_message(data_dir, name):
    start = time.monotonic()
    with pytest.raises(InvalidInputError) as refusal:
        DataDirectory(data_dir).resolve(name)
    assert time.monotonic() - start < 1.0  # a FIFO is never opened
    assert str(refusal.value) == (
        f"terrain file {name!r} is not a readable .npy file in the server's data directory (give a path relative to it)"
    )


def test_a_state_naming_a_server_file_is_refused_and_changes_nothing(data_dir):
    server = SimulationServer(data_directory=DataDirectory(data_dir))
    for path, ok in [("/etc/passwd", False), ("/etc/shadow", False), ("fifo.npy", False), ("flat.npy", True)]:
        message = {"tag": 1, "command": "STATE", "parameters": {"terrain": f"heightfield:path={path},spacing=0.001"}}
        reply, _ = server.handle_message(json.dumps(message))
        assert reply["ok"] is ok, reply
        if not ok:
            assert reply["error"]["type"] == "InvalidInputError"
            assert reply["error"]["message"].startswith(f"terrain file {path!r} is not a readable .npy file")
    assert reply["parameters"]["terrain"] == "heightfield:path=flat.npy,spacing=0.001"

    unserved = SimulationServer()
    reply, _ = unserved.handle_message(
        json.dumps(
            {"tag": 1, "command": "STATE", "parameters": {"terrain": "heightfield:path=/etc/passwd,spacing=0.001"}}
        )
    )
    assert reply["error"]["type"] == "InvalidInputError" and "passwd" not in reply["error"]["message"]
    assert unserved.simulation.config.terrain == "flat"


# ----------------------------------------------------------------------------- binding and token
@pytest.mark.parametrize(
    "host, loopback",
    [
        ("127.0.0.1", True),
        ("127.1.2.3", True),
        ("::1", True),
        ("localhost", True),
        ("0.0.0.0", False),
        ("::", False),
        ("192.168.1.5", False),
        ("crunching-host", False),
    ],
)
def test_a_host_off_loopback_requires_a_token(host, loopback, monkeypatch):
    monkeypatch.delenv(TOKEN_ENVIRONMENT, raising=False)
    assert is_loopback(host) is loopback
    if loopback:
        assert access_policy(host).token is None
    else:
        with pytest.raises(InvalidInputError, match="--token"):
            access_policy(host)
        assert access_policy(host, token=TOKEN).token == TOKEN
        monkeypatch.setenv(TOKEN_ENVIRONMENT, TOKEN)
        assert access_policy(host).token == TOKEN


@pytest.fixture(scope="module")
def guarded_url():
    """A server with a token and one more allowed origin."""
    service = start_server(arguments=["--token", TOKEN, "--allow-origin", LAB_ORIGIN])
    yield service.url
    with SimulationClient(service.url, timeout=10.0, token=TOKEN) as client:
        client.exit()
    assert service.close() == 0


@pytest.mark.parametrize("token", [None, "", "wrong", TOKEN + "x", TOKEN[:-1]])
def test_connections_without_the_token_are_refused(guarded_url, token, monkeypatch):
    monkeypatch.delenv(TOKEN_ENVIRONMENT, raising=False)
    with pytest.raises(ConnectionRefusedError, match="HTTP 401"):
        SimulationClient(guarded_url, timeout=5.0, token=token)


def test_the_token_opens_the_connection_by_header_environment_or_query(guarded_url, monkeypatch):
    with SimulationClient(guarded_url, timeout=10.0, token=TOKEN) as client:
        assert client.reset().time == 0.0
    monkeypatch.setenv(TOKEN_ENVIRONMENT, TOKEN)
    with SimulationClient(guarded_url, timeout=10.0) as client:
        assert client.state().command == "STATE"
    with connect(f"{guarded_url}/?token={TOKEN}", open_timeout=5.0) as websocket:
        websocket.send(json.dumps({"tag": 1, "command": "STATE"}))
        assert json.loads(websocket.recv(timeout=10))["ok"] is True


@pytest.mark.parametrize(
    "origin, allowed",
    [
        ("http://localhost:8888", True),
        ("http://127.0.0.1", True),
        ("https://[::1]:443", True),
        (LAB_ORIGIN, True),
        ("http://evil.example", False),
        ("null", False),
        ("http://localhost.evil.example", False),
        ("https://lab.example.org.evil.example", False),
    ],
)
def test_origins_are_checked_against_the_allow_list(guarded_url, origin, allowed):
    url = f"{guarded_url}/?token={TOKEN}"
    if allowed:
        with connect(url, origin=origin, open_timeout=5.0):
            pass
    else:
        with pytest.raises(InvalidStatus) as refusal:
            connect(url, origin=origin, open_timeout=5.0)
        assert refusal.value.response.status_code == 403


def test_an_accepted_file_is_shown_by_the_name_the_client_gave(data_dir):
    """Issue 26, D9: the reply echoed the real absolute path behind the data directory (and
    its links), which told a client the server's file layout; it echoes the client's name."""
    server = SimulationServer(data_directory=DataDirectory(data_dir))
    message = {"tag": 1, "command": "STATE", "parameters": {"terrain": "heightfield:path=link_in.npy,spacing=0.001"}}
    reply, _ = server.handle_message(json.dumps(message))
    assert reply["parameters"]["terrain"] == "heightfield:path=link_in.npy,spacing=0.001"
    assert str(data_dir) not in encode(reply)
    assert server.simulation.config.terrain == f"heightfield:path={data_dir / 'flat.npy'},spacing=0.001"


def test_a_nul_byte_in_a_path_is_refused_at_the_server(data_dir):
    server = SimulationServer(data_directory=DataDirectory(data_dir))
    message = {"tag": 1, "command": "STATE", "parameters": {"terrain": "heightfield:path=fl\u0000at.npy,spacing=0.001"}}
    reply, _ = server.handle_message(json.dumps(message))
    assert reply["error"]["type"] == "InvalidInputError"
    assert "is not a readable .npy file in the server's data directory" in reply["error"]["message"]
