"""A run's database row, built in the worker from its SimulationResult (plain values only)."""

from __future__ import annotations

from typing import Any

import simcore
from simcore import SimulationResult
from simcore.results.plain import finite_or_none, json_safe
from simcore.results.result import SUMMARY_FIELDS


def run_row(
    result: SimulationResult, *, run_id: str, job_id: str, cell_index: int, sample_hz: float
) -> dict[str, Any]:
    case = result.case
    summary = result.summary.to_dict()
    drive = case.drive
    is_torque = drive.control_unit == "N m"  # else a speed: a set or no-load speed
    body = json_safe(result.to_dict())
    body["run_id"] = run_id
    row: dict[str, Any] = {
        "id": run_id,
        "job_id": job_id,
        "cell_index": cell_index,
        "status": result.status.value,
        "message": result.message,
        **{k: json_safe(summary[k]) for k in SUMMARY_FIELDS if k != "settled_window_s"},
        "settled_window_start_s": finite_or_none(float(result.summary.settled_window_s[0])),
        "settled_window_end_s": finite_or_none(float(result.summary.settled_window_s[1])),
        "drive_kind": drive.kind,
        "torque_nm": drive.control_value if is_torque else None,
        "speed_rad_s": None if is_torque else drive.control_value,
        "wob_n": case.wob_n,
        "duration_s": case.duration_s,
        "sample_hz": sample_hz,
        "initial_state": case.initial_state.label,
        "formation": case.formation.name,
        "formation_spec": json_safe(case.formation.to_dict()),
        "string_name": case.string.name,
        "string_spec": json_safe(case.string.to_dict()),
        "drive": json_safe(drive.to_dict()),
        "model_version": simcore.MODEL_VERSION,
        "archive_path": None,
        "archive_bytes": None,
        "result": body,
    }
    return row
