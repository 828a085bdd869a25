"""The bit-friction laws, in one table: which laws exist and which integrators solve them.

These are *contact models* (how stick and slip are switched: located events or the Karnopp
band), not the friction curve ``mu(w)`` of a slipping bit, which is the formation's and has
its own table, :data:`simcore.spec.friction_curve.FRICTION_CURVES`; every law here uses it.

``SolverOptions.friction`` names a row; :mod:`simcore.solvers.dispatch` runs the case on an
integrator the row lists (falling back to the reference path when the asked-for one cannot
solve that law). Adding a law means a row here and its solver function registered in the
dispatch table. See docs/model.md section 2.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class FrictionLaw:
    name: str
    integrators: tuple[str, ...]  # the integrators that solve it, the preferred first
    summary: str


FRICTION_LAWS: dict[str, FrictionLaw] = {
    law.name: law
    for law in (
        FrictionLaw(
            "hybrid",
            ("kernel", "implicit", "reference"),
            "Stribeck slip, bit locked in stick, switches at located events (the default)",
        ),
        FrictionLaw(
            "karnopp_band",
            ("reference",),
            "the paper's Karnopp law with a velocity band D_v (for comparison only)",
        ),
    )
}
