"""A stream's MCAP archive, written chunk by chunk as the samples come.

The official writer (the ``mcap`` package) closes a chunk once it holds ``chunk_bytes``; the
file is flushed after each batch (the writer hands it whole chunks only; it keeps the open
one in memory), so each closed chunk is in the operating system's hands at once, and a
process killed (kill -9) leaves a file whose every closed chunk the official reader reads
(``mcap.reader.NonSeekingReader``: records in order, up to the cut). Such a file is named
``stream-<id>.mcap.part``; :func:`recover` (at the service's start) reads what it holds and
writes it again as a complete archive (summary, indexes, footer), ``stream-<id>.mcap``. A
stream closed normally is finished the same way, by the writer itself.

Channels (JSON, with a JSON schema each, as the run archives' are): ``/surface`` (top
speed, surface torque), ``/estimate`` (bit speed with its std, torque on bit), ``/events``
(stick-slip onset and end, severity, advice). Log times are the samples' own clock [ns].
"""

from __future__ import annotations

import json
import os
import struct
from pathlib import Path
from typing import Any

import numpy as np
from mcap.exceptions import McapError
from mcap.reader import NonSeekingReader
from mcap.records import MessageIndex
from mcap.writer import CompressionType, Writer

from simcore.estimate.online import OnlineBatch

from .body import Batch

LIBRARY = "stickslip-stream"
PART = ".mcap.part"
CHANNELS: dict[str, dict[str, str]] = {
    "/surface": {"t_s": "number", "top_speed_rad_s": "number", "surface_torque_nm": "number"},
    "/estimate": {
        "t_s": "number",
        "bit_speed_rad_s": "number",
        "bit_speed_std_rad_s": "number",
        "bit_torque_nm": "number",
    },  # fmt: skip
    "/events": {"t_s": "number", "kind": "string"},
}


def _schema(fields: dict[str, str]) -> bytes:
    props = {k: {"type": v} for k, v in fields.items()}
    return json.dumps({"type": "object", "properties": props}).encode()


class ArchiveWriter:
    """The official writer on an unbuffered file, with the stream's channels registered."""

    def __init__(self, path: Path, chunk_bytes: int, metadata: dict[str, str]) -> None:
        self.path = path
        self.file = open(path, "wb")  # noqa: SIM115 - closed by finish()
        self.writer = Writer(self.file, chunk_size=chunk_bytes, compression=CompressionType.ZSTD)
        self.writer.start(profile="", library=LIBRARY)
        self.writer.add_metadata("stickslip.stream", metadata)
        self.channel: dict[str, int] = {}
        for topic, fields in CHANNELS.items():
            sid = self.writer.register_schema(topic.strip("/"), "jsonschema", _schema(fields))
            self.channel[topic] = self.writer.register_channel(topic, "json", sid)
        self.messages = 0

    def write(self, topic: str, t_s: float, data: dict[str, Any]) -> None:
        self.write_bytes(topic, t_s, json.dumps(data).encode())

    def write_bytes(self, topic: str, t_s: float, data: bytes) -> None:
        ns = max(int(round(t_s * 1e9)), 0)
        self.writer.add_message(self.channel[topic], ns, data, ns)
        self.messages += 1

    def write_many(self, topic: str, messages: list[tuple[float, bytes]]) -> None:
        """:meth:`write_bytes` of each, the same bytes in the file: the official writer's
        ``add_message`` (its statistics, the chunk's message index, the record, a full chunk
        closed) done in one loop, each record packed at once (``add_message`` was 6.4 us a
        message, twenty a batch, in the loop every stream shares). Falls back to it when
        the writer is not the one this was written against (mcap 1.x's internals)."""
        fast = _FastMessages.of(self.writer)
        if fast is None:
            for t, data in messages:
                self.write_bytes(topic, t, data)
            return
        fast.add(self.channel[topic], [(max(int(round(t * 1e9)), 0), d) for t, d in messages])
        self.messages += len(messages)

    def flush(self) -> None:
        """Hand what the writer has written (whole chunks only: it holds an open chunk in
        memory) to the operating system, where a killed process cannot lose it."""
        self.file.flush()

    def finish(self) -> None:
        self.writer.finish()
        self.file.close()


