"""Calibrate a model to a measured window: the fitted case, uncertainties and a comparison.

Two stages (see :mod:`simcore.studies.calibrate_equations` and
:mod:`simcore.studies.calibrate_loss`):

1. the parameters the equations of motion determine from the signals are found by linear
   least squares (no simulation);
2. the rest by a global search (``scipy.optimize.differential_evolution``, Latin hypercube
   start, a population evaluated per generation through the injected ``map_fn``) and a
   local one (``scipy.optimize.least_squares`` with a forward-difference Jacobian whose
   ``p`` extra runs also go through ``map_fn``) on the figures-and-spectra residuals.

Uncertainties: the linear stage's ``s^2 (A^T A)^-1``; the search stage's Gauss-Newton
covariance ``s^2 (J^T J)^-1`` at the optimum, ``s^2`` the residual sum over its degrees of
freedom. simcore never starts processes: ``map_fn`` is the caller's (``map`` by default; a
process pool's or a Dask client's map for parallel runs). Every simulation goes through it,
the single ones too (a local step, the best fit's run): a caller that keeps its own process
free (the service's coordinator) runs none itself. ``keep_best`` makes what the caller keeps
of the best fit's run where that run ran (an archive encoded on a worker), so its series
need not travel back.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np
from scipy.optimize import differential_evolution, least_squares

from ..errors import ParameterError, check_range
from ..results.figures import measured_figures
from ..results.measured import MeasuredSeries
from ..results.result import SimulationResult
from ..results.threshold import (
    RELEASE_OF_THRESHOLD,
    STICK_THRESHOLD_RAD_S,
    ever_released,
    stick_threshold,
)
from ..spec.case import SimulationCase
from ..spec.model_plain import model_to_dict
from ..spec.options import SolverOptions
from .calibrate_equations import EQUATIONS, LinearFit, linear_fit
from .calibrate_hindcast import hindcast_case, replayed, without_replayed_inputs
from .calibrate_linear import correlation_of
from .calibrate_loss import FAILED, Objective, Target
from .calibrate_params import FITTABLE, apply, check_fit, resolve_bounds, with_first_bristles
from .calibrate_quality import FitQuality, assess
from .calibrate_sensor import check_sensor, measured_from_run
from .calibrate_windows import WindowSpread, split_windows, spread

MapFn = Callable[[Callable[[Any], Any], Iterable[Any]], Iterable[Any]]
Progress = Callable[[float], None]
Keep = Callable[[SimulationResult], object]
JACOBIAN_STEP = 5e-3  # of each parameter's range: above the sampled figures' granularity
COMPARED = ("period_s", "oscillation_period_s", "stick_fraction")
FLAT = 1e-9  # a Jacobian column this small: the residuals do not see the parameter


@dataclass(frozen=True)
class CalibrationOptions:
    """How hard the search tries.

    Attributes:
        popsize, maxiter, seed: differential evolution's (population ``popsize * p``).
        local_nfev: budget of the local least-squares stage (0: no local stage).
        warmup_s: simulated time before the compared window (the cycle settles).
        stick_threshold_rad_s: the stick threshold of both measured and simulated figures;
            None: the one ``measure`` applies to the window's bit speed,
            ``max(1 r/min, 3 x noise floor)`` (:func:`simcore.results.threshold.stick_threshold`).
        bit_torque_sensor: where the measured torque on bit is read
            (:data:`simcore.studies.calibrate_sensor.BIT_TORQUE_SENSORS`): ``above_bit``, the
            string's torque just above the bit (a downhole sub), or ``at_contact``, the
            friction torque below the bit's inertia (a rig's brake or torque cell).
        equations: the equations of motion the linear stage may use
            (:data:`simcore.studies.calibrate_equations.EQUATIONS` names); None: every one.
            A parameter none of them gives is fitted by the search.
        solver: integration settings of every run, its friction law among them
            (``SolverOptions.friction``: ``lugre`` fits with friction with memory; the
            bristles' ``bristle_stiffness``, ``bristle_damping`` are then fittable, and a
            template without bristles starts from
            :func:`~simcore.studies.calibrate_params.first_bristles`, said in the notes).
        bootstrap_windows: repeat the calibration on this many contiguous windows of the
            record for a data-driven std (:mod:`simcore.studies.calibrate_windows`); 0: no.
        replay_inputs: drive every run with the record's measured WOB and, with an
            imposed-speed drive, its top speed (a hindcast,
            :mod:`simcore.studies.calibrate_hindcast`): the drive leaves the fit, and the
            bit speed is compared sample by sample (a residual of the search, the waveform
            correlation among the fit's figures): with the top's motion given, the cycles
            must fall where the record's do, which pins the shaft's stiffness that the
            phase-free figures leave free.
    """

    popsize: int = 10
    maxiter: int = 20
    seed: int = 0
    local_nfev: int = 20
    warmup_s: float = 6.0
    stick_threshold_rad_s: float | None = None
    bit_torque_sensor: str = "above_bit"
    equations: tuple[str, ...] | None = None
    solver: SolverOptions = field(default_factory=SolverOptions)
    bootstrap_windows: int = 0
    replay_inputs: bool = False

    def __post_init__(self) -> None:
        if self.bootstrap_windows != 0:
            check_range("bootstrap_windows", self.bootstrap_windows, 2, 64)
        check_range("popsize", self.popsize, 1, 1000)
        check_range("maxiter", self.maxiter, 0, 10_000)
        check_range("local_nfev", self.local_nfev, 0, 10_000)
        check_range("warmup_s", self.warmup_s, 0.0, 3600.0, "s")
        if self.stick_threshold_rad_s is not None:
            check_range("stick_threshold_rad_s", self.stick_threshold_rad_s, 0.0, 100.0, "rad/s")
        check_sensor(self.bit_torque_sensor)
        if self.equations is not None:
            unknown = [e for e in self.equations if e not in EQUATIONS]
            if unknown:
                raise ParameterError("equations", unknown, f"names of {sorted(EQUATIONS)}")


@dataclass(frozen=True)
class FittedValue:
    name: str
    value: float
    std: float
    unit: str
    stage: str  # "linear" (equations of motion) or "search"
    bounds: tuple[float, float] | None = None
    window_std: float | None = None  # batch means over windows, when asked for

    def to_dict(self) -> dict[str, object]:
        return {
            "value": self.value,
            "std": self.std if math.isfinite(self.std) else None,
            "identified": math.isfinite(self.std),  # False: the data do not tell its value
            "window_std": self.window_std,
            "unit": self.unit,
            "stage": self.stage,
            "bounds": list(self.bounds) if self.bounds else None,
        }


@dataclass(frozen=True)
class Calibration:
    """The fitted model and how well it matches.

    Attributes:
        case: the template with the fitted values (its duration: warm-up plus window).
        fitted: one row per fitted parameter, in the order asked.
        comparison: ``{"measured": {...}, "simulated": {...}}`` figures of the window.
        loss: the search's final sum of squared residuals (None without a search stage).
        evaluations: simulations run.
        linear: the equations-of-motion stage.
        best: the best fit's run (warm-up and window), for an archive; without its series
            when ``keep_best`` was given (they stayed where the run ran).
        windows: the calibration repeated on windows of the record (None: not asked).
        kept: what ``keep_best`` made of the best fit's run (None: not asked).
        model: the fitted model to run elsewhere (``to_dict``'s ``model``): ``case``
            without the fit window's replayed inputs when they were replayed (the window's
            mean WOB and top speed, :func:`~simcore.studies.calibrate_hindcast.
            without_replayed_inputs`), else ``case``.
    """

    case: SimulationCase
    fitted: tuple[FittedValue, ...]
    comparison: dict[str, dict[str, float | None]]
    loss: float | None
    evaluations: int
    linear: LinearFit
    window_s: tuple[float, float]
    best: SimulationResult
    windows: WindowSpread | None = None
    kept: object = None
    quality: FitQuality | None = None
    correlation: dict[str, dict[str, float]] = field(default_factory=dict)
    failed_candidates: int = 0
    notes: tuple[str, ...] = ()
    stick_threshold_rad_s: float | None = None  # the one applied (fixed, or the measure rule)
    # the friction law the fit ran (SolverOptions.friction): the model's bristles are
    # that law's, so run ``case`` with it
    friction_law: str = "hybrid"
    model: SimulationCase | None = None

    @property
    def portable(self) -> SimulationCase:
        """The fitted model to run on another record or operating point."""
        return self.case if self.model is None else self.model

    @property
    def verdict(self) -> str:
        return "not assessed" if self.quality is None else self.quality.verdict

    @property
    def values(self) -> dict[str, float]:
        return {f.name: f.value for f in self.fitted}

    def to_dict(self) -> dict[str, object]:
        return {
            "verdict": self.verdict,
            "quality": None if self.quality is None else self.quality.to_dict(),
            "correlation": self.correlation,
            "failed_candidates": self.failed_candidates,
            "notes": list(self.notes),
            "stick_threshold_rad_s": self.stick_threshold_rad_s,
            "friction_law": self.friction_law,
            "model": model_to_dict(self.portable),
            "fitted": {f.name: f.to_dict() for f in self.fitted},
            "comparison": self.comparison,
            "loss": self.loss,
            "evaluations": self.evaluations,
            "window_s": list(self.window_s),
            "linear": {
                "rms_residual_nm": self.linear.rms_residual_nm,
                "samples": self.linear.samples,
                "handed_over": self.linear.handed_over,
            },
            "windows": None if self.windows is None else self.windows.to_dict(),
        }


def calibration_threshold(series: MeasuredSeries, fixed: float | None) -> float:
    """The stick threshold of a calibration on ``series``: ``fixed`` when given, else the
    rule ``measure`` applies to the window's bit speed (:func:`stick_threshold`); without a
    bit speed, the floor (what a simulated speed gets)."""
    if fixed is not None:
        return float(fixed)
    if series.bit_speed_rad_s is None:
        return STICK_THRESHOLD_RAD_S
    return stick_threshold(series.t_s, series.bit_speed_rad_s).rad_s


def figures_dict(series: MeasuredSeries, threshold: float) -> dict[str, float | None]:
    """The comparison's figures of a window: the stick-slip period (else the oscillation
    period), stick fraction, bit speed mean and max, and every signal's mean."""
    f = measured_figures(series, stick_threshold_rad_s=threshold)
    bit = f.bit
    out: dict[str, float | None] = {
        "period_s": (bit.period_s if bit is not None and bit.period_s else None)
        or f.oscillation_period_s,
        "oscillation_period_s": f.oscillation_period_s,
        "stick_fraction": None if bit is None else bit.stick_fraction,
        "bit_speed_mean_rad_s": None if bit is None else bit.bit_speed_mean_rad_s,
        "bit_speed_max_rad_s": None if bit is None else bit.bit_speed_max_rad_s,
    }
    from ..results.measured import SIGNALS

    for name, lv in f.levels.items():
        out[f"{SIGNALS[name][0]}_mean"] = lv.mean
    return {k: (v if v is None or math.isfinite(v) else None) for k, v in out.items()}


