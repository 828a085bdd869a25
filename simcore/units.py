"""Unit conversions, in one place.

simcore is SI throughout (N, N m, rad, rad/s, s, m). The drilling domain speaks kN,
kN m and r/min; the ROP formula of Wang et al. (2023), eq. 6, takes WOB in kN and the
bit speed in r/min. Every such conversion goes through this module: the scalar helpers
below, and the registry :data:`UNITS` of the units a measured file may use (r/min, kN m,
kft lbf, klbf, ft, psi, gal/min, ms ...), looked up by :func:`unit_named`. The factors are
the exact definitions (NIST SP 811, appendix B).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .errors import ParameterError

RAD_S_PER_RPM = 2.0 * math.pi / 60.0
SECONDS_PER_HOUR = 3600.0


def rpm_to_rad_s(rpm: float) -> float:
    return rpm * RAD_S_PER_RPM


def rad_s_to_rpm(rad_s: float) -> float:
    return rad_s / RAD_S_PER_RPM


def n_to_kn(newton: float) -> float:
    return newton / 1000.0


def kn_to_n(kilonewton: float) -> float:
    return kilonewton * 1000.0


def nm_to_knm(newton_metre: float) -> float:
    return newton_metre / 1000.0


def knm_to_nm(kilonewton_metre: float) -> float:
    return kilonewton_metre * 1000.0


# -- the unit registry: what a measured file's column may be given in ----------------------

LBF_N = 4.4482216152605  # pound-force, exact by definition (0.45359237 kg x 9.80665 m/s^2)
FT_M = 0.3048  # foot, exact by definition
FT_LBF_NM = FT_M * LBF_N
IN_M = 0.0254  # inch, exact
PSI_PA = LBF_N / IN_M**2  # pound-force per square inch
GAL_M3 = 231.0 * IN_M**3  # US gallon, 231 cubic inches exactly
BBL_M3 = 42.0 * GAL_M3  # oil barrel, 42 US gallons
TONNE_FORCE_N = 1000.0 * 9.80665


@dataclass(frozen=True)
class Unit:
    """A unit of a measured quantity: ``value_si = value * to_si``."""

    name: str
    quantity: str  # a key of SI_UNIT: "angular_speed", "torque", "force", "length", ...
    to_si: float


def _units(quantity: str, table: dict[str, float]) -> dict[str, Unit]:
    return {normalise_unit(name): Unit(name, quantity, factor) for name, factor in table.items()}


def normalise_unit(text: str) -> str:
    """Case, spaces and ``. - * _`` do not matter: "N m", "N.m", "n*m" and "Nm" are one unit."""
    return "".join(ch for ch in text.strip().lower() if ch not in " .-*·_")


UNITS: dict[str, Unit] = {
    **_units(
        "angular_speed",
        {
            "rad/s": 1.0,
            "rpm": RAD_S_PER_RPM,
            "r/min": RAD_S_PER_RPM,
            "rev/min": RAD_S_PER_RPM,
            "deg/s": math.pi / 180.0,
            "Hz": 2.0 * math.pi,
            "rev/s": 2.0 * math.pi,
        },
    ),  # fmt: skip
    **_units(
        "torque",
        {
            "N m": 1.0,
            "kN m": 1000.0,
            "ft lbf": FT_LBF_NM,
            "ft lb": FT_LBF_NM,
            "lbf ft": FT_LBF_NM,
            "kft lbf": 1000.0 * FT_LBF_NM,
            "kft lb": 1000.0 * FT_LBF_NM,
        },
    ),  # fmt: skip
    **_units(
        "force",
        {
            "N": 1.0,
            "kN": 1000.0,
            "daN": 10.0,
            "kdaN": 1e4,
            "lbf": LBF_N,
            "klbf": 1000.0 * LBF_N,
            "klb": 1000.0 * LBF_N,  # LAS files and rig displays write hook load "KLB"
            "kip": 1000.0 * LBF_N,
            "tf": TONNE_FORCE_N,  # metric tonne-force, on hook-load gauges outside the US
        },
    ),  # fmt: skip
    **_units(
        "time",
        {"s": 1.0, "sec": 1.0, "ms": 1e-3, "us": 1e-6, "ns": 1e-9, "min": 60.0, "h": 3600.0},
    ),
    # LAS 2.0 writes feet "F" as often as "FT" (CWLS LAS 2.0 standard, its examples)
    **_units("length", {"m": 1.0, "cm": 0.01, "mm": 1e-3, "ft": FT_M, "F": FT_M, "in": IN_M}),
    **_units(
        "pressure",
        {
            "Pa": 1.0,
            "kPa": 1e3,
            "MPa": 1e6,
            "bar": 1e5,
            "psi": PSI_PA,
            "psig": PSI_PA,  # standpipe gauges read relative to the atmosphere: so do we
            "kpsi": 1000.0 * PSI_PA,
        },
    ),  # fmt: skip
    **_units(
        "flow_rate",
        {
            "m3/s": 1.0,
            "m3/min": 1.0 / 60.0,
            "m3/h": 1.0 / SECONDS_PER_HOUR,
            "l/s": 1e-3,
            "l/min": 1e-3 / 60.0,
            "lpm": 1e-3 / 60.0,
            "gal/min": GAL_M3 / 60.0,
            "gpm": GAL_M3 / 60.0,
            "bbl/min": BBL_M3 / 60.0,
            "bpm": BBL_M3 / 60.0,
        },
    ),  # fmt: skip
}
"""Keys normalised by :func:`normalise_unit`; ``Unit.name`` is the usual spelling."""

SI_UNIT = {
    "angular_speed": "rad/s",
    "torque": "N m",
    "force": "N",
    "time": "s",
    "length": "m",
    "pressure": "Pa",
    "flow_rate": "m3/s",
}


def unit_named(text: str, quantity: str, field: str) -> Unit:
    """The registered unit spelled ``text``, which must measure ``quantity``.

    Raises:
        ParameterError: naming ``field``: the unit is unknown, or measures something else
            (a torque column given in kN).
    """
    unit = UNITS.get(normalise_unit(text))
    choices = sorted(u.name for u in UNITS.values() if u.quantity == quantity)
    if unit is None:
        raise ParameterError(f"{field}.unit", text, f"a known {quantity} unit, one of {choices}")
    if unit.quantity != quantity:
        raise ParameterError(
            f"{field}.unit",
            text,
            f"a {quantity} unit (it is a {unit.quantity} unit), one of {choices}",
        )
    return unit


def to_si(values: np.ndarray, unit: Unit) -> np.ndarray:
    """``values`` given in ``unit``, in SI (a new float64 array)."""
    return np.asarray(values, dtype=np.float64) * unit.to_si
