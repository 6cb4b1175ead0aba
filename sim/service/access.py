"""Who may connect to the simulation server: the token a server off loopback requires,
and the Origin allow-list, both checked at the WebSocket handshake (``docs/server.md``).

A client presents the token as the HTTP header ``Authorization: Bearer TOKEN`` (what
:class:`~stickinsect.sim.service.client.SimulationClient` sends) or, from a browser, which
cannot set headers on a WebSocket, as the query parameter ``?token=TOKEN``. A browser
always sends ``Origin``; other clients usually do not, and are let through.
"""

from __future__ import annotations

import hmac
import ipaddress
import os
import re
from collections.abc import Iterable
from dataclasses import dataclass
from http import HTTPStatus
from typing import Any
from urllib.parse import parse_qs, urlsplit

from stickinsect.errors import InvalidInputError

#: The environment variable that holds the token when ``--token`` is not given.
TOKEN_ENVIRONMENT = "STICKINSECT_TOKEN"
#: Origins always allowed: pages served from this machine (any port).
LOCAL_ORIGIN = re.compile(r"https?://(localhost|127\.0\.0\.1|\[::1\])(:\d{1,5})?")


def is_loopback(host: str) -> bool:
    """Whether ``host`` (an address or ``localhost``) is reachable from this machine only."""
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:  # another name: it may resolve to any interface
        return False


@dataclass(frozen=True)
class AccessPolicy:
    """What a WebSocket handshake must carry.

    Attributes
    ----------
    token : str or None
        The token every client must present; None: none needed (loopback only).
    allowed_origins : tuple of str
        ``Origin`` values allowed besides :data:`LOCAL_ORIGIN` and no Origin at all.
    """

    token: str | None = None
    allowed_origins: tuple[str, ...] = ()

    def origin_allowed(self, origin: str | None) -> bool:
        """Whether a handshake's ``Origin`` header may connect: none, a local one, or one of ``allowed_origins``."""
        return origin is None or origin in self.allowed_origins or LOCAL_ORIGIN.fullmatch(origin) is not None

    def token_presented(self, authorization: str | None, path: str) -> bool:
        """Whether the handshake carries the token (compared in constant time)."""
        if self.token is None:
            return True
        scheme, _, presented = (authorization or "").partition(" ")
        if scheme.lower() != "bearer":
            presented = parse_qs(urlsplit(path).query).get("token", [""])[0]
        return hmac.compare_digest(presented.strip().encode(), self.token.encode())

    def check(self, connection: Any, request: Any) -> Any:  # websockets' ServerConnection, Request, Response | None
        """``websockets``' ``process_request``: None to accept, else a 403 or 401 response."""
        if not self.origin_allowed(request.headers.get("Origin")):
            return connection.respond(HTTPStatus.FORBIDDEN, "Origin not allowed (stickinsect serve --allow-origin)\n")
        if not self.token_presented(request.headers.get("Authorization"), request.path):
            return connection.respond(HTTPStatus.UNAUTHORIZED, "a valid token is required\n")
        return None


def access_policy(host: str, token: str | None = None, allowed_origins: Iterable[str] = ()) -> AccessPolicy:
    """The policy of a server listening on ``host``.

    Parameters
    ----------
    host : str
    token : str, optional
        Defaults to the environment variable :data:`TOKEN_ENVIRONMENT`; required when
        ``host`` is not a loopback address.
    allowed_origins : iterable of str
        More allowed ``Origin`` values, e.g. ``"https://lab.example.org"``.

    Raises
    ------
    InvalidInputError
        ``host`` is not loopback and there is no token.
    """
    token = token or os.environ.get(TOKEN_ENVIRONMENT) or None
    if token is None and not is_loopback(host):
        raise InvalidInputError(
            f"--host {host} is not a loopback address, so clients need a token: give --token TOKEN "
            f"or set {TOKEN_ENVIRONMENT}"
        )
    return AccessPolicy(token, tuple(allowed_origins))


__all__ = ["AccessPolicy", "LOCAL_ORIGIN", "TOKEN_ENVIRONMENT", "access_policy", "is_loopback"]
