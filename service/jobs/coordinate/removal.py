"""Removing archive files no row points to: a job's that ended without storing them, a
deleted run's (``DELETE /v1/runs/{id}``, retention). A file a row points to stays whatever
asked."""

from __future__ import annotations

import contextlib
import logging
from pathlib import Path

from ...archive.display_copy import DISPLAY_DIR
from ...archive.writer import archive_filename
from ...db import Database, runs_table

log = logging.getLogger("stickslip.jobs")


def remove_archives(data_dir: Path, paths: list[str]) -> int:
    """Remove the archive files of deleted runs, or of runs a job ended without storing
    (paths relative to ``data_dir``), and each one's display copy (derived from it:
    :mod:`service.archive.display_copy`). Returns how many archives were removed."""
    removed = 0
    for rel in paths:
        path = data_dir / rel
        with contextlib.suppress(OSError):
            (data_dir / DISPLAY_DIR / Path(rel).name).unlink(missing_ok=True)
        try:
            path.unlink()
            removed += 1
        except FileNotFoundError:
            continue
        except OSError as exc:  # left for the start-up sweep: no row points to it now
            log.warning("could not remove the archive %s of a run no row points to: %s",
                        path.name, exc)  # fmt: skip
    return removed


def remove_runs(db: Database, archive_dir: Path, run_ids: set[str]) -> None:
    """Remove the archives of runs no row nor kept chunk points to (a job that ended
    without storing them); the ones a row points to stay whatever asked."""
    gone = runs_table.unreferenced(db, run_ids)
    remove_archives(archive_dir.parent,
                    [f"{archive_dir.name}/{archive_filename(r)}" for r in gone])  # fmt: skip


def unlink(paths: list[Path]) -> None:
    """Remove files this process just wrote and no row will point to."""
    for path in paths:
        with contextlib.suppress(FileNotFoundError):
            path.unlink()