def _messages(fields: dict[str, str], columns: tuple[np.ndarray, ...]) -> list[tuple[float, bytes]]:
    """Per row its time and its JSON message, the bytes ``json.dumps`` of the row's dict
    would give (keys in ``fields``' order): finite floats are written by ``float.__repr__``
    as json does, so one format string per row does it at a fraction of a dict and a dumps
    each (the archive's messages were a third of a batch's time in the loop)."""
    rows = np.column_stack(columns) if len(columns[0]) else np.empty((0, len(columns)))
    values = rows.tolist()
    if not np.all(np.isfinite(rows)):  # NaN, Infinity: json's own spelling
        return [(r[0], json.dumps(dict(zip(fields, r, strict=True))).encode()) for r in values]
    template = "{{" + ", ".join(f'"{k}": {{!r}}' for k in fields) + "}}"
    return [(r[0], template.format(*r).encode()) for r in values]


_MESSAGE = struct.Struct("<BQHIQQ")  # opcode, record length, channel, sequence, log, publish


class _FastMessages:
    """Messages into an official writer's open chunk as its ``add_message`` puts them there
    (mcap 1.x, ``writer.py``/``_chunk_builder.py``: the same fields in the same order)."""

    def __init__(self, writer: Writer) -> None:
        self.writer = writer
        self.stats = writer._Writer__statistics  # type: ignore[attr-defined]
        self.chunk_size = writer._Writer__chunk_size  # type: ignore[attr-defined]
        self.finalize = writer._Writer__finalize_chunk  # type: ignore[attr-defined]

    @classmethod
    def of(cls, writer: Writer) -> _FastMessages | None:
        if not hasattr(writer, "_stickslip_fast"):  # looked at once per writer
            fast: _FastMessages | None = None
            try:
                cb = writer._Writer__chunk_builder  # type: ignore[attr-defined]
                if cb is not None and hasattr(cb.record_writer, "_buffer"):
                    fast = cls(writer)
            except AttributeError:
                pass
            writer._stickslip_fast = fast  # type: ignore[attr-defined]
        found: _FastMessages | None = writer._stickslip_fast  # type: ignore[attr-defined]
        return found

    def add(self, channel_id: int, messages: list[tuple[int, bytes]]) -> None:
        """The messages in order; the chunk closed after the message that takes it past its
        size, as ``add_message`` closes it (each record's size is known beforehand: the
        messages up to there go in at once)."""
        st, w = self.stats, self.writer
        i = 0
        while i < len(messages):
            cb = w._Writer__chunk_builder  # type: ignore[attr-defined]
            buf = cb.record_writer._buffer
            at = buf.tell()
            j, offsets = i, []
            while j < len(messages):
                offsets.append(at)
                at += 31 + len(messages[j][1])  # opcode and length 9 bytes, the fields 22
                j += 1
                if at > self.chunk_size:
                    break
            part = messages[i:j]
            times = [ns for ns, _ in part]
            lo, hi = min(times), max(times)
            st.message_start_time = lo if st.message_count == 0 else min(lo, st.message_start_time)
            st.message_end_time = max(hi, st.message_end_time)
            st.channel_message_counts[channel_id] += len(part)
            st.message_count += len(part)
            cb.message_start_time = lo if cb.num_messages == 0 else min(cb.message_start_time, lo)
            cb.message_end_time = max(cb.message_end_time, hi)
            index = cb.message_indices.get(channel_id)
            if not index:
                index = cb.message_indices[channel_id] = MessageIndex(channel_id=channel_id,
                                                                      records=[])  # fmt: skip
            index.records.extend(zip(times, offsets, strict=True))
            cb.num_messages += len(part)
            pack = _MESSAGE.pack
            buf.write(
                b"".join(pack(0x05, 22 + len(d), channel_id, 0, ns, ns) + d for ns, d in part)
            )
            if at > self.chunk_size:
                self.finalize()
            i = j


