"""Random and adversarial uploads of every format through the capped upload reader: each is
answered (its figures, a 413 naming a limit or a 422 naming a field: no other exception),
within the time limit, without the reader's memory passing its cap and with nothing left in
the temporary folder.

Shapes: Parquet of many rows or columns, with NULLs and strings; ``.mat`` files whose headers
claim other sizes than they hold, truncated or with flipped bytes; MCAP with and without a
summary, truncated, flipped; CSV of many columns, rows, odd delimiters, binary and gzip.
"""

from __future__ import annotations

import gzip
import io
import os
import tempfile
import time
from collections.abc import Iterator
from pathlib import Path

import duckdb
import numpy as np
import pytest
import scipy.io
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from bench import hostile_files as hostile
from service.measured.limits import UploadLimits, UploadTooLarge
from service.measured.upload import MeasureOptions
from service.measured.upload_pool import FOLDER_PREFIX, UploadPool
from simcore.errors import ParameterError

LIMITS = UploadLimits(max_rows=20_000, max_columns=50, max_values=200_000,
                      max_decoded_bytes=8 * 2**20, memory_mb=256, timeout_s=10.0)  # fmt: skip
SLACK_S = 5.0  # the API's own work around a read, on a shared machine
FUZZ = settings(max_examples=12, deadline=None, derandomize=True,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])  # fmt: skip


@pytest.fixture(scope="module")
def pool() -> Iterator[UploadPool]:
    p = UploadPool(LIMITS, 1)
    p.warm(wait=True)
    yield p
    p.close()


def _vm_hwm_kb(pool: UploadPool) -> int:
    procs = list((pool._all[0].pool._processes or {}).values())
    for proc in procs:
        try:
            for line in Path(f"/proc/{proc.pid}/status").read_text().splitlines():
                if line.startswith("VmPeak:"):
                    return int(line.split()[1])
        except OSError:
            pass
    return 0


def _cap_kb(pool: UploadPool) -> int:
    procs = list((pool._all[0].pool._processes or {}).values())
    for proc in procs:
        for line in Path(f"/proc/{proc.pid}/limits").read_text().splitlines():
            if line.startswith("Max address space"):
                return int(line.split()[3]) // 1024
    return 0


def answered(pool: UploadPool, data: bytes, fmt: str, map_: tuple[str, ...]) -> None:
    before = {p for p in os.listdir(tempfile.gettempdir()) if p.startswith(FOLDER_PREFIX)}
    t0 = time.monotonic()
    try:
        pool.read(data, f"upload.{fmt}", map=map_, sample_hz=100.0, measure=MeasureOptions())
    except UploadTooLarge as exc:
        assert "STICKSLIP_" in str(exc)
    except ParameterError as exc:
        assert tempfile.gettempdir() not in str(exc) and "np.float64" not in str(exc), exc
    took = time.monotonic() - t0
    assert took < LIMITS.timeout_s + SLACK_S, took
    cap = _cap_kb(pool)
    if cap:  # the reader alive: its peak address space stayed under its cap
        assert _vm_hwm_kb(pool) <= cap
    after = {p for p in os.listdir(tempfile.gettempdir()) if p.startswith(FOLDER_PREFIX)}
    assert after <= before


def _flip(data: bytes, seed: int, n: int) -> bytes:
    rng = np.random.default_rng(seed)
    out = bytearray(data)
    for i in rng.integers(0, len(out), size=n):
        out[i] = int(rng.integers(0, 256))
    return bytes(out)


def _cut(data: bytes, fraction: float) -> bytes:
    return data[: max(1, int(len(data) * fraction))]


damage = st.tuples(st.sampled_from(["none", "flip", "cut"]), st.integers(0, 2**16),
                   st.floats(0.05, 0.99))  # fmt: skip


def _damaged(data: bytes, how: tuple[str, int, float]) -> bytes:
    kind, seed, fraction = how
    if kind == "flip":
        return _flip(data, seed, max(1, int(len(data) * (1 - fraction) * 0.01)))
    if kind == "cut":
        return _cut(data, fraction)
    return data


