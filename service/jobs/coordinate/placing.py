"""Where a run's archive ends up: the one rule the runner and a coordinator both follow.

A run comes back from its worker with its archive as bytes (a Dask worker) or already
written at its final place (a local pool worker, ``JobSpec.archive_dir``). Either way the
API-side code ends with the file at ``archive/run-<id>.mcap`` and a row that points to it;
bytes are written here with the same atomic write the worker uses (temporary name, fsync,
rename).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from ...archive.writer import archive_filename, save_archive_bytes
from ..work.job import RunOutcome


def archive_error(exc: OSError | ValueError) -> str:
    """A job's error for an archive that could not be written: the reason without the
    server's paths (the job's error is public; an OSError's text names the file)."""
    reason = (exc.strerror or type(exc).__name__) if isinstance(exc, OSError) else str(exc)
    return f"archive failed: {reason}"


def placed_row(run: RunOutcome, archive_dir: Path, written: list[Path]) -> dict[str, Any]:
    """``run``'s row, pointing to its archive once that is in ``archive_dir`` (appended to
    ``written``, so that a caller that fails later removes it)."""
    row = dict(run.row)
    if run.written is not None:
        path, size = Path(run.written), run.written_bytes
    elif run.archive is not None:
        archive_dir.mkdir(parents=True, exist_ok=True)
        path, size = (
            save_archive_bytes(run.archive, archive_dir, run_id=run.run_id),
            len(run.archive),
        )
    else:
        return row
    written.append(path)
    row["archive_path"] = f"archive/{archive_filename(run.run_id)}"
    row["archive_bytes"] = size
    return row
