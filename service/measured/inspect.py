"""How much a measurement file decodes to, read from its own headers before it is decoded.

One inspector per file type (the registry :data:`INSPECTORS`), each raising
:class:`~service.measured.limits.UploadTooLarge` at the first bound the file passes:

* Parquet: the footer's row count and leaf columns, and the column chunks' uncompressed
  sizes (DuckDB's ``parquet_file_metadata``/``parquet_metadata``/``parquet_schema``).
* MATLAB ``.mat``: v4 headers give rows x columns of each variable; v5 element headers give
  each top-level variable's dimensions (a compressed one's from the first bytes of its zlib
  stream), and a compressed element is counted to its decompressed size, stopping past the
  bound (nothing decoded is kept).
* MCAP: the summary's statistics (message count) and chunk indexes (uncompressed sizes);
  a file without them is scanned: chunks' declared sizes first, then its messages counted,
  stopping past the bound.
* CSV and LAS: their lines and the widest line's delimiters (or fields) (a 980 KB line of 490,000 columns kept
  DuckDB's sniffer busy for minutes).

The header of a hostile file can lie; what it hides is bounded by the parse's memory cap
and time limit (:mod:`service.measured.pool`), not here.
"""

from __future__ import annotations

import struct
import zlib
from collections.abc import Callable
from pathlib import Path
from typing import Any

import duckdb

from .limits import UploadLimits, UploadTooLarge, check

Inspector = Callable[[Path, UploadLimits], None]

# bytes of one value as numpy holds it, by MATLAB class (mxCHAR: numpy's 4-byte unicode;
# a cell's or struct's element: an object pointer and its array, ~100 B)
_MAT_CLASS_BYTES = {1: 112, 2: 112, 3: 112, 4: 4, 5: 8, 6: 8, 7: 4, 8: 1, 9: 1, 10: 2,
                    11: 2, 12: 4, 13: 4, 14: 8, 15: 8}  # fmt: skip
_MI_MATRIX, _MI_COMPRESSED = 14, 15
_MAT_SPARSE = 5
_READ = 1 << 16
_HEAD = 512  # bytes of an inflated element that hold its flags, dimensions and name


def inspect_file(path: Path, limits: UploadLimits) -> None:
    """Check ``path`` (its type by suffix) against ``limits``; a type without an inspector
    passes (the reader refuses it)."""
    inspector = INSPECTORS.get(path.suffix.lower())
    if inspector is not None:
        inspector(path, limits)


# -- CSV ------------------------------------------------------------------------------------


def inspect_csv(path: Path, limits: UploadLimits) -> None:
    data = path.read_bytes()
    lines = data.count(b"\n") + (0 if data.endswith(b"\n") or not data else 1)
    widest = max((len(line) for line in data.splitlines()), default=0)
    columns = 1
    if widest:
        # every candidate delimiter on the widest lines: an upper bound of what DuckDB's
        # sniffer can settle on (a quoted field's delimiters count too: a bound, not a parse)
        candidates = sorted(data.splitlines(), key=len, reverse=True)[:8]
        columns = 1 + max(line.count(d) for line in candidates for d in (b",", b";", b"\t", b"|"))
    check(limits, "the CSV file", rows=lines, columns=columns, nbytes=len(data))


def inspect_las(path: Path, limits: UploadLimits) -> None:
    """A LAS file's lines and its widest line's whitespace-separated fields."""
    data = path.read_bytes()
    lines = data.splitlines()
    widest = sorted(lines, key=len, reverse=True)[:8]
    columns = max((len(line.split()) for line in widest), default=1)
    check(limits, "the LAS file", rows=len(lines), columns=columns, nbytes=len(data))


# -- Parquet ----------------------------------------------------------------------------------


def inspect_parquet(path: Path, limits: UploadLimits) -> None:
    con = duckdb.connect()
    try:
        name = str(path)
        (rows,) = con.execute("SELECT sum(num_rows) FROM parquet_file_metadata(?)", [name]).fetchone() or (0,)  # fmt: skip
        (leaves,) = con.execute(
            "SELECT count(*) FROM parquet_schema(?) WHERE coalesce(num_children, 0) = 0", [name]
        ).fetchone() or (0,)
        (packed,) = con.execute(
            "SELECT coalesce(sum(total_uncompressed_size), 0) FROM parquet_metadata(?)", [name]
        ).fetchone() or (0,)
    except duckdb.Error:
        return  # not a Parquet file: the reader says so, naming it
    finally:
        con.close()
    rows, columns = int(rows or 0), int(leaves or 0)
    # dictionary and run-length pages decode to far more than they take: 8 B a value at least
    nbytes = max(int(packed or 0), 8 * rows * columns)
    check(limits, "the Parquet file", rows=rows, columns=columns, nbytes=nbytes)


