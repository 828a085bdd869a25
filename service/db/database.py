"""The DuckDB database of the API process: one writer, concurrent readers.

DuckDB lets one process open a database file; the API process is that process and workers
never open the file. Writes go through :meth:`Database.transaction` on the main connection,
under a lock, so request threads and the job runner thread never interleave a transaction.
Reads (:meth:`Database.rows`) do not take that lock: each thread reads through its own
cursor (a DuckDB connection to the same database), so reads run side by side, and beside
a write, each seeing the last committed state.

``generation`` counts the commits that changed runs or cells (:meth:`changed`): caches of
what is derived from them (:mod:`service.api.cache`) are valid for one generation. A change
is counted only once its ``preparers`` have computed their answers for the new generation
from the committed data (under the write lock: no other commit comes between): readers are
served the previous generation's answers until then and the new ones from then on, so none
waits for an answer to be recomputed after results land.

A fatal DuckDB error (a checkpoint that met a full disk) invalidates the database: DuckDB
refuses every statement after it until the database is opened again. The next access
reopens it (at most once every ``REOPEN_EVERY_S``; the write-ahead log is replayed, nothing
committed is lost), so the service recovers by itself when space returns. A commit that
DuckDB reports as durable although its automatic checkpoint failed is a commit: the
caller is not told it failed (it would remove the files the new rows point to).
"""

from __future__ import annotations

import contextlib
import json
import logging
import threading
import time
from collections.abc import Callable, Iterator, Mapping, Sequence
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import duckdb

log = logging.getLogger("stickslip.db")
REOPEN_EVERY_S = 1.0
# DuckDB's words when the commit itself was written and only the checkpoint after it failed
_DURABLE = "COMMIT succeeded and is durable"


class Database:
    def __init__(self, path: Path | str, *, read_only: bool = False) -> None:
        self.path = Path(path)
        if not read_only:
            self.path.parent.mkdir(parents=True, exist_ok=True)
        self._conn = duckdb.connect(str(self.path), read_only=read_only)
        self._lock = threading.RLock()
        self._local = threading.local()
        self._cursors: list[duckdb.DuckDBPyConnection] = []
        self._cursors_lock = threading.Lock()
        self.generation = 0
        self.removals = 0  # commits that deleted runs: what one run or job shows changes
        self._epoch = 0  # opens of the database: a thread's cursor of an older one is dropped
        self._broken: duckdb.Error | None = None  # the fatal error that invalidated it
        self._reopen_at = 0.0
        # each is given the next generation and returns what installs its answers for it
        self.preparers: list[Callable[[int], Callable[[], None]]] = []

    def close(self) -> None:
        with self._lock, self._cursors_lock:
            for cur in self._cursors:
                cur.close()
            self._cursors.clear()
            self._conn.close()

    def changed(self) -> None:
        """Runs or cells changed (after the commit): derived caches are stale."""
        self._count(removal=False)

    def removed(self) -> None:
        """Stored runs were deleted or changed (after the commit): cached single runs and
        jobs are stale too."""
        self._count(removal=True)

    def _count(self, *, removal: bool) -> None:
        """The preparers' answers for the next generation, installed, then the change
        counted; under the write lock, so the answers are those of this commit's data."""
        with self._lock:
            following = self.generation + 1
            installs = []
            for prepare in self.preparers:
                try:
                    installs.append(prepare(following))
                except Exception:  # readers compute what was not prepared
                    log.warning("could not prepare answers for readers", exc_info=True)
            for install in installs:
                install()
            if removal:
                self.removals += 1
            self.generation = following

    def _cursor(self) -> duckdb.DuckDBPyConnection:
        self._check_open()
        epoch, cur = getattr(self._local, "cursor", (None, None))
        if cur is None or epoch != self._epoch:
            with self._cursors_lock:
                cur = self._conn.cursor()
                self._cursors.append(cur)
            self._local.cursor = (self._epoch, cur)
        return cur

    def _fatal(self, exc: BaseException) -> None:
        """Note a fatal error: the database is reopened on the next access."""
        if isinstance(exc, duckdb.FatalException) and self._broken is None:
            self._broken = exc
            log.error("the database was invalidated (%s); reopening it",
                      str(exc).splitlines()[-1][:300])  # fmt: skip

    def _check_open(self) -> None:
        """Reopen an invalidated database, or raise the error that invalidated it while that
        cannot be done yet."""
        if self._broken is None:
            return
        with self._lock, self._cursors_lock:
            broken = self._broken
            if broken is None:
                return
            if time.monotonic() < self._reopen_at:
                raise broken
            self._reopen_at = time.monotonic() + REOPEN_EVERY_S
            for cur in self._cursors:
                with contextlib.suppress(duckdb.Error):
                    cur.close()
            self._cursors.clear()
            with contextlib.suppress(duckdb.Error):
                self._conn.close()
            try:
                self._conn = duckdb.connect(str(self.path))
            except duckdb.Error as exc:
                log.warning("could not reopen the database yet: %s", exc)
                raise broken from exc
            self._broken = None
            self._epoch += 1
        log.warning("the database was reopened")
        self.removed()  # what was cached may predate commits it lost sight of

    @contextmanager
    def transaction(self, *, changes: str = "any") -> Iterator[duckdb.DuckDBPyConnection]:
        """All statements in the block commit together or not at all.

        ``changes`` says what the block may change, for the caches: ``"none"`` (no run,
        cell or formation: only jobs), ``"added"`` (new runs, cells or formations; the stored
        ones stay as they are) or ``"any"`` (the default: anything may have changed)."""
        with self._lock:
            self._check_open()
            try:
                self._conn.execute("BEGIN TRANSACTION")
            except duckdb.Error as exc:
                self._fatal(exc)
                raise
            try:
                yield self._conn
            except BaseException as exc:
                self._fatal(exc)
                with contextlib.suppress(duckdb.Error):  # an invalidated one refuses it
                    self._conn.execute("ROLLBACK")
                raise
            try:
                self._conn.execute("COMMIT")
            except duckdb.Error as exc:
                self._fatal(exc)
                if _DURABLE not in str(exc):
                    raise
                log.warning("a commit was durable though its checkpoint failed")
            if changes == "added":
                self.changed()
            elif changes != "none":
                self.removed()

    def rows(
        self, sql: str, params: Sequence[Any] | Mapping[str, Any] = ()
    ) -> list[dict[str, Any]]:
        args = dict(params) if isinstance(params, Mapping) else list(params)
        try:
            cur = self._cursor().execute(sql, args)
            names = [d[0] for d in cur.description]
            return [dict(zip(names, row, strict=True)) for row in cur.fetchall()]
        except duckdb.Error as exc:
            self._fatal(exc)
            raise

    def row(
        self, sql: str, params: Sequence[Any] | Mapping[str, Any] = ()
    ) -> dict[str, Any] | None:
        found = self.rows(sql, params)
        return found[0] if found else None

    def ready(self) -> bool:
        try:
            self._cursor().execute("SELECT 1").fetchone()
            return True
        except duckdb.Error as exc:
            self._fatal(exc)
            return False


def dumps(value: object) -> str:
    """JSON for a JSON column: no NaN or Infinity (they become null upstream)."""
    return json.dumps(value, allow_nan=False, separators=(",", ":"))


def loads(value: str | None) -> Any:
    return None if value is None else json.loads(value)
