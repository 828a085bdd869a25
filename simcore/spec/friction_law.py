"""The bit-friction laws, in one table: which laws exist and which integrators solve them.

These are *contact models* (how stick and slip are switched: located events or the Karnopp
band), not the friction curve ``mu(w)`` of a slipping bit, which is the formation's and has
its own table, :data:`simcore.spec.friction_curve.FRICTION_CURVES`; every law here uses it.

``SolverOptions.friction`` names a row; :mod:`simcore.solvers.dispatch` runs the case on an
integrator the row lists (falling back to the reference path when the asked-for one cannot
solve that law). Adding a law means a row here and its solver function registered in the
dispatch table (and, for a law with a state, its branch in the kernel's right-hand side
:func:`simcore.solvers.kernel.dopri.rhs` and stage solve :func:`simcore.solvers.kernel.sdirk.bit_law`).
See docs/model.md section 2 and its LuGre section.
"""

from __future__ import annotations

from dataclasses import dataclass

from .bounds import check


@dataclass(frozen=True)
class FrictionLaw:
    name: str
    integrators: tuple[str, ...]  # the integrators that solve it, the preferred first
    summary: str
    # "auto" picks the cheaper of the compiled paths by estimate (simcore.solvers.choice);
    # otherwise the first of ``integrators`` that is available
    chosen_by_cost: bool = False


FRICTION_LAWS: dict[str, FrictionLaw] = {
    law.name: law
    for law in (
        FrictionLaw(
            "hybrid",
            ("kernel", "implicit", "reference"),
            "Stribeck slip, bit locked in stick, switches at located events (the default)",
            chosen_by_cost=True,
        ),
        FrictionLaw(
            "karnopp_band",
            ("reference",),
            "the paper's Karnopp law with a velocity band D_v (for comparison only)",
        ),
        # the implicit path first: the bristle's relaxation rate sigma0 |w| / mu reaches
        # 1e4-1e6 1/s in slip, which holds the explicit kernel to steps of 3.3 / rate
        FrictionLaw(
            "lugre",
            ("implicit", "kernel", "reference"),
            "LuGre: a bristle deflection with memory, no events (Canudas de Wit et al. 1995)",
        ),
    )
}
"""The laws by name; ``lugre`` needs the formation's :class:`Bristles`."""

# the laws whose friction carries a state of its own (the bristle deflection z)
LAWS_WITH_BRISTLES = frozenset({"lugre"})


@dataclass(frozen=True)
class Bristles:
    """The LuGre law's bristles, normalised by the normal torque ``R_b W`` (so one formation
    serves every WOB; docs/model.md, the LuGre section).

    ``dz/dt = w - sigma0 |w| z / mu(|w|)`` and ``T = R_b W (sigma0 z + sigma1 dz/dt)`` (plus
    the curve's viscous term), ``z`` the bristle deflection [rad], ``mu`` the formation's
    friction curve (C. Canudas de Wit, H. Olsson, K.J. Astrom, P. Lischinsky, "A new model
    for control of systems with friction", IEEE Trans. Automatic Control 40(3) (1995)
    419-425).

    Attributes:
        stiffness_per_rad: ``sigma0`` [1/rad]; a presliding bit is a spring of
            ``R_b W sigma0`` N m/rad.
        damping_s_per_rad: ``sigma1`` [s/rad]; the bristles' damping ``R_b W sigma1`` N m s/rad.
    """

    stiffness_per_rad: float
    damping_s_per_rad: float

    def __post_init__(self) -> None:
        check("formation.bristles.stiffness_per_rad", self.stiffness_per_rad)
        check("formation.bristles.damping_s_per_rad", self.damping_s_per_rad)

    def to_dict(self) -> dict[str, float]:
        return {
            "stiffness_per_rad": self.stiffness_per_rad,
            "damping_s_per_rad": self.damping_s_per_rad,
        }