def _search_correlation(jac: np.ndarray, names: tuple[str, ...]) -> dict[str, dict[str, float]]:
    """The searched parameters' correlations from the Gauss-Newton covariance ``(J^T J)^-1``
    (the scale cancels): near +-1, the data cannot tell the two apart."""
    seen = np.linalg.norm(jac, axis=0) > FLAT
    idx = [i for i in range(jac.shape[1]) if seen[i]]
    if len(idx) < 2:
        return {}
    j = jac[:, idx]
    return correlation_of(np.linalg.pinv(j.T @ j), [names[i] for i in idx])


def _search_std(jac: np.ndarray, r0: np.ndarray, widths: np.ndarray) -> np.ndarray:
    """Gauss-Newton stds of the searched values; infinite for a parameter the residuals do
    not move with at all (its column of ``jac`` is zero: the data cannot tell its value,
    e.g. a torque limit never reached). A pseudo-inverse would give such a value a std of
    0, reporting a guess as exact."""
    seen = np.linalg.norm(jac, axis=0) > FLAT
    std = np.full(jac.shape[1], np.inf)
    if seen.any():
        j = jac[:, seen]
        dof = max(len(r0) - j.shape[1], 1)
        cov = float(r0 @ r0) / dof * np.linalg.pinv(j.T @ j)
        std[seen] = np.sqrt(np.abs(np.diag(cov))) * widths[seen]
    return std


