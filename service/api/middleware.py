"""ASGI middleware: how many requests are served at once (503), the bearer token (401),
the body's type (415) and size (413).

All act before the application reads the body, so a refused request costs nothing else;
the body is buffered (at most the limit) and replayed to the app.
"""

from __future__ import annotations

import asyncio
import json
from collections.abc import Sequence
from typing import Any

from .deps import token_ok

# Routes whose body is a file (a measurement), sent as bytes or by its own type.
BINARY_UPLOADS = frozenset({"/v1/measurements/figures"})
# a measurement's natural content types, and the format each says (octet-stream: none)
UPLOAD_TYPES = {"application/octet-stream": None, "text/csv": "csv", "text/plain": "csv",
                "application/csv": "csv", "application/vnd.apache.parquet": "parquet",
                "application/x-parquet": "parquet", "application/x-matlab-data": "mat",
                "application/x-mat": "mat", "application/mcap": "mcap",
                "application/x-mcap": "mcap", "application/x-las": "las"}  # fmt: skip
MUTATING = {"POST", "PUT", "PATCH", "DELETE"}
# never refused for being busy: health probes must answer under load (a 503 from them would
# read as "not ready"), and an event stream is one long request that mostly sleeps
UNLIMITED_PATHS = ("/healthz", "/readyz")
RETRY_AFTER_S = 1
LAG_PROBE_S = 0.02
LAG_PROBES = 3


async def _reply(
    send: Any, status: int, detail: str, headers: Sequence[tuple[bytes, bytes]] = ()
) -> None:
    body = json.dumps({"detail": detail}).encode()
    await send(
        {
            "type": "http.response.start",
            "status": status,
            "headers": [
                (b"content-type", b"application/json"),
                (b"content-length", str(len(body)).encode()),
                *headers,
            ],
        }
    )
    await send({"type": "http.response.body", "body": body})


class ConcurrencyLimit:
    """Overload is refused, not queued: a request is answered 503 with ``Retry-After`` at
    once when ``limit`` requests are already in the app, or when the event loop runs late
    by more than ``max_lag_s`` in ``LAG_PROBES`` probes in a row (requests then wait before any handler sees them: uvicorn
    has read them, the loop has not come to them yet). The lag is measured by a task that
    sleeps ``LAG_PROBE_S`` and notes how late it wakes."""

    def __init__(self, app: Any, *, limit: int, max_lag_s: float = 0.5) -> None:
        self.app = app
        self.limit = limit
        self.max_lag_s = max_lag_s
        self.active = 0
        self.refused = 0
        self.lag_s = 0.0
        self._probe: asyncio.Task[None] | None = None

    async def _watch_lag(self) -> None:
        loop = asyncio.get_running_loop()
        recent = [0.0] * LAG_PROBES
        while True:
            before = loop.time()
            await asyncio.sleep(LAG_PROBE_S)
            recent = [*recent[1:], max(0.0, loop.time() - before - LAG_PROBE_S)]
            # sustained lateness, not one hiccup (a busy neighbour on the machine)
            self.lag_s = min(recent)

    async def __call__(self, scope: Any, receive: Any, send: Any) -> None:
        if self._probe is None and self.max_lag_s > 0:  # the first call runs in the loop
            self._probe = asyncio.get_running_loop().create_task(self._watch_lag())
        path = scope.get("path", "")
        if scope["type"] != "http" or path in UNLIMITED_PATHS or path.endswith("/events"):
            await self.app(scope, receive, send)
            return
        late = self.max_lag_s > 0 and self.lag_s > self.max_lag_s
        if self.active >= self.limit or late:
            self.refused += 1
            why = (f"the event loop runs {1e3 * self.lag_s:.0f} ms late (STICKSLIP_MAX_LOOP_LAG_S)"
                   if late else f"{self.active} requests are in progress, the limit is"
                   f" {self.limit} (STICKSLIP_MAX_CONCURRENT_REQUESTS)")  # fmt: skip
            await _reply(
                send,
                503,
                f"the server is busy: {why}; retry after {RETRY_AFTER_S} s",
                [(b"retry-after", str(RETRY_AFTER_S).encode())],
            )
            return
        self.active += 1  # one event loop: no lock needed
        try:
            await self.app(scope, receive, send)
        finally:
            self.active -= 1


class GuardMiddleware:
    def __init__(
        self, app: Any, *, max_body_bytes: int, token: str | None, protect_reads: bool = False
    ) -> None:
        self.app = app
        self.max_body_bytes = max_body_bytes
        self.token = token
        self.protect_reads = protect_reads

    async def __call__(self, scope: Any, receive: Any, send: Any) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        method = scope["method"]
        guarded = method in MUTATING or (
            self.protect_reads and method != "OPTIONS" and scope["path"] not in UNLIMITED_PATHS
        )
        if not guarded:
            await self.app(scope, receive, send)
            return
        headers = {k.decode("latin-1").lower(): v.decode("latin-1") for k, v in scope["headers"]}
        if not token_ok(self.token, headers.get("authorization")):
            await _reply(
                send, 401, "missing or wrong bearer token", [(b"www-authenticate", b"Bearer")]
            )
            return
        if method not in MUTATING:
            await self.app(scope, receive, send)
            return
        length = headers.get("content-length")
        kind = headers.get("content-type", "").split(";")[0].strip().lower()
        upload = scope.get("path") in BINARY_UPLOADS
        json_body = kind == "application/json" or kind.endswith("+json")
        if upload and kind and kind not in UPLOAD_TYPES:
            types = ", ".join(UPLOAD_TYPES)
            await _reply(send, 415, f"a measurement is sent as one of {types}, not {kind!r}")
            return
        if method == "POST" and kind and not json_body and not upload:
            await _reply(send, 415, f"the body must be application/json, not {kind!r}")
            return
        length = headers.get("content-length")
        if length is not None and (not length.isdigit() or int(length) > self.max_body_bytes):
            await _reply(send, 413, f"request body larger than {self.max_body_bytes} bytes")
            return
        chunks, size = [], 0
        while True:
            message = await receive()
            if message["type"] == "http.disconnect":
                return
            chunk = message.get("body", b"")
            size += len(chunk)
            if size > self.max_body_bytes:
                await _reply(send, 413, f"request body larger than {self.max_body_bytes} bytes")
                return
            chunks.append(chunk)
            if not message.get("more_body", False):
                break
        body = b"".join(chunks)
        sent = False

        async def replay() -> Any:
            nonlocal sent
            if not sent:
                sent = True
                return {"type": "http.request", "body": body, "more_body": False}
            return await receive()

        await self.app(scope, replay, send)
