"""Small files that decode to a lot, written without holding what they decode to: the
upload tests and ``bench/probe_hostile.py`` share them (test tooling, not shipped).

* :func:`parquet_rows`: DuckDB's ``COPY (SELECT (i%7)::DOUBLE x FROM range(n))`` with zstd,
  one row group: 784 B for 10^7 rows.
* :func:`mat_rows`: a ``.mat`` v5 file of one compressed ``n`` x 1 double vector of zeros,
  its zlib stream written piecewise (~466 KB for 2x10^7).
* :func:`mcap_messages`: an MCAP of ``n`` identical JSON messages on ``/m`` (zstd chunks).
* :func:`wide_csv`: one row of ``n`` columns (980 KB for 490,000).
"""

from __future__ import annotations

import struct
import zlib
from pathlib import Path

import duckdb

MI_INT8, MI_INT32, MI_UINT32, MI_DOUBLE, MI_MATRIX, MI_COMPRESSED = 1, 5, 6, 9, 14, 15
MX_DOUBLE = 6


def parquet_rows(path: Path, n: int) -> Path:
    con = duckdb.connect()
    try:
        con.execute(
            f"COPY (SELECT (i%7)::DOUBLE x FROM range({int(n)}) r(i)) TO '{path}'"
            " (FORMAT parquet, COMPRESSION zstd, ROW_GROUP_SIZE 100000000)"
        )
    finally:
        con.close()
    return path


def _el(kind: int, data: bytes) -> bytes:
    return struct.pack("<II", kind, len(data)) + data + b"\0" * (-len(data) % 8)


def mat_rows(path: Path, n: int, name: bytes = b"x", dims: tuple[int, ...] | None = None) -> Path:
    """A v5 file holding ``name``, an ``n`` x 1 double vector of zeros (or ``dims``: a
    header declaring them, its data the same ``n`` zeros)."""
    shape = dims or (n, 1)
    data_bytes = 8 * n
    head = (
        _el(MI_UINT32, struct.pack("<II", MX_DOUBLE, 0))
        + _el(MI_INT32, struct.pack(f"<{len(shape)}i", *shape))
        + _el(MI_INT8, name)
        + struct.pack("<II", MI_DOUBLE, data_bytes)
    )
    matrix = struct.pack("<II", MI_MATRIX, len(head) + data_bytes + (-data_bytes % 8))
    z = zlib.compressobj(9)
    parts = [z.compress(matrix + head)]
    block = b"\0" * (1 << 20)
    left = data_bytes
    while left > 0:
        parts.append(z.compress(block[: min(left, len(block))]))
        left -= len(block)
    parts.append(z.compress(b"\0" * (-data_bytes % 8)))
    parts.append(z.flush())
    stream = b"".join(parts)
    header = b"MATLAB 5.0 MAT-file, hostile probe".ljust(116, b" ") + b"\0" * 8
    header += struct.pack("<H", 0x0100) + b"IM"
    path.write_bytes(header + struct.pack("<II", MI_COMPRESSED, len(stream)) + stream)
    return path


def mcap_messages(path: Path, n: int, *, summary: bool = True) -> Path:
    """Without message indexes (16 B a message, uncompressed); ``summary`` False: no summary
    section either (a streamed recording), so only a scan counts the messages."""
    from mcap.writer import CompressionType, IndexType, Writer

    with path.open("wb") as f:
        w = Writer(f, compression=CompressionType.ZSTD, chunk_size=64 * 2**20,
                   index_types=IndexType.CHUNK if summary else IndexType.NONE,
                   use_statistics=summary, use_summary_offsets=summary,
                   repeat_channels=summary, repeat_schemas=summary)  # fmt: skip
        w.start()
        schema = w.register_schema("m", "jsonschema", b'{"type": "object"}')
        channel = w.register_channel("/m", "json", schema)
        payload = b'{"v": 1.0}'
        for i in range(n):
            w.add_message(channel, log_time=i * 1000, data=payload, publish_time=i * 1000)
        w.finish()
    return path


def wide_csv(path: Path, n: int) -> Path:
    """One row of ``n`` columns, no header: 2 bytes a column."""
    path.write_text(",".join("1" for _ in range(n)) + "\n")
    return path
