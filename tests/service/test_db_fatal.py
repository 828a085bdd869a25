"""A checkpoint that meets a full disk: DuckDB invalidates the database ("must be restarted
prior to being used again") and refuses every statement after it, reads too. The service
must still recover by itself once space returns (found by the soak's disk phase).

A real DuckDB file on a small tmpfs mounted for the test (root only; skipped elsewhere);
the checkpoint threshold is lowered so that the next commit checkpoints, as a commit does
once the write-ahead log passes 16 MB."""

from __future__ import annotations

import time
from collections.abc import Iterator
from pathlib import Path

import duckdb
import pytest

from bench.soak_disk import SmallDisk
from service.db import Database
from service.storage_health import storage_cause


@pytest.fixture
def small_disk(tmp_path: Path) -> Iterator[SmallDisk]:
    disk = SmallDisk(tmp_path / "disk", 32)
    why_not = disk.mount()
    if why_not is not None:
        pytest.skip(f"cannot mount a small file system here: {why_not}")
    try:
        yield disk
    finally:
        disk.free()
        disk.unmount()


def insert(db: Database, value: str) -> None:
    with db.transaction() as conn:
        conn.execute("INSERT INTO t VALUES (?)", [value])


def until_ok(fn, timeout_s: float = 10.0):  # type: ignore[no-untyped-def]
    deadline = time.monotonic() + timeout_s
    while True:
        try:
            return fn()
        except duckdb.Error:
            if time.monotonic() > deadline:
                raise
            time.sleep(0.1)


def test_a_database_invalidated_by_a_full_disk_is_reopened_when_space_returns(
    small_disk: SmallDisk,
) -> None:
    db = Database(small_disk.mount_point / "x.duckdb")
    try:
        with db.transaction() as conn:
            conn.execute("CREATE TABLE t (a VARCHAR)")
            conn.execute("INSERT INTO t SELECT repeat('y', 100) || i FROM range(20000) r(i)")
        with db.transaction() as conn:
            conn.execute("SET checkpoint_threshold = '1KB'")
        small_disk.fill()
        # the commit is durable, its checkpoint meets the full disk: DuckDB raises, but the
        # row is stored, so the caller must not hear of a failure (it would undo its files)
        insert(db, "during")
        # the invalidated database is reopened: reads answer meanwhile, the file is readable
        assert until_ok(lambda: db.row("SELECT count(*) AS n FROM t")) == {"n": 20001}
        with pytest.raises(duckdb.Error) as failed:
            for i in range(100):  # a write while the disk is still full fails, naming it
                insert(db, f"full-{i}")
        assert storage_cause(failed.value) == "the disk is full"
        small_disk.free()
        until_ok(lambda: insert(db, "after"))
        assert until_ok(lambda: db.row("SELECT a FROM t WHERE a = 'after'")) == {"a": "after"}
        assert db.ready()
    finally:
        db.close()
    reopened = duckdb.connect(str(small_disk.mount_point / "x.duckdb"))  # all of it on disk
    try:
        got = reopened.execute("SELECT count(*) FILTER (a IN ('during', 'after')) FROM t")
        assert got.fetchone() == (2,)
    finally:
        reopened.close()