class StreamArchive:
    """A live stream's archive: ``stream-<id>.mcap.part`` while written, then ``.mcap``."""

    def __init__(self, folder: Path, stream_id: str, chunk_bytes: int,
                 metadata: dict[str, str]) -> None:  # fmt: skip
        folder.mkdir(parents=True, exist_ok=True)
        self.final = folder / f"stream-{stream_id}.mcap"
        self.path = folder / f"stream-{stream_id}{PART}"
        self.out = ArchiveWriter(self.path, chunk_bytes, metadata)

    def add(self, batch: Batch, out: OnlineBatch) -> None:
        surface = (batch.t_s, batch.top_speed_rad_s, batch.surface_torque_nm)
        std = float(out.std["bit_speed"])
        estimate = (out.t_s, out.values["bit_speed"], np.full(len(out.t_s), std),
                    out.values["bit_torque"])  # fmt: skip
        for topic, columns in (("/surface", surface), ("/estimate", estimate)):
            self.out.write_many(topic, _messages(CHANNELS[topic], columns))
        for e in out.events:
            self.out.write("/events", e.t_s, e.to_dict())
        if out.ssi is not None and len(out.t_s):
            t = float(out.t_s[-1])
            self.out.write("/events", t, {"t_s": t, "kind": "severity", "ssi": out.ssi,
                                          "stick_fraction": out.stick_fraction})  # fmt: skip
        self.out.flush()

    def add_design(self, t_s: float, data: dict[str, object]) -> None:
        """A design the stream goes on with from ``t_s`` (the provisional one at the first
        sample, the full one where it took over): with the samples, what a replay needs to
        give the stream's estimate again."""
        self.out.write("/events", t_s, {"t_s": t_s, "kind": "design", **data})
        self.out.flush()

    def finish(self) -> Path:
        """Close the archive (summary, footer) and give it its final name."""
        self.out.finish()
        os.replace(self.path, self.final)
        return self.final


def read_partial(path: Path) -> tuple[dict[str, str], list[tuple[str, int, bytes]]]:
    """The metadata and the messages ``(topic, log_time, data)`` of an archive cut short,
    every one of its complete chunks (the official reader, in order, up to the cut)."""
    metadata: dict[str, str] = {}
    messages: list[tuple[str, int, bytes]] = []
    with open(path, "rb") as f:
        reader = NonSeekingReader(f)
        try:
            for m in reader.iter_metadata():
                metadata = dict(m.metadata)
        except (McapError, EOFError, ValueError):
            pass
    with open(path, "rb") as f:
        reader = NonSeekingReader(f)
        try:
            for _, channel, message in reader.iter_messages(log_time_order=False):
                messages.append((channel.topic, message.log_time, message.data))
        except (McapError, EOFError, ValueError):
            pass  # the cut: what came before it is kept
    return metadata, messages


def recover(folder: Path, chunk_bytes: int) -> list[Path]:
    """Close every archive a killed process left unfinished: its messages up to the last
    complete chunk, written again as a complete ``stream-<id>.mcap``. Returns those written."""
    done = []
    for part in sorted(folder.glob(f"stream-*{PART}")) if folder.is_dir() else []:
        metadata, messages = read_partial(part)
        metadata = {**metadata, "recovered": "true", "messages": str(len(messages))}
        final = part.with_name(part.name.removesuffix(PART) + ".mcap")
        tmp = part.with_name(part.name + ".recovering")
        out = ArchiveWriter(tmp, chunk_bytes, metadata)
        for topic, ns, data in messages:
            out.writer.add_message(out.channel[topic], ns, data, ns)
        out.finish()
        os.replace(tmp, final)
        part.unlink()
        done.append(final)
    return done
