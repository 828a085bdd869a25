"""Archives read back with the official TypeScript reader (tests/js/read_mcap.mjs)."""

from __future__ import annotations

import hashlib
from pathlib import Path

import pytest

from service.archive import ArchiveOptions, save_run_archive
from service.archive.messages import to_ns
from simcore import SimulationResult

from .conftest import EPOCH_NS, node_available, read_archive, read_with_typescript

pytestmark = pytest.mark.skipif(not node_available(), reason="node is not on PATH")


@pytest.mark.parametrize("chunk_size", [1 << 20, 32 * 1024])
def test_typescript_reader_agrees_with_the_python_reader(
    tmp_path: Path, stick_slip_run: SimulationResult, chunk_size: int
) -> None:
    path = save_run_archive(
        stick_slip_run,
        tmp_path,
        run_id="ts",
        epoch_ns=EPOCH_NS,
        options=ArchiveOptions(chunk_size_bytes=chunk_size),
    )
    py = read_archive(path.read_bytes())
    ts = read_with_typescript(path)

    counts = {t: len(m) for t, m in py.messages.items()}
    assert int(ts["statistics"]["messageCount"]) == sum(counts.values())
    ts_counts = {
        ts["channels"][c]["topic"]: int(n)
        for c, n in ts["statistics"]["channelMessageCounts"].items()
    }
    assert ts_counts == counts
    assert ts["statistics"]["chunkCount"] == ts["chunkIndexes"] == len(py.summary.chunk_indexes)
    assert ts["chunkIndexes"] > (3 if chunk_size < 1 << 20 else 0)
    assert ts["chunkCompressions"] == ["zstd"]
    assert ts["chunksWithMessageIndexes"] == ts["chunkIndexes"]
    assert ts["statistics"]["messageStartTime"] == str(EPOCH_NS)
    assert ts["metadata"] == [
        {"name": "stickslip.run", "keys": sorted(py.metadata["stickslip.run"])}
    ]
    assert {s["name"] for s in ts["schemas"].values()} == set(py.schema_names.values())
    assert {s["encoding"] for s in ts["schemas"].values()} == {"jsonschema"}

    assert ts["globalOrder"] is True
    assert ts["perTopicRead"] == counts  # selection through the message indexes
    for topic, stats in ts["perChannel"].items():
        assert stats["count"] == counts[topic]
        assert stats["monotonic"] and stats["publishEqualsLog"] and stats["jsonErrors"] == 0
        assert int(stats["first"]) == py.messages[topic][0].log_time
        assert int(stats["last"]) == py.messages[topic][-1].log_time
        digest = hashlib.sha256(b"".join(m.data for m in py.messages[topic])).hexdigest()
        assert stats["sha256"] == digest, f"{topic}: payloads differ between the readers"

    assert [int(e["logTime"]) for e in ts["events"]] == [
        int(to_ns(EPOCH_NS, e.t_s)) for e in stick_slip_run.events
    ]
    assert [e["level"] for e in ts["events"]] == [
        2 if e.kind == "slip" else 3 for e in stick_slip_run.events
    ]

    stream = ts["stream"]
    assert stream["done"] and stream["bytesRemaining"] == 0
    assert stream["recordCounts"]["Message"] == sum(counts.values())
    assert stream["recordCounts"]["Footer"] == 1 and stream["recordCounts"]["DataEnd"] == 1
    assert ts["dataSectionCrc"] != 0 and ts["dataSectionCrc"] == ts["dataSectionCrcComputed"]
