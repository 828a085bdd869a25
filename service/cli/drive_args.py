"""The drive and schedule options of ``stickslip simulate`` (and ``calibrate``).

A drive is chosen by ``--drive`` or by the option that gives its control value: a torque
(``--torque-nm``, ``--torque-knm``) is a constant torque, a speed (``--speed-rad-s``,
``--speed-rpm``) a PI speed loop, unless ``--drive imposed_speed`` makes it a kinematic drive;
a motor line takes ``--stall-torque-nm|-knm`` and ``--no-load-speed-rad-s|-rpm``. Schedules are ``T:V`` points,
comma-separated, times in seconds, values in the unit of ``--set-point-unit`` /
``--wob-unit`` (any unit :mod:`simcore.units` knows: ``rpm``, ``kN m``, ``ft lbf``,
``klbf``...), by default the unit of the option that gave the drive's value (r/min after
``--speed-rpm``) or the WOB (kN after ``--wob-kn``). Two points at one time are a step.
"""

from __future__ import annotations

import argparse
from collections.abc import Callable
from dataclasses import MISSING, fields, replace
from typing import Any

from simcore import ConstantTorqueDrive, SpeedControlledDrive
from simcore.errors import ParameterError
from simcore.spec.drive import CONTROLS, DRIVES, Drive, ImposedSpeedDrive, MotorLineDrive
from simcore.spec.presets import BASE_TORQUE_NM
from simcore.spec.schedule import DESCRIBED_POINTS, Schedule
from simcore.units import knm_to_nm, nm_to_knm, rad_s_to_rpm, rpm_to_rad_s, unit_named

PI_GAINS = ("kp_nms_per_rad", "ki_nm_per_rad", "torque_limit_nm", "torque_lower_limit_nm")
# every option of this module, for the --model exclusivity check
DRIVE_OPTIONS = ("drive", "torque", "torque_knm", "speed", "speed_rpm", "stall_torque",
                 "stall_torque_knm", "no_load_speed", "no_load_speed_rpm", "torque_limit_knm",
                 "torque_lower_limit_knm", "set_point_schedule", "set_point_unit",
                 "wob_schedule", "wob_unit", *PI_GAINS)  # fmt: skip


