"""The service's answers (SI JSON) as text in drillers' units, for ``submit`` and ``recommend``.

``--json`` prints the service's JSON unchanged (SI); the text speaks kN m, kN, r/min and
m/h as the rest of the CLI does.
"""

from __future__ import annotations

import math
from typing import Any

from simcore.units import n_to_kn, nm_to_knm, rad_s_to_rpm


def _num(value: Any, unit: str, digits: int = 4) -> str:
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        return "-"
    return f"{value:.{digits}g} {unit}".rstrip()


def _knm(v: Any) -> str:
    return _num(nm_to_knm(v) if isinstance(v, int | float) else None, "kN m")


def _kn(v: Any) -> str:
    return _num(n_to_kn(v) if isinstance(v, int | float) else None, "kN")


def _rpm(v: Any) -> str:
    return _num(rad_s_to_rpm(v) if isinstance(v, int | float) else None, "r/min")


def point_text(torque_nm: Any, speed_rad_s: Any, wob_n: Any) -> str:
    control = _knm(torque_nm) if torque_nm is not None else f"set speed {_rpm(speed_rad_s)}"
    return f"{control}, WOB {_kn(wob_n)}"


def recommendation_text(rec: dict[str, Any]) -> str:
    """``GET /v1/formations/{name}/recommendation`` in words."""
    robust = {True: "robust", False: "not robust", None: "robustness not checked"}
    lines = [
        f"recommendation for {rec.get('formation')} (string {rec.get('string_name')},"
        f" {rec.get('strategy')}): "
        + point_text(rec.get("torque_nm"), rec.get("speed_rad_s"), rec.get("wob_n"))
        + f" -> ROP {_num(rec.get('rop_mean_m_per_h'), 'm/h')}"
        + f" ({robust.get(rec.get('robust'), 'robustness not checked')})",
        f"  based on {rec.get('basis')}",
        f"  model version {rec.get('model_version')}; jobs {', '.join(rec.get('job_ids') or [])}",
    ]
    return "\n".join(lines)


def _simulation(result: dict[str, Any]) -> list[str]:
    bit = (result.get("figures") or {}).get("bit") or result
    return [
        f"  regime {result.get('regime')}; bit speed mean {_rpm(bit.get('bit_speed_mean_rad_s'))},"
        f" max {_rpm(bit.get('bit_speed_max_rad_s'))}; stick fraction"
        f" {_num(bit.get('stick_fraction'), '', 3)}; ROP {_num(result.get('rop_mean_m_per_h'), 'm/h')}",
        f"  run {result.get('run_id')}",
    ]


def _optimisation(result: dict[str, Any]) -> list[str]:
    rec = result.get("recommendation")
    if not rec:
        return [f"  no recommendation: {result.get('reason') or 'no cell qualifies'}"]
    cell = rec.get("cell") or {}
    torque = cell.get("control") == "torque"
    value = cell.get("value")
    return [
        "  recommendation ("
        + str(rec.get("strategy"))
        + "): "
        + point_text(value if torque else None, None if torque else value, cell.get("wob_n"))
        + f" -> ROP {_num(cell.get('rop_mean_m_per_h'), 'm/h')}"
    ]


def _calibration(result: dict[str, Any]) -> list[str]:
    fitted = result.get("fitted") or []
    rows = fitted if isinstance(fitted, list) else [{"name": k, **v} for k, v in fitted.items()]
    return [
        f"  {f.get('name')}: {_num(f.get('value'), str(f.get('unit') or ''), 5)}"
        f" +- {_num(f.get('std'), '', 3)}"
        for f in rows
        if isinstance(f, dict)
    ]


KINDS = {"simulation": _simulation, "optimisation": _optimisation, "calibration": _calibration}


def job_text(job: dict[str, Any], url: str) -> str:
    """A submitted or finished job in words."""
    head = f"job {job.get('id')} {job.get('status')}"
    if job.get("kind"):
        head += f" ({job['kind']})"
    lines = [head]
    if job.get("error"):
        lines.append(f"  {job['error']}")
    result = job.get("result")
    if isinstance(result, dict):
        lines += KINDS.get(str(job.get("kind")), lambda _: [])(result)
    if job.get("status") in ("queued", "running"):
        lines.append(f"  follow it: GET {url.rstrip('/')}/v1/jobs/{job.get('id')}"
                     " (or submit with --wait)")  # fmt: skip
    return "\n".join(lines)