# -- MATLAB .mat ---------------------------------------------------------------------------


def inspect_mat(path: Path, limits: UploadLimits) -> None:
    with path.open("rb") as f:
        head = f.read(128)
        if len(head) < 128 or 0 in head[:4]:
            f.seek(0)
            _mat_v4(f, limits)
            return
        endian = "<" if head[126:128] == b"IM" else ">"
        total, variables = 0, 0

        def matrix(first: bytes) -> None:  # an inflated element: its tag, then its data
            _mat_matrix(first[8:], endian, limits)

        while True:
            tag = f.read(8)
            if len(tag) < 8:
                return
            kind, nbytes = struct.unpack(endian + "II", tag)
            if kind >> 16:  # a small data element: its 4 bytes of data were the tag's
                continue
            variables += 1
            if variables > limits.max_columns:
                raise UploadTooLarge.over(
                    limits, "max_columns", variables, "the .mat file", at_least=True
                )
            if kind == _MI_COMPRESSED:
                total += _inflated(f, nbytes, limits.max_decoded_bytes - total, matrix)
            else:
                start = f.tell()
                if kind == _MI_MATRIX:
                    _mat_matrix(f.read(min(nbytes, 4096)), endian, limits)
                total += nbytes
                f.seek(start + nbytes + (-nbytes % 8))
            if total > limits.max_decoded_bytes:
                raise UploadTooLarge.over(
                    limits, "max_decoded_bytes", total, "the .mat file", at_least=True
                )


def _inflated(f: Any, nbytes: int, budget: int, first: Callable[[bytes], None]) -> int:
    """The decompressed size of a compressed element of ``nbytes``, read from ``f``;
    ``first`` is handed its first bytes as soon as they are out (a refusal then costs no
    more). Stops once the size passes ``budget``; nothing decompressed is kept."""
    inflater = zlib.decompressobj()
    head, size, left, seen = b"", 0, nbytes, False
    while left > 0 and size <= budget:
        piece = f.read(min(_READ, left))
        if not piece:
            break
        left -= len(piece)
        try:
            out = inflater.decompress(piece, _READ)
            while True:
                size += len(out)
                if not seen:
                    head += out[: _HEAD - len(head)]
                    if len(head) >= _HEAD:
                        seen = True
                        first(head)
                if size > budget or not inflater.unconsumed_tail:
                    break
                out = inflater.decompress(inflater.unconsumed_tail, _READ)
        except zlib.error:
            break  # a broken stream: the reader names it
    if not seen and len(head) >= 8:
        first(head)
    if left > 0:
        f.seek(left, 1)
    return size


