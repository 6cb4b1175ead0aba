"""A bounded protocol fuzzer: a few thousand seeded random and malformed messages against
a real server on loopback (with the data directory of ``conftest.data_dir``: a FIFO, a link out).

Every request must get exactly one reply in strict JSON, with ``ok`` and, when it fails,
a documented error type; afterwards the server must still answer a normal RESET/STATE
with the state it gave before, and its resident memory must stay bounded.
"""

from __future__ import annotations

import contextlib
import json
import random
import time

import pytest
from websockets.exceptions import ConnectionClosed
from websockets.sync.client import connect

from stickinsect.sim.config import field_settings
from stickinsect.sim.service.processes import start_server
from stickinsect.sim.service.protocol import (
    ERROR_TYPES,
    INTERNAL_ERROR,
    MAX_MESSAGE_CHARS,
    STATE_SIZE,
    TABLE_FIELDS,
)

SEED = 20261215
N_RANDOM = 3000
DOCUMENTED_TYPES = {kind.__name__ for kind in ERROR_TYPES} | {INTERNAL_ERROR}
#: Commands and how often they are sent: mostly the ones that take fields.
COMMANDS = {"STATE": 45, "SIM": 20, "RESET": 10, "STOP": 10, "EXIT": 5, "state": 4, "FLY": 3, "": 3}
PARAMETERS = sorted(field_settings()) + ["bogus"]
FIELDS = list(TABLE_FIELDS) + ["state", "parameters", "duration", "bogus"]
STRINGS = [
    "",
    "svd",
    "qp",
    "exact",
    "thesis",
    "gait",
    "flat",
    "fast",
    "\u0000",
    "\ud7ff" * 3,
    "x" * 300,
    "bumps:amplitude=0.001",
    "bumps:amplitude=0.001,seed=-1",
    "slope:angle=0.05",
    "steps:height=0.002,depth=0.02",
    "heightfield:path=/etc/passwd,spacing=0.001",
    "heightfield:path=/dev/zero,spacing=0.001",
    "heightfield:path=fifo.npy,spacing=0.001",
    "heightfield:path=../outside.npy,spacing=0.001",
    "heightfield:path=link_out.npy,spacing=0.001",
    "heightfield:path=flat.npy,spacing=0.001",
    "heightfield:path=empty.npy,spacing=0.001",
    "heightfield:path=flat.npy",
    "heightfield:",
]
#: Text that is not strict JSON or breaks a limit, spliced in for a value.
RAW_VALUES = [
    "NaN",
    "Infinity",
    "-Infinity",
    "1e999",
    "-1e400",
    "9" * 4301,
    "1" * 4300,
    "[" * 700 + "]" * 700,
    '"' + "y" * (MAX_MESSAGE_CHARS + 10) + '"',
    "1e-300",
    "5e-324",
    "1e308",
    "1e9",
    "-0",
    "tru",
    "nul",
]
#: The cases of issue 16, sent as they are.
FIXED_CASES = [
    '{"tag": ' + "[" * 600 + "]" * 600 + ', "command": "STATE"}',
    '{"tag": ' + "[" * 900 + "]" * 900 + ', "command": "STATE"}',
    '{"tag": ' + "9" * 5000 + ', "command": "STATE"}',
    '{"tag": 1, "command": "STATE", "r": NaN}',
    '{"tag": 1, "command": "STATE", "r": 1e999}',
    '{"tag": 1, "command": "SIM", "duration": 1e9}',
    '{"tag": 1, "command": "SIM", "duration": 1e308}',
    '{"tag": 1, "command": "STATE", "parameters": {"terrain": "heightfield:path=/etc/passwd,spacing=0.001"}}',
    '{"tag": 1, "command": "STATE", "parameters": {"terrain": "heightfield:path=fifo.npy,spacing=0.001"}}',
    '{"tag": 1, "command": "STATE", "parameters": {"terrain": "' + "z" * 70000 + '"}}',
    '{"tag": 1, "command": "SIM", "duration": 0.02, "time_interval": 1e-300}',
    '{"tag": 1, "command": "SIM", "duration": 0.02, "time_interval": 5e-324}',
]


def random_value(rng: random.Random, depth: int = 0):
    kind = rng.randrange(10 if depth < 3 else 7)
    if kind == 0:
        return rng.randint(-3, 3)
    if kind == 1:
        return rng.choice([-1, 1]) * 10 ** rng.randint(0, 40)
    if kind == 2:
        return rng.gauss(0.0, 1.0) * 10.0 ** rng.randint(-12, 12)
    if kind == 3:
        return rng.choice(STRINGS)
    if kind == 4:
        return rng.choice([True, False, None])
    if kind == 5:
        return rng.choice([0.5, 0.2, 1.0, 1e-4, 0.01, 5e3])
    if kind == 6:
        return "".join(chr(rng.randrange(1, 0xD7FF)) for _ in range(rng.randrange(8)))
    if kind == 7:
        return [random_value(rng, depth + 1) for _ in range(rng.choice([0, 1, 3, 6, STATE_SIZE, STATE_SIZE + 1]))]
    if kind == 8:
        return {rng.choice(PARAMETERS): random_value(rng, depth + 1) for _ in range(rng.randrange(4))}
    return [0.0, 0.0, 0.008, 0.0, 0.0, 0.0] + [rng.uniform(-3.5, 3.5) for _ in range(18)]  # a random pose


