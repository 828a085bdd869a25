"""The API process's open streams, counted against their own limit."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from .stream import Stream


class TooManyStreams(Exception):
    def __init__(self, limit: int) -> None:
        super().__init__(
            f"{limit} streams are open, the limit is {limit} (STICKSLIP_MAX_STREAMS);"
            " close one (DELETE /v1/streams/{id}) or retry later"
        )


class StreamRegistry:
    """Open streams by id (this process's only: module docstring of :mod:`service.streams`)."""

    def __init__(self, limit: int, on_close: Callable[[Stream], Any] | None = None) -> None:
        self.limit = limit
        self.streams: dict[str, Stream] = {}
        self.on_close = on_close
        self.opened = 0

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
        if self.on_close is not None:
            self.on_close(stream)
        stream.publish("closed", {"id": stream.id, "counts": stream.counts.to_dict(stream.waiting)})
        return stream

    def close_all(self) -> None:
        for sid in list(self.streams):
            self.close(sid)
