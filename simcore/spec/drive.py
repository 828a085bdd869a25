"""Drives at the top of the string, as rigs have them.

* constant torque ``T_m`` (the paper's case, Wang et al. 2023, Section 2);
* a PI speed loop with two-sided torque limits and back-calculation anti-windup (Astrom and
  Hagglund, *Advanced PID Control*, 2006, sec. 3.5), which keeps the right-hand side
  continuous: a top drive's speed controller;
* an imposed speed (a kinematic drive): the drive element turns at the set speed whatever
  the string does, and the torque the motor must supply is the reaction; the usual model
  of a laboratory rig whose motor is stiffly speed-controlled;
* a motor's torque-speed line: a DC motor at fixed armature voltage (or a stiff-field
  induction motor near its working point) gives ``T = T_stall (1 - w / w_nl)``.

Each drive is a frozen dataclass that follows the :class:`DriveLaw` protocol and is listed
once in :data:`DRIVE_LAWS`: its ``kind`` (the name in JSON, archives and the service), its
``code`` (the number the compiled kernel and the scipy reference branch on), its control
variable (the field a grid sweeps or a schedule drives, with unit and bound) and its torque
law. The numerical core sees a drive only through :meth:`encode` (its code and
:data:`N_DRIVE_NUMBERS` numbers, the first always the control value, the one a set-point
:class:`~simcore.spec.schedule.Schedule` replaces in time), so the kernel and the reference
read the same description.

Adding a drive takes, in simcore: its class here and its row in :data:`DRIVE_LAWS`; a bound
per field in :data:`simcore.spec.bounds.BOUNDS` (``drive.<field>``); its branch in the
kernel's two compiled drive functions, ``simcore.solvers.kernel.dopri.drive_law`` and
``simcore.solvers.kernel.sdirk.drive_implicit`` (compiled code cannot call through a
table); its steady rotations in :func:`simcore.physics.steady.steady_rotations`; a line in
``simcore.solvers.choice`` if it damps the drive element (as a motor line does); its export
in ``simcore/__init__.py``; a row in ``simcore.studies.calibrate_params.FITTABLE`` for a
setting a calibration may fit. The service reads the table: its request model
(``service.schemas.drives``), the optimisation's drive kinds and settings
(``service.schemas.optimisations``) and the CLI's ``--drive`` choices are built from it;
``service/cli/drive_args.py`` takes an option for a field no drive had before
(``FIELD_OPTIONS``) and, for the summary in drillers' units, an entry in ``DRIVE_TEXTS``
(else simcore's :meth:`describe`).

See docs/model.md section 3.
"""

from __future__ import annotations

import math
from dataclasses import MISSING, dataclass, fields, replace
from typing import Any, ClassVar, Protocol, TypeVar

import numpy as np

from ..errors import ParameterError
from ..units import rpm_to_rad_s
from .bounds import MAX_DRIVE_SPEED_RAD_S, MAX_DRIVE_TORQUE_NM, check
from .schedule import Schedule, for_field

CONSTANT_TORQUE = 0
SPEED_PI = 1
IMPOSED_SPEED = 2
MOTOR_LINE = 3
N_DRIVE_NUMBERS = 5

D = TypeVar("D", bound="DriveLaw")


class DriveLaw(Protocol):
    """What the core needs of a drive (see the module docstring)."""

    kind: ClassVar[str]
    code: ClassVar[int]
    n_states: ClassVar[int]
    control: ClassVar[str]  # what a grid of this drive varies: "torque", "speed", ...
    control_field: ClassVar[str]
    control_unit: ClassVar[str]
    control_max: ClassVar[float]
    # the chain with the bit locked is linear under this drive (simcore.physics.lookahead)
    locked_linear: ClassVar[bool]

    @property
    def schedule(self) -> Schedule | None: ...

    @property
    def control_value(self) -> float: ...

    def encode(self) -> tuple[int, np.ndarray]: ...

    def held_torque_nm(self) -> float: ...

    def to_dict(self) -> dict[str, object]: ...

    def describe(self) -> str: ...


def with_control(drive: D, value: float) -> D:
    """The same drive with its control variable (torque or set speed) set to ``value``."""
    return replace(drive, **{drive.control_field: float(value)})  # type: ignore[type-var]


