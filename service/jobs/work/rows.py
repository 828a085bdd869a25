"""A run's database row, built in the worker from its SimulationResult (plain values only)."""

from __future__ import annotations

from typing import Any

import simcore
from simcore import SimulationResult
from simcore.results.plain import json_safe
from simcore.spec.drillstring import DrillString
from simcore.spec.drive import Drive
from simcore.spec.formation import Formation

from ...run_columns import summary_columns


def model_columns(string: DrillString, formation: Formation, drive: Drive) -> dict[str, Any]:
    """What ran, as a row's columns: the drive with its set point (a torque, or a speed: a
    set or no-load one), the formation and the string, each by name and in full, and the
    model's version. A simulated run's and an estimate's row share them."""
    is_torque = drive.control_unit == "N m"
    return {
        "drive_kind": drive.kind,
        "torque_nm": drive.control_value if is_torque else None,
        "speed_rad_s": None if is_torque else drive.control_value,
        "formation": formation.name,
        "formation_spec": json_safe(formation.to_dict()),
        "string_name": string.name,
        "string_spec": json_safe(string.to_dict()),
        "drive": json_safe(drive.to_dict()),
        "model_version": simcore.MODEL_VERSION,
    }


def run_row(
    result: SimulationResult, *, run_id: str, job_id: str, cell_index: int, sample_hz: float
) -> dict[str, Any]:
    case = result.case
    body = json_safe(result.to_dict())
    body["run_id"] = run_id
    return {
        "id": run_id,
        "job_id": job_id,
        "cell_index": cell_index,
        "status": result.status.value,
        "message": result.message,
        **summary_columns(result.summary),
        **model_columns(case.string, case.formation, case.drive),
        "wob_n": case.wob_n,
        "duration_s": case.duration_s,
        "sample_hz": sample_hz,
        "initial_state": case.initial_state.label,
        "archive_path": None,
        "archive_bytes": None,
        "result": body,
    }
