"""The start-up sweep of the archive folder: leftovers of writes and attempts that never
reached their commit. Only safe while no job is being stored (before the runner starts)."""

from __future__ import annotations

import logging
import re
from pathlib import Path

from ...db import Database, runs_table

log = logging.getLogger("stickslip.jobs")
# what the archive folder holds: run-<id>.mcap and temporary files named ".*.tmp" (those of
# save_archive_bytes are ".run-<id>.mcap.<random>.tmp"); the sweep touches nothing else
# the runner's own archives only (run ids are uuid5 hex, service.jobs.work.job.run_id_for):
# an archive another command wrote into the folder (`stickslip measure --archive`, its
# run-measured-NAME.mcap) is not the runner's to remove
_ARCHIVE = re.compile(r"run-(?P<id>[0-9a-f]{32})\.mcap")
_TEMPORARY = re.compile(r"\..+\.tmp")


def sweep_archives(db: Database, archive_dir: Path) -> list[Path]:
    """Remove leftover temporary archive files (``.*.tmp``) and archives that no run row
    points to (orphans of attempts killed between the rename and the commit; a re-run
    writes them again). A file a row points to, by its archive path or by its run id,
    is never removed; nor is any file the runner does not write. Returns the removed
    paths."""
    if not archive_dir.is_dir():
        return []
    paths, run_ids = runs_table.archive_references(db)
    kept = {Path(p).name for p in paths}
    removed = []
    for path in sorted(archive_dir.iterdir()):
        if path.is_symlink() or not path.is_file():
            continue
        archive = _ARCHIVE.fullmatch(path.name)
        if archive is not None:
            if path.name in kept or archive["id"] in run_ids:
                continue
        elif not _TEMPORARY.fullmatch(path.name):
            continue
        try:
            path.unlink()
        except FileNotFoundError:
            continue
        except OSError as exc:
            log.warning("could not remove leftover archive file %s: %s", path, exc)
            continue
        log.warning("removed leftover archive file %s (%s)", path,
                    "no run row points to it" if archive else "an unfinished write")  # fmt: skip
        removed.append(path)
    return removed
