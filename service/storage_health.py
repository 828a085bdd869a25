"""Is the storage under the data folder usable? What a failure of it is called, in words.

A full disk, a read-only folder or a lost mount shows up as an ``OSError`` (the archive
files) or a DuckDB error whose message carries the system's reason (the database). Both
are recognised here, in one place, so that the API answers 503 naming the cause, the
runner backs off instead of failing jobs, and ``/readyz`` says not ready, until a write
probe succeeds again.
"""

from __future__ import annotations

import contextlib
import errno
import logging
import os
import threading
import time
from pathlib import Path

log = logging.getLogger("stickslip.storage")

CAUSES = {
    errno.ENOSPC: "the disk is full",
    errno.EDQUOT: "the disk quota is exceeded",
    errno.EROFS: "the file system is read-only",
    errno.EACCES: "permission denied",
    errno.EIO: "an input/output error",
}
# the system's wording, as DuckDB puts it in its messages
_TEXTS = {os.strerror(code): cause for code, cause in CAUSES.items()}
PROBE_BYTES = 64 * 1024
PROBE_EVERY_S = 1.0


def storage_cause(exc: BaseException) -> str | None:
    """The cause in words if ``exc`` is a storage failure, else None."""
    for e in _chain(exc):
        if isinstance(e, OSError) and e.errno in CAUSES:
            return CAUSES[e.errno]
        text = str(e)
        for words, cause in _TEXTS.items():
            if words in text:
                return cause
    return None


def _chain(exc: BaseException) -> list[BaseException]:
    seen: list[BaseException] = []
    e: BaseException | None = exc
    while e is not None and e not in seen:
        seen.append(e)
        e = e.__cause__ or e.__context__
    return seen


def probe(folder: Path) -> str | None:
    """Write, sync and remove a small file in ``folder``: None if that works, else the cause."""
    path = folder / f".probe-{os.getpid()}-{threading.get_ident()}.tmp"
    try:
        folder.mkdir(parents=True, exist_ok=True)
        with open(path, "wb") as f:
            f.write(b"\0" * PROBE_BYTES)
            f.flush()
            os.fsync(f.fileno())
        return None
    except OSError as exc:
        return CAUSES.get(exc.errno or 0, exc.strerror or type(exc).__name__)
    finally:
        with contextlib.suppress(OSError):
            path.unlink()


class StorageHealth:
    """The last storage failure seen, until a probe of every folder succeeds again."""

    def __init__(self, folders: list[Path]) -> None:
        self.folders = folders
        self.cause: str | None = None
        self.since: float | None = None
        self._checked = 0.0
        self._lock = threading.Lock()

    def failed(self, cause: str, where: str) -> None:
        with self._lock:
            if self.cause is None:
                log.error("storage failed: %s (%s); refusing writes until it recovers",
                          cause, where)  # fmt: skip
                self.since = time.monotonic()
            self.cause = cause

    def check(self) -> str | None:
        """The current cause (None: healthy), probing at most every ``PROBE_EVERY_S``."""
        now = time.monotonic()
        if now - self._checked < PROBE_EVERY_S:
            return self.cause
        self._checked = now
        cause = next((c for c in (probe(f) for f in self.folders) if c), None)
        with self._lock:
            if cause is None and self.cause is not None:
                log.warning("storage recovered after %.0f s", now - (self.since or now))
                self.since = None
            elif cause is not None and self.cause is None:
                log.error("storage failed: %s (write probe)", cause)
                self.since = now
            self.cause = cause
        return cause
