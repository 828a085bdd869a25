"""How a string built from its geometry is damped: three rules, one registry.

``stiffness_proportional``
    ``c_i = beta k_i`` on every link, the rule that reproduces the paper's chain (Table 1 of
    Navarro-Lopez and Cortes 2007 has ``c / k = 0.2 s``). On a refined chain it damps mode
    ``j`` with the ratio ``beta omega_j / 2``, ever more heavily as the elements shrink
    (about 60 at 100 Hz for ``beta = 0.2 s``): kept for the paper's chain.
``distributed``
    A viscous torque per unit length on the pipe's *speed*, from the mud and the wall,
    ``-d w`` per metre, as in the distributed torsional models of Aarsnes and Shor
    (J. Petroleum Sci. Eng. 163, 2018): each element carries ``d`` times its length. It does
    not grow with refinement (the chain converges to the damped wave equation). An optional
    ``beta`` adds material damping on the links. :func:`couette_wall_damping` gives ``d`` of
    a laminar Newtonian mud in the annulus.
``modal``
    Damping ratios ``zeta_1, zeta_2`` of the first two modes of the string clamped at the
    drive and free at the bit, met exactly by Rayleigh damping ``C = alpha J + beta K``
    (Clough and Penzien, *Dynamics of Structures*, sec. 12.4): ``alpha J_i`` acts on each
    element's speed (like the mud), ``beta k_i`` on each link. It is the form of modal
    damping that keeps the chain banded, so the implicit path stays linear in N.

Each rule is a frozen dataclass; :meth:`apply` returns the links' and the elements' damping
and a description that every result carries.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any, ClassVar

import numpy as np
from scipy.linalg import eigh_tridiagonal

from ..errors import ParameterError, check_nonnegative, check_range
from .bounds import MAX_DAMPING_PER_STIFFNESS_S

Applied = tuple[np.ndarray, np.ndarray, str]


@dataclass(frozen=True)
class StiffnessProportional:
    """``c_i = beta k_i`` on the links (the paper's rule)."""

    per_stiffness_s: float = 0.2
    kind: ClassVar[str] = "stiffness_proportional"

    def __post_init__(self) -> None:
        check_range(
            "damping.per_stiffness_s", self.per_stiffness_s, 0.0, MAX_DAMPING_PER_STIFFNESS_S, "s"
        )

    def apply(
        self, inertia: np.ndarray, stiffness: np.ndarray, length: np.ndarray, own: np.ndarray
    ) -> Applied:
        del length, own
        return (
            self.per_stiffness_s * stiffness,
            np.zeros_like(inertia),
            f"stiffness_proportional: c = {self.per_stiffness_s:g} s * k",
        )


@dataclass(frozen=True)
class Distributed:
    """Viscous torque per unit length on the pipe's speed (mud and wall), plus optional
    material damping ``beta k`` on the links. A section's own value, if it has one, wins."""

    wall_nms_per_rad_per_m: float
    per_stiffness_s: float = 0.0
    kind: ClassVar[str] = "distributed"

    def __post_init__(self) -> None:
        check_range(
            "damping.wall_nms_per_rad_per_m", self.wall_nms_per_rad_per_m, 0.0, 1e4, "N m s/rad/m"
        )
        check_range(
            "damping.per_stiffness_s", self.per_stiffness_s, 0.0, MAX_DAMPING_PER_STIFFNESS_S, "s"
        )

    def apply(
        self, inertia: np.ndarray, stiffness: np.ndarray, length: np.ndarray, own: np.ndarray
    ) -> Applied:
        """``length``: each element's length [m] (0 for the drive and the bit); ``own``: its
        section's own ``d`` per metre (NaN where the section has none: this rule's then)."""
        per_m = np.where(np.isnan(own), self.wall_nms_per_rad_per_m, own)
        return (
            self.per_stiffness_s * stiffness,
            per_m * length,
            f"distributed: {self.wall_nms_per_rad_per_m:g} N m s/rad per m on the speeds, "
            f"c = {self.per_stiffness_s:g} s * k on the links",
        )


@dataclass(frozen=True)
class Modal:
    """Ratios of critical damping of modes 1 and 2 (drive clamped, bit free), by Rayleigh."""

    ratio_1: float
    ratio_2: float
    kind: ClassVar[str] = "modal"

    def __post_init__(self) -> None:
        check_range("damping.ratio_1", self.ratio_1, 0.0, 1.0)
        check_range("damping.ratio_2", self.ratio_2, 0.0, 1.0)

    def apply(
        self, inertia: np.ndarray, stiffness: np.ndarray, length: np.ndarray, own: np.ndarray
    ) -> Applied:
        del length, own
        w1, w2 = clamped_free_omegas(inertia, stiffness, 2)
        # zeta(w) = alpha / (2 w) + beta w / 2 at w1 and w2
        alpha, beta = np.linalg.solve(
            np.array([[0.5 / w1, 0.5 * w1], [0.5 / w2, 0.5 * w2]]),
            np.array([self.ratio_1, self.ratio_2]),
        )
        if alpha < -1e-12 * abs(beta) * w1 * w1:
            raise ParameterError(
                "damping.ratio_2",
                self.ratio_2,
                f">= {self.ratio_1 * w1 / w2:.4g} (ratio_1 * f_1 / f_2; less needs negative "
                "damping on the speeds)",
            )
        if beta < -1e-12 * abs(alpha) / (w1 * w1):
            raise ParameterError(
                "damping.ratio_2",
                self.ratio_2,
                f"<= {self.ratio_1 * w2 / w1:.4g} (ratio_1 * f_2 / f_1; more needs negative "
                "damping on the links)",
            )
        alpha, beta = max(alpha, 0.0), max(beta, 0.0)
        wall = alpha * inertia
        wall[0] = 0.0  # the drive keeps its own c_r
        return (
            beta * stiffness,
            wall,
            f"modal: ratios {self.ratio_1:g}, {self.ratio_2:g} at {w1 / (2 * math.pi):.4g} Hz, "
            f"{w2 / (2 * math.pi):.4g} Hz (Rayleigh: alpha = {alpha:.4g} 1/s on the speeds, "
            f"beta = {beta:.4g} s on the links)",
        )


Damping = StiffnessProportional | Distributed | Modal

DAMPINGS: dict[str, Callable[..., Damping]] = {
    StiffnessProportional.kind: StiffnessProportional,
    Distributed.kind: Distributed,
    Modal.kind: Modal,
}


def damping_from_dict(data: Mapping[str, Any]) -> Damping:
    """``{"kind": NAME, ...fields}`` as a damping rule; unknown kinds and keys name the field."""
    if not isinstance(data, Mapping) or "kind" not in data:
        raise ParameterError(
            "string.geometry.damping", data, f"an object with kind in {sorted(DAMPINGS)}"
        )
    body = dict(data)
    kind = body.pop("kind")
    if kind not in DAMPINGS:
        raise ParameterError("string.geometry.damping.kind", kind, f"one of {sorted(DAMPINGS)}")
    try:
        return DAMPINGS[kind](**body)
    except TypeError as exc:
        raise ParameterError(
            "string.geometry.damping", sorted(body), f"the fields of {kind} ({exc})"
        ) from None


def clamped_free_omegas(inertia: np.ndarray, stiffness: np.ndarray, count: int) -> np.ndarray:
    """The ``count`` lowest natural angular frequencies [rad/s] with the drive clamped.

    ``K v = omega^2 J v`` on elements 1..N-1 is symmetric tridiagonal once scaled by
    ``J^-1/2``: ``eigh_tridiagonal`` takes O(N) per eigenvalue.
    """
    j = inertia[1:]
    k = stiffness
    diag = (k + np.append(k[1:], 0.0)) / j
    off = -k[1:] / np.sqrt(j[:-1] * j[1:])
    count = min(count, len(j))
    w2 = eigh_tridiagonal(diag, off, eigvals_only=True, select="i", select_range=(0, count - 1))
    return np.sqrt(np.clip(w2, 0.0, None))


def couette_wall_damping(
    outer_diameter_m: float, hole_diameter_m: float, viscosity_pa_s: float
) -> float:
    """``d`` [N m s/rad per m] of a Newtonian fluid in laminar flow between a pipe turning in
    a still hole: ``4 pi mu R_1^2 R_2^2 / (R_2^2 - R_1^2)`` (circular Couette flow, e.g.
    Landau and Lifshitz, *Fluid Mechanics*, sec. 18)."""
    r1 = 0.5 * outer_diameter_m
    r2 = 0.5 * hole_diameter_m
    check_nonnegative("viscosity_pa_s", viscosity_pa_s, "Pa s")
    if not r2 > r1 > 0.0:
        raise ParameterError("hole_diameter_m", hole_diameter_m, f"> {outer_diameter_m:g}", "m")
    gap = r2 * r2 - r1 * r1
    if not gap > 0.0:  # radii so small their squares underflow (1e-200 m)
        raise ParameterError("outer_diameter_m", outer_diameter_m, "> 1e-100", "m")
    return 4.0 * math.pi * viscosity_pa_s * r1 * r1 * r2 * r2 / gap
