"""``/viewer/``: the Lichtblick web app shipped with the package (:mod:`service.viewer`).

It is served from the service itself, on the archives' origin, so a browser on a rig's
network opens runs with no request leaving the machine and no CORS. Only the build's own
files are reachable: their names are read once, at import, into :data:`FILES` (a request
for anything else is a 404, whatever its ``..``). Each file is answered with a content type
from its extension (the wasm decoders must come as ``application/wasm`` to be compiled
while they stream, the workers and chunks as JavaScript) and with ``Range``, ``HEAD`` and
``ETag`` (:func:`service.api.file_response.file_or_not_modified`).

Caching: webpack names every script, wasm, font and image after a hash of its content, so
those are kept a year and never revalidated (``immutable``); ``index.html`` (which names
the current ``main.<hash>.js``) and the favicons are revalidated on every load
(``no-cache``, then a 304), so an upgraded service's viewer is seen at once.
"""

from __future__ import annotations

import re
from pathlib import Path

from fastapi import APIRouter, HTTPException, Request, status
from fastapi.responses import RedirectResponse, Response

from ...viewer import BUILD_DIR
from ..file_response import file_or_not_modified

router = APIRouter(include_in_schema=False)

INDEX = "index.html"
# a path relative to the build -> the file; nothing else is ever opened
FILES: dict[str, Path] = {
    p.relative_to(BUILD_DIR).as_posix(): p for p in sorted(BUILD_DIR.rglob("*")) if p.is_file()
}
MEDIA = {
    ".html": "text/html",
    ".js": "text/javascript",
    ".mjs": "text/javascript",
    ".wasm": "application/wasm",
    ".json": "application/json",
    ".map": "application/json",  # source maps (this build has none; a debug build does)
    ".css": "text/css",
    ".ttf": "font/ttf",
    ".otf": "font/otf",
    ".woff": "font/woff",
    ".woff2": "font/woff2",
    ".png": "image/png",
    ".svg": "image/svg+xml",
    ".ico": "image/x-icon",
    ".txt": "text/plain",
}
# a dot-separated part of 16+ hex digits: webpack's [contenthash] (``main.1790f160....js``,
# ``0c915ff6b53c94fc1dc1.wasm``); ``favicon-16x16.png`` has none
_HASHED = re.compile(r"(?:^|\.)[0-9a-f]{16,}(?:\.|$)")
IMMUTABLE = "public, max-age=31536000, immutable"
REVALIDATE = "no-cache"


def cache_control(name: str) -> str:
    """``Cache-Control`` of the build's file ``name``: hashed names never change content."""
    return IMMUTABLE if _HASHED.search(Path(name).name) else REVALIDATE


def media_type(name: str) -> str:
    return MEDIA.get(Path(name).suffix.lower(), "application/octet-stream")


@router.get("/viewer")
def viewer_root(request: Request) -> RedirectResponse:
    """``/viewer`` -> ``/viewer/`` (the query kept): the build's URLs are relative to it."""
    return RedirectResponse(str(request.url.replace(path=request.url.path + "/")), 308)


@router.api_route("/viewer/{name:path}", methods=["GET", "HEAD"])
def viewer_file(name: str, request: Request) -> Response:
    """A file of the build; ``/viewer/`` is its ``index.html``."""
    name = name or INDEX
    path = FILES.get(name)
    if path is None:
        raise HTTPException(status.HTTP_404_NOT_FOUND, f"the viewer has no file {name!r}")
    headers = {"Cache-Control": cache_control(name), "X-Content-Type-Options": "nosniff"}
    return file_or_not_modified(path, request.headers, media_type=media_type(name),
                                headers=headers)  # fmt: skip
