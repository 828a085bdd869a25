"""The shaft's equation: the torque on bit against the twist of a two-inertia chain.

With top and bit speed and the torque on bit measured, the shaft's torque balance is linear
in its stiffness and damping, and, for a torque read at the contact
(:mod:`simcore.studies.calibrate_sensor`), in the bit's inertia too::

    above_bit:   T = k (theta_d - theta_b) + c (w_d - w_b)
    at_contact:  T = k (theta_d - theta_b) + c (w_d - w_b) - J_b dw_b/dt

(the bit's damping acts at the contact, with the friction: the cell reads it).

at every sample, stuck or slipping (a stuck bit's torque is the shaft's). The twist is the
integral of ``w_d - w_b`` less an unknown initial twist; the equation is integrated over
chunks of :data:`CHUNK_S` (as the top equation, :func:`calibrate_linear.top_equation`)
with one nuisance intercept per chunk, so that a small bias between the two speed sensors,
which the twist integrates into a drift, is absorbed chunk by chunk instead of bending the
stiffness. This is what identifies the shaft when no motor torque was recorded: the
search, comparing limit cycles, trades the shaft's compliance against the friction curve
(on the UFRJ record it put the stiffness on the lower edge of its range, a tenth of the
3.2 N m/rad this equation gives).
"""

from __future__ import annotations

import numpy as np

from ..results.measured import MeasuredSeries
from ..spec.case import SimulationCase
from .calibrate_linear import (
    CHUNK_S,
    EquationFit,
    Limits,
    run_change,
    run_integral,
    smooth,
    solve_linear,
    uniform,
)
from .calibrate_params import FITTABLE

# the terms each sensor's equation holds, in the order the columns are built
SHAFT_TERMS: dict[str, tuple[str, ...]] = {
    "above_bit": ("stiffness", "link_damping"),
    "at_contact": ("stiffness", "link_damping", "bit_inertia"),
}


def shaft_equation(
    case: SimulationCase,
    series: MeasuredSeries,
    fit: set[str],
    threshold: float,
    limits: Limits,
    *,
    sensor: str = "above_bit",
) -> EquationFit | None:
    """The shaft's stiffness and damping (and, ``at_contact``, the bit's inertia) from the torque on bit and the two speeds; None when the chain is not two
    inertias, a signal is missing or no fitted parameter is in the equation."""
    terms = SHAFT_TERMS[sensor]
    want = fit & set(terms)
    needed = ("top_speed", "bit_speed", "bit_torque")
    if not want or case.string.n_elements != 2 or any(n not in series.signals for n in needed):
        return None
    t, dt, sig = uniform(series)
    n = len(t)
    step = max(int(round(CHUNK_S / dt)), 8)
    chunks = [(a, min(a + step, n)) for a in range(0, n - 4, step)]
    wb = smooth(sig["bit_speed"], dt)
    rel = smooth(sig["top_speed"] - sig["bit_speed"], dt)
    twist = run_integral(rel, [(0, n)], dt)
    # the signs put each term on the torque's side of the balance
    regress = {
        "stiffness": run_integral(twist, chunks, dt),
        "link_damping": run_change(twist, chunks),
        "bit_inertia": -run_change(wb, chunks),
    }
    known = {name: FITTABLE[name].get(case) for name in terms if name not in fit}
    lhs = run_integral(smooth(sig["bit_torque"], dt), chunks, dt)
    lhs = lhs - sum(known[name] * regress[name] for name in known)
    cols = {name: regress[name] for name in terms if name in fit}
    ramp = run_change(t, chunks)
    offsets = np.cumsum([0, *(b - a for a, b in chunks)])
    for j in range(len(chunks)):  # k * (initial twist of chunk j), integrated
        col = np.zeros(len(ramp))
        col[offsets[j] : offsets[j + 1]] = ramp[offsets[j] : offsets[j + 1]]
        cols[f"_twist_{j}"] = col
    values, std, rms, notes, correlation = solve_linear(cols, lhs, None, limits)
    nuisance = [k for k in values if k.startswith("_twist_")]
    for k in nuisance:
        values.pop(k)
        std.pop(k)
        correlation.pop(k, None)
    for row in correlation.values():
        for k in nuisance:
            row.pop(k, None)
    return EquationFit(values, std, rms, n, notes, correlation)