def _set_schedule(drive: DriveLaw) -> None:
    """Check the set-point schedule against the control's bound (``drive.<field>``)."""
    object.__setattr__(drive, "schedule", for_field(f"drive.{drive.control_field}", drive.schedule))


def _with_schedule(drive: DriveLaw, out: dict[str, object]) -> dict[str, object]:
    if drive.schedule is not None:  # absent when unset: records of older runs stay as they were
        out["schedule"] = drive.schedule.to_dict()
    return out


def _describe_schedule(drive: DriveLaw, text: str) -> str:
    if drive.schedule is None:
        return text
    return f"{text}, set point {drive.schedule.describe(drive.control_unit)}"


def _numbers(*values: float) -> np.ndarray:
    out = np.zeros(N_DRIVE_NUMBERS)
    out[: len(values)] = values
    return out


class _Controlled:
    """What every drive law derives from its ``control_field``: the value a grid varies,
    and the checks of its own fields and of its set-point schedule against their bounds."""

    control_field: ClassVar[str]

    @property
    def control_value(self) -> float:
        return float(getattr(self, self.control_field))

    def _check(self, *fields: str) -> None:
        """Each of ``fields`` against the bounds table (errors name ``drive.<field>``),
        then the schedule against the control's bound."""
        for name in fields:
            check(f"drive.{name}", getattr(self, name))
        _set_schedule(self)  # type: ignore[arg-type]


@dataclass(frozen=True)
class ConstantTorqueDrive(_Controlled):
    """A constant motor torque ``T_m`` [N m] on the drive element (``schedule``: its steps
    and ramps in time)."""

    torque_nm: float
    schedule: Schedule | None = None
    kind: ClassVar[str] = "constant_torque"
    code: ClassVar[int] = CONSTANT_TORQUE
    n_states: ClassVar[int] = 0
    control: ClassVar[str] = "torque"
    control_field: ClassVar[str] = "torque_nm"
    control_unit: ClassVar[str] = "N m"
    control_max: ClassVar[float] = MAX_DRIVE_TORQUE_NM
    locked_linear: ClassVar[bool] = True

    def __post_init__(self) -> None:
        self._check("torque_nm")

    def encode(self) -> tuple[int, np.ndarray]:
        return self.code, _numbers(self.torque_nm)

    @staticmethod
    def torque(p: np.ndarray, sp: np.ndarray | float, w0: np.ndarray | float, z: object):
        """Motor torque and controller-state derivative (none) for encoded parameters and
        the set point ``sp`` (``p[0]`` unless a schedule moves it)."""
        return sp + 0.0 * w0, None

    @staticmethod
    def held_torque(p: np.ndarray) -> float:
        """Torque the drive ends up applying to a stuck string (it keeps winding up)."""
        return float(p[0])

    def held_torque_nm(self) -> float:
        return self.held_torque(self.encode()[1])

    def to_dict(self) -> dict[str, object]:
        return _with_schedule(self, {"kind": self.kind, "torque_nm": self.torque_nm})

    def describe(self) -> str:
        return _describe_schedule(self, f"constant torque {self.torque_nm:g} N m")


