"""The domain of every scalar a user sets, in one table: the core checks against it and the
service's request schemas are built from it (so the two never disagree).

A bound is ``[lo, hi]`` (or ``(lo, hi]`` with ``lo_open``) in the field's SI unit; ``hi``
may be infinite. W = 0 is allowed (the bit off bottom, rotating free).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..errors import ParameterError, check_finite

MAX_WOB_N = 2.0e6
MAX_DURATION_S = 86_400.0
MAX_DRIVE_TORQUE_NM = 1.0e6
MAX_DRIVE_SPEED_RAD_S = 100.0
MAX_SAMPLE_HZ = 1000.0
# A chain's size and its elements' values: far beyond any drill string, small enough that the
# compiled kernel's fixed-size buffers and double precision stay meaningful.
# a 5 km string at 5 m per element, with room: the implicit path's cost is linear in N
MAX_ELEMENTS = 5000
MAX_INERTIA_KG_M2 = 1.0e8
MAX_STIFFNESS_NM_PER_RAD = 1.0e12
MAX_DAMPING_NMS_PER_RAD = 1.0e9
# A section of pipe or collars lumped from its geometry (geometry.Section).
MAX_SECTION_LENGTH_M = 20_000.0
MAX_DIAMETER_M = 2.0
MAX_SHEAR_MODULUS_PA = 1.0e13
# The softest solid a string is made of: composite (glass or carbon fibre) pipe's few GPa,
# below aluminium's 27, titanium's 44 and steel's 79. Any G > 0 passed before, and a
# vanishing one (1e-300 Pa) makes a chain of near-zero stiffness whose twist under the
# drive's torque overflows in the integrator instead of being refused here.
MIN_SHEAR_MODULUS_PA = 1.0e9
MAX_DENSITY_KG_M3 = 1.0e5
MAX_DAMPING_PER_STIFFNESS_S = 100.0


@dataclass(frozen=True)
class Bound:
    lo: float
    hi: float = math.inf
    unit: str = ""
    lo_open: bool = False

    def check(self, field: str, value: object) -> float:
        """``value`` as a float, or ParameterError naming the field, the bound and the unit."""
        v = check_finite(field, value, self.unit)  # type: ignore[arg-type]
        if (v <= self.lo if self.lo_open else v < self.lo) or v > self.hi:
            raise ParameterError(field, value, self.text(), self.unit)
        return v

    def text(self) -> str:
        if math.isinf(self.hi):
            return f"{'>' if self.lo_open else '>='} {self.lo:g}"
        return f"in {'(' if self.lo_open else '['}{self.lo:g}, {self.hi:g}]"

    def pydantic(self) -> dict[str, float]:
        """The bound as pydantic ``Field`` constraints (``gt``/``ge``, ``le``)."""
        out = {"gt" if self.lo_open else "ge": self.lo}
        if not math.isinf(self.hi):
            out["le"] = self.hi
        return out


BOUNDS: dict[str, Bound] = {
    "wob_n": Bound(0.0, MAX_WOB_N, "N"),
    "duration_s": Bound(0.0, MAX_DURATION_S, "s", lo_open=True),
    "sample_hz": Bound(0.0, MAX_SAMPLE_HZ, "Hz"),
    "stick_threshold_rad_s": Bound(0.0, 100.0, "rad/s"),
    "drive.torque_nm": Bound(0.0, MAX_DRIVE_TORQUE_NM, "N m", lo_open=True),
    "drive.speed_rad_s": Bound(0.0, MAX_DRIVE_SPEED_RAD_S, "rad/s", lo_open=True),
    "drive.kp_nms_per_rad": Bound(0.0, math.inf, "N m s/rad", lo_open=True),
    "drive.ki_nm_per_rad": Bound(0.0, math.inf, "N m/rad"),
    "drive.torque_limit_nm": Bound(0.0, MAX_DRIVE_TORQUE_NM, "N m", lo_open=True),
    # below zero the drive brakes (a regenerative or four-quadrant drive)
    "drive.torque_lower_limit_nm": Bound(-MAX_DRIVE_TORQUE_NM, MAX_DRIVE_TORQUE_NM, "N m"),
    "drive.stall_torque_nm": Bound(0.0, MAX_DRIVE_TORQUE_NM, "N m", lo_open=True),
    "drive.no_load_speed_rad_s": Bound(0.0, MAX_DRIVE_SPEED_RAD_S, "rad/s", lo_open=True),
    "formation.mu_c": Bound(0.0, 2.0),
    "formation.mu_s": Bound(0.0, 2.0),
    "formation.stribeck_gamma_s_per_rad": Bound(0.0, 1000.0, "s/rad"),
    # the friction curve's shape (simcore.spec.friction_curve); gamma is the same as above
    "formation.curve.gamma_s_per_rad": Bound(0.0, 1000.0, "s/rad"),
    "formation.curve.stribeck_speed_rad_s": Bound(0.0, 1000.0, "rad/s", lo_open=True),
    "formation.curve.shape_exponent": Bound(1.0, 10.0),
    "formation.curve.viscous_s_per_rad": Bound(0.0, 10.0, "s/rad"),
    # the LuGre law's bristles, per unit normal torque (simcore.spec.friction_law.Bristles):
    # above 1e8 the deflection mu / sigma0 falls below the default atol
    "formation.bristles.stiffness_per_rad": Bound(0.0, 1.0e8, "1/rad", lo_open=True),
    "formation.bristles.damping_s_per_rad": Bound(0.0, 1.0e3, "s/rad"),
    "formation.rop.drillability_k_r": Bound(0.0, math.inf, lo_open=True),
    "formation.rop.threshold_wob_kn": Bound(0.0, math.inf, "kN"),
    "formation.rop.rotary_exponent": Bound(0.0, 3.0, lo_open=True),
    "formation.rop.tooth_wear_coefficient": Bound(0.0),
    "formation.rop.tooth_wear": Bound(0.0, 1.0),
    "formation.rop.pressure_coefficient": Bound(0.0, math.inf, lo_open=True),
    "formation.rop.hydraulics_coefficient": Bound(0.0, math.inf, lo_open=True),
    "bit.radius_m": Bound(0.0, 1.0, "m", lo_open=True),
    "bit.damping_nms_per_rad": Bound(0.0, MAX_DAMPING_NMS_PER_RAD, "N m s/rad"),
    "string.inertia_kg_m2": Bound(0.0, MAX_INERTIA_KG_M2, "kg m^2", lo_open=True),
    "string.stiffness_nm_per_rad": Bound(0.0, MAX_STIFFNESS_NM_PER_RAD, "N m/rad", lo_open=True),
    "string.damping_nms_per_rad": Bound(0.0, MAX_DAMPING_NMS_PER_RAD, "N m s/rad"),
    "string.drive_damping_nms_per_rad": Bound(0.0, MAX_DAMPING_NMS_PER_RAD, "N m s/rad"),
    "string.damping_per_stiffness_s": Bound(0.0, MAX_DAMPING_PER_STIFFNESS_S, "s"),
    "section.length_m": Bound(0.0, MAX_SECTION_LENGTH_M, "m", lo_open=True),
    "section.outer_diameter_m": Bound(0.0, MAX_DIAMETER_M, "m", lo_open=True),
    "section.inner_diameter_m": Bound(0.0, MAX_DIAMETER_M, "m"),
    "section.shear_modulus_pa": Bound(MIN_SHEAR_MODULUS_PA, MAX_SHEAR_MODULUS_PA, "Pa"),
    "section.density_kg_m3": Bound(0.0, MAX_DENSITY_KG_M3, "kg/m^3", lo_open=True),
}


def check(field: str, value: object, *, as_field: str | None = None) -> float:
    """Check ``value`` against :data:`BOUNDS` ``[field]``; the error names ``as_field`` if
    given (an indexed element ``string.inertia_kg_m2[3]``, a section ``pipe.length_m``)."""
    return BOUNDS[field].check(as_field or field, value)


def check_each(field: str, values: tuple[float, ...]) -> tuple[float, ...]:
    """Check every entry against :data:`BOUNDS` ``[field]``, naming the index in the error."""
    return tuple(check(field, v, as_field=f"{field}[{i}]") for i, v in enumerate(values))