def _mat_matrix(body: bytes, endian: str, limits: UploadLimits) -> None:
    """The array flags and dimensions at the start of a miMATRIX element's data."""
    flags = _element(body, 0, endian)
    if flags is None:
        return
    (word,), after = struct.unpack(endian + "I", flags[0][:4]), flags[1]
    cls = word & 0xFF
    dims = _element(body, after, endian)
    if dims is None or len(dims[0]) < 8:
        return
    shape = struct.unpack(endian + f"{len(dims[0]) // 4}i", dims[0][: len(dims[0]) // 4 * 4])
    _check_shape(shape, cls, limits)


def _element(body: bytes, at: int, endian: str) -> tuple[bytes, int] | None:
    """(data, offset after) of the element at ``at``."""
    if len(body) < at + 8:
        return None
    kind, nbytes = struct.unpack(endian + "II", body[at : at + 8])
    if kind >> 16:
        return body[at + 4 : at + 4 + (kind >> 16)], at + 8
    end = at + 8 + nbytes
    return body[at + 8 : end], end + (-nbytes % 8)


def _check_shape(shape: tuple[int, ...], cls: int, limits: UploadLimits) -> None:
    dims = [max(int(d), 0) for d in shape] or [0]
    rows = max(dims)  # a vector's length, a matrix's longest side
    values = 1
    for d in dims:
        values *= d
    columns = values // rows if rows else 0
    if cls == _MAT_SPARSE:  # scipy holds a column pointer per column, whatever it holds
        values = rows
    check(limits, "a variable of the .mat file", rows=rows, columns=columns,
          nbytes=values * _MAT_CLASS_BYTES.get(cls, 8))  # fmt: skip


def _mat_v4(f: object, limits: UploadLimits) -> None:
    read, seek = f.read, f.seek  # type: ignore[attr-defined]
    total = 0
    while True:
        header = read(20)
        if len(header) < 20:
            return
        for endian in ("<", ">"):
            mopt, mrows, ncols, imagf, namlen = struct.unpack(endian + "5i", header)
            if 0 <= mopt < 5000:
                break
        else:
            return  # not v4 either: the reader names it
        size = (8, 4, 4, 2, 2, 1)[min((mopt // 10) % 10, 5)]
        rows, cols = max(mrows, 0), max(ncols, 0)
        nbytes = rows * cols * size * (2 if imagf else 1)
        check(limits, "a variable of the .mat file", rows=max(rows, cols),
              columns=min(rows, cols), nbytes=max(nbytes, rows * cols * 8))  # fmt: skip
        total += nbytes
        if total > limits.max_decoded_bytes:
            raise UploadTooLarge.over(limits, "max_decoded_bytes", total, "the .mat file")
        seek(max(namlen, 0) + nbytes, 1)


# -- MCAP -----------------------------------------------------------------------------------


def inspect_mcap(path: Path, limits: UploadLimits) -> None:
    from mcap.reader import make_reader

    try:
        with path.open("rb") as f:
            summary = make_reader(f).get_summary()
    except Exception:  # not indexed, or not MCAP (the library fails in many ways): scanned
        summary = None
    if summary is not None and summary.statistics is not None:
        unpacked = sum(c.uncompressed_size for c in summary.chunk_indexes)
        stats = summary.statistics
        check(limits, _MCAP, rows=stats.message_count, columns=stats.channel_count,
              nbytes=unpacked, noun="messages")  # fmt: skip
        return
    data = path.read_bytes()
    if data[:8] != _MCAP_MAGIC:
        return  # the reader names it
    _McapCount(limits).records(data, 8, declared_first=True)


# MCAP records (https://mcap.dev/spec): opcode (1 byte) and length (uint64 LE), then the body
_MCAP = "the MCAP file"
_MCAP_MAGIC = b"\x89MCAP0\r\n"
_OP_MESSAGE, _OP_CHUNK = 0x05, 0x06


class _McapCount:
    """Messages and decompressed bytes of an MCAP file without a summary, walking the
    records' headers (the library's stream reader decodes every record: 23,000 a second)."""

    def __init__(self, limits: UploadLimits) -> None:
        self.limits = limits
        self.messages = 0
        self.unpacked = 0

    def records(self, data: bytes, at: int, *, declared_first: bool = False) -> None:
        if declared_first:  # every chunk's declared size, before any is decompressed
            self._walk(data, at, count=False)
        self._walk(data, at, count=True)

    def _walk(self, data: bytes, at: int, *, count: bool) -> None:
        limits, end = self.limits, len(data)
        while at + 9 <= end:
            op = data[at]
            (length,) = struct.unpack_from("<Q", data, at + 1)
            body = at + 9
            at = body + length
            if op == _OP_MESSAGE and count:
                self.messages += 1
                if self.messages > limits.max_rows:
                    raise UploadTooLarge.over(limits, "max_rows", self.messages, _MCAP,
                                              at_least=True, noun="messages")  # fmt: skip
            elif op == _OP_CHUNK and body + 28 <= end:
                (size,) = struct.unpack_from("<Q", data, body + 16)
                if not count:
                    self.unpacked += size
                    if self.unpacked > limits.max_decoded_bytes:
                        raise UploadTooLarge.over(limits, "max_decoded_bytes", self.unpacked,
                                                  _MCAP, at_least=True)  # fmt: skip
                    continue
                self._walk(self._chunk(data, body, size), 0, count=True)

    @staticmethod
    def _chunk(data: bytes, body: int, size: int) -> bytes:
        """A chunk's records, decompressed to (at most) its declared ``size``."""
        (name_len,) = struct.unpack_from("<I", data, body + 28)
        name = data[body + 32 : body + 32 + name_len].decode("ascii", "replace")
        start = body + 32 + name_len
        (n,) = struct.unpack_from("<Q", data, start)
        packed = data[start + 8 : start + 8 + n]
        try:
            if name == "zstd":
                import zstandard

                return zstandard.ZstdDecompressor().decompress(packed, max_output_size=size)
            if name == "lz4":
                import lz4.frame

                return bytes(lz4.frame.decompress(packed))[:size]
        except Exception:
            return b""  # a broken chunk: the reader names it
        return packed if not name else b""


INSPECTORS: dict[str, Inspector] = {
    ".csv": inspect_csv,
    ".txt": inspect_csv,
    ".tsv": inspect_csv,
    ".las": inspect_las,
    ".parquet": inspect_parquet,
    ".mat": inspect_mat,
    ".mcap": inspect_mcap,
}
