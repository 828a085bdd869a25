"""ASGI middleware: how many requests are served at once (503), which web pages may call
the service (CORS, and the ``Origin`` of a mutating request: 403), the bearer token (401),
the body's type (415) and size (413).

All act before the application reads the body, so a refused request costs nothing else;
the body is buffered (at most the limit) and replayed to the app.
"""

from __future__ import annotations

import asyncio
import json
import re
from collections.abc import Sequence
from typing import Any
from urllib.parse import urlsplit

from starlette.middleware.cors import CORSMiddleware

from .deps import token_ok

# Routes whose body is a file (a measurement), sent as bytes or by its own type.
BINARY_UPLOADS = frozenset({"/v1/measurements/figures", "/v1/simulations/hindcast"})
# a live stream's samples come as NDJSON or CSV (service/streams/body.py)
SAMPLE_KINDS = frozenset({"application/x-ndjson", "text/csv"})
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
# what a viewer on its own origin (Lichtblick, Foxglove) fetches of a run: its archive (with
# Range) and its layout; no other route answers a foreign page
VIEWER_READS = re.compile(r"^/v1/runs/[^/]+/(mcap|layout|run-[^/]+\.(mcap|json))$")
READ_METHODS = ["GET", "HEAD", "OPTIONS"]
# a viewer's cache revalidates (If-None-Match, If-Modified-Since) and resumes (If-Range)
VIEWER_HEADERS = ["Range", "Authorization", "If-None-Match", "If-Modified-Since", "If-Range"]
EXPOSED = ["Content-Range", "Accept-Ranges", "Content-Length", "Content-Disposition", "ETag",
           "Last-Modified"]  # fmt: skip
