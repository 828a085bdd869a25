"""The linear stage of a calibration: every equation of motion the signals allow.

Each equation (:data:`EQUATIONS`) takes the template, the measured window, the fitted names,
the stick threshold and each name's limits, and returns the values and standard deviations
of the fitted parameters it determines (a bounded least squares), or None when the signals
do not carry it:

* ``bit``: the torque balance at the bit (:func:`calibrate_linear.bit_equation`);
* ``shaft``: the shaft's torque balance against its twist, from top and bit speed and the
  torque on bit (:func:`calibrate_shaft.shaft_equation`);
* ``top``: the torque balance at the top of a two-inertia chain
  (:func:`calibrate_linear.top_equation`);
* ``drive``: the PI drive's law (:func:`calibrate_drive.drive_equation`), surface signals
  only.

A parameter two equations could give is taken from the first in this order. An answer is
checked before it is used: on a bound, ill-conditioned or not a valid model (``mu_s < mu_c``),
the equation's parameters go to the search instead, with the reason
(:attr:`LinearFit.handed_over`).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from functools import partial

import numpy as np

from ..errors import ParameterError
from ..results.measured import MeasuredSeries
from ..spec.case import SimulationCase
from .calibrate_drive import DRIVE_TERMS, drive_equation
from .calibrate_linear import (
    BIT_TERMS,
    CURVE_SHAPE,
    TOP_TERMS,
    EquationFit,
    Limits,
    bit_equation,
    top_equation,
)
from .calibrate_params import FITTABLE, apply
from .calibrate_shaft import SHAFT_TERMS, shaft_equation

# the parameters each equation can hold (a failed equation hands these to the search)
EQUATION_TERMS: dict[str, tuple[str, ...]] = {
    "bit": (*BIT_TERMS, *(n for names in CURVE_SHAPE.values() for n in names)),
    "top": TOP_TERMS,
    "shaft": SHAFT_TERMS["at_contact"],
    "drive": DRIVE_TERMS,
}

Equation = Callable[[SimulationCase, MeasuredSeries, set[str], float, Limits], EquationFit | None]


def equations_for(sensor: str) -> dict[str, Equation]:
    """The equations, in the order they are tried, for a torque on bit read at ``sensor``
    (:data:`simcore.studies.calibrate_sensor.BIT_TORQUE_SENSORS`)."""
    return {
        "bit": partial(bit_equation, inertia=sensor == "above_bit"),
        "top": top_equation,
        "shaft": partial(shaft_equation, sensor=sensor),
        "drive": drive_equation,
    }


EQUATIONS: dict[str, Equation] = equations_for("above_bit")
# what an equation may raise on a record it cannot use (a singular system, a value the
# model refuses): the equation is skipped, with the reason, never the calibration
EQUATION_ERRORS = (ParameterError, ArithmeticError, ValueError, np.linalg.LinAlgError)


@dataclass(frozen=True)
class LinearFit:
    """Values and standard deviations of the parameters the equations determined.

    ``handed_over``: per parameter an equation held but whose value is not used, why (on a
    bound, ill-conditioned, an infeasible set such as ``mu_s < mu_c``, the equation
    failed); the search fits those. ``correlation``: per equation's parameters, their
    correlation coefficients from its covariance."""

    values: dict[str, float]
    std: dict[str, float]
    equation: dict[str, str]  # parameter -> "bit", "top" or "drive"
    rms_residual_nm: dict[str, float]  # equation -> rms residual of the integrated torque [N m s]
    samples: dict[str, int]
    handed_over: dict[str, str] = field(default_factory=dict)
    correlation: dict[str, dict[str, float]] = field(default_factory=dict)


def linear_fit(
    case: SimulationCase,
    series: MeasuredSeries,
    fit: tuple[str, ...],
    threshold: float,
    limits: Limits | None = None,
    *,
    sensor: str = "above_bit",
    equations: Sequence[str] | None = None,
) -> LinearFit:
    """The fitted parameters the signals' equations of motion determine (maybe none),
    each inside ``limits`` (the user's range cut to the physical one). An equation whose
    answer is on a bound, ill-conditioned or not a valid model hands all its parameters
    to the search (:attr:`LinearFit.handed_over`); one that raises is skipped the same way.
    ``sensor``: where the torque on bit was read; ``equations``: the ones to use (None: all)."""
    limits = dict(limits or {})
    for n in fit:
        limits.setdefault(n, FITTABLE[n].limits)
    values: dict[str, float] = {}
    std: dict[str, float] = {}
    equation: dict[str, str] = {}
    rms: dict[str, float] = {}
    samples: dict[str, int] = {}
    handed: dict[str, str] = {}
    corr: dict[str, dict[str, float]] = {}
    for name, solve in equations_for(sensor).items():
        if equations is not None and name not in equations:
            continue
        todo = set(fit) - set(values) - set(handed)
        try:
            out = solve(case, series, todo, threshold, limits)
            if out is not None and not out.notes:
                apply(apply(case, values), out.values)  # a valid model, or ParameterError
        except EQUATION_ERRORS as exc:
            held = sorted(todo & set(EQUATION_TERMS[name]))
            handed.update(dict.fromkeys(held, f"the {name} equation failed: {exc}"))
            continue
        if out is None:
            continue
        if out.notes or not all(math.isfinite(v) for v in out.values.values()):
            why = "; ".join(f"{k} {v}" for k, v in sorted(out.notes.items())) or "not finite"
            handed.update(dict.fromkeys(out.values, f"the {name} equation: {why}"))
            continue
        values.update(out.values)
        std.update(out.std)
        equation.update(dict.fromkeys(out.values, name))
        rms[name], samples[name] = out.rms, out.samples
        corr.update(out.correlation)
    return LinearFit(values, std, equation, rms, samples, handed, corr)