def add_drive_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--drive",
        choices=sorted(DRIVES),
        help="drive law (default: constant_torque with a torque, speed_pi with a speed)",
    )
    value = p.add_mutually_exclusive_group()
    value.add_argument("--torque-nm", dest="torque", type=float, metavar="N_M",
                       help=f"constant drive torque [N m] (default {BASE_TORQUE_NM:g})")  # fmt: skip
    value.add_argument(
        "--torque-knm", type=float, metavar="KN_M", help="constant drive torque [kN m]"
    )
    value.add_argument("--speed-rad-s", dest="speed", type=float, metavar="RAD_S",
                       help="speed set point of a PI or imposed-speed drive [rad/s]")  # fmt: skip
    value.add_argument("--speed-rpm", type=float, metavar="RPM",
                       help="speed set point of a PI or imposed-speed drive [r/min]")  # fmt: skip
    stall = p.add_mutually_exclusive_group()
    stall.add_argument("--stall-torque-nm", dest="stall_torque", type=float,
                       metavar="N_M", help="motor line: torque at zero speed [N m]")  # fmt: skip
    stall.add_argument("--stall-torque-knm", type=float, metavar="KN_M",
                       help="motor line: torque at zero speed [kN m]")  # fmt: skip
    no_load = p.add_mutually_exclusive_group()
    no_load.add_argument("--no-load-speed-rad-s", dest="no_load_speed",
                         type=float, metavar="RAD_S", help="motor line: speed at zero torque [rad/s]")  # fmt: skip
    no_load.add_argument("--no-load-speed-rpm", type=float, metavar="RPM",
                         help="motor line: speed at zero torque [r/min]")  # fmt: skip
    p.add_argument("--kp", dest="kp_nms_per_rad", type=float, metavar="N_M_S_PER_RAD",
                   help="speed drive: proportional gain [N m s/rad] (default 8000, field scale)")  # fmt: skip
    p.add_argument("--ki", dest="ki_nm_per_rad", type=float, metavar="N_M_PER_RAD",
                   help="speed drive: integral gain [N m/rad] (default 4000)")  # fmt: skip
    upper = p.add_mutually_exclusive_group()
    upper.add_argument("--torque-limit-nm", dest="torque_limit_nm", type=float, metavar="N_M",
                       help="speed drive: largest motor torque [N m] (default 30000)")  # fmt: skip
    upper.add_argument("--torque-limit-knm", type=float, metavar="KN_M",
                       help="speed drive: largest motor torque [kN m]")  # fmt: skip
    lower = p.add_mutually_exclusive_group()
    lower.add_argument("--torque-lower-limit-nm", dest="torque_lower_limit_nm", type=float,
                       metavar="N_M", help="speed drive: smallest motor torque [N m] (default 0; "
                       "negative lets the drive brake)")  # fmt: skip
    lower.add_argument("--torque-lower-limit-knm", type=float, metavar="KN_M",
                       help="speed drive: smallest motor torque [kN m]")  # fmt: skip
    p.add_argument("--set-point-schedule", metavar="T:V,...",
                   help="steps and ramps of the drive's set point (torque, speed or no-load "
                   "speed): points time[s]:value; two at one time are a step")  # fmt: skip
    p.add_argument("--set-point-unit", metavar="UNIT",
                   help="unit of the set-point schedule's values (default: the unit of the "
                   "drive's option, e.g. rpm after --speed-rpm)")  # fmt: skip
    p.add_argument(
        "--wob-schedule",
        metavar="T:V,...|JSON",
        help="steps and ramps of the WOB: points time[s]:value, or the API's wob_schedule"
        ' {"times_s": [...], "values": [N]}',
    )
    p.add_argument(
        "--wob-unit",
        metavar="UNIT",
        help="unit of the WOB schedule's values (default kN after --wob-kn, else N)",
    )


def _given(args: argparse.Namespace, *names: str) -> list[str]:
    return [n for n in names if getattr(args, n, None) is not None]


def _points(option: str, text: str, to_si: float, field: str) -> Schedule:
    """``T:V,T:V`` -> a Schedule of ``field`` (values times ``to_si``)."""
    times: list[float] = []
    values: list[float] = []
    for i, item in enumerate(p for p in text.split(",") if p.strip()):
        parts = item.split(":")
        try:
            t, v = (float(x) for x in parts)
        except ValueError:
            raise ParameterError(f"{option}[{i}]", item, "a point time_s:value") from None
        times.append(t)
        values.append(v * to_si)
    return Schedule(tuple(times), tuple(values), field)


def _unit_factor(option: str, given: str | None, default: str, quantity: str) -> float:
    return unit_named(given or default, quantity, option).to_si


# The options that give a drive field, by field: the option (in SI), and the option in
# drillers' units with that unit, the default unit of a set-point schedule it gave.
FIELD_OPTIONS: dict[str, tuple[str, str | None, str, str]] = {
    "torque_nm": ("torque", "torque_knm", "kN m", "N m"),
    "speed_rad_s": ("speed", "speed_rpm", "rpm", "rad/s"),
    "stall_torque_nm": ("stall_torque", "stall_torque_knm", "kN m", "N m"),
    "no_load_speed_rad_s": ("no_load_speed", "no_load_speed_rpm", "rpm", "rad/s"),
}


# a field's options: its dest with the SI unit's suffix (``--torque-nm``) and the drillers'
def _flags(name: str) -> str:
    dest, drillers, _, si_unit = FIELD_OPTIONS[name]
    si = f"--{dest}-{si_unit.replace(' ', '').replace('/', '-').lower()}".replace("_", "-")
    return f"{si} or --{drillers.replace('_', '-')}" if drillers else si


