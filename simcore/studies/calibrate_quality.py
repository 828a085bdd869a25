"""How good a fit is: each figure against the spread the data themselves have.

A limit cycle measured on a rig is not one number per figure: its period, its stick
fraction, its peak speed move from one cycle to the next. The window is cut into its cycles
(consecutive stretches one oscillation period long) and each figure is computed per cycle;
the standard deviation over the cycles is the figure's *spread*. The fitted model's value of
the figure (on its simulated window) is then compared with the measured one in units of
that spread: ``z = (simulated - measured) / spread``. A spread smaller than the figure's
floor (:data:`FLOORS`: what the sensor and the sampling resolve) is raised to it, so a
figure that does not move (a bit that never sticks) is not held to zero.

Figures (each where its signal was measured): the oscillation period (its spread from the
spacing of the bit speed's peaks), the stick fraction, the bit speed's mean, max and min,
each torque's and the top speed's mean, and the frequencies of the three highest peaks
of the amplitude spectrum of the period signal, the highest first and the others by
frequency (spread: the spectrum's resolution ``1 / T``); for a hindcast
(the measured inputs replayed), the waveform correlation of the bit speed.

The verdict:

* ``fits``: every figure within :data:`FITS_Z` spreads;
* ``does not fit``: the period is off by more than :data:`FITS_Z` spreads and
  :data:`PERIOD_MISS` of its value, or the model sticks where the bit never did or never
  sticks where it did (another regime), or most figures are beyond :data:`FAR_Z` spreads;
* ``fits partly: ...`` otherwise, naming the worst figure (``the stick fraction is 3.2x the
  measured``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
from scipy.signal import find_peaks

from ..results.measured import SIGNALS, MeasuredSeries
from ..results.threshold import ever_released, oscillation_period_s, stuck_intervals

FITS_Z = 2.0
FAR_Z = 3.0
PERIOD_MISS = 0.10
STICKS = 0.005  # a stick fraction above this: the bit sticks in the window
N_PEAKS = 3
# per figure: (label, unit, absolute floor of the spread, relative floor of the spread)
FLOORS: dict[str, tuple[str, str, float, float]] = {
    "period_s": ("the period", "s", 0.0, 0.01),
    "stick_fraction": ("the stick fraction", "", 0.01, 0.0),
    "bit_speed_mean_rad_s": ("the bit speed's mean", "rad/s", 0.05, 0.01),
    "bit_speed_max_rad_s": ("the bit speed's max", "rad/s", 0.05, 0.01),
    "bit_speed_min_rad_s": ("the bit speed's min", "rad/s", 0.1, 0.0),
    "top_speed_mean_rad_s": ("the top speed's mean", "rad/s", 0.05, 0.01),
    "bit_torque_mean_nm": ("the torque on bit's mean", "N m", 0.0, 0.01),
    "surface_torque_mean_nm": ("the surface torque's mean", "N m", 0.0, 0.01),
    **{
        f"spectrum_peak_{k}_hz": (f"the spectrum's peak {k}", "Hz", 0.0, 0.0)
        for k in range(1, N_PEAKS + 1)
    },  # fmt: skip
    "waveform_correlation": ("the bit speed's waveform correlation", "", 0.1, 0.0),
}
MEAN_SIGNALS = {"top_speed": "top_speed_mean_rad_s", "bit_torque": "bit_torque_mean_nm",
                "surface_torque": "surface_torque_mean_nm"}  # fmt: skip


@dataclass(frozen=True)
class FigureFit:
    """One figure: measured value, its spread over the window's cycles, simulated value,
    and the error in units of that spread."""

    name: str
    unit: str
    measured: float | None
    spread: float | None
    simulated: float | None
    error_in_spread: float | None

    def to_dict(self) -> dict[str, object]:
        return {"measured": self.measured, "spread": self.spread, "simulated": self.simulated,
                "error_in_spread": self.error_in_spread, "unit": self.unit}  # fmt: skip


@dataclass(frozen=True)
class FitQuality:
    figures: tuple[FigureFit, ...]
    cycles: int
    verdict: str  # "fits", "fits partly: ...", "does not fit: ..."

    @property
    def fits(self) -> bool:
        return self.verdict == "fits"

    def figure(self, name: str) -> FigureFit | None:
        return next((f for f in self.figures if f.name == name), None)

    def to_dict(self) -> dict[str, object]:
        return {"verdict": self.verdict, "cycles": self.cycles,
                "figures": {f.name: f.to_dict() for f in self.figures}}  # fmt: skip


def _finite(v: float | None) -> float | None:
    return None if v is None or not math.isfinite(v) else float(v)


def _period_signal(series: MeasuredSeries) -> tuple[str, np.ndarray] | None:
    for name in ("bit_speed", "top_speed", "surface_torque", "bit_torque"):
        x = series.signal(name)
        if x is not None:
            return name, np.asarray(x)
    return None


def _stick_fraction(t: np.ndarray, w: np.ndarray, threshold: float) -> float:
    st = stuck_intervals(t, w, threshold)
    return float(np.sum(st[:, 1] - st[:, 0]) / (t[-1] - t[0])) if len(st) else 0.0


def _spectrum_peaks(t: np.ndarray, x: np.ndarray) -> list[float]:
    """Frequencies of the :data:`N_PEAKS` highest peaks of the amplitude spectrum (Hann
    window): the highest first (peak 1: the dominant frequency), then by frequency."""
    dt = float(np.median(np.diff(t)))
    d = (x - x.mean()) * np.hanning(len(x))
    amp = np.abs(np.fft.rfft(d))
    f = np.fft.rfftfreq(len(x), dt)
    idx, _ = find_peaks(amp[1:])
    idx = idx + 1
    top = idx[np.argsort(amp[idx])[::-1][:N_PEAKS]]
    # the dominant one first, the others by frequency: two spectra with the same peaks
    # but a different order of the weaker ones compare peak by peak
    return [float(f[top[0]]), *sorted(float(f[i]) for i in top[1:])] if len(top) else []


def window_figures(
    series: MeasuredSeries, threshold: float, period: float | None
) -> dict[str, float | None]:
    """The figures of a whole window (``period``: its oscillation period, for nothing else
    than the name's sake here; the window's own is measured)."""
    t = series.t_s
    out: dict[str, float | None] = {}
    which = _period_signal(series)
    if which is not None:
        name, x = which
        floor = threshold if name.endswith("speed") else 0.0
        out["period_s"] = oscillation_period_s(t, x, floor)
        # a bit at rest (its speed never reaching the release speed) has no spectrum but
        # its readout's noise: peaks of that are no figure a model could be held to
        if len(t) > 16 and ever_released(x, floor):
            for k, fk in enumerate(_spectrum_peaks(t, x), start=1):
                out[f"spectrum_peak_{k}_hz"] = fk
    w = series.bit_speed_rad_s
    if w is not None:
        out["stick_fraction"] = _stick_fraction(t, w, threshold)
        out["bit_speed_mean_rad_s"] = float(np.mean(w))
        out["bit_speed_max_rad_s"] = float(np.max(w))
        out["bit_speed_min_rad_s"] = float(np.min(w))
    for sig, key in MEAN_SIGNALS.items():
        level = series.signal(sig)
        if level is not None:
            out[key] = float(np.mean(level))
    return {k: _finite(v) for k, v in out.items()}


def cycle_spreads(
    series: MeasuredSeries, threshold: float, period: float | None
) -> tuple[dict[str, float], int]:
    """Per figure, its standard deviation over the window's cycles, and how many cycles."""
    t = series.t_s
    # the spectrum's resolution is its peaks' spread, with cycles or without (a window
    # with no period still has a spectrum; without this its peaks were held to 1e-12 Hz)
    resolution = 1.0 / float(t[-1] - t[0])
    spreads = {f"spectrum_peak_{k}_hz": resolution for k in range(1, N_PEAKS + 1)}
    if period is None or not period > 0 or t[-1] - t[0] < 2 * period:
        return spreads, 0
    edges = np.arange(t[0], t[-1] - period + 1e-12, period)
    per: dict[str, list[float]] = {}
    for a in edges:
        keep = (t >= a) & (t < a + period)
        if np.count_nonzero(keep) < 4:
            continue
        tt = t[keep]
        w = series.bit_speed_rad_s
        if w is not None:
            ww = w[keep]
            st = stuck_intervals(tt, ww, threshold)
            frac = float(np.sum(st[:, 1] - st[:, 0]) / period) if len(st) else 0.0
            per.setdefault("stick_fraction", []).append(frac)
            per.setdefault("bit_speed_mean_rad_s", []).append(float(np.mean(ww)))
            per.setdefault("bit_speed_max_rad_s", []).append(float(np.max(ww)))
            per.setdefault("bit_speed_min_rad_s", []).append(float(np.min(ww)))
        for sig, key in MEAN_SIGNALS.items():
            x = series.signal(sig)
            if x is not None:
                per.setdefault(key, []).append(float(np.mean(x[keep])))
    for key, vals in per.items():
        if len(vals) >= 2:
            spreads[key] = float(np.std(vals, ddof=1))
    which = _period_signal(series)
    if which is not None:
        _, x = which
        dt = float(np.median(np.diff(t)))
        lo, hi = np.percentile(x, [5.0, 95.0])
        # one peak per cycle: at least 0.75 periods apart and standing out by half the
        # 5-95 % range (a slip phase's ripple is no cycle of its own)
        peaks, _ = find_peaks(x, distance=max(1, int(0.75 * period / dt)),
                              prominence=0.5 * float(hi - lo))  # fmt: skip
        if len(peaks) >= 3:
            spreads["period_s"] = float(np.std(np.diff(t[peaks]), ddof=1))
    return spreads, len(edges)


