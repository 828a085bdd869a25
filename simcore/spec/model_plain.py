"""A whole model as plain data: string, formation, drive and weight on bit in one object.

This is what a calibration hands back and what ``stickslip simulate --model-json`` and
``POST /v1/simulations`` (``"model"``) accept unchanged::

    {"string": {"kind": "lumped", ...}, "formation": {...}, "drive": {"kind": ..., ...},
     "wob_n": 500.0}

The string is always written as lumped values (a fitted string has no geometry any more);
any string form of :func:`string_from_dict` is read.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from ..errors import ParameterError
from .case import SimulationCase
from .drillstring import DrillString
from .drive import DRIVES, Drive
from .formation import Formation
from .plain import _call, _object, formation_from_dict, string_from_dict
from .schedule import for_field

MODEL_KEYS = ("string", "formation", "drive", "wob_n")
OPTIONAL_KEYS = ("wob_schedule",)  # written only when set


def lumped_of(string: DrillString) -> dict[str, Any]:
    j = string.inertia_kg_m2
    return {
        "name": string.name,
        "drive_inertia_kg_m2": j[0],
        "pipe_inertia_kg_m2": list(j[1 : 1 + string.n_pipe]),
        "collar_inertia_kg_m2": list(j[1 + string.n_pipe : -1]),
        "bit_inertia_kg_m2": j[-1],
        "stiffness_nm_per_rad": list(string.stiffness_nm_per_rad),
        "damping_nms_per_rad": list(string.damping_nms_per_rad),
        "drive_damping_nms_per_rad": string.drive_damping_nms_per_rad,
        "bit_radius_m": string.bit.radius_m,
        "bit_damping_nms_per_rad": string.bit.damping_nms_per_rad,
    }


def model_to_dict(case: SimulationCase) -> dict[str, Any]:
    f = case.formation.to_dict()
    if f["rop"] is None:
        del f["rop"]
    return {
        "string": {"kind": "lumped", **lumped_of(case.string)},
        "formation": f,
        "drive": case.drive.to_dict(),
        "wob_n": case.wob_n,
        **({} if case.wob_schedule is None else {"wob_schedule": case.wob_schedule.to_dict()}),
    }


def drive_from_dict(data: Any) -> Drive:
    body = _object("model.drive", data)
    kind = body.pop("kind", None)
    if kind not in DRIVES:
        raise ParameterError("model.drive.kind", kind, f"one of {sorted(DRIVES)}")
    return _call(DRIVES[kind], "model.drive", body)


def model_from_dict(data: Mapping[str, Any]) -> tuple[DrillString, Formation, Drive, float]:
    """``(string, formation, drive, wob_n)`` of a model object; unknown keys are refused."""
    body = _object("model", data)
    extra = sorted(set(body) - set(MODEL_KEYS) - set(OPTIONAL_KEYS))
    missing = [k for k in MODEL_KEYS if k not in body]
    if extra or missing:
        raise ParameterError("model", extra or missing, f"exactly the keys {list(MODEL_KEYS)}")
    wob = body["wob_n"]
    if isinstance(wob, bool) or not isinstance(wob, int | float):
        raise ParameterError("model.wob_n", wob, "a number", "N")
    parts = (("string", string_from_dict), ("formation", formation_from_dict),
             ("drive", drive_from_dict))  # fmt: skip
    out: list[Any] = []
    for key, read in parts:
        try:
            out.append(read(body[key]))
        except ParameterError:
            raise
        except (TypeError, ValueError) as exc:  # a value of the wrong type deep inside
            raise ParameterError(f"model.{key}", body[key], f"well-formed ({exc})") from None
    return out[0], out[1], out[2], float(wob)


def case_from_model(data: Mapping[str, Any], duration_s: float) -> SimulationCase:
    string, formation, drive, wob = model_from_dict(data)
    schedule = for_field("wob_n", data.get("wob_schedule")) if isinstance(data, Mapping) else None
    return SimulationCase(string, formation, drive, wob, duration_s, wob_schedule=schedule)
