"""The API process's open streams, counted against their own limit; each recorded as a run.

A stream's archive becomes a run row (kind ``stream``, :mod:`.run_row`) when the stream
closes: the archive is finished and renamed first (``stream-<id>.mcap``, whole), the row
inserted after, so no row ever points to a half-written file. A crash between the two
leaves a whole archive without its row; a crash before leaves a ``.part``. At the start both
are closed properly and registered (:meth:`StreamRegistry.recover`).
"""

from __future__ import annotations

import json
import logging
from pathlib import Path
from typing import Any

import anyio

from ..db import Database, runs_table
from .archive import PART, StreamArchive, recover
from .design import Designer
from .run_row import stream_run_row
from .stream import Stream

log = logging.getLogger("stickslip.streams")


class TooManyStreams(Exception):
    def __init__(self, limit: int) -> None:
        super().__init__(
            f"{limit} streams are open, the limit is {limit} (STICKSLIP_MAX_STREAMS);"
            " close one (DELETE /v1/streams/{id}) or retry later"
        )


class StreamRegistry:
    """Open streams by id (this process's only: module docstring of :mod:`service.streams`)."""

    def __init__(self, limit: int, archive_folder: Path, chunk_bytes: int, *,
                 db: Database | None = None, data_dir: Path | None = None) -> None:  # fmt: skip
        self.limit = limit
        self.streams: dict[str, Stream] = {}
        self.archive_folder = archive_folder
        self.chunk_bytes = chunk_bytes
        self.db = db
        self.data_dir = data_dir
        self.designer = Designer()
        self.opened = 0
        self.recovered: list[Path] = []
        self.registered: list[str] = []

    def recover(self) -> None:
        """Close the archives a killed process left unfinished, and register every whole
        archive that has no run row yet (those, and any a crash left between its rename and
        its row). Before any new stream."""
        self.recovered = recover(self.archive_folder, self.chunk_bytes)
        if self.db is None or not self.archive_folder.is_dir():
            return
        known = runs_table.stream_run_ids(self.db)
        for path in sorted(self.archive_folder.glob("stream-*.mcap")):
            sid = path.name.removeprefix("stream-").removesuffix(".mcap")
            if sid not in known and not path.name.endswith(PART):
                self._register(path)

    def _register(self, path: Path) -> str | None:
        assert self.db is not None and self.data_dir is not None
        try:
            row = stream_run_row(path, self.data_dir)
        except Exception as exc:  # an unreadable archive stays on disk, named in the log
            log.warning("stream archive %s not recorded as a run: %s", path, exc)
            return None
        if row is None:
            return None
        runs_table.insert_stream_run(self.db, row)
        self.registered.append(row["id"])
        return str(row["id"])

    def start_archive(self, stream: Stream, request: dict[str, object],
                      model: dict[str, Any]) -> None:  # fmt: skip
        meta = {"stream_id": stream.id, "string_name": stream.string.name,
                "sample_hz": repr(stream.sample_hz), "request": json.dumps(request),
                "model": json.dumps(model), "model_name": stream.model_name or ""}  # fmt: skip
        stream.archive = StreamArchive(self.archive_folder, stream.id, self.chunk_bytes, meta)

    def add(self, stream: Stream) -> Stream:
        if len(self.streams) >= self.limit:
            raise TooManyStreams(self.limit)
        stream.designer = self.designer
        self.streams[stream.id] = stream
        self.opened += 1
        return stream

    def get(self, stream_id: str) -> Stream | None:
        return self.streams.get(stream_id)

    def _finish(self, stream: Stream) -> None:
        """Finish the archive (renamed whole) and record its run: file and database work."""
        if stream.archive is not None:
            stream.archive_path = stream.archive.finish()
            if self.db is not None:
                stream.run_id = self._register(stream.archive_path)

    def _closed(self, stream: Stream) -> None:
        stream.publish("closed", {"id": stream.id, "run_id": stream.run_id,
                                  "counts": stream.counts.to_dict(stream.waiting)})  # fmt: skip

    async def aclose(self, stream_id: str) -> Stream | None:
        """Close a stream from the event loop: its design under way done first (the samples
        waiting for it used), the archive and its run on a thread."""
        stream = self.streams.pop(stream_id, None)
        if stream is None:
            return None
        await stream.settle()
        stream.closed = True
        await anyio.to_thread.run_sync(self._finish, stream)
        self._closed(stream)
        return stream

    def close(self, stream_id: str) -> Stream | None:
        """Close a stream at once (at the service's stop: a design under way is dropped,
        its samples counted waiting)."""
        stream = self.streams.pop(stream_id, None)
        if stream is None:
            return None
        stream.closed = True
        self._finish(stream)
        self._closed(stream)
        return stream

    def close_all(self) -> None:
        for sid in list(self.streams):
            self.close(sid)
        self.designer.close()
