"""Answers derived from the stored runs and cells, kept until the next change.

The runs list, a run and a recommendation read only runs, cells and formations, which
change when a job's results land (or runs are deleted); :attr:`service.db.Database.generation`
counts those changes. An answer is kept for the generation it was computed in. Before a
change is counted, :meth:`ReadCache.prepare` (one of the database's ``preparers``, run by
the committing thread) recomputes the most recently asked answers from the committed data
and installs them beside the previous ones: until the count, readers are served the
previous answers (the data they can see: a job whose results these are is not reported
finished before, ``service/api/routes/jobs.py``), from then on the new ones, and none waits
for an answer to be recomputed. Storing a 400-cell job while a recommendation was asked 50
times a second made readers wait up to 150 ms when the answers were recomputed after the
count, one after the other, the largest pages first.
An answer that was not prepared is computed once per version: readers who ask for it
meanwhile wait for that computation rather than repeat it beside it.
The functions computed are the routes' own (``service.recommend``, ``service.db``);
the cache only remembers what they returned.
"""

from __future__ import annotations

import logging
import threading
import time
from collections import OrderedDict
from collections.abc import Callable, Hashable
from concurrent.futures import Future
from typing import Any, NamedTuple

import anyio

from ..db import Database

log = logging.getLogger("stickslip.api")
MAX_ENTRIES = 1024
# answers recomputed before a change is counted: those asked since the previous change, the
# most recently asked first, at most PREPARED of them for at most PREPARE_BUDGET_S (the
# committing thread holds the write lock meanwhile: writers wait, readers do not, but each
# answer holds the GIL while it is serialised). What is left is computed by its next reader:
# a page of 1,000 runs asked once is not worth 80 ms of every reader's time at each change.
PREPARED = 64
PREPARE_BUDGET_S = 0.5
MISSING: Any = object()  # what peek() answers when nothing is kept


class _Entry(NamedTuple):
    version: int
    value: Any
    compute: Callable[[], Any]
    stable: bool
    # the previous version's answer: served until the version an answer was prepared for
    # is counted
    before: tuple[int, Any] | None = None


class ReadCache:
    """``stable`` answers (one run, one finished job) change only when runs are deleted
    (:attr:`Database.removals`); the others (lists, recommendations) whenever runs or cells
    change (:attr:`Database.generation`)."""

    def __init__(self, db: Database, max_entries: int = MAX_ENTRIES) -> None:
        self.db = db
        self.max_entries = max_entries
        self._entries: OrderedDict[Hashable, _Entry] = OrderedDict()
        self._lock = threading.Lock()
        self._running: dict[tuple[Hashable, int], Future[Any]] = {}
        self.hits = 0
        self.misses = 0
        self.prepared = 0  # answers prepared before a change was counted
        self._asked: set[Hashable] = set()  # keys asked since the last prepare()

    def version(self, stable: bool) -> int:
        """The version of the data an answer (``stable`` or not) is valid for."""
        return self.db.removals if stable else self.db.generation

    def peek(self, key: Hashable, *, stable: bool = False) -> Any:
        """The answer kept for ``key`` in the current version, or MISSING."""
        with self._lock:
            hit = self._entries.get(key)
            if hit is None:
                return MISSING
            version = self.version(stable)
            if hit.version == version:
                found = hit.value
            elif hit.before is not None and hit.before[0] == version:
                found = hit.before[1]  # a newer one is prepared, not counted yet
            else:
                return MISSING
            self._entries.move_to_end(key)
            self._asked.add(key)
            self.hits += 1
            return found

    async def aget(self, key: Hashable, compute: Callable[[], Any], *, stable: bool = False) -> Any:
        """:meth:`get` for an ``async`` route: a hit is answered on the event loop, a miss
        is computed in a worker thread (it runs SQL)."""
        found = self.peek(key, stable=stable)
        if found is not MISSING:
            return found
        return await anyio.to_thread.run_sync(lambda: self.get(key, compute, stable=stable))

    def get(self, key: Hashable, compute: Callable[[], Any], *, stable: bool = False) -> Any:
        """``compute()``, or what it returned earlier in the current version."""
        found = self.peek(key, stable=stable)
        if found is not MISSING:
            return found
        version = self.version(stable)
        with self._lock:
            self.misses += 1
            self._asked.add(key)
        value = self._once(key, version, compute)
        self.remember(key, version, value, compute, stable=stable)
        return value

    def _once(self, key: Hashable, version: int, compute: Callable[[], Any]) -> Any:
        """``compute()`` once per answer and version: readers who ask while another reader
        computes it wait for that computation instead of running the same SQL beside it."""
        with self._lock:
            running = self._running.get((key, version))
            owner = running is None
            if running is None:
                running = self._running[(key, version)] = Future()
        if not owner:
            return running.result()
        try:
            value = compute()
        except BaseException as exc:
            running.set_exception(exc)
            raise
        else:
            running.set_result(value)
            return value
        finally:
            with self._lock:
                self._running.pop((key, version), None)

    def remember(
        self,
        key: Hashable,
        version: int,
        value: Any,
        compute: Callable[[], Any],
        *,
        stable: bool = False,
    ) -> None:
        """Keep ``value``, computed from the data of ``version``; ``compute`` refreshes it."""
        if value is None and stable:
            return  # a run or job not found yet: it may be stored without a removal
        with self._lock:
            known = self._entries.get(key)
            if known is not None and known.version > version:
                return  # a newer answer is already there
            before = known.before if known is not None and known.version == version else None
            if known is not None and known.version < version:
                before = (known.version, known.value)
            self._entries[key] = _Entry(version, value, compute, stable, before)
            self._entries.move_to_end(key)
            while len(self._entries) > self.max_entries:
                self._entries.popitem(last=False)

    def prepare(self, version: int) -> Callable[[], None]:
        """Recompute the most recently asked answers (not ``stable`` ones) from the committed
        data, for ``version`` (the next generation); returns what installs them. Called by
        :meth:`Database._count <service.db.Database.changed>` before the version is counted,
        under the write lock."""
        with self._lock:
            recent = [(k, e.compute) for k, e in reversed(self._entries.items())
                      if not e.stable and k in self._asked]  # fmt: skip
            self._asked.clear()
        t0 = time.perf_counter()
        ready = []
        for key, compute in recent[:PREPARED]:
            if time.perf_counter() - t0 > PREPARE_BUDGET_S:
                break
            try:
                ready.append((key, compute(), compute))
            except Exception:  # not kept: its next reader computes it (and gets the error)
                log.debug("could not prepare a cached answer", exc_info=True)
        spent_s = time.perf_counter() - t0
        log.info("prepared %d of %d cached answers in %.3f s", len(ready), len(recent), spent_s)

        def install() -> None:
            for key, value, compute in ready:
                self.remember(key, version, value, compute)
            self.prepared += len(ready)

        return install