@dataclass(frozen=True)
class SpeedControlledDrive(_Controlled):
    """A PI speed loop on the drive element with two-sided torque limits.

    ``T_cmd = k_p (w_set - w_0) + z``, ``T_m = clip(T_cmd, T_min, T_max)`` and
    ``dz/dt = k_i (w_set - w_0) + (T_m - T_cmd) / T_t`` with the tracking time
    ``T_t = k_p / k_i``. ``T_min`` (``torque_lower_limit_nm``) is 0 by default: the drive
    only drives forward. A negative ``T_min`` lets it brake (a four-quadrant or regenerative
    drive holds the string back when it runs ahead of the set speed). ``schedule`` moves
    ``w_set`` in time.
    """

    speed_rad_s: float
    kp_nms_per_rad: float = 8000.0
    ki_nm_per_rad: float = 4000.0
    torque_limit_nm: float = 30_000.0
    torque_lower_limit_nm: float = 0.0
    schedule: Schedule | None = None
    kind: ClassVar[str] = "speed_pi"
    code: ClassVar[int] = SPEED_PI
    n_states: ClassVar[int] = 1
    control: ClassVar[str] = "speed"
    control_field: ClassVar[str] = "speed_rad_s"
    control_unit: ClassVar[str] = "rad/s"
    control_max: ClassVar[float] = MAX_DRIVE_SPEED_RAD_S
    locked_linear: ClassVar[bool] = False

    def __post_init__(self) -> None:
        self._check("speed_rad_s", "kp_nms_per_rad", "ki_nm_per_rad", "torque_limit_nm",
                    "torque_lower_limit_nm")  # fmt: skip
        lo = self.torque_lower_limit_nm
        if lo >= self.torque_limit_nm:
            raise ParameterError(
                "drive.torque_lower_limit_nm",
                lo,
                f"< drive.torque_limit_nm = {self.torque_limit_nm:g}",
                "N m",
            )

    @classmethod
    def from_rpm(cls, speed_rpm: float, **gains: Any) -> SpeedControlledDrive:
        if not speed_rpm > 0:
            raise ParameterError("drive.speed_rpm", speed_rpm, "> 0", "r/min")
        return cls(speed_rad_s=rpm_to_rad_s(speed_rpm), **gains)

    def encode(self) -> tuple[int, np.ndarray]:
        return self.code, _numbers(
            self.speed_rad_s,
            self.kp_nms_per_rad,
            self.ki_nm_per_rad,
            self.torque_limit_nm,
            self.torque_lower_limit_nm,
        )

    @staticmethod
    def torque(p: np.ndarray, sp: np.ndarray | float, w0: np.ndarray | float, z: object):
        """Clipped PI torque and the back-calculated integrator derivative (vectorised)."""
        err = sp - w0
        cmd = p[1] * err + z
        torque = np.clip(cmd, p[4], p[3])
        dz = p[2] * err
        if p[2] > 0.0:
            dz = dz + (torque - cmd) * (p[2] / p[1])
        return torque, dz

    @staticmethod
    def held_torque(p: np.ndarray) -> float:
        return float(p[3])

    def held_torque_nm(self) -> float:
        return self.torque_limit_nm

    def to_dict(self) -> dict[str, object]:
        out: dict[str, object] = {
            "kind": self.kind,
            "speed_rad_s": self.speed_rad_s,
            "kp_nms_per_rad": self.kp_nms_per_rad,
            "ki_nm_per_rad": self.ki_nm_per_rad,
            "torque_limit_nm": self.torque_limit_nm,
        }
        if self.torque_lower_limit_nm != 0.0:  # absent at its default, as in older records
            out["torque_lower_limit_nm"] = self.torque_lower_limit_nm
        return _with_schedule(self, out)

    def describe(self) -> str:
        limits = (
            f"limit {self.torque_limit_nm:g} N m"
            if self.torque_lower_limit_nm == 0.0
            else f"limits {self.torque_lower_limit_nm:g}..{self.torque_limit_nm:g} N m"
        )
        return _describe_schedule(self, f"speed control {self.speed_rad_s:g} rad/s (PI, {limits})")


@dataclass(frozen=True)
class ImposedSpeedDrive(_Controlled):
    """A kinematic drive: the drive element's speed is prescribed, ``w_0(t) = w_set(t)``.

    The motor supplies whatever torque that takes; it is reported as the drive torque,
    the reaction ``T_m = J_0 dw_set/dt + c_r w_0 + tau_0`` (inertia, the drive's own
    damping and the first link's torque). This is the usual model of a laboratory rig
    whose motor is under a stiff speed loop, and the limit of :class:`SpeedControlledDrive`
    with infinite gains and no torque limit. A step in ``schedule`` sets the drive's speed
    to the new value at once (the angle stays continuous); a ramp accelerates it at the
    ramp's rate. At ``t = 0`` the drive element starts at the set speed, whatever the
    initial state says.
    """

    speed_rad_s: float
    schedule: Schedule | None = None
    kind: ClassVar[str] = "imposed_speed"
    code: ClassVar[int] = IMPOSED_SPEED
    n_states: ClassVar[int] = 0
    control: ClassVar[str] = "speed"
    control_field: ClassVar[str] = "speed_rad_s"
    control_unit: ClassVar[str] = "rad/s"
    control_max: ClassVar[float] = MAX_DRIVE_SPEED_RAD_S
    locked_linear: ClassVar[bool] = False

    def __post_init__(self) -> None:
        self._check("speed_rad_s")

    @classmethod
    def from_rpm(cls, speed_rpm: float) -> ImposedSpeedDrive:
        if not speed_rpm > 0:
            raise ParameterError("drive.speed_rpm", speed_rpm, "> 0", "r/min")
        return cls(speed_rad_s=rpm_to_rad_s(speed_rpm))

    def encode(self) -> tuple[int, np.ndarray]:
        return self.code, _numbers(self.speed_rad_s)

    @staticmethod
    def torque(p: np.ndarray, sp: np.ndarray | float, w0: np.ndarray | float, z: object):
        """No torque law: the reaction is found from the chain (see the class docstring);
        NaN so that a caller who forgets that cannot use it."""
        return math.nan + 0.0 * w0, None

    @staticmethod
    def held_torque(p: np.ndarray) -> float:
        return math.inf  # a turning drive winds a stuck string up without end

    def held_torque_nm(self) -> float:
        return math.inf

    def to_dict(self) -> dict[str, object]:
        return _with_schedule(self, {"kind": self.kind, "speed_rad_s": self.speed_rad_s})

    def describe(self) -> str:
        return _describe_schedule(self, f"imposed speed {self.speed_rad_s:g} rad/s")


