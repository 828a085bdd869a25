"""The vectorised MCAP writer against the reference one (mcap.writer.Writer)."""

from __future__ import annotations

import io

import numpy as np
import pytest
from mcap.reader import NonSeekingReader, make_reader
from mcap.writer import Writer

from service.archive.container import ChannelRecord, Messages, SchemaRecord, write_mcap

SCHEMAS = [
    SchemaRecord(1, "a.A", "jsonschema", b'{"type":"object"}'),
    SchemaRecord(2, "b.B", "jsonschema", b"{}"),
]
CHANNELS = [
    ChannelRecord(1, 1, "/one", "json", {"k": "v"}),
    ChannelRecord(2, 2, "/two", "json"),
    ChannelRecord(3, 1, "/never", "json"),
]


def _messages(n: int, seed: int = 0) -> Messages:
    rng = np.random.default_rng(seed)
    log = np.sort(rng.integers(10**18, 10**18 + 10**12, n)).astype(np.uint64)
    data = [b'{"x":%d,"pad":"%s"}' % (i, b"z" * int(rng.integers(0, 300))) for i in range(n)]
    return Messages(
        channel_id=rng.integers(1, 3, n).astype(np.uint16),
        sequence=np.arange(n, dtype=np.uint32),
        log_time=log,
        publish_time=log + np.uint64(7),
        data=data,
    )


def _ours(msgs: Messages, chunk_size: int) -> bytes:
    buf = io.BytesIO()
    n = write_mcap(
        buf,
        schemas=SCHEMAS,
        channels=CHANNELS,
        metadata=[("meta", {"a": "1", "b": "two"})],
        messages=msgs,
        library="test",
        chunk_size=chunk_size,
    )
    assert n == len(buf.getvalue())
    return buf.getvalue()


def _reference(msgs: Messages) -> bytes:
    buf = io.BytesIO()
    w = Writer(buf, enable_data_crcs=True)
    w.start(library="test")
    for s in SCHEMAS:
        w.register_schema(s.name, s.encoding, s.data)
    for c in CHANNELS:
        w.register_channel(c.topic, c.message_encoding, c.schema_id, c.metadata)
    w.add_metadata("meta", {"a": "1", "b": "two"})
    for i in range(len(msgs.data)):
        w.add_message(
            int(msgs.channel_id[i]),
            int(msgs.log_time[i]),
            msgs.data[i],
            int(msgs.publish_time[i]),
            int(msgs.sequence[i]),
        )
    w.finish()
    return buf.getvalue()


def _content(raw: bytes) -> tuple[object, ...]:
    reader = make_reader(io.BytesIO(raw), validate_crcs=True)
    summary = reader.get_summary()
    assert summary is not None
    msgs = [
        (s.name, s.data, c.topic, dict(c.metadata), m.log_time, m.publish_time, m.sequence, m.data)
        for s, c, m in reader.iter_messages()
    ]
    stream = [
        (c.topic, m.log_time, m.data)
        for _, c, m in NonSeekingReader(io.BytesIO(raw), validate_crcs=True).iter_messages(
            log_time_order=False
        )
    ]
    stats = summary.statistics
    meta = [(m.name, dict(m.metadata)) for m in reader.iter_metadata()]
    topics = sorted(c.topic for c in summary.channels.values())
    return (
        msgs,
        stream,
        meta,
        topics,
        stats.message_count,
        dict(stats.channel_message_counts),
        stats.message_start_time,
        stats.message_end_time,
    )


@pytest.mark.parametrize("chunk_size", [1 << 20, 4096, 1])
def test_same_content_as_the_reference_writer(chunk_size: int) -> None:
    msgs = _messages(3000)
    ours, ref = _content(_ours(msgs, chunk_size)), _content(_reference(msgs))
    # The reference omits channels without messages from the counts; we list them with 0.
    ours_counts = {k: v for k, v in ours[5].items() if v}  # type: ignore[union-attr]
    assert ours[:5] == ref[:5] and ours_counts == ref[5] and ours[6:] == ref[6:]


def test_chunks_split_at_the_size_and_never_empty() -> None:
    raw = _ours(_messages(3000), 4096)
    summary = make_reader(io.BytesIO(raw)).get_summary()
    assert summary is not None
    assert len(summary.chunk_indexes) > 10
    assert all(c.uncompressed_size < 4096 + 400 for c in summary.chunk_indexes)
    one = make_reader(io.BytesIO(_ours(_messages(50), 1))).get_summary()
    assert one is not None and len(one.chunk_indexes) == 50


def test_no_messages_is_a_valid_file() -> None:
    empty = Messages(
        np.zeros(0, np.uint16),
        np.zeros(0, np.uint32),
        np.zeros(0, np.uint64),
        np.zeros(0, np.uint64),
        [],
    )
    raw = _ours(empty, 1 << 20)
    reader = make_reader(io.BytesIO(raw), validate_crcs=True)
    summary = reader.get_summary()
    assert summary is not None and summary.statistics.message_count == 0
    assert list(reader.iter_messages()) == []


def test_out_of_order_or_unknown_channel_is_refused() -> None:
    msgs = _messages(10)
    backwards = Messages(
        msgs.channel_id, msgs.sequence, msgs.log_time[::-1], msgs.publish_time, msgs.data
    )
    with pytest.raises(ValueError, match="log_time order"):
        _ours(backwards, 1 << 20)
    unknown = Messages(
        np.full(10, 9, np.uint16), msgs.sequence, msgs.log_time, msgs.publish_time, msgs.data
    )
    with pytest.raises(ValueError, match="unregistered channel"):
        _ours(unknown, 1 << 20)
