"""Warnings about a case that is valid but probably not what was meant, for the CLI and API.

Two kinds, each said in one line naming the field and what to change:

* a schedule that does not apply: its points after the run's end are never reached (a WOB
  schedule starting at 150 s in a 100 s run is never applied);
* a value implausible for its unit on this string: a field-scale string (drive inertia of
  at least :data:`FIELD_DRIVE_INERTIA_KG_M2`) is drilled at kN m and kN and turned at tens
  to a few hundred r/min (Wang et al. 2023 Table 1: 9.4 kN m, 97 kN, 60-120 r/min), so a
  torque under 100 N m, a WOB under 1 kN or a set speed over 60 rad/s (573 r/min) reads as
  a value given in the other unit (``--torque 4.2`` for 4.2 kN m, ``--speed 60`` for
  60 r/min). A laboratory rig (inertias of a fraction of kg m^2) is left alone.
"""

from __future__ import annotations

from simcore import SimulationCase
from simcore.spec.drillstring import DrillString
from simcore.spec.schedule import Schedule
from simcore.units import rad_s_to_rpm

FIELD_DRIVE_INERTIA_KG_M2 = 10.0  # a top drive's rotor and gearing; a rig's is < 1
MIN_FIELD_TORQUE_NM = 100.0
MIN_FIELD_WOB_N = 1000.0
MAX_FIELD_SPEED_RAD_S = 30.0  # 286 r/min: above what top drives turn


def is_field_scale(string: DrillString) -> bool:
    return float(string.inertia_kg_m2[0]) >= FIELD_DRIVE_INERTIA_KG_M2


def schedule_warnings(field: str, schedule: Schedule | None, duration_s: float) -> list[str]:
    if schedule is None or not schedule.times_s:
        return []
    first, last = schedule.times_s[0], schedule.times_s[-1]
    if first > duration_s:
        return [f"{field} starts at {first:g} s, after the run ends at {duration_s:g} s: it is"
                " never applied (lengthen duration_s or move its times)"]  # fmt: skip
    if last > duration_s:
        late = sum(t > duration_s for t in schedule.times_s)
        return [f"{field}: {late} of its points lie after the run ends at {duration_s:g} s and"
                " are never reached"]  # fmt: skip
    return []


def torque_warnings(field: str, values_nm: list[float], string: DrillString) -> list[str]:
    low = [v for v in values_nm if 0 < v < MIN_FIELD_TORQUE_NM]
    if not low or not is_field_scale(string):
        return []
    v = low[0]
    return [f"{field} {v:g} N m is implausibly small for the field-scale string {string.name}"
            f" (drilling torques are kN m): for {v:g} kN m give --torque-knm {v:g}"
            f" (torque_nm {v * 1000:g} in the API)"]  # fmt: skip


def wob_warnings(field: str, values_n: list[float], string: DrillString) -> list[str]:
    low = [v for v in values_n if 0 < v < MIN_FIELD_WOB_N]
    if not low or not is_field_scale(string):
        return []
    v = low[0]
    return [f"{field} {v:g} N is implausibly small for the field-scale string {string.name}"
            f" (WOBs are tens of kN): for {v:g} kN give --wob-kn {v:g}"
            f" (wob_n {v * 1000:g} in the API)"]  # fmt: skip


def speed_warnings(field: str, values_rad_s: list[float], string: DrillString) -> list[str]:
    high = [v for v in values_rad_s if v > MAX_FIELD_SPEED_RAD_S]
    if not high or not is_field_scale(string):
        return []
    v = high[0]
    return [f"{field} {v:g} rad/s is {rad_s_to_rpm(v):.0f} r/min, implausibly fast for the"
            f" field-scale string {string.name}: for {v:g} r/min give --speed-rpm {v:g}"]  # fmt: skip


def case_warnings(case: SimulationCase) -> list[str]:
    """What in ``case`` probably is not what was meant (empty when nothing is)."""
    d = case.drive
    out = schedule_warnings("wob_schedule", case.wob_schedule, case.duration_s)
    out += schedule_warnings("drive.schedule", d.schedule, case.duration_s)
    torque = getattr(d, "torque_nm", None)
    if torque is not None:
        out += torque_warnings("drive.torque_nm", [float(torque)], case.string)
    speed = getattr(d, "speed_rad_s", None)
    if speed is not None:
        out += speed_warnings("drive.speed_rad_s", [float(speed)], case.string)
    out += wob_warnings("wob_n", [float(case.wob_n)], case.string)
    return out