@dataclass(frozen=True)
class MotorLineDrive(_Controlled):
    """A motor's torque-speed line: ``T = T_stall (1 - w_0 / w_nl)``.

    A DC motor with constant field at a fixed armature voltage ``V`` has this straight
    line: the back-EMF ``k w`` opposes ``V``, so the current ``(V - k w) / R`` and the
    torque ``k (V - k w) / R`` fall linearly from the stall torque ``k V / R`` at rest to
    zero at the no-load speed ``V / k`` (any electric drives text, e.g. Hughes and Drury,
    *Electric Motors and Drives*, 4th ed., 2013, ch. 3). The line is used as it is on
    both sides: past the no-load speed the torque turns negative (the back-EMF exceeds the
    supply, the current reverses and the motor brakes as a generator), and a string turned
    backwards meets more than the stall torque. No current limit is modelled.

    The control value is the no-load speed (the voltage): a ``schedule`` of it moves the
    line parallel to itself, ``T = (T_stall / w_nl) (w_nl(t) - w_0)``, as a change of
    voltage does (the slope ``k^2 / R`` stays).
    """

    stall_torque_nm: float
    no_load_speed_rad_s: float
    schedule: Schedule | None = None
    kind: ClassVar[str] = "motor_line"
    code: ClassVar[int] = MOTOR_LINE
    n_states: ClassVar[int] = 0
    control: ClassVar[str] = "no_load_speed"
    control_field: ClassVar[str] = "no_load_speed_rad_s"
    control_unit: ClassVar[str] = "rad/s"
    control_max: ClassVar[float] = MAX_DRIVE_SPEED_RAD_S
    locked_linear: ClassVar[bool] = True

    @property
    def slope_nms_per_rad(self) -> float:
        """``T_stall / w_nl``: the torque lost per unit of speed."""
        return self.stall_torque_nm / self.no_load_speed_rad_s

    def __post_init__(self) -> None:
        self._check("stall_torque_nm", "no_load_speed_rad_s")

    def encode(self) -> tuple[int, np.ndarray]:
        return self.code, _numbers(self.no_load_speed_rad_s, self.slope_nms_per_rad)

    @staticmethod
    def torque(p: np.ndarray, sp: np.ndarray | float, w0: np.ndarray | float, z: object):
        """The line through ``(0, p[1] sp)`` and ``(sp, 0)``, continued on both sides."""
        return p[1] * (sp - w0), None

    @staticmethod
    def held_torque(p: np.ndarray) -> float:
        return float(p[1] * p[0])  # the stall torque

    def held_torque_nm(self) -> float:
        return self.stall_torque_nm

    def to_dict(self) -> dict[str, object]:
        return _with_schedule(
            self,
            {
                "kind": self.kind,
                "stall_torque_nm": self.stall_torque_nm,
                "no_load_speed_rad_s": self.no_load_speed_rad_s,
            },
        )

    def describe(self) -> str:
        return _describe_schedule(
            self,
            f"motor line (stall {self.stall_torque_nm:g} N m, "
            f"no load {self.no_load_speed_rad_s:g} rad/s)",
        )