def _one(map_fn: MapFn, fn: Callable[[Any], Any], item: Any) -> Any:
    """``fn(item)`` where ``map_fn`` runs its batches (a local step is a batch of one)."""
    return next(iter(map_fn(fn, [item])))


def _jacobian(obj: Objective, x: np.ndarray, map_fn: MapFn) -> tuple[np.ndarray, np.ndarray]:
    """The residuals at ``x`` and their forward-difference Jacobian, in one batch."""
    steps = [np.where(np.arange(len(x)) == i, JACOBIAN_STEP, 0.0) for i in range(len(x))]
    # step inwards at the upper bound so every point stays in [0, 1]
    points = [x + s if x[i] + JACOBIAN_STEP <= 1.0 else x - s for i, s in enumerate(steps)]
    r0, *rows = list(map_fn(obj.residuals, [x, *points]))
    cols = [(r - r0) / (p[i] - x[i]) for i, (r, p) in enumerate(zip(rows, points, strict=True))]
    return r0, np.column_stack(cols)


@dataclass(frozen=True)
class _FinalRun:
    """The best fit's run and its simulated figures, where ``map_fn`` runs it (a top-level
    object: a pool or Dask pickles it). With ``keep``, the run comes back without its series
    and with what ``keep`` made of it there."""

    objective: Objective
    threshold_rad_s: float
    keep: Keep | None = None

    def __call__(
        self, _: object
    ) -> tuple[SimulationResult, dict[str, float | None], object, MeasuredSeries | None]:
        best = self.objective.run(np.zeros(0))
        sim: MeasuredSeries | None = None
        figures: dict[str, float | None] = {}
        if best.status.ok and best.series is not None:
            sim = measured_from_run(best, self.objective.sensor).window(
                self.objective.warmup_s, None
            )
            figures = figures_dict(sim, self.threshold_rad_s)
        if self.keep is None:
            return best, figures, None, sim
        return replace(best, series=None), figures, self.keep(best), sim


