"""The API process's open streams, counted against their own limit."""

from __future__ import annotations

import json
from pathlib import Path

from .archive import StreamArchive, recover
from .stream import Stream


class TooManyStreams(Exception):
    def __init__(self, limit: int) -> None:
        super().__init__(
            f"{limit} streams are open, the limit is {limit} (STICKSLIP_MAX_STREAMS);"
            " close one (DELETE /v1/streams/{id}) or retry later"
        )


class StreamRegistry:
    """Open streams by id (this process's only: module docstring of :mod:`service.streams`)."""

    def __init__(self, limit: int, archive_folder: Path, chunk_bytes: int) -> None:
        self.limit = limit
        self.streams: dict[str, Stream] = {}
        self.archive_folder = archive_folder
        self.chunk_bytes = chunk_bytes
        self.opened = 0
        # archives a killed process left unfinished, closed properly before any new stream
        self.recovered = recover(archive_folder, chunk_bytes)

    def start_archive(self, stream: Stream, request: dict[str, object]) -> None:
        meta = {"stream_id": stream.id, "string_name": stream.string.name,
                "sample_hz": repr(stream.sample_hz), "request": json.dumps(request)}  # fmt: skip
        stream.archive = StreamArchive(self.archive_folder, stream.id, self.chunk_bytes, meta)

    def add(self, stream: Stream) -> Stream:
        if len(self.streams) >= self.limit:
            raise TooManyStreams(self.limit)
        self.streams[stream.id] = stream
        self.opened += 1
        return stream

    def get(self, stream_id: str) -> Stream | None:
        return self.streams.get(stream_id)

    def close(self, stream_id: str) -> Stream | None:
        stream = self.streams.pop(stream_id, None)
        if stream is None:
            return None
        stream.closed = True
        if stream.archive is not None:
            stream.archive_path = stream.archive.finish()
        stream.publish("closed", {"id": stream.id, "counts": stream.counts.to_dict(stream.waiting)})
        return stream

    def close_all(self) -> None:
        for sid in list(self.streams):
            self.close(sid)