Drive = ConstantTorqueDrive | SpeedControlledDrive | ImposedSpeedDrive | MotorLineDrive
DriveClass = (
    type[ConstantTorqueDrive]
    | type[SpeedControlledDrive]
    | type[ImposedSpeedDrive]
    | type[MotorLineDrive]
)

# The one table of drives; every other lookup is derived from it.
DRIVE_LAWS: tuple[DriveClass, ...] = (
    ConstantTorqueDrive,
    SpeedControlledDrive,
    ImposedSpeedDrive,
    MotorLineDrive,
)
DRIVES: dict[str, DriveClass] = {d.kind: d for d in DRIVE_LAWS}
DRIVE_CODES: dict[int, DriveClass] = {d.code: d for d in DRIVE_LAWS}
# a control's first drive in the table is the one a grid of that control builds
CONTROLS: dict[str, DriveClass] = {d.control: d for d in reversed(DRIVE_LAWS)}
CONTROL_KEYS: dict[str, str] = {c: d.control_field for c, d in CONTROLS.items()}
CONTROL_UNITS: dict[str, str] = {c: d.control_unit for c, d in CONTROLS.items()}


def grid_drive(
    grid: str,
    value: float,
    *,
    kind: str | None = None,
    like: Drive | None = None,
    **params: Any,
) -> Drive:
    """The drive of a grid cell whose control is ``value``: a ``grid`` of "torque" values
    or of "speed" ones (a set speed, or a motor line's no-load speed).

    ``like`` is a model's drive moved to the cell: under a torque grid a constant torque
    takes its place (a speed loop has no torque set point); ``kind`` names a law of
    :data:`DRIVE_LAWS`, built with its other parameters ``params`` (a motor line's stall
    torque, a speed loop's gains); neither: the grid's default law (:data:`CONTROLS`).

    Raises:
        ParameterError: a law whose control is not the grid's (``drive_kind``, or
            ``speed_rad_s`` for a torque-driven model), an unknown ``kind``, a bad value.
    """
    if like is not None:
        if grid == "torque":
            return ConstantTorqueDrive(value)
        if like.control == "torque":
            raise ParameterError(
                "speed_rad_s", value, f"a torque grid: the model's drive is {like.kind}"
            )
        return with_control(like, value)
    law: DriveClass = CONTROLS[grid] if kind is None else DRIVES.get(kind)  # type: ignore[assignment]
    if law is None:
        raise ParameterError("drive_kind", kind, f"one of {', '.join(DRIVES)}")
    if (law.control == "torque") != (grid == "torque"):
        fits = [d.kind for d in DRIVE_LAWS if (d.control == "torque") == (grid == "torque")]
        raise ParameterError("drive_kind", kind, f"for a {grid} grid, one of {', '.join(fits)}")
    own = {f.name: f for f in fields(law)}  # every drive law is a frozen dataclass
    for name in params:
        if name not in own or name in (law.control_field, "schedule"):
            raise ParameterError(name, params[name], f"left out (a {law.kind} drive has none)")
    for name, f in own.items():
        if name != law.control_field and f.default is MISSING and name not in params:
            raise ParameterError(name, None, f"given (a {law.kind} drive needs it)")
    return law(**{law.control_field: value}, **params)  # type: ignore[arg-type]


def drive_torque(
    code: int,
    p: np.ndarray,
    w0: np.ndarray | float,
    z: np.ndarray | float,
    sp: np.ndarray | float | None = None,
):
    """Motor torque and the controller's state derivative of the drive with ``code`` at the
    set point ``sp`` (``p[0]``, the encoded control value, unless a schedule moves it)."""
    return DRIVE_CODES[code].torque(p, p[0] if sp is None else sp, w0, z)


__all__ = [
    "CONSTANT_TORQUE", "CONTROLS", "CONTROL_KEYS", "CONTROL_UNITS", "DRIVES", "DRIVE_CODES",
    "grid_drive",
    "DRIVE_LAWS", "IMPOSED_SPEED", "MAX_DRIVE_SPEED_RAD_S", "MAX_DRIVE_TORQUE_NM", "MOTOR_LINE",
    "N_DRIVE_NUMBERS", "SPEED_PI", "ConstantTorqueDrive", "Drive", "DriveLaw", "ImposedSpeedDrive",
    "MotorLineDrive", "SpeedControlledDrive", "drive_torque", "with_control",
]  # fmt: skip