def calibrate(
    template: SimulationCase,
    measured: MeasuredSeries,
    *,
    fit: Sequence[str],
    bounds: Mapping[str, tuple[float, float]] | None = None,
    options: CalibrationOptions | None = None,
    map_fn: MapFn = map,
    progress: Progress | None = None,
    keep_best: Keep | None = None,
) -> Calibration:
    """Fit the parameters ``fit`` of ``template`` to the window ``measured``.

    Args:
        template: the model's structure and every value not fitted (and the first guess).
        measured: the window to fit (cut it with :meth:`MeasuredSeries.window`).
        fit: names of :data:`simcore.studies.calibrate_params.FITTABLE`.
        bounds: search range per fitted name (default: the row's spread around the
            template's value, :func:`~simcore.studies.calibrate_params.default_bounds`); any
            range is cut to the parameter's physical limits.
        map_fn: how a batch of simulations runs (``map``, a pool's or Dask's map); every
            simulation of the calibration goes through it.
        progress: ``progress(fraction)`` after each generation and local step; it may raise
            to stop the calibration (a cancelled job).
        keep_best: called on the best fit's run where ``map_fn`` runs it; its return is
            ``Calibration.kept`` and ``Calibration.best`` comes back without its series.

    Returns:
        A :class:`Calibration`.

    Raises:
        ParameterError: an unknown or unreadable parameter, bad bounds, a window shorter
            than two oscillation periods when a search is needed, bounds in which no
            candidate can be simulated. Nothing else: a stage that cannot use its answer
            hands over to the search (:attr:`Calibration.notes`), a candidate that cannot
            be simulated is a penalty.
    """
    opts = options or CalibrationOptions()
    law = opts.solver.law_for(template.formation)  # named, else the template formation's
    template, first_note = with_first_bristles(template, law)
    original = template
    # the bit speed is compared sample by sample only where the top's motion is replayed:
    # under its own drive the model's cycles keep their own phase
    waveform = opts.replay_inputs and "top_speed" in replayed(measured, template)
    if opts.replay_inputs:
        template = hindcast_case(template, measured, warmup_s=opts.warmup_s)
    names = check_fit(fit, template, law)
    ranges = dict(zip(names, resolve_bounds(names, template, bounds or {}), strict=True))
    threshold = calibration_threshold(measured, opts.stick_threshold_rad_s)
    lin = linear_fit(template, measured, names, threshold, ranges,
                     sensor=opts.bit_torque_sensor, equations=opts.equations)  # fmt: skip
    case = apply(template, lin.values)
    rest = tuple(n for n in names if n not in lin.values)
    reasons: dict[str, list[str]] = {}
    for n, why in lin.handed_over.items():
        reasons.setdefault(why, []).append(n)
    notes = [f"{', '.join(ns)}: {why}; fitted by the search instead" for why, ns in reasons.items()]
    if first_note is not None:
        notes.insert(0, first_note)
    target = Target.of(measured, threshold)
    coarse = _coarse_note(measured, target.period_s)
    if coarse is not None:
        notes.append(coarse)
    obj = Objective(case, rest, tuple(ranges[n] for n in rest), target, opts.warmup_s, opts.solver,
                    sensor=opts.bit_torque_sensor, waveform=waveform)  # fmt: skip
    evaluations = 0
    loss = None
    search: dict[str, tuple[float, float]] = {}
    correlation = dict(lin.correlation)
    books = _Books(map_fn, obj.failed_loss)
    if rest:
        if target.period_s is None:
            raise ParameterError(
                "window",
                f"{measured.t_s[0]:g}:{measured.t_s[-1]:g}",
                _at_rest(measured, threshold)
                or "at least two oscillation periods of "
                f"{target.period_signal or 'a speed or torque signal'} to search on",
                "s",
            )
        x, loss, evaluations = _search(obj, opts, books, progress)
        if loss >= obj.failed_loss:
            raise ParameterError(
                "bounds",
                {n: list(ranges[n]) for n in rest},
                "a range holding a model that can be simulated (no candidate could be)",
            )
        r0, jac = _jacobian(obj, x, books)
        evaluations += 1 + len(x)
        std = _search_std(jac, r0, obj.widths_at(x))
        correlation.update(_search_correlation(jac, rest))
        for n, xi in zip(rest, x, strict=True):
            if xi <= 1e-3 or xi >= 1 - 1e-3:
                lo, hi = ranges[n]
                notes.append(f"{n}: on the {'lower' if xi <= 1e-3 else 'upper'} bound of its "
                             f"range {lo:g}:{hi:g} {FITTABLE[n].unit}; widen it (--bounds)")  # fmt: skip
        search = {n: (v, float(s)) for (n, v), s in zip(obj.values_of(x).items(), std, strict=True)}
        case = apply(case, {n: v for n, (v, _) in search.items()})
    fitted = tuple(
        FittedValue(n, lin.values[n], lin.std[n], FITTABLE[n].unit, "linear", ranges[n])
        if n in lin.values
        else FittedValue(n, search[n][0], search[n][1], FITTABLE[n].unit, "search", ranges[n])
        for n in names
    )
    final = replace(obj, template=case, names=(), bounds=())
    best, simulated, kept, sim_window = _one(map_fn, _FinalRun(final, threshold, keep_best), None)
    evaluations += 1
    comparison = {"measured": figures_dict(measured, threshold), "simulated": simulated}
    if sim_window is not None:  # on the record's time base (simulated warmup_s is t0)
        shift = float(measured.t_s[0]) - opts.warmup_s
        sim_window = replace(sim_window, t_s=sim_window.t_s + shift)
    quality = assess(measured, sim_window, threshold, waveform=waveform)
    if books.failed:
        notes.append(f"{books.failed} candidates could not be simulated (a penalty each)")
    window = (float(measured.t_s[0]), float(measured.t_s[-1]))
    spread_ = None
    if opts.bootstrap_windows:
        parts = split_windows(measured, opts.bootstrap_windows)
        one = replace(opts, bootstrap_windows=0)
        tasks = [_Replicate(original, part, names, ranges, one) for part in parts]
        fits = list(map_fn(_run_replicate, tasks))  # the windows in parallel, each serial
        evaluations += sum(n for _, n in fits)
        spread_ = spread(names, parts, [v for v, _ in fits])
        fitted = tuple(replace(f, window_std=spread_.std[f.name]) for f in fitted)
    if progress is not None:
        progress(1.0)
    return Calibration(
        case, fitted, comparison, loss, evaluations, lin, window, best, spread_, kept,
        quality, correlation, books.failed, tuple(notes), threshold, law,
        without_replayed_inputs(case, measured) if opts.replay_inputs else None,
    )  # fmt: skip