MOTOR_OPTIONS = ("stall_torque", "stall_torque_knm", "no_load_speed", "no_load_speed_rpm")


def _settings(kind: str) -> dict[str, bool]:
    """The fields of a ``kind`` drive besides its schedule, each True where required."""
    return {f.name: f.default is MISSING for f in fields(DRIVES[kind]) if f.name != "schedule"}


def _kinds_with(name: str) -> str:
    return " or ".join(k for k in DRIVES if name in _settings(k))


def drive_from_args(args: argparse.Namespace) -> Drive:
    """The drive the options describe (ParameterError naming the option when they clash)."""
    gains: dict[str, Any] = {k: v for k in PI_GAINS if (v := getattr(args, k)) is not None}
    if args.torque_limit_knm is not None:
        gains["torque_limit_nm"] = knm_to_nm(args.torque_limit_knm)
    if args.torque_lower_limit_knm is not None:
        gains["torque_lower_limit_nm"] = knm_to_nm(args.torque_lower_limit_knm)
    speed = rpm_to_rad_s(args.speed_rpm) if args.speed_rpm is not None else args.speed
    torque = knm_to_nm(args.torque_knm) if args.torque_knm is not None else args.torque
    stall = (
        knm_to_nm(args.stall_torque_knm) if args.stall_torque_knm is not None else args.stall_torque
    )
    no_load = (
        rpm_to_rad_s(args.no_load_speed_rpm)
        if args.no_load_speed_rpm is not None
        else args.no_load_speed
    )
    motor = _given(args, *MOTOR_OPTIONS)
    # without --drive: the law the motor options set, else the grid default of the control
    kind = args.drive or (
        _kinds_with("stall_torque_nm").split(" or ")[0]
        if motor
        else CONTROLS["speed" if speed is not None else "torque"].kind
    )
    own = _settings(kind)
    control = DRIVES[kind].control_field
    stray = [name for name in gains if name not in own]
    if stray:
        raise ParameterError(
            stray[0], gains[stray[0]], f"a setting of a {_kinds_with(stray[0])} drive"
            " (--speed-rad-s or --speed-rpm)",
        )  # fmt: skip
    if motor and "stall_torque_nm" not in own:
        raise ParameterError(
            motor[0], getattr(args, motor[0]), f"a setting of a {_kinds_with('stall_torque_nm')} drive"
        )  # fmt: skip
    if control == "speed_rad_s" and speed is None:
        raise ParameterError(
            "speed", None, f"given for a {kind} drive (--speed-rad-s or --speed-rpm)"
        )
    if control != "speed_rad_s" and speed is not None:
        raise ParameterError("speed", speed, f"not given for a {kind} drive", "rad/s")
    if control != "torque_nm" and torque is not None:
        raise ParameterError("torque", torque, f"not given for a {kind} drive", "N m")
    values = {"torque_nm": BASE_TORQUE_NM if torque is None else torque, "speed_rad_s": speed,
              "stall_torque_nm": stall, "no_load_speed_rad_s": no_load, **gains}  # fmt: skip
    params = {name: values[name] for name in own if values.get(name) is not None}
    for name, required in own.items():
        if required and name not in params:
            raise ParameterError(
                FIELD_OPTIONS[name][0],
                None,
                f"given for a {kind} drive ({_flags(name)})",
            )
    drive: Drive = DRIVES[kind](**params)
    _, drillers, drillers_unit, si_unit = FIELD_OPTIONS[control]
    default_unit = drillers_unit if drillers and getattr(args, drillers) is not None else si_unit
    unit = args.set_point_unit
    if args.set_point_schedule is None:
        if unit is not None:
            raise ParameterError("set_point_unit", unit, "given with --set-point-schedule")
        return drive
    quantity = "torque" if drive.control_unit == "N m" else "angular_speed"
    factor = _unit_factor("set_point_unit", unit, default_unit, quantity)
    field = f"drive.{drive.control_field}"
    schedule = _points("set_point_schedule", args.set_point_schedule, factor, field)
    return replace(drive, schedule=schedule)


