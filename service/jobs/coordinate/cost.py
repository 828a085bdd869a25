"""What a job will cost, estimated before it is queued, and the budgets it must fit.

A job is refused at submission (a 422 naming the field to change and the budget it broke)
rather than discovered too big while it runs. The estimate is an upper bound of the work
in the units that drive it:

* ``elements``: lumped elements of the string (the size of every state vector);
* ``runs``: simulations the job may start (an optimisation's cells, their robustness
  checks, the bisection of the stick-slip boundary of every WOB row);
* ``steps``: integration steps of all runs, on the integrator simcore will choose for the
  case (:func:`simcore.solvers.dispatch.resolve_method`, the rule ``simulate`` follows):

  - the explicit Dormand-Prince step of a stiff chain (and scipy's RK45 on the reference
    path) is bounded by its largest eigenvalue, itself bounded (Gershgorin) by the
    largest row sum ``2 (c_i-1 + c_i) / J_i`` of the damping (or ``sqrt(2 (k_i-1 + k_i) /
    J_i)`` of the stiffness); measured steps are one fifth of that row sum per simulated
    second on geometric strings of 9 to 204 elements, so a quarter of it, plus
    ``BASE_STEPS_PER_S`` for the stick-slip switching of a short chain, is an upper bound;
  - the implicit SDIRK4 step is held by accuracy, not by the chain's stiffness: its count
    follows the stick/slip events and the lightly damped modes they ring, not the number
    of elements. Measured per simulated second (rtol 1e-6): 6-8 on smooth field strings
    of 12 to 1,000 elements, 28-33 in their stick-slip, 51 and 179 on the four-section
    ``field_5in_8half`` preset (distributed damping) smooth and in stick-slip, 107-300 on
    the lab rig (6 mm rod) for speed-loop gains over three decades.
    ``IMPLICIT_STEPS_PER_S`` = 1,000 is over three times the largest of these;
* ``element_steps``: steps x elements, the CPU work (30-55 ns each with the compiled
  kernel on this machine; an implicit step costs ``IMPLICIT_STEP_COST`` explicit ones per
  element, 105 ns measured at 202 and 1,000 elements), plus the look-ahead of a stuck bit
  at the end of each run (up to ``MAX_GRID_POINTS`` evaluations of every mode,
  :mod:`simcore.physics.lookahead`);
* ``sampled_values``: numbers kept in archives (samples x channels of every archived run).

An estimate simulates nothing: its one run is the record's window estimated sample by
sample, so its cost is counted from that window's samples, read (through the capped upload
pool, as the job itself reads it) before the job is queued.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from simcore import DrillString, SimulationCase, SolverOptions
from simcore.physics.lookahead import MAX_GRID_POINTS
from simcore.solvers.dispatch import resolve_method
from simcore.spec.model_plain import case_from_model, model_from_dict
from simcore.studies.optimise import BISECTION_STEPS

from ...config import Settings
from ...convert import case_of, optimisation_of
from ...measured.options import parse_window
from ...schemas.calibrations import CalibrationRequest
from ...schemas.estimates import EstimateRequest
from ...schemas.hindcast import HindcastRequest
from ...schemas.optimisations import OptimisationRequest
from ...schemas.simulations import SimulationRequest

BASE_STEPS_PER_S = 10.0
STIFF_RATE_FRACTION = 0.25
IMPLICIT_STEPS_PER_S = 1000.0
# an implicit step's work per element in explicit ones (five stage solves of a tridiagonal
# system against Dormand-Prince's six right-hand sides: 105 ns against 30-45 ns measured)
IMPLICIT_STEP_COST = 4.0
# a robust-only optimisation checks each smooth cell three more times (a stall, a stopped
# bit, a kick): simcore.optimise counts its work the same way
ROBUSTNESS_RUNS = 3


class OverBudget(Exception):
    """A job's estimate is larger than a budget of :class:`service.config.Settings`."""

    def __init__(self, field: str, message: str) -> None:
        super().__init__(message)
        self.field = field