def _at_rest(measured: MeasuredSeries, threshold: float) -> str | None:
    """Why a window whose bit never moves cannot be searched on (None: it moves)."""
    w = measured.bit_speed_rad_s
    if w is None or ever_released(w, threshold):
        return None
    return (f"a window where the bit moves (here it stays below {RELEASE_OF_THRESHOLD:g} x the "
            f"stick threshold {threshold:.3g} rad/s throughout: stuck, stick fraction 1, no "
            "cycle to fit a friction curve or a shaft to)")  # fmt: skip


# fewer samples per oscillation period than this: a stick phase of the cycle (a tenth of it
# on the UFRJ rig) lasts under a sample, and the stick fraction measured is a lower bound
RESOLVED_SAMPLES_PER_PERIOD = 20


def _coarse_note(measured: MeasuredSeries, period_s: float | None) -> str | None:
    dt = float(np.median(np.diff(measured.t_s)))
    if period_s is None or not dt > 0 or period_s / dt >= RESOLVED_SAMPLES_PER_PERIOD:
        return None
    return (f"the record samples its {period_s:.3g} s period {period_s / dt:.3g} times "
            f"({1.0 / dt:.3g} Hz): a stick shorter than {dt:.3g} s falls between two samples, "
            "so the measured stick fraction (and the fit's) is a lower bound")  # fmt: skip


