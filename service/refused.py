"""The server cannot take this now: what is full, and when asking again may help.

Raised where a request meets a bound of the server (the job queue, the disk, the archive
budget at submission; every upload reader busy); the API answers it with its status and
``Retry-After``. Kept below the jobs and the measurement readers, which both raise it.
"""

from __future__ import annotations


class Refused(Exception):
    """The server cannot take the job now."""

    def __init__(self, status: int, detail: str, retry_after_s: int | None = None) -> None:
        super().__init__(detail)
        self.status = status
        self.detail = detail
        self.retry_after_s = retry_after_s
