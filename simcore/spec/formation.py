"""The formation: bit-rock friction (static and Coulomb levels, and the friction curve between
them, :mod:`simcore.spec.friction_curve`) and the ROP model's coefficients."""

from __future__ import annotations

from dataclasses import InitVar, dataclass, replace
from typing import Any

from ..errors import ParameterError
from .bounds import check
from .friction_curve import (
    CURVES,
    FRICTION_CURVES,
    Curve,
    StribeckCurve,
    curve_coefficient,
    curve_slope,
)
from .friction_law import Bristles


@dataclass(frozen=True)
class RopParameters:
    """Coefficients of the paper's eq. 6 (a Young-type model).

    ``v = K_R (W - M) n^lambda / (1 + C_2 h) * C_p * C_h`` in m/h, with W and M in kN and
    n in r/min (Wang et al. 2023, eq. 6 and Table 2).
    """

    drillability_k_r: float
    threshold_wob_kn: float
    rotary_exponent: float
    tooth_wear_coefficient: float
    tooth_wear: float
    pressure_coefficient: float = 1.0
    hydraulics_coefficient: float = 1.0

    def __post_init__(self) -> None:
        check("formation.rop.drillability_k_r", self.drillability_k_r)
        check("formation.rop.threshold_wob_kn", self.threshold_wob_kn)
        check("formation.rop.rotary_exponent", self.rotary_exponent)
        check("formation.rop.tooth_wear_coefficient", self.tooth_wear_coefficient)
        check("formation.rop.tooth_wear", self.tooth_wear)
        check("formation.rop.pressure_coefficient", self.pressure_coefficient)
        check("formation.rop.hydraulics_coefficient", self.hydraulics_coefficient)

    def to_dict(self) -> dict[str, float]:
        return {
            "drillability_k_r": self.drillability_k_r,
            "threshold_wob_kn": self.threshold_wob_kn,
            "rotary_exponent": self.rotary_exponent,
            "tooth_wear_coefficient": self.tooth_wear_coefficient,
            "tooth_wear": self.tooth_wear,
            "pressure_coefficient": self.pressure_coefficient,
            "hydraulics_coefficient": self.hydraulics_coefficient,
        }


@dataclass(frozen=True)
class Formation:
    """Bit-rock interaction of one formation.

    Attributes:
        mu_c: Coulomb (dynamic) friction coefficient.
        mu_s: static friction coefficient, >= mu_c.
        stribeck_gamma_s_per_rad: init-only shorthand for ``curve=StribeckCurve(gamma)``
            (JSON and code written before the curve table); given, it sets the Stribeck curve's ``gamma`` (keeping
            its viscous term). Not stored: read ``curve``.
        rop: coefficients of the ROP model, or None when the formation has none.
        curve: how ``mu`` falls from ``mu_s`` to ``mu_c`` with speed, one of
            :data:`simcore.spec.friction_curve.FRICTION_CURVES` (default: Wang et al.'s
            exponential, gamma 0.9 s/rad).
        bristles: the LuGre law's bristles (:class:`simcore.spec.friction_law.Bristles`),
            read only by ``SolverOptions(friction="lugre")``; None: the formation has none.
    """

    name: str
    mu_c: float
    mu_s: float
    stribeck_gamma_s_per_rad: InitVar[float | None] = None
    rop: RopParameters | None = None
    curve: Curve = StribeckCurve()
    bristles: Bristles | None = None

    def __post_init__(self, stribeck_gamma_s_per_rad: float | None) -> None:
        check("formation.mu_c", self.mu_c)
        check("formation.mu_s", self.mu_s)
        if self.mu_s < self.mu_c:
            raise ParameterError("formation.mu_s", self.mu_s, f">= mu_c = {self.mu_c:g}")
        if not isinstance(self.curve, CURVES):
            raise ParameterError("formation.curve", self.curve, f"one of {sorted(FRICTION_CURVES)}")
        if stribeck_gamma_s_per_rad is not None:
            if not isinstance(self.curve, StribeckCurve):
                raise ParameterError(
                    "formation.stribeck_gamma_s_per_rad",
                    stribeck_gamma_s_per_rad,
                    f"absent with a {self.curve.kind} curve (it is the stribeck curve's gamma)",
                )
            check("formation.stribeck_gamma_s_per_rad", stribeck_gamma_s_per_rad)
            curve = replace(self.curve, gamma_s_per_rad=float(stribeck_gamma_s_per_rad))
            object.__setattr__(self, "curve", curve)
        if self.bristles is not None and not isinstance(self.bristles, Bristles):
            raise ParameterError("formation.bristles", self.bristles, "a Bristles or None")

    def friction_coefficient(self, speed_rad_s: Any) -> Any:
        """``mu(w)`` of a bit slipping forward at ``w >= 0`` (vectorised)."""
        code, p = self.curve.encode()
        return curve_coefficient(code, p, self.mu_c, self.mu_s, speed_rad_s)

    def friction_slope_s_per_rad(self, speed_rad_s: Any) -> Any:
        """``d mu / d w`` at ``w >= 0``: negative where the curve weakens with speed."""
        code, p = self.curve.encode()
        return curve_slope(code, p, self.mu_c, self.mu_s, speed_rad_s)

    def to_dict(self) -> dict[str, object]:
        """Plain fields; a plain Stribeck curve is written as before the curve table
        (``stribeck_gamma_s_per_rad``), so stored formations keep their keys."""
        out: dict[str, object] = {"name": self.name, "mu_c": self.mu_c, "mu_s": self.mu_s}
        c = self.curve
        if isinstance(c, StribeckCurve) and c.viscous_s_per_rad == 0.0:
            out["stribeck_gamma_s_per_rad"] = c.gamma_s_per_rad
        else:
            out["curve"] = c.to_dict()
        out["rop"] = self.rop.to_dict() if self.rop else None
        if self.bristles is not None:  # absent: not written (stored formations keep their keys)
            out["bristles"] = self.bristles.to_dict()
        return out