class _Books:
    """The caller's ``map_fn``, counting the candidates that came back as failed (every
    residual the penalty, or the penalty's loss)."""

    def __init__(self, map_fn: MapFn, failed_loss: float) -> None:
        self.map_fn = map_fn
        self.failed_loss = failed_loss
        self.failed = 0

    def __call__(self, fn: Callable[[Any], Any], items: Iterable[Any]) -> list[Any]:
        out = list(self.map_fn(fn, items))
        for r in out:
            if (
                isinstance(r, np.ndarray)
                and r.size
                and bool(np.all(r == FAILED))
                or isinstance(r, float)
                and r >= self.failed_loss
            ):
                self.failed += 1
        return out


@dataclass(frozen=True)
class _Replicate:
    template: SimulationCase
    measured: MeasuredSeries
    fit: tuple[str, ...]
    bounds: dict[str, tuple[float, float]]
    options: CalibrationOptions


def _run_replicate(task: _Replicate) -> tuple[dict[str, float] | None, int]:
    """One window's calibration (a top-level function: a pool or Dask pickles it); a
    window the calibration refuses (too short to search on) counts as failed."""
    try:
        cal = calibrate(task.template, task.measured, fit=task.fit, bounds=task.bounds,
                        options=task.options)  # fmt: skip
    except ParameterError:
        return None, 0
    return cal.values, cal.evaluations


def _search(
    obj: Objective, opts: CalibrationOptions, map_fn: MapFn, progress: Progress | None
) -> tuple[np.ndarray, float, int]:
    p = len(obj.names)
    total = max(opts.maxiter + 1, 1) + max(opts.local_nfev, 0) // 2
    done = 0

    def step(*_: object) -> None:
        nonlocal done
        done += 1
        if progress is not None:
            progress(min(0.95, 0.95 * done / total))

    x0 = 0.5 * np.ones(p)
    evaluations = 0
    if opts.maxiter > 0:
        de = differential_evolution(
            obj.loss,
            [(0.0, 1.0)] * p,
            popsize=opts.popsize,
            maxiter=opts.maxiter,
            seed=opts.seed,
            init="latinhypercube",
            polish=False,
            updating="deferred",
            workers=map_fn,
            tol=1e-8,
            callback=step,
        )
        x0, evaluations = de.x, int(de.nfev)
    if opts.local_nfev > 0:
        counter = {"n": 0}

        def fun(x: np.ndarray) -> np.ndarray:
            counter["n"] += 1
            step()
            return np.asarray(_one(map_fn, obj.residuals, x))

        def jac(x: np.ndarray) -> np.ndarray:
            counter["n"] += p
            return _jacobian(obj, x, map_fn)[1]

        ls = least_squares(
            fun, x0, jac=jac, bounds=(0.0, 1.0), max_nfev=opts.local_nfev, x_scale=0.1
        )
        evaluations += counter["n"] + ls.njev  # each Jacobian also re-ran its centre point
        if 2.0 * float(ls.cost) <= _one(map_fn, obj.loss, x0):
            x0 = ls.x
        evaluations += 1
    return x0, float(_one(map_fn, obj.loss, x0)), evaluations
