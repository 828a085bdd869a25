"""A file answered as RFC 9110 says: ``HEAD``, ``ETag`` with ``If-None-Match`` (304), and
``Range`` ignored when invalid, trimmed to its satisfiable part, 416 only when none is.

Starlette's ``FileResponse`` serves the bytes (one range, several as multipart/byteranges,
``HEAD`` without a body, ``If-Range``) and makes the validators (``ETag`` from the file's
mtime and size, ``Last-Modified``). Two of its answers differ from RFC 9110 and are
replaced here:

- a range set with an invalid spec (``bytes=100-50``, RFC 9110 §14.1.1: last-pos below
  first-pos) is a 400 there; a server that supports ranges may ignore such a header
  (§14.2) and clients expect that: the whole file, 200;
- a set where one range starts past the end (``bytes=0-9,5000-`` on a 4,000-byte file) is
  a 416 there; §14.1.1 says a set is satisfiable if *any* range is: the others are served.

Also, too many ranges (more than :data:`MAX_RANGES`) or a header longer than
:data:`MAX_RANGE_CHARS` are ignored rather than served, and
overlapping ones are merged, so a request cannot make the answer larger than the file by
much (§15.3.7.3's warning about range sets built to amplify).
"""

from __future__ import annotations

import os
from email.utils import parsedate_to_datetime
from pathlib import Path
from typing import Any

from starlette.datastructures import Headers
from starlette.responses import FileResponse, RangeNotSatisfiable, Response

MAX_RANGES = 16
MAX_RANGE_CHARS = 1000  # a longer header is ignored (the whole file), not refused


def parse_byte_ranges(header: str, size: int) -> list[tuple[int, int]]:
    """The half-open byte ranges ``[start, end)`` a ``Range`` header asks of ``size`` bytes,
    merged and sorted; ``[]`` when the header is to be ignored (another unit, a malformed
    or invalid spec, too many ranges).

    Raises:
        RangeNotSatisfiable: every range is valid but none overlaps the file (416).
    """
    if len(header) > MAX_RANGE_CHARS:
        return []
    unit, _, specs = header.partition("=")
    if unit.strip().lower() != "bytes" or not specs.strip():
        return []
    parts = [p.strip() for p in specs.split(",") if p.strip()]  # empty elements: §5.6.1
    if len(parts) > MAX_RANGES:
        return []
    ranges: list[tuple[int, int]] = []
    for part in parts:
        first, dash, last = part.partition("-")
        first, last = first.strip(), last.strip()
        if not dash or not (first or last) or not all(s.isdigit() for s in (first, last) if s):
            return []  # malformed (RFC 9110 §14.2: ignored, like an invalid one)
        if not first:  # suffix: the last N bytes
            if int(last) > 0 and size > 0:
                ranges.append((max(size - int(last), 0), size))
            continue
        start = int(first)
        if last and int(last) < start:
            return []  # invalid: the whole header is ignored
        if start < size:  # satisfiable
            ranges.append((start, min(int(last) + 1, size) if last else size))
    if not ranges:
        raise RangeNotSatisfiable(size)
    ranges.sort()
    merged = [ranges[0]]
    for start, end in ranges[1:]:
        if start <= merged[-1][1]:
            merged[-1] = (merged[-1][0], max(merged[-1][1], end))
        else:
            merged.append((start, end))
    return merged


def _etags(header: str) -> list[str]:
    """The entity tags of an ``If-None-Match`` list, weak prefixes dropped (§13.1.2 compares
    them weakly)."""
    return [t.strip().removeprefix("W/") for t in header.split(",") if t.strip()]


class ArchiveFile(FileResponse):
    """A file response with RFC 9110's range rules (:func:`parse_byte_ranges`)."""

    @classmethod
    def _parse_range_header(cls, http_range: str, file_size: int) -> list[tuple[int, int]]:
        return parse_byte_ranges(http_range, file_size)


def file_or_not_modified(path: Path, request_headers: Headers, **kwargs: Any) -> Response:
    """The file, or a 304 with its validators when the client's copy is current:
    ``If-None-Match`` naming its ``ETag`` (or ``*``), or, without ``If-None-Match``,
    ``If-Modified-Since`` not before its ``Last-Modified`` (RFC 9110 §13.1.2-3)."""
    response = ArchiveFile(path, stat_result=os.stat(path), **kwargs)
    etag, modified = response.headers["etag"], response.headers["last-modified"]
    if_none_match = request_headers.get("if-none-match")
    if if_none_match is not None:
        current = if_none_match.strip() == "*" or etag in _etags(if_none_match)
    else:
        since = request_headers.get("if-modified-since")
        current = since is not None and _not_after(modified, since)
    if not current:
        return response
    kept = {k: response.headers[k] for k in ("etag", "last-modified", "accept-ranges")}
    return Response(status_code=304, headers=kept)


def _not_after(modified: str, since: str) -> bool:
    try:
        return parsedate_to_datetime(modified) <= parsedate_to_datetime(since)
    except (TypeError, ValueError):
        return False  # an unparseable date is ignored (§13.1.3)