@dataclass(frozen=True)
class JobCost:
    elements: int
    runs: int
    cells: int
    steps: float
    element_steps: float
    sampled_values: float
    grid_field: str = "torque_nm"  # the request field that sets the number of cells
    span_field: str = "duration_s"  # the request field that sets the steps and samples
    rate_field: str = "sample_hz"  # the request field that sets the archived samples

    def to_dict(self) -> dict[str, float | int]:
        return {k: getattr(self, k) for k in self.__dataclass_fields__ if not k.endswith("_field")}


def steps_per_second(string: DrillString) -> float:
    """Upper bound of the integration steps per simulated second of a run of ``string``."""
    j, k, c = string.arrays()
    links_k = np.zeros(len(j))
    links_c = np.zeros(len(j))
    links_k[:-1] += k
    links_k[1:] += k
    links_c[:-1] += c
    links_c[1:] += c
    links_c[0] += string.drive_damping_nms_per_rad
    links_c[-1] += string.bit.damping_nms_per_rad
    rate = max(float(np.max(2 * links_c / j)), float(np.sqrt(np.max(2 * links_k / j))))
    return BASE_STEPS_PER_S + STIFF_RATE_FRACTION * rate


def run_steps_per_second(case: SimulationCase, method: str | None = None) -> tuple[float, float]:
    """``(steps per simulated second, work per element-step)`` of ``case`` on the integrator
    ``simulate(case, method=method)`` runs it on (upper bounds, in explicit steps' work)."""
    if resolve_method(method, SolverOptions(), case) == "implicit":
        return IMPLICIT_STEPS_PER_S, IMPLICIT_STEP_COST
    return steps_per_second(case.string), 1.0


def _cost(
    cases: list[SimulationCase],
    method: str | None,
    runs: int,
    cells: int,
    archived: int,
    hz: float,
) -> JobCost:
    """The cost of ``runs`` runs like the dearest of ``cases`` (the grid's distinct cells)."""
    string, duration_s = cases[0].string, cases[0].duration_s
    n = string.n_elements
    rate, work = max((run_steps_per_second(c, method) for c in cases), key=lambda p: p[0] * p[1])
    steps = runs * duration_s * rate
    channels = 4 * n + 4  # what OutputOptions.check_budget counts per sample
    return JobCost(
        elements=n,
        runs=runs,
        cells=cells,
        steps=steps,
        element_steps=steps * n * work + runs * MAX_GRID_POINTS * 2 * n,
        sampled_values=archived * (duration_s * hz + 1) * channels if hz > 0 else 0.0,
    )


def simulation_cost(req: SimulationRequest) -> JobCost:
    return _cost([case_of(req)], req.method, 1, 1, 1, req.sample_hz)


def optimisation_cost(req: OptimisationRequest) -> JobCost:
    rq = optimisation_of(req)
    cells = len(rq.values) * len(rq.wobs_n)
    per = 1 + ROBUSTNESS_RUNS if req.robust_only else 1
    runs = cells * per + len(rq.wobs_n) * BISECTION_STEPS * per
    # the integrator can differ between cells (the Stribeck slope grows with the WOB)
    wobs = sorted(set(rq.grid.wobs_n)) or [rq.template.wob_n]
    cases = [replace(rq.template, wob_n=w) for w in wobs]
    cost = _cost(cases, req.method, runs, cells, cells, req.sample_hz)
    grid = "speed_rad_s" if req.speed_rad_s is not None else "torque_nm"
    return replace(cost, grid_field=grid)


def calibration_cost(req: CalibrationRequest) -> JobCost:
    """An upper bound: every generation's population, the local stage's Jacobians and the
    final runs, each over the warm-up and the window (10 s when the window is open-ended)."""
    lo, hi = parse_window(req.window)
    window_s = hi - lo if lo is not None and hi is not None else 10.0
    p = len(req.fit)
    runs = req.popsize * p * (req.maxiter + 1) + req.local_nfev * (p + 1) + p + 2
    runs *= 1 + req.bootstrap_windows  # each window is a calibration (of a shorter record)
    case = case_from_model(req.model, req.warmup_s + window_s)
    return _cost([case], None, runs, 1, 1, 1000.0)


