"""The paths under which a run is opened in the viewer, and its measurement's derived files
(:mod:`service.api.routes.run_views`): functions of the run's id only, so a run's JSON,
which names them, is the same for every client."""

from __future__ import annotations

from pathlib import Path

from ..archive.writer import archive_filename

MEASURED_DIR = "measured"  # under the data folder: derived files, made again when missing


def viewer_path(run_id: str) -> str:
    return f"/v1/runs/{run_id}/viewer"


def overlay_path(run_id: str) -> str:
    return f"/v1/runs/{run_id}/overlay"


def measured_url(run_id: str) -> str:
    """The measurement's archive: a path ending in ``.mcap`` (the viewer picks its reader by
    it), named unlike the run's own ``run-<id>.mcap``."""
    return f"/v1/runs/{run_id}/measured-{run_id}.mcap"


def overlay_layout_url(run_id: str) -> str:
    """The overlay's layout: the viewer imports it as ``overlay-<id>``, not over the run's."""
    return f"/v1/runs/{run_id}/overlay-{run_id}.json"


def measured_file(data_dir: Path, run_id: str, suffix: str) -> Path:
    """Where the run's measurement archive (``.mcap``) and its paths (``.json``) are kept."""
    return data_dir / MEASURED_DIR / archive_filename(run_id).replace(".mcap", suffix)


def remove_measured(data_dir: Path, run_id: str) -> None:
    """Drop a run's measurement files (derived: made again from its job when asked for)."""
    for suffix in (".mcap", ".json"):
        measured_file(data_dir, run_id, suffix).unlink(missing_ok=True)