def wob_schedule_from_args(args: argparse.Namespace) -> Schedule | None:
    if args.wob_schedule is None:
        if args.wob_unit is not None:
            raise ParameterError("wob_unit", args.wob_unit, "given with --wob-schedule")
        return None
    return wob_schedule_of(args.wob_schedule, args.wob_unit, getattr(args, "wob_kn", None))


def wob_schedule_of(text: str, unit: str | None, wob_kn: float | None) -> Schedule:
    """``--wob-schedule``: ``T:V`` points in ``unit`` (default kN after ``--wob-kn``, else N)
    or the API's JSON object (SI), read through its schema; one reading for every command."""
    if text.lstrip().startswith("{"):
        from pydantic import TypeAdapter

        from ..schemas.drives import WobSchedule
        from ..schemas.inputs import read_json

        if unit is not None:
            raise ParameterError("wob_unit", unit, "given with T:V points (the JSON is in N)")
        spec = read_json(TypeAdapter(WobSchedule), "wob_schedule", "--wob-schedule", text)
        return Schedule(tuple(spec.times_s), tuple(spec.values), "wob_n")
    factor = _unit_factor("wob_unit", unit, "kN" if wob_kn is not None else "N", "force")
    return _points("wob_schedule", text, factor, "wob_n")


def _pi_text(d: SpeedControlledDrive) -> str:
    limits = f"limit {nm_to_knm(d.torque_limit_nm):.4g} kN m"
    if d.torque_lower_limit_nm != 0.0:
        limits = f"limits {nm_to_knm(d.torque_lower_limit_nm):.4g}..{nm_to_knm(d.torque_limit_nm):.4g} kN m"
    return f"speed control {rad_s_to_rpm(d.speed_rad_s):.4g} r/min (PI, {limits})"


# each drive in drillers' units; a law without an entry is described as simcore does (SI)
DRIVE_TEXTS: dict[str, Callable[[Any], str]] = {
    ConstantTorqueDrive.kind: lambda d: f"constant torque {nm_to_knm(d.torque_nm):.4g} kN m",
    SpeedControlledDrive.kind: _pi_text,
    ImposedSpeedDrive.kind: lambda d: f"imposed speed {rad_s_to_rpm(d.speed_rad_s):.4g} r/min",
    MotorLineDrive.kind: lambda d: (
        f"motor line (stall {nm_to_knm(d.stall_torque_nm):.4g} kN m, "
        f"no load {rad_s_to_rpm(d.no_load_speed_rad_s):.4g} r/min)"
    ),
}


def drive_text(d: Drive) -> str:
    """The drive in drillers' units, for the summary."""
    own = DRIVE_TEXTS.get(d.kind)
    text = own(d) if own else replace(d, schedule=None).describe()
    if d.schedule is not None:
        torque = d.control_unit == "N m"
        unit, to_unit = ("kN m", nm_to_knm) if torque else ("r/min", rad_s_to_rpm)
        sch = d.schedule
        if len(sch.times_s) > DESCRIBED_POINTS:  # a replayed measurement: its span
            points = (f"{len(sch.times_s)} points, {to_unit(min(sch.values)):.4g} .. "
                      f"{to_unit(max(sch.values)):.4g} from {sch.times_s[0]:g} to "
                      f"{sch.times_s[-1]:g} s")  # fmt: skip
        else:
            points = ", ".join(f"{to_unit(v):.4g} at {t:g} s"
                               for t, v in zip(sch.times_s, sch.values, strict=True))  # fmt: skip
        text += f", set point schedule [{unit}] {points}"
    return text


__all__ = ["DRIVE_OPTIONS", "PI_GAINS", "add_drive_arguments", "drive_from_args", "drive_text",
           "wob_schedule_from_args", "wob_schedule_of"]  # fmt: skip