def _sampled_as(simulated: MeasuredSeries, t: np.ndarray) -> MeasuredSeries:
    """``simulated`` sampled at the record's times where the record is the coarser: a stick
    shorter than a sample falls between two samples of either, so the two stick fractions
    are taken alike (a 10 Hz record of the UFRJ rig reads 0.004 where its 1 kHz original
    reads 0.073; against a run sampled at 200 Hz that read "the model sticks where the
    bit never did")."""
    if np.median(np.diff(t)) <= np.median(np.diff(simulated.t_s)):
        return simulated
    inside = t[(t >= simulated.t_s[0]) & (t <= simulated.t_s[-1])]
    if len(inside) < 2:
        return simulated
    arrays = {name: np.interp(inside, simulated.t_s, x) for name, x in
              ((f, getattr(simulated, f)) for f, _ in SIGNALS.values()) if x is not None}  # fmt: skip
    return replace(simulated, t_s=inside, **arrays)


def _floor(name: str, spread: float | None, measured: float) -> float:
    _, _, absolute, relative = FLOORS[name]
    return max(spread or 0.0, absolute, relative * abs(measured), 1e-12)


def _describe(f: FigureFit) -> str:
    label = FLOORS[f.name][0]
    m, s = f.measured, f.simulated
    assert m is not None and s is not None
    if f.name == "waveform_correlation":
        return f"{label} is {s:.2f}"
    if f.name == "period_s" and m > 0:
        rel = (s - m) / m
        return f"{label} is {abs(rel) * 100:.0f} % {'long' if rel > 0 else 'short'}"
    if m > 0 and s > 0:
        return f"{label} is {s / m:.2g}x the measured"
    return f"{label} is {s:.3g} against {m:.3g} measured"