def hindcast_cost(req: HindcastRequest) -> JobCost:
    """One run over the warm-up and the window (closed by the route to the span it read;
    10 s, as a calibration's, while open), plus a step per point of the replayed inputs."""
    from simcore.studies.calibrate_hindcast import INPUT_HZ, INPUTS

    span = 10.0 if req.window_span_s is None else req.window_span_s
    case = case_from_model(req.model, req.warmup_s + span)
    cost = _cost([case], req.method, 1, 1, 1, req.sample_hz)
    # every point of the replayed inputs' schedules ends an integration interval
    extra = span * INPUT_HZ * len(INPUTS)
    return replace(cost, steps=cost.steps + extra,
                   element_steps=cost.element_steps + extra * cost.elements * IMPLICIT_STEP_COST)  # fmt: skip


# What an estimate keeps per sample: in its archive the surface signals (2), the bit speed,
# torque on bit and twist each with its band's two edges (9) and the measured downhole
# signals (2) (service/archive/estimate_archive.py); as many again in the job's result when
# it asks for the series.
ESTIMATE_CHANNELS = 13


def estimate_samples(req: EstimateRequest) -> int:
    """The samples of the record's window the estimate will run over, read as the job reads
    them, under the upload limits (in the capped upload pool when the process has one).

    Raises:
        UploadTooLarge: the file passes an upload limit (413).
        ParameterError: a bad file, map or window (422).
    """
    from ...measured.upload_pool import read_measurement

    m = req.measurement
    series = read_measurement(
        m.data(), f"measurement.{m.format}", Settings().upload_limits,
        map=tuple(m.map), sample_hz=m.sample_hz, header=m.header,
        window=parse_window(req.window), drop_empty=not m.map,
    )  # fmt: skip
    return len(series.t_s)


def estimate_cost(req: EstimateRequest) -> JobCost:
    """One run, the estimate over the window's samples: each is one pass over the string's
    elements (the wave inversion is linear in them, the Kalman smoother is used on short
    chains only), and is kept in the run's archive (and in the result with ``series``)."""
    n = model_from_dict(req.model)[0].n_elements if isinstance(req.model, dict) else 2
    samples = estimate_samples(req)
    kept = samples * ESTIMATE_CHANNELS * (2 if req.series else 1)
    return JobCost(elements=n, runs=1, cells=1, steps=float(samples),
                   element_steps=float(samples * n), sampled_values=float(kept),
                   span_field="window", rate_field="window")  # fmt: skip


# what to change, by the request field a budget names
ADVICE = {
    "duration_s": "shorten duration_s or use fewer elements",
    "sample_hz": "lower sample_hz (0 keeps no series) or shorten duration_s",
    "window": "estimate a shorter window of the record (window A:B [s])",
}


def check_budget(cost: JobCost, settings: Settings) -> None:
    """Raise OverBudget naming the request field to change when a budget is exceeded."""
    limits = (
        ("string", cost.elements, settings.max_string_elements, "elements",
         "STICKSLIP_MAX_STRING_ELEMENTS", "use a string of fewer elements"),
        (cost.grid_field, cost.cells, settings.max_job_cells, "grid cells",
         "STICKSLIP_MAX_JOB_CELLS", "use a smaller grid"),
        (cost.span_field, cost.element_steps, settings.max_job_element_steps,
         "element-steps (integration steps x elements, estimated)",
         "STICKSLIP_MAX_JOB_ELEMENT_STEPS", ADVICE[cost.span_field]),
        (cost.rate_field, cost.sampled_values, settings.max_job_sampled_values,
         "archived values (samples x channels)", "STICKSLIP_MAX_JOB_SAMPLED_VALUES",
         ADVICE[cost.rate_field]),
    )  # fmt: skip
    for field, value, budget, what, env, advice in limits:
        if value > budget:
            raise OverBudget(
                field,
                f"this job needs {value:.3g} {what}; the server's budget is {budget:.3g}"
                f" ({env}): {advice}",
            )
