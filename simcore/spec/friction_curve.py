"""Friction curves ``mu(w)`` of the bit in slip, in one table: :data:`FRICTION_CURVES`.

Not to be confused with :data:`simcore.spec.friction_law.FRICTION_LAWS`, which chooses the
*contact model* (the hybrid stick/slip switch or the paper's Karnopp band) and the
integrators that solve it. A friction curve says how the friction coefficient of a slipping
bit depends on its speed ``w >= 0``; every contact model uses the formation's curve.

Every curve falls from the static level ``mu_s`` at rest towards the Coulomb level
``mu_c`` (both held by :class:`simcore.spec.formation.Formation`, shared by all curves) and
may add a viscous term linear in speed::

    mu(w) = mu_c + (mu_s - mu_c) g(w) + mu_v w,     g(0) = 1, g(inf) = 0.

So the static limit of a stuck bit stays ``T_s = mu_s R_b W`` whatever the curve. The
curves here (docs/model.md section 2):

* ``stribeck``: ``g = exp(-gamma w)``, the exponential of Wang et al. 2023 (section 2), the
  default; its results are those of the code before this table existed, to the last bit.
* ``generalised_stribeck``: ``g = exp(-(w / v_s)^delta)`` with a Stribeck speed ``v_s``
  and a shape exponent ``delta`` (Armstrong-Helouvry, Dupont and Canudas de Wit,
  *Automatica* 30(7), 1994; reviewed by Pennestri et al., *Nonlinear Dyn.* 83, 2016).
  ``delta = 1`` is the exponential with ``gamma = 1 / v_s``; ``delta = 2`` the Gaussian
  curve, flat at low speed and falling after (a laboratory rig's measured
  curve can look like this; the exponential cannot follow it). ``delta`` is
  at least 1: below it the curve's slope at rest is infinite, which no linearisation
  (the stick-slip onset) and no Newton iteration (the implicit path) can use.

``mu_v`` [s/rad] (``viscous_s_per_rad``) is the viscous term of either (the ``F_v v`` of
Armstrong-Helouvry et al.): friction that grows with speed in proportion to the WOB, unlike
the bit's own viscous coefficient ``c_b`` (``Bit.damping_nms_per_rad``), which does not
scale with the WOB.

Each curve is a frozen dataclass listed once in :data:`CURVES`, with its ``kind`` (the name
in JSON), ``code`` (the number the compiled kernel branches on), citation and
:meth:`encode` (its code and three numbers: a rate ``1 / v_s`` or ``gamma`` [s/rad], the
shape exponent, ``mu_v``). The kernel's one compiled copy of the formulas is
:func:`simcore.solvers.kernel.friction_curve.friction_curve`; :func:`curve_coefficient`
and :func:`curve_slope` here are the same formulas for the scipy reference path and the
steady-state analysis. Adding a curve takes its class here and its row in :data:`CURVES`,
its branch there, a bound per field in :data:`simcore.spec.bounds.BOUNDS`
(``formation.curve.<field>``), its export in ``simcore/__init__.py``, its parameters'
linear fit in ``simcore.studies.calibrate_linear`` and their rows in
``simcore.studies.calibrate_params.FITTABLE`` if a calibration may fit them; in the service
its request model in ``service.schemas.common`` (``CurveIn``; a test checks the two tables
agree) and the ``--formation-json`` help of ``service/cli/simulate_cmd.py``.

Each curve's velocity weakening ``-mu'(w)`` (without the viscous term) is unimodal: it
peaks at :meth:`weakening_peak_rad_s` and falls on either side. The steady analysis relies
on this (:mod:`simcore.physics.steady`); a new curve must keep it or say otherwise there.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, fields
from typing import Any, ClassVar, Protocol

import numpy as np

from ..errors import ParameterError
from .bounds import check

STRIBECK = 0
GENERALISED_STRIBECK = 1
# g(w) below exp(-42) ~ 6e-19 of the drop is below rounding of mu: the curve is linear after
DECAY_END = 42.0


class FrictionCurve(Protocol):
    """What the core needs of a friction curve (see the module docstring)."""

    kind: ClassVar[str]
    code: ClassVar[int]
    citation: ClassVar[str]

    @property
    def viscous_s_per_rad(self) -> float: ...

    def encode(self) -> tuple[int, np.ndarray]: ...

    def decay_end_rad_s(self) -> float: ...

    def weakening_peak_rad_s(self) -> float: ...

    def to_dict(self) -> dict[str, object]: ...

    def describe(self) -> str: ...


def _checked(curve: object, *names: str) -> None:
    """Each field against its bound (``formation.curve.NAME``), stored as a float."""
    for name in names:
        object.__setattr__(curve, name, check(f"formation.curve.{name}", getattr(curve, name)))


def _viscous(p: np.ndarray, mu: Any, x: Any) -> Any:
    # added only when present, so a curve without it is the same float expression as before
    return mu + p[2] * x if p[2] != 0.0 else mu


@dataclass(frozen=True)
class StribeckCurve:
    """``mu = mu_c + (mu_s - mu_c) exp(-gamma w) + mu_v w`` (Wang et al. 2023, section 2).

    Attributes:
        gamma_s_per_rad: decay constant ``gamma`` [s/rad]; 0 keeps ``mu_s`` at every speed.
        viscous_s_per_rad: viscous term ``mu_v`` [s/rad].
    """

    gamma_s_per_rad: float = 0.9
    viscous_s_per_rad: float = 0.0
    kind: ClassVar[str] = "stribeck"
    code: ClassVar[int] = STRIBECK
    citation: ClassVar[str] = (
        "Wang et al. 2023, section 2 (after Navarro-Lopez and Cortes 2007): exponential"
        " Stribeck curve"
    )

    def __post_init__(self) -> None:
        _checked(self, "gamma_s_per_rad", "viscous_s_per_rad")

    def encode(self) -> tuple[int, np.ndarray]:
        return self.code, np.array([self.gamma_s_per_rad, 1.0, self.viscous_s_per_rad])

    @staticmethod
    def coefficient(p: np.ndarray, mu_c: float, mu_s: float, x: Any) -> Any:
        """``mu`` at ``x = s w`` (vectorised); continued smoothly a little below 0."""
        return _viscous(p, mu_c + (mu_s - mu_c) * np.exp(-p[0] * x), x)

    @staticmethod
    def slope(p: np.ndarray, mu_c: float, mu_s: float, x: Any) -> Any:
        """``d mu / dx``."""
        return -(mu_s - mu_c) * p[0] * np.exp(-p[0] * x) + p[2]

    def decay_end_rad_s(self) -> float:
        return DECAY_END / self.gamma_s_per_rad if self.gamma_s_per_rad > 0 else math.inf

    def weakening_peak_rad_s(self) -> float:
        return 0.0

    def to_dict(self) -> dict[str, object]:
        return {
            "kind": self.kind,
            "gamma_s_per_rad": self.gamma_s_per_rad,
            "viscous_s_per_rad": self.viscous_s_per_rad,
        }

    def describe(self) -> str:
        return f"Stribeck exponential, gamma {self.gamma_s_per_rad:g} s/rad" + _v(self)


@dataclass(frozen=True)
class GeneralisedStribeckCurve:
    """``mu = mu_c + (mu_s - mu_c) exp(-(w / v_s)^delta) + mu_v w``.

    Armstrong-Helouvry, Dupont and Canudas de Wit, Automatica 30(7), 1083-1138, 1994;
    Pennestri, Rossi, Salvini and Valentini, Nonlinear Dynamics 83, 1785-1801, 2016.

    Attributes:
        stribeck_speed_rad_s: ``v_s`` [rad/s], the speed over which the curve falls.
        shape_exponent: ``delta`` >= 1; 1 is the exponential, 2 the Gaussian (flat at rest).
        viscous_s_per_rad: viscous term ``mu_v`` [s/rad].
    """

    stribeck_speed_rad_s: float
    shape_exponent: float = 2.0
    viscous_s_per_rad: float = 0.0
    kind: ClassVar[str] = "generalised_stribeck"
    code: ClassVar[int] = GENERALISED_STRIBECK
    citation: ClassVar[str] = (
        "Armstrong-Helouvry, Dupont and Canudas de Wit, Automatica 30(7), 1994; "
        "Pennestri et al., Nonlinear Dynamics 83, 2016"
    )

    def __post_init__(self) -> None:
        _checked(self, "stribeck_speed_rad_s", "shape_exponent", "viscous_s_per_rad")

    def encode(self) -> tuple[int, np.ndarray]:
        # the kernel multiplies by the rate 1 / v_s (with delta = 1 it is Stribeck's gamma)
        rate = 1.0 / self.stribeck_speed_rad_s
        return self.code, np.array([rate, self.shape_exponent, self.viscous_s_per_rad])

    @staticmethod
    def coefficient(p: np.ndarray, mu_c: float, mu_s: float, x: Any) -> Any:
        """``mu`` at ``x = s w``; held at ``mu_s`` below 0 (the curve is flat there for
        ``delta > 1``, and a negative base has no real power)."""
        if p[1] == 1.0:
            return StribeckCurve.coefficient(p, mu_c, mu_s, x)
        u = p[0] * np.maximum(x, 0.0)
        return _viscous(p, mu_c + (mu_s - mu_c) * np.exp(-(u ** p[1])), x)

    @staticmethod
    def slope(p: np.ndarray, mu_c: float, mu_s: float, x: Any) -> Any:
        if p[1] == 1.0:
            return StribeckCurve.slope(p, mu_c, mu_s, x)
        u = p[0] * np.maximum(x, 0.0)
        return -(mu_s - mu_c) * p[0] * p[1] * u ** (p[1] - 1.0) * np.exp(-(u ** p[1])) + p[2]

    def decay_end_rad_s(self) -> float:
        return self.stribeck_speed_rad_s * DECAY_END ** (1.0 / self.shape_exponent)

    def weakening_peak_rad_s(self) -> float:
        d = self.shape_exponent
        return self.stribeck_speed_rad_s * ((d - 1.0) / d) ** (1.0 / d)

    def to_dict(self) -> dict[str, object]:
        return {
            "kind": self.kind,
            "stribeck_speed_rad_s": self.stribeck_speed_rad_s,
            "shape_exponent": self.shape_exponent,
            "viscous_s_per_rad": self.viscous_s_per_rad,
        }

    def describe(self) -> str:
        return (
            f"generalised Stribeck, v_s {self.stribeck_speed_rad_s:g} rad/s, "
            f"delta {self.shape_exponent:g}" + _v(self)
        )


def _v(curve: FrictionCurve) -> str:
    return f", viscous {curve.viscous_s_per_rad:g} s/rad" if curve.viscous_s_per_rad else ""


Curve = StribeckCurve | GeneralisedStribeckCurve
CurveClass = type[StribeckCurve] | type[GeneralisedStribeckCurve]

# The one table of friction curves; every other lookup is derived from it.
CURVES: tuple[CurveClass, ...] = (StribeckCurve, GeneralisedStribeckCurve)
FRICTION_CURVES: dict[str, CurveClass] = {c.kind: c for c in CURVES}
CURVE_CODES: dict[int, CurveClass] = {c.code: c for c in CURVES}


def curve_coefficient(code: int, p: np.ndarray, mu_c: float, mu_s: float, x: Any) -> Any:
    """``mu`` at ``x = s w`` of the curve with ``code`` and encoded numbers ``p``."""
    return CURVE_CODES[code].coefficient(p, mu_c, mu_s, x)


def curve_slope(code: int, p: np.ndarray, mu_c: float, mu_s: float, x: Any) -> Any:
    """``d mu / dx`` of the curve with ``code`` at ``x = s w``."""
    return CURVE_CODES[code].slope(p, mu_c, mu_s, x)


def curve_from_dict(data: Any, field: str = "formation.curve") -> Curve:
    """A curve from ``{"kind": NAME, ...its fields}``, refusing unknown kinds and keys."""
    if not isinstance(data, Mapping):
        raise ParameterError(field, data, "an object")
    body = dict(data)
    kind = body.pop("kind", None)
    if kind not in FRICTION_CURVES:
        raise ParameterError(f"{field}.kind", kind, f"one of {sorted(FRICTION_CURVES)}")
    cls = FRICTION_CURVES[kind]
    known = {f.name for f in fields(cls)}
    extra = sorted(set(body) - known)
    if extra:
        raise ParameterError(f"{field}.{extra[0]}", body[extra[0]], f"one of {sorted(known)}")
    try:
        return cls(**body)
    except TypeError as exc:  # a missing field
        raise ParameterError(field, sorted(body), f"the fields of {cls.__name__} ({exc})") from None


__all__ = [
    "CURVES", "CURVE_CODES", "FRICTION_CURVES", "GENERALISED_STRIBECK", "STRIBECK", "Curve",
    "FrictionCurve", "GeneralisedStribeckCurve", "StribeckCurve", "curve_coefficient",
    "curve_from_dict", "curve_slope",
]  # fmt: skip