@FUZZ
@given(rows=st.sampled_from([0, 1, 2, 500, 20_001, 10**6, 10**7]),
       cols=st.sampled_from([1, 3, 49, 51, 300]),
       kind=st.sampled_from(["DOUBLE", "VARCHAR", "NULL", "BIGINT"]), how=damage)  # fmt: skip
def test_parquet(pool, tmp_path: Path, rows: int, cols: int, kind: str, how) -> None:
    cols = min(cols, max(1, 2 * 10**7 // max(rows, 1)))  # what DuckDB writes in a second
    path = tmp_path / f"f{rows}-{cols}.parquet"
    value = {"DOUBLE": "(i%7)::DOUBLE", "VARCHAR": "'a'||i", "NULL": "NULL::DOUBLE",
             "BIGINT": "i"}[kind]  # fmt: skip
    select = ", ".join(f"{value} AS c{j}" for j in range(cols))
    con = duckdb.connect()
    con.execute(f"COPY (SELECT {select} FROM range({rows}) r(i)) TO '{path}' (FORMAT parquet,"
                " COMPRESSION zstd)")  # fmt: skip
    con.close()
    answered(pool, _damaged(path.read_bytes(), how), "parquet", ("bit_speed=c0:rpm",))


@FUZZ
@given(rows=st.sampled_from([1, 3, 1000, 20_001, 2 * 10**6]),
       lie=st.sampled_from([None, (1, 1), (10**9, 1), (2**31 - 1, 2**31 - 1), (0, 5), (-1, 3)]),
       how=damage)  # fmt: skip
def test_mat(pool, tmp_path: Path, rows: int, lie, how) -> None:
    path = hostile.mat_rows(tmp_path / "f.mat", rows, dims=lie)
    answered(pool, _damaged(path.read_bytes(), how), "mat", ("bit_speed=x:rpm",))


@FUZZ
@given(rows=st.integers(2, 3000), cols=st.integers(1, 80), compress=st.booleans(), how=damage)
def test_mat_written_by_scipy(pool, rows: int, cols: int, compress: bool, how) -> None:
    buf = io.BytesIO()
    scipy.io.savemat(buf, {"x": np.arange(rows * cols, dtype=float).reshape(rows, cols)},
                     do_compression=compress)  # fmt: skip
    answered(pool, _damaged(buf.getvalue(), how), "mat", ("bit_speed=x#1:rpm",))


@FUZZ
@given(n=st.sampled_from([0, 1, 100, 20_001, 60_000]), summary=st.booleans(), how=damage)
def test_mcap(pool, tmp_path: Path, n: int, summary: bool, how) -> None:
    path = hostile.mcap_messages(tmp_path / "f.mcap", n, summary=summary)
    answered(pool, _damaged(path.read_bytes(), how), "mcap", ("bit_speed=/m.v:rpm",))


@FUZZ
@given(rows=st.sampled_from([0, 1, 5, 20_001, 60_000]), cols=st.sampled_from([1, 2, 49, 51, 5000]),
       sep=st.sampled_from([",", ";", "\t", "|", " "]), header=st.booleans(),
       wrap=st.sampled_from(["plain", "gzip", "junk", "quotes"]))  # fmt: skip
def test_csv(pool, rows: int, cols: int, sep: str, header: bool, wrap: str) -> None:
    lines = [sep.join(f"c{j}" for j in range(cols))] if header else []
    row = sep.join("1.5" for _ in range(cols))
    data = ("\n".join(lines + [row] * rows) + "\n").encode()
    if wrap == "gzip":
        data = gzip.compress(data)
    elif wrap == "junk":
        data = _flip(data, rows + cols, max(1, len(data) // 50))
    elif wrap == "quotes":
        data = b'"' + data.replace(b"\n", b'"\n"', 3)
    answered(pool, data, "csv", ("bit_speed=#1:rpm",))


@FUZZ
@given(data=st.binary(max_size=4096), fmt=st.sampled_from(["csv", "parquet", "mat", "mcap"]))
def test_random_bytes(pool, data: bytes, fmt: str) -> None:
    column = "/m.v" if fmt == "mcap" else "#1" if fmt == "csv" else "x"
    answered(pool, data, fmt, (f"bit_speed={column}:rpm",))