TRUSTED_HEADERS = ["Authorization", "Content-Type", "Idempotency-Key", "Range", "If-None-Match",
                   "If-Modified-Since", "If-Range"]  # fmt: skip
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
    sleeps ``LAG_PROBE_S`` and notes how late it wakes.

    An event stream (``.../events``) is one long request that mostly sleeps: it does not
    take one of the ``limit`` places, it is counted against ``stream_limit`` of its own
    (each polls the database: 1,000 of them made ``/readyz`` take 2.7 s)."""

    def __init__(
        self, app: Any, *, limit: int, max_lag_s: float = 0.5, stream_limit: int = 64
    ) -> None:
        self.app = app
        self.limit = limit
        self.stream_limit = stream_limit
        self.streams = 0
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
        if scope["type"] != "http" or path in UNLIMITED_PATHS:
            await self.app(scope, receive, send)
            return
        if path.endswith("/events"):
            await self._stream(scope, receive, send)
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

    async def _stream(self, scope: Any, receive: Any, send: Any) -> None:
        if self.streams >= self.stream_limit:
            self.refused += 1
            await _reply(
                send, 503,
                f"the server is busy: {self.streams} event streams are open, the limit is"
                f" {self.stream_limit} (STICKSLIP_MAX_EVENT_STREAMS); retry after"
                f" {RETRY_AFTER_S} s or poll GET /v1/jobs/{{id}}",
                [(b"retry-after", str(RETRY_AFTER_S).encode())],
            )  # fmt: skip
            return
        self.streams += 1
        try:
            await self.app(scope, receive, send)
        finally:
            self.streams -= 1


def _headers(scope: Any) -> dict[str, str]:
    return {k.decode("latin-1").lower(): v.decode("latin-1") for k, v in scope["headers"]}


_DEFAULT_PORTS = {"http": "80", "https": "443"}


def _netloc(scheme: str, netloc: str) -> str:
    host, _, port = netloc.lower().rpartition(":") if ":" in netloc else (netloc.lower(), "", "")
    return host if port in ("", _DEFAULT_PORTS.get(scheme, "")) else f"{host}:{port}"


def own_origin(origin: str, host: str | None) -> bool:
    """Whether ``origin`` (``scheme://host[:port]``) is the page's own: the host it asked."""
    parts = urlsplit(origin)
    if not host or parts.scheme not in _DEFAULT_PORTS or not parts.netloc:
        return False
    return _netloc(parts.scheme, parts.netloc) == _netloc(parts.scheme, host)


class CorsByRoute:
    """CORS where a browser on another origin needs it, and nowhere else.

    * The viewer's reads (:data:`VIEWER_READS`: GET, HEAD and Range of an archive or layout)
      answer any origin (``*``): a hosted viewer opens a run by URL.
    * Every route answers the origins of ``STICKSLIP_ALLOWED_ORIGINS`` (a dashboard hosted
      elsewhere), mutating methods included.
    * Any other preflight is answered 403 without an ``Access-Control-Allow-*`` header, so the
      browser does not send the request; a request that needs no preflight (a form's POST)
      is refused by :class:`GuardMiddleware` for its ``Origin``.
    """

    def __init__(self, app: Any, *, allowed_origins: Sequence[str]) -> None:
        self.app = app
        self.viewer = CORSMiddleware(app, allow_origins=["*"], allow_methods=READ_METHODS,
                                     allow_headers=VIEWER_HEADERS, expose_headers=EXPOSED)  # fmt: skip
        self.trusted = (
            CORSMiddleware(app, allow_origins=list(allowed_origins),
                           allow_methods=["GET", "HEAD", "OPTIONS", "POST", "DELETE"],
                           allow_headers=TRUSTED_HEADERS, expose_headers=EXPOSED)
            if allowed_origins else None
        )  # fmt: skip
        self.allowed = frozenset(allowed_origins)

    async def __call__(self, scope: Any, receive: Any, send: Any) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        headers = _headers(scope)
        origin = headers.get("origin")
        if origin is None or own_origin(origin, headers.get("host")):
            await self.app(scope, receive, send)
            return
        if VIEWER_READS.match(scope.get("path", "")) and (
            scope["method"] in READ_METHODS
            and headers.get("access-control-request-method", "GET") in READ_METHODS
        ):
            await self.viewer(scope, receive, send)
            return
        if self.trusted is not None and (origin in self.allowed or "*" in self.allowed):
            await self.trusted(scope, receive, send)
            return
        if scope["method"] == "OPTIONS" and "access-control-request-method" in headers:
            await _reply(
                send, 403,
                f"cross-origin requests from {origin} are not allowed here: only archive and"
                " layout reads answer any origin (STICKSLIP_ALLOWED_ORIGINS names others)",
            )  # fmt: skip
            return
        await self.app(scope, receive, send)


class GuardMiddleware:
    def __init__(
        self, app: Any, *, max_body_bytes: int, token: str | None, protect_reads: bool = False,
        allowed_origins: Sequence[str] = (),
    ) -> None:  # fmt: skip
        self.app = app
        self.max_body_bytes = max_body_bytes
        self.token = token
        self.protect_reads = protect_reads
        self.allowed_origins = frozenset(allowed_origins)

    def _foreign(self, headers: dict[str, str]) -> str | None:
        """The ``Origin`` of a browser's request from a page not ours nor allowed, else None
        (a client that is no browser sends none)."""
        origin = headers.get("origin")
        if origin is None or "*" in self.allowed_origins or origin in self.allowed_origins:
            return None
        return None if own_origin(origin, headers.get("host")) else origin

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
        headers = _headers(scope)
        foreign = self._foreign(headers) if method in MUTATING else None
        if foreign is not None:
            # with no token set (the default) nothing else would stop a page on any site
            await _reply(
                send, 403,
                f"cross-origin request refused: the page's origin {foreign} is not this"
                " service's own nor one of STICKSLIP_ALLOWED_ORIGINS",
            )  # fmt: skip
            return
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
        path = str(scope.get("path", ""))
        samples = path.startswith("/v1/streams/") and path.endswith("/samples")
        upload = upload or (samples and kind in SAMPLE_KINDS)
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