def random_message(rng: random.Random, tag: int) -> str:
    """A request: mostly well-formed envelopes with random fields, some mangled text."""
    command = rng.choices(list(COMMANDS), weights=list(COMMANDS.values()))[0]
    message: dict = {"tag": tag, "command": command}
    n_fields = rng.randrange(4) if command in ("STATE", "SIM") or rng.random() < 0.1 else 0
    for _ in range(n_fields):
        field = rng.choice(FIELDS)
        if field == "duration" and command == "STATE":
            continue
        if field == "parameters":
            message[field] = {rng.choice(PARAMETERS): random_value(rng, 1) for _ in range(rng.randrange(1, 4))}
        else:
            message[field] = random_value(rng)
    if command == "SIM" and rng.random() < 0.7:
        message["duration"] = rng.choice([0.01, 0.05, 0.2])
    if command == "EXIT":
        message["bogus"] = 1  # a real EXIT would end the server; this one is refused
    text = json.dumps(message)
    mangle = rng.random()
    if mangle < 0.1:
        text = text.replace(f'"tag": {tag}', f'"tag": {tag}, "r": {rng.choice(RAW_VALUES)}', 1)
    elif mangle < 0.15:
        text = text[: rng.randrange(len(text))]
    elif mangle < 0.2:
        position = rng.randrange(len(text))
        text = text[:position] + rng.choice('{}[]",:\\x0 ') + text[position:]
    elif mangle < 0.22:
        text = rng.choice(["null", "[]", "42", '"STATE"', "{}", "", " ", "{" * 10, "\ufeff{}"])
    return text


def rss_kib(pid: int) -> int:
    with open(f"/proc/{pid}/status") as status:
        return next(int(line.split()[1]) for line in status if line.startswith("VmRSS:"))


@pytest.fixture
def fuzz_server(data_dir):
    service = start_server(arguments=["--data-dir", str(data_dir)])
    yield service
    assert service.exit() == 0


class Session:
    """A raw WebSocket that sends one request and returns its reply (UPDATE and DONE
    skipped), reconnecting when the server closes it (a frame over 1 MiB)."""

    def __init__(self, url: str) -> None:
        self.url = url
        self._connections = contextlib.ExitStack()
        self._connect()

    def _connect(self) -> None:
        self.websocket = self._connections.enter_context(connect(self.url, open_timeout=10.0, max_size=None))

    def request(self, payload: str | bytes) -> dict | None:
        """The reply to ``payload``; None if the server closed the connection instead."""
        try:
            self.websocket.send(payload)
            while True:
                reply = json.loads(
                    self.websocket.recv(timeout=15.0), parse_constant=lambda name: pytest.fail(f"{name} in a reply")
                )
                if reply["command"] not in ("UPDATE", "DONE"):
                    return reply
        except ConnectionClosed:
            self._connect()
            return None

    def close(self) -> None:
        self._connections.close()


def test_fuzzed_messages_get_documented_replies_and_leave_the_server_sound(fuzz_server, capsys):
    rng = random.Random(SEED)
    session = Session(fuzz_server.url)
    baseline = session.request(json.dumps({"tag": 1, "command": "RESET"}))
    assert baseline["ok"]
    rss_before = rss_kib(fuzz_server.process.pid)
    payloads: list[str | bytes] = list(FIXED_CASES) + [b"\x00\xff binary", "x" * (2**20 + 10)]
    payloads += [random_message(rng, tag) for tag in range(100, 100 + N_RANDOM)]
    outcomes = {"ok": 0, "closed": 0}
    start = time.monotonic()
    for payload in payloads:
        reply = session.request(payload)
        if reply is None:
            outcomes["closed"] += 1
            continue
        assert isinstance(reply["ok"], bool) and len(reply["state"]) == STATE_SIZE, (payload[:200], reply)
        if reply["ok"]:
            outcomes["ok"] += 1
        else:
            kind = reply["error"]["type"]
            assert kind in DOCUMENTED_TYPES and kind != INTERNAL_ERROR, (payload[:300], reply["error"])
            outcomes[kind] = outcomes.get(kind, 0) + 1
    elapsed = time.monotonic() - start
    assert outcomes["closed"] == 1  # only the frame over 1 MiB closes the connection (1009)

    # Put the settings back as they were, then a normal RESET and STATE.
    if session.request(json.dumps({"tag": 2, "command": "STATE"}))["running"]:
        stop = session.request(json.dumps({"tag": 3, "command": "STOP"}))
        # The run may end by itself between the STATE and the STOP (seen on a loaded machine).
        assert stop["ok"] or "STOP without a run in progress" in stop["error"]["message"], stop
    restore = session.request(
        json.dumps(
            {
                "tag": 4,
                "command": "STATE",
                "parameters": baseline["parameters"],
                "time_interval": baseline["time_interval"],
            }
        )
    )
    assert restore["ok"], restore
    reset = session.request(json.dumps({"tag": 5, "command": "RESET"}))
    state = session.request(json.dumps({"tag": 6, "command": "STATE"}))
    session.close()
    rss_after = rss_kib(fuzz_server.process.pid)
    assert reset["ok"] and reset["parameters"] == baseline["parameters"]
    assert state["ok"] and not state["running"] and state["time"] == 0.0
    assert state["state"] == baseline["state"]
    assert rss_after - rss_before < 150 * 1024, f"RSS grew from {rss_before} to {rss_after} KiB"
    with capsys.disabled():
        print(
            f"\nfuzz: {len(payloads)} messages in {elapsed:.1f} s, {outcomes}; "
            f"server RSS {rss_before / 1024:.0f} -> {rss_after / 1024:.0f} MiB"
        )