def assess(
    measured: MeasuredSeries,
    simulated: MeasuredSeries | None,
    threshold: float,
    *,
    waveform: bool = False,
) -> FitQuality:
    """The fit's quality: ``simulated`` (the fitted model's window, on any time base)
    against ``measured``. ``waveform``: the two share their time (a hindcast), so the bit
    speed's correlation is a figure too. ``simulated`` None: the fitted model could not be
    simulated."""
    meas = window_figures(measured, threshold, None)
    spreads, cycles = cycle_spreads(measured, threshold, meas.get("period_s"))
    if simulated is None:
        return FitQuality((), cycles, "does not fit: the fitted model could not be simulated")
    sim = window_figures(_sampled_as(simulated, measured.t_s), threshold, None)
    figures = []
    for name in FLOORS:
        if name not in meas or meas[name] is None:
            continue
        m, s = meas[name], sim.get(name)
        assert m is not None
        spread = spreads.get(name)
        z = None if s is None else (s - m) / _floor(name, spread, m)
        figures.append(FigureFit(name, FLOORS[name][1], m, spread, s, z))
    w_meas = measured.bit_speed_rad_s
    # a bit at rest has no waveform to follow (its readout is noise), as it has no spectrum
    moving = w_meas is not None and ever_released(w_meas, threshold)
    if waveform and moving and simulated.bit_speed_rad_s is not None:
        assert w_meas is not None
        w_sim = np.interp(measured.t_s, simulated.t_s, simulated.bit_speed_rad_s)
        # a simulated bit that never moves has no correlation with anything: 0, unwarned
        flat = float(np.std(w_sim)) == 0.0 or float(np.std(w_meas)) == 0.0
        rho = 0.0 if flat else float(np.corrcoef(w_meas, w_sim)[0, 1])
        rho = rho if math.isfinite(rho) else 0.0
        figures.append(FigureFit("waveform_correlation", "", 1.0, None, rho,
                                 (rho - 1.0) / FLOORS["waveform_correlation"][2]))  # fmt: skip
    return FitQuality(tuple(figures), cycles, verdict(figures, meas))


def verdict(figures: list[FigureFit], measured: dict[str, float | None]) -> str:
    by = {f.name: f for f in figures}
    # a spectrum with fewer peaks is no miss of its own (the period says what matters)
    figures = [f for f in figures if f.simulated is not None or not f.name.startswith("spectrum")]
    missing = [f for f in figures if f.simulated is None]
    if missing:
        return f"does not fit: the model has no {FLOORS[missing[0].name][0].removeprefix('the ')}"
    zs = {f.name: abs(f.error_in_spread or 0.0) for f in figures}
    period = by.get("period_s")
    if period is not None and period.measured and period.simulated is not None:
        rel = abs(period.simulated - period.measured) / period.measured
        if zs["period_s"] > FITS_Z and rel > PERIOD_MISS:
            return f"does not fit: {_describe(period)}"
    stick = by.get("stick_fraction")
    m_stick = None if stick is None else stick.measured
    s_stick = None if stick is None else stick.simulated
    if m_stick is not None and s_stick is not None and (m_stick > STICKS) != (s_stick > STICKS):
        regime = "never sticks" if m_stick > STICKS else "sticks"
        return (
            f"does not fit: the model {regime} (stick fraction {s_stick:.3g} against {m_stick:.3g})"
        )
    if figures and sum(z > FAR_Z for z in zs.values()) > len(figures) / 2:
        worst = max(figures, key=lambda f: zs[f.name])
        return f"does not fit: most figures miss, worst {_describe(worst)}"
    bad = [f for f in figures if zs[f.name] > FITS_Z]
    if not bad:
        return "fits"
    worst = max(bad, key=lambda f: zs[f.name])
    return f"fits partly: {_describe(worst)}"
