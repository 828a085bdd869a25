"""A long measured log's report: its quality, its activities, stick-slip figures per drilling
interval, and the severity in time.

* ``activities``: :func:`simcore.results.activities.activities`, each with its mean top
  speed and surface torque, the surface-torque index and speed SSI over it (mean and max of
  the rolling values, :mod:`simcore.results.severity`), and, for a drilling interval (a
  ``rotating`` one when the log cannot tell on from off bottom), the stick-slip figures of
  :func:`simcore.results.figures.measured_figures` over it;
* ``figures``: those figures for the whole log when it has no gap nor missing value, else
  for its longest stretch without one (``figures.window_s`` says which);
* the severity is defined while the string rotates, from windows of rotating samples only:
  elsewhere it is NaN (a torque about zero at rest has no meaningful ratio to its mean, and
  a window over the start of rotation would measure the torque's rise, not stick-slip).

No figure is ever taken across a gap: each is computed on :meth:`MeasuredLog.pieces`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .activities import (
    DRILLING,
    KINDS,
    ROTATING,
    ROTATING_KINDS,
    Activity,
    ActivityRules,
    Basis,
    activities,
    basis_of,
    sample_kinds,
)
from .figures import MeasuredFigures, measured_figures
from .log import MeasuredLog, Quality
from .measured import MeasuredSeries
from .severity import DEFAULT_WINDOW_S, speed_ssi, torque_index


@dataclass(frozen=True)
class ActivityReport:
    activity: Activity
    top_speed_mean_rad_s: float | None
    surface_torque_mean_nm: float | None
    torque_index_mean: float | None
    torque_index_max: float | None
    speed_ssi_mean: float | None
    speed_ssi_max: float | None
    figures: MeasuredFigures | None

    def to_dict(self) -> dict[str, object]:
        a = self.activity
        return {
            "kind": a.kind,
            "start_s": a.start_s,
            "end_s": a.end_s,
            "duration_s": a.duration_s,
            "samples": a.stop - a.first,
            "top_speed_mean_rad_s": self.top_speed_mean_rad_s,
            "surface_torque_mean_nm": self.surface_torque_mean_nm,
            "torque_index_mean": self.torque_index_mean,
            "torque_index_max": self.torque_index_max,
            "speed_ssi_mean": self.speed_ssi_mean,
            "speed_ssi_max": self.speed_ssi_max,
            "figures": None if self.figures is None else self.figures.to_dict(),
        }


@dataclass(frozen=True)
class LogReport:
    """See the module docstring. The arrays are per sample of ``log.t_s``."""

    log: MeasuredLog
    quality: Quality
    basis: Basis
    rules: ActivityRules
    severity_window_s: float
    figures: MeasuredFigures | None
    activities: tuple[ActivityReport, ...]
    kind: np.ndarray  # index into KINDS
    torque_index: np.ndarray
    speed_ssi: np.ndarray

    @property
    def figures_kinds(self) -> tuple[str, ...]:
        """The activities that get stick-slip figures."""
        return (ROTATING,) if self.basis.on_bottom is None else (DRILLING,)

    def totals(self) -> dict[str, dict[str, float]]:
        """Per kind present: intervals, total time [s] and share of the log's span."""
        span = sum(r.activity.duration_s for r in self.activities) or 1.0
        out: dict[str, dict[str, float]] = {}
        for r in self.activities:
            t = out.setdefault(r.activity.kind, {"intervals": 0, "duration_s": 0.0, "share": 0.0})
            t["intervals"] += 1
            t["duration_s"] += r.activity.duration_s
        for t in out.values():
            t["share"] = t["duration_s"] / span
        return {k: out[k] for k in KINDS if k in out}

    def to_dict(self) -> dict[str, object]:
        b = self.basis
        return {
            "quality": self.quality.to_dict(),
            "activity_basis": {
                "rotating": b.rotating,
                "on_bottom": b.on_bottom,
                "circulating": b.circulating,
            },
            "severity_window_s": self.severity_window_s,
            "activity_totals": self.totals(),
            "activities": [r.to_dict() for r in self.activities],
        }


def log_report(
    log: MeasuredLog,
    *,
    rules: ActivityRules | None = None,
    stick_threshold_rad_s: float | None = None,
    severity_window_s: float = DEFAULT_WINDOW_S,
) -> LogReport:
    """The report of ``log`` (module docstring). ``stick_threshold_rad_s``: a fixed
    threshold; None derives each stretch's from its bit speed's noise floor
    (:func:`simcore.results.threshold.stick_threshold`)."""
    rules = rules or ActivityRules()
    basis = basis_of(log)
    kind = sample_kinds(log, rules)
    rotating = np.isin(kind, [KINDS.index(k) for k in ROTATING_KINDS])
    step = log.step_s
    tq = log.signal("surface_torque")
    bit = log.signal("bit_speed")
    nan = np.full(len(log.t_s), np.nan)
    # only rotating samples enter a window: one straddling the start of rotation would
    # measure the torque's rise from rest, not a swing of stick-slip
    window = {"window_s": severity_window_s, "step_s": step}
    tsi = (
        nan if tq is None else torque_index(np.where(rotating, tq, np.nan), log.gap_after, **window)
    )
    ssi = (
        nan if bit is None else speed_ssi(np.where(rotating, bit, np.nan), log.gap_after, **window)
    )
    with_figures = (ROTATING,) if basis.on_bottom is None else (DRILLING,)
    reports = []
    for a in activities(log, rules):
        sl = slice(a.first, a.stop)
        figures = None
        if a.kind in with_figures and a.stop - a.first >= 2:
            figures = _figures_of(log.rows(a.first, a.stop), stick_threshold_rad_s)
        reports.append(
            ActivityReport(
                activity=a,
                top_speed_mean_rad_s=_mean(log.signal("top_speed"), sl),
                surface_torque_mean_nm=_mean(tq, sl),
                torque_index_mean=_mean(tsi, sl),
                torque_index_max=_max(tsi, sl),
                speed_ssi_mean=_mean(ssi, sl),
                speed_ssi_max=_max(ssi, sl),
                figures=figures,
            )
        )
    return LogReport(
        log=log,
        quality=log.quality,
        basis=basis,
        rules=rules,
        severity_window_s=float(severity_window_s),
        figures=_figures_of(log, stick_threshold_rad_s),
        activities=tuple(reports),
        kind=kind,
        torque_index=tsi,
        speed_ssi=ssi,
    )


def longest_piece(log: MeasuredLog) -> MeasuredSeries | None:
    pieces = log.pieces()
    return max(pieces, key=lambda p: p.duration_s) if pieces else None


def _figures_of(log: MeasuredLog | None, threshold: float | None) -> MeasuredFigures | None:
    if log is None:
        return None
    piece = longest_piece(log)
    if piece is None:
        return None
    return measured_figures(piece, stick_threshold_rad_s=threshold)


def _finite(x: np.ndarray | None, sl: slice) -> np.ndarray | None:
    if x is None:
        return None
    v = x[sl]
    v = v[np.isfinite(v)]
    return v if len(v) else None


def _mean(x: np.ndarray | None, sl: slice) -> float | None:
    v = _finite(x, sl)
    return None if v is None else float(np.mean(v))


def _max(x: np.ndarray | None, sl: slice) -> float | None:
    v = _finite(x, sl)
    return None if v is None else float(np.max(v))
