"""The parameters a calibration can fit: one row each, how to read and set it on a case.

Each :class:`Fittable` names a number of a :class:`SimulationCase` (friction levels and the
friction curve's parameters, :mod:`simcore.spec.friction_curve`, damping, stiffness,
inertia, drive: a PI loop's gains and limit, a motor line's stall torque and no-load
speed; the LuGre law's bristles, :class:`simcore.spec.friction_law.Bristles`), its unit, its
physical limits (a row of :data:`simcore.spec.bounds.BOUNDS`) and its default search range
around the template's value (or one the physics gives, as the bristles' are). On a chain longer than two inertias, ``stiffness`` and
``link_damping`` scale every link in proportion (the value is the top link's): a surface
measurement sees the string as a whole, not link by link.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from ..errors import ParameterError
from ..spec.bounds import BOUNDS
from ..spec.case import SimulationCase
from ..spec.drive import (
    ConstantTorqueDrive,
    ImposedSpeedDrive,
    MotorLineDrive,
    SpeedControlledDrive,
)
from ..spec.friction_curve import CURVES, GeneralisedStribeckCurve, StribeckCurve
from ..spec.friction_law import LAWS_WITH_BRISTLES, Bristles


@dataclass(frozen=True)
class Fittable:
    """One fittable number of a case.

    Attributes:
        name, unit: as the CLI, the API and the result name it (SI unit).
        get, set: read it from a case and set it on one.
        field: its row in :data:`simcore.spec.bounds.BOUNDS`, the physical limits every stage
            keeps to (a positive inertia, a shape exponent in [1, 10]).
        spread: the default search range is ``value / spread .. value * spread`` inside
            those limits: a friction level or a motor's rating is known to a factor of 2 or
            3, an inertia, a stiffness, a gain or a curve's shape to a factor of 10.
        zero_hi: where the template's value is 0 (no damping, no viscous term), the default
            range is ``[0, zero_hi(template)]``; None: a 0 has no default range.
        default_range: the default range from the template's physics, in place of the
            spread (the bristles': a presliding angle, a damping ratio).
        log_scale: the search moves along ``log(value)`` (a range of decades; its physical
            lower limit must be open, so that every range is above 0).
        law: the friction law (:data:`simcore.spec.friction_law.FRICTION_LAWS`) whose
            parameter it is; None: a parameter of every law.
    """

    name: str
    unit: str
    get: Callable[[SimulationCase], float]
    set: Callable[[SimulationCase, float], SimulationCase]
    field: str
    spread: float = 3.0
    zero_hi: Callable[[SimulationCase], float] | None = None
    default_range: Callable[[SimulationCase], tuple[float, float]] | None = None
    log_scale: bool = False
    law: str | None = None

    @property
    def limits(self) -> tuple[float, float]:
        """The physical limits ``[lo, hi]``; an open lower limit (an inertia > 0) is kept
        a relative hair above it, so that a value on it is a valid case."""
        b = BOUNDS[self.field]
        lo = b.lo + (max(abs(b.lo), 1.0) * OPEN_MARGIN if b.lo_open else 0.0)
        return lo, b.hi


def _formation(field: str) -> tuple[Callable, Callable]:
    return (
        lambda c: float(getattr(c.formation, field)),
        lambda c, v: replace(c, formation=replace(c.formation, **{field: float(v)})),
    )


def _curve(field: str, kinds: tuple[type, ...] = CURVES) -> tuple[Callable, Callable]:
    """A parameter of the formation's friction curve (only curves of ``kinds`` have it)."""

    def get(c: SimulationCase) -> float:
        if not isinstance(c.formation.curve, kinds):
            raise ParameterError(
                "fit",
                field,
                f"a parameter of the template's friction curve ({c.formation.curve.kind})",
            )
        return float(getattr(c.formation.curve, field))

    def set_(c: SimulationCase, v: float) -> SimulationCase:
        curve = replace(c.formation.curve, **{field: float(v)})  # type: ignore[arg-type]
        return replace(c, formation=replace(c.formation, curve=curve))

    return get, set_


def _bit_damping() -> tuple[Callable, Callable]:
    def set_(c: SimulationCase, v: float) -> SimulationCase:
        bit = replace(c.string.bit, damping_nms_per_rad=float(v))
        return replace(c, string=replace(c.string, bit=bit))

    return (lambda c: float(c.string.bit.damping_nms_per_rad), set_)


def _string_field(field: str) -> tuple[Callable, Callable]:
    return (
        lambda c: float(getattr(c.string, field)),
        lambda c, v: replace(c, string=replace(c.string, **{field: float(v)})),
    )


def _links(field: str) -> tuple[Callable, Callable]:
    """The top link's value; setting it scales every link in proportion (or sets all equal
    when the template's top link is 0)."""

    def get(c: SimulationCase) -> float:
        return float(getattr(c.string, field)[0])

    def set_(c: SimulationCase, v: float) -> SimulationCase:
        old = np.asarray(getattr(c.string, field), dtype=np.float64)
        new = old * (v / old[0]) if old[0] > 0 else np.full_like(old, v)
        changed: dict[str, Any] = {field: tuple(float(x) for x in new)}
        return replace(c, string=replace(c.string, **changed))

    return get, set_


def _element(index: int) -> tuple[Callable, Callable]:
    def set_(c: SimulationCase, v: float) -> SimulationCase:
        j = list(c.string.inertia_kg_m2)
        j[index] = float(v)
        return replace(c, string=replace(c.string, inertia_kg_m2=tuple(j)))

    return (lambda c: float(c.string.inertia_kg_m2[index]), set_)


def _interior() -> tuple[Callable, Callable]:
    """The string's interior inertia (pipe and collars) as one number, their sum; setting
    it scales every interior element in proportion. A rig of two inertias has none."""

    def get(c: SimulationCase) -> float:
        if c.string.n_elements < 3:
            raise ParameterError(
                "fit", "string_inertia", "a string with elements between drive and bit"
            )
        return float(sum(c.string.inertia_kg_m2[1:-1]))

    def set_(c: SimulationCase, v: float) -> SimulationCase:
        j = np.asarray(c.string.inertia_kg_m2, dtype=np.float64).copy()
        j[1:-1] *= v / float(np.sum(j[1:-1]))
        return replace(c, string=replace(c.string, inertia_kg_m2=tuple(float(x) for x in j)))

    return get, set_


def _drive(field: str, kinds: tuple[type, ...]) -> tuple[Callable, Callable]:
    def get(c: SimulationCase) -> float:
        if not isinstance(c.drive, kinds):
            raise ParameterError(
                "fit", field, f"a parameter of the template's drive ({c.drive.kind})"
            )
        return float(getattr(c.drive, field))

    return get, lambda c, v: replace(c, drive=replace(c.drive, **{field: float(v)}))


def _bristles(field: str) -> tuple[Callable, Callable]:
    """A parameter of the formation's bristles (the LuGre law's; a template with that law and
    none gets :func:`first_bristles` before the fit)."""

    def get(c: SimulationCase) -> float:
        if c.formation.bristles is None:
            raise ParameterError("fit", field, "bristles on the template's formation (lugre's)")
        return float(getattr(c.formation.bristles, field))

    def set_(c: SimulationCase, v: float) -> SimulationCase:
        bristles = replace(c.formation.bristles, **{field: float(v)})  # type: ignore[type-var]
        return replace(c, formation=replace(c.formation, bristles=bristles))

    return get, set_


def _row(name: str, unit: str, pair: tuple[Callable, Callable], field: str, **kw: Any) -> Fittable:
    return Fittable(name, unit, pair[0], pair[1], field, **kw)


def _critical(c: SimulationCase) -> float:
    """Twice the critical damping of the top link on the lighter of its two inertias,
    ``4 sqrt(k J)``: more damping than any string or rig shaft has."""
    j = min(c.string.inertia_kg_m2[0], c.string.inertia_kg_m2[1])
    return 4.0 * float(np.sqrt(c.string.stiffness_nm_per_rad[0] * j))


def _viscous_hi(c: SimulationCase) -> float:
    """A viscous friction term as large as the whole static level at 10 rad/s."""
    return max(c.formation.mu_s, 1e-3) / 10.0


# The bristles' physics (normalised LuGre: dz/dt = w - sigma0 |w| z / mu(w), T = R W (sigma0 z
# + sigma1 dz/dt)). In steady slip z = mu / sigma0, so mu_s / sigma0 is the presliding angle
# at break-away: the bit turns that far on the bristles before it breaks loose. The default
# range runs from a contact stiffer than a 1 kHz speed record resolves (0.1 mrad) to one
# whose give is a fair part of a stick-slip cycle's twist (0.1 rad; the UFRJ rig twists ~0.7);
# three decades, so searched on a log scale.
PRESLIDING_RAD = (1e-4, 1e-1)
FIRST_PRESLIDING_RAD = 1e-3  # a template with the law and no bristles: their first guess
# The bristle's damping sigma1 by its damping ratio on the bit's inertia: the bristle is a
# torsional spring R W sigma0 on J_b, critically damped at sigma1 = 2 sqrt(sigma0 J_b / (R W)).
# Up to twice critical by default (more only slows the presliding, which the record cannot
# resolve); the first guess lightly damped.
MAX_BRISTLE_DAMPING_RATIO = 2.0
FIRST_BRISTLE_DAMPING_RATIO = 0.1


def _bit_load_nm(c: SimulationCase) -> float:
    """``R W`` [N m]: the bit-rock torque per unit friction coefficient (at least 1 N of WOB,
    so that an off-bottom template still has a scale)."""
    return c.string.bit.radius_m * max(c.wob_n, 1.0)


def critical_bristle_damping(c: SimulationCase, stiffness_per_rad: float) -> float:
    """``sigma1`` [s/rad] at damping ratio 1 of the bristle ``stiffness_per_rad`` on the bit."""
    return 2.0 * float(np.sqrt(stiffness_per_rad * c.string.inertia_kg_m2[-1] / _bit_load_nm(c)))


def _presliding_range(c: SimulationCase) -> tuple[float, float]:
    mu_s = max(c.formation.mu_s, 1e-6)
    return mu_s / PRESLIDING_RAD[1], mu_s / PRESLIDING_RAD[0]


def _bristle_damping_range(c: SimulationCase) -> tuple[float, float]:
    sigma0 = FITTABLE["bristle_stiffness"].get(c)
    return 0.0, MAX_BRISTLE_DAMPING_RATIO * critical_bristle_damping(c, sigma0)


def first_bristles(c: SimulationCase) -> tuple[float, float]:
    """``(sigma0, sigma1)`` of a template with the LuGre law and no bristles: a presliding
    angle of :data:`FIRST_PRESLIDING_RAD`, damping ratio :data:`FIRST_BRISTLE_DAMPING_RATIO`."""
    sigma0 = max(c.formation.mu_s, 1e-6) / FIRST_PRESLIDING_RAD
    return sigma0, FIRST_BRISTLE_DAMPING_RATIO * critical_bristle_damping(c, sigma0)


OPEN_MARGIN = 1e-9
SPEED = (SpeedControlledDrive,)
SET_SPEED = (SpeedControlledDrive, ImposedSpeedDrive)
MOTOR = (MotorLineDrive,)
GENERALISED = (GeneralisedStribeckCurve,)
# The one list of what a calibration can fit: the CLI's help, the API's checks and the docs
# read it. To add one: a row here (reading and setting it on a case, its bounds field);
# nothing else.
FITTABLE: dict[str, Fittable] = {
    f.name: f
    for f in (
        # a friction level is seldom known to better than a factor of 2 (the pair's order
        # is the model's: a candidate with mu_s < mu_c is a penalty)
        _row("mu_s", "", _formation("mu_s"), "formation.mu_s", spread=2.0),
        _row("mu_c", "", _formation("mu_c"), "formation.mu_c", spread=2.0),
        _row(
            "stribeck_gamma",
            "s/rad",
            _curve("gamma_s_per_rad", (StribeckCurve,)),
            "formation.curve.gamma_s_per_rad",
            spread=10.0,
        ),  # fmt: skip
        _row(
            "stribeck_speed",
            "rad/s",
            _curve("stribeck_speed_rad_s", GENERALISED),
            "formation.curve.stribeck_speed_rad_s",
            spread=10.0,
        ),  # fmt: skip
        _row(
            "shape_exponent",
            "",
            _curve("shape_exponent", GENERALISED),
            "formation.curve.shape_exponent",
            spread=10.0,
        ),  # fmt: skip
        _row(
            "viscous_friction",
            "s/rad",
            _curve("viscous_s_per_rad"),
            "formation.curve.viscous_s_per_rad",
            zero_hi=_viscous_hi,
        ),  # fmt: skip
        _row(
            "bit_damping",
            "N m s/rad",
            _bit_damping(),
            "bit.damping_nms_per_rad",
            spread=10.0,
            zero_hi=_critical,
        ),  # fmt: skip
        _row(
            "drive_damping",
            "N m s/rad",
            _string_field("drive_damping_nms_per_rad"),
            "string.drive_damping_nms_per_rad",
            spread=10.0,
            zero_hi=_critical,
        ),  # fmt: skip
        _row(
            "link_damping",
            "N m s/rad",
            _links("damping_nms_per_rad"),
            "string.damping_nms_per_rad",
            spread=10.0,
            zero_hi=_critical,
        ),  # fmt: skip
        _row(
            "stiffness",
            "N m/rad",
            _links("stiffness_nm_per_rad"),
            "string.stiffness_nm_per_rad",
            spread=10.0,
        ),  # fmt: skip
        _row("drive_inertia", "kg m^2", _element(0), "string.inertia_kg_m2", spread=10.0),
        _row("bit_inertia", "kg m^2", _element(-1), "string.inertia_kg_m2", spread=10.0),
        _row("string_inertia", "kg m^2", _interior(), "string.inertia_kg_m2", spread=10.0),
        _row("torque", "N m", _drive("torque_nm", (ConstantTorqueDrive,)), "drive.torque_nm"),
        _row(
            "speed", "rad/s", _drive("speed_rad_s", SET_SPEED), "drive.speed_rad_s", spread=2.0
        ),  # fmt: skip
        _row(
            "kp", "N m s/rad", _drive("kp_nms_per_rad", SPEED), "drive.kp_nms_per_rad", spread=10.0
        ),  # fmt: skip
        _row(
            "ki", "N m/rad", _drive("ki_nm_per_rad", SPEED), "drive.ki_nm_per_rad", spread=10.0
        ),  # fmt: skip
        _row("torque_limit", "N m", _drive("torque_limit_nm", SPEED), "drive.torque_limit_nm"),
        _row("stall_torque", "N m", _drive("stall_torque_nm", MOTOR), "drive.stall_torque_nm"),
        _row(
            "no_load_speed",
            "rad/s",
            _drive("no_load_speed_rad_s", MOTOR),
            "drive.no_load_speed_rad_s",
            spread=2.0,
        ),  # fmt: skip
        _row(
            "bristle_stiffness",
            "1/rad",
            _bristles("stiffness_per_rad"),
            "formation.bristles.stiffness_per_rad",
            default_range=_presliding_range,
            log_scale=True,
            law="lugre",
        ),  # fmt: skip
        _row(
            "bristle_damping",
            "s/rad",
            _bristles("damping_s_per_rad"),
            "formation.bristles.damping_s_per_rad",
            default_range=_bristle_damping_range,
            law="lugre",
        ),  # fmt: skip
    )
}


def with_first_bristles(template: SimulationCase, law: str) -> tuple[SimulationCase, str | None]:
    """The template ready for ``law``: a law with bristles
    (:data:`~simcore.spec.friction_law.LAWS_WITH_BRISTLES`) and a formation without them
    gets :func:`first_bristles`, and the note saying so; anything else comes back unchanged."""
    if law not in LAWS_WITH_BRISTLES or template.formation.bristles is not None:
        return template, None
    sigma0, sigma1 = first_bristles(template)
    bristles = Bristles(stiffness_per_rad=sigma0, damping_s_per_rad=sigma1)
    case = replace(template, formation=replace(template.formation, bristles=bristles))
    return case, (
        f"bristles: none on the template's formation; started from stiffness {sigma0:.4g} 1/rad "
        f"(presliding angle {FIRST_PRESLIDING_RAD:g} rad at break-away) and damping "
        f"{sigma1:.4g} s/rad (damping ratio {FIRST_BRISTLE_DAMPING_RATIO:g} on the bit)"
    )


def check_fit(
    names: Sequence[str], template: SimulationCase, friction_law: str = "hybrid"
) -> tuple[str, ...]:
    """The fitted names, each known, a parameter of ``friction_law`` (or of every law) and
    readable on the template, none twice."""
    if not names:
        raise ParameterError("fit", "", f"at least one of {sorted(FITTABLE)}")
    for name in names:
        if name not in FITTABLE:
            raise ParameterError("fit", name, f"one of {sorted(FITTABLE)}")
        law = FITTABLE[name].law
        if law is not None and law != friction_law:
            raise ParameterError(
                "fit", name, f"a parameter of the friction law in use ({friction_law}): {law}'s"
            )
        try:
            FITTABLE[name].get(template)
        except ParameterError as exc:  # named by the fitted name, not the field behind it
            raise ParameterError("fit", name, exc.bound) from None
    if len(set(names)) != len(names):
        raise ParameterError("fit", ",".join(names), "each parameter once")
    return tuple(names)


def default_bounds(name: str, template: SimulationCase) -> tuple[float, float]:
    """The row's spread either side of the template's value (``[0, zero_hi]`` for a 0), or
    its physical range (:attr:`Fittable.default_range`), inside its physical limits."""
    f = FITTABLE[name]
    v = f.get(template)
    lo, hi = f.limits
    if f.default_range is not None:
        a, b = f.default_range(template)
        return max(lo, a), min(hi, b)
    if v <= 0:
        if f.zero_hi is None or lo > 0:
            raise ParameterError(
                f"bounds.{name}", v, "given: the template's value is 0, so no default range", f.unit
            )
        return 0.0, min(hi, f.zero_hi(template))
    return max(lo, v / f.spread), min(hi, v * f.spread)


def resolve_bounds(
    names: Sequence[str], template: SimulationCase, given: Mapping[str, tuple[float, float]]
) -> tuple[tuple[float, float], ...]:
    """Each fitted name's range: the one given (else :func:`default_bounds`), intersected
    with the physical limits (a range reaching past them is cut, not refused: it says "I
    do not know", and the limits are what is known)."""
    for name in given:
        if name not in names:
            raise ParameterError(f"bounds.{name}", name, f"a fitted parameter ({', '.join(names)})")
    out = []
    for name in names:
        f = FITTABLE[name]
        lo, hi = given.get(name) or default_bounds(name, template)
        if not (np.isfinite(lo) and np.isfinite(hi) and lo < hi):
            raise ParameterError(f"bounds.{name}", f"{lo:g}:{hi:g}", "finite, lo < hi", f.unit)
        p_lo, p_hi = f.limits
        lo, hi = max(float(lo), p_lo), min(float(hi), p_hi)
        if not lo < hi:
            raise ParameterError(
                f"bounds.{name}",
                f"{given[name][0]:g}:{given[name][1]:g}",
                f"overlapping the physical range {BOUNDS[f.field].text()}",
                f.unit,
            )
        out.append((lo, hi))
    return tuple(out)


def apply(template: SimulationCase, values: Mapping[str, float]) -> SimulationCase:
    """The template with ``values`` set (raises ParameterError for an infeasible set, e.g.
    ``mu_s < mu_c``: formation friction is set in one step so the order does not matter)."""
    case = template
    friction: dict[str, Any] = {k: float(values[k]) for k in ("mu_s", "mu_c") if k in values}
    if friction:
        case = replace(case, formation=replace(case.formation, **friction))
    for name, v in values.items():
        if name not in friction:
            case = FITTABLE[name].set(case, v)
    return case
