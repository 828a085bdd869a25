"""The search's loss: a measured window against a simulation of it, figures and spectra.

A stick-slip record cannot be compared sample by sample (the limit cycle's phase is
arbitrary), so the residual vector holds phase-free quantities of the measured signals
only (what the simulation would have logged through the same sensors):

* the oscillation period of the measurement's period signal, relative;
* with a bit speed: the stick fraction, and the bit speed's mean and max relative to the
  measured max;
* per signal: its mean and its 5-95 % spread relative to the measured signal's scale;
* for a hindcast (``waveform``), the bit speed's rms difference from the measured, sample
  by sample (the replayed inputs fix the phase);
* per signal: its amplitude spectrum (Hann window, up to :data:`SPECTRUM_HZ_OF_PERIOD`
  times the measured oscillation frequency), relative to the measured spectrum's norm,
  weighted so that the spectra together weigh as much as the figures.

The simulation runs ``warmup_s`` before the window (from the template's initial state) so
that the compared part is the settled cycle. :class:`Objective` is a picklable top-level
object so that an injected map (processes, Dask) can evaluate it.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, replace

import numpy as np

from ..errors import ParameterError
from ..results.measured import MeasuredSeries
from ..results.result import SimulationResult
from ..results.threshold import oscillation_period_s, stuck_intervals
from ..solvers.dispatch import simulate
from ..spec.case import SimulationCase
from ..spec.options import MAX_SAMPLE_HZ, OutputOptions, SolverOptions
from .calibrate_params import FITTABLE, apply
from .calibrate_sensor import measured_from_run

LOG = logging.getLogger("simcore.calibrate")
SPECTRUM_HZ_OF_PERIOD = 8.0
SPECTRUM_WEIGHT = 1.0
WAVEFORM_WEIGHT = 1.0  # the hindcast's sample-by-sample residual, against one figure's
FAILED = 10.0  # every residual of a parameter set that cannot be simulated
PERIOD_SIGNALS = ("bit_speed", "top_speed", "surface_torque", "bit_torque")


def _stick_fraction(t: np.ndarray, w: np.ndarray, threshold: float) -> float:
    st = stuck_intervals(t, w, threshold)
    return float(np.sum(st[:, 1] - st[:, 0]) / (t[-1] - t[0])) if len(st) else 0.0


def _spectrum(x: np.ndarray, n_bins: int) -> np.ndarray:
    d = (x - x.mean()) * np.hanning(len(x))
    return np.abs(np.fft.rfft(d))[1 : n_bins + 1]


@dataclass(frozen=True)
class Target:
    """The measured window reduced to what the residuals compare, on a uniform grid."""

    signals: tuple[str, ...]
    t_s: np.ndarray  # uniform, starting at 0
    values: dict[str, np.ndarray]
    threshold_rad_s: float
    period_signal: str | None
    period_s: float | None
    n_bins: int

    @classmethod
    def of(cls, series: MeasuredSeries, threshold_rad_s: float) -> Target:
        t = series.t_s
        dt = float(np.median(np.diff(t)))
        grid = dt * np.arange(int(np.floor((t[-1] - t[0]) / dt + 1e-9)) + 1)
        signals = tuple(s for s in series.signals if s != "wob")
        values: dict[str, np.ndarray] = {
            s: np.interp(grid + t[0], t, np.asarray(series.signal(s))) for s in signals
        }
        which = next((s for s in PERIOD_SIGNALS if s in values), None)
        period = None
        if which is not None:
            floor = threshold_rad_s if which.endswith("speed") else 0.0
            period = oscillation_period_s(grid, values[which], floor)
        duration = float(grid[-1])
        f_max = SPECTRUM_HZ_OF_PERIOD / period if period else 20.0 / duration
        n_bins = max(4, min(len(grid) // 2 - 1, int(f_max * duration)))
        return cls(signals, grid, values, float(threshold_rad_s), which, period, n_bins)

    @property
    def sample_hz(self) -> float:
        """The rate the simulation samples at: the measurement's (interpolated onto its grid
        when faster than simcore keeps)."""
        return min(round(1.0 / float(self.t_s[1] - self.t_s[0]), 6), MAX_SAMPLE_HZ)

    @property
    def duration_s(self) -> float:
        return float(self.t_s[-1])

    def features(self, values: dict[str, np.ndarray]) -> np.ndarray:
        """The phase-free feature vector of signals ``values`` on this target's grid."""
        out: list[float] = []
        t = self.t_s
        if self.period_signal is not None:
            floor = self.threshold_rad_s if self.period_signal.endswith("speed") else 0.0
            p = oscillation_period_s(t, values[self.period_signal], floor)
            out.append(p if p is not None else np.nan)
        if "bit_speed" in values:
            w = values["bit_speed"]
            out += [_stick_fraction(t, w, self.threshold_rad_s), float(w.mean()), float(w.max())]
        for s in self.signals:
            lo, hi = np.percentile(values[s], [5.0, 95.0])
            out += [float(values[s].mean()), float(hi - lo)]
        for s in self.signals:
            out += list(_spectrum(values[s], self.n_bins))
        return np.asarray(out)

    def scales(self) -> np.ndarray:
        """Per feature, what a difference is measured against (so residuals are ~relative)."""
        out: list[float] = []
        if self.period_signal is not None:
            out.append(self.period_s or 1.0)
        if "bit_speed" in self.values:
            w_max = max(float(np.max(np.abs(self.values["bit_speed"]))), 1e-9)
            out += [1.0, w_max, w_max]
        for s in self.signals:
            scale = max(float(np.max(np.abs(self.values[s]))), 1e-12)
            out += [scale, scale]
        n_spec = len(self.signals) * self.n_bins
        for s in self.signals:
            norm = max(float(np.linalg.norm(_spectrum(self.values[s], self.n_bins))), 1e-12)
            # the spectra together weigh as much as the figures above
            out += [norm * np.sqrt(n_spec) / SPECTRUM_WEIGHT / np.sqrt(self.n_bins)] * self.n_bins
        return np.asarray(out)


def _mapped(name: str, x: float, lo: float, hi: float) -> float:
    if FITTABLE[name].log_scale:
        return float(lo * (hi / lo) ** x)
    return lo + x * (hi - lo)


@dataclass(frozen=True)
class Objective:
    """Residuals of normalised parameters ``x`` in [0, 1]^p (mapped onto ``bounds``)."""

    template: SimulationCase
    names: tuple[str, ...]
    bounds: tuple[tuple[float, float], ...]
    target: Target
    warmup_s: float
    solver: SolverOptions
    method: str | None = None
    sensor: str = "above_bit"  # where the record's torque on bit was read (calibrate_sensor)
    waveform: bool = False  # a hindcast: the bit speed is compared sample by sample too

    def __post_init__(self) -> None:
        object.__setattr__(self, "_measured", self.target.features(self.target.values))
        object.__setattr__(self, "_scales", self.target.scales())

    @property
    def n_residuals(self) -> int:
        return len(self._measured) + int(self._compares_waveform)  # type: ignore[attr-defined]

    @property
    def _compares_waveform(self) -> bool:
        return self.waveform and "bit_speed" in self.target.values

    def _waveform_residual(self, signals: dict[str, np.ndarray]) -> list[float]:
        """A hindcast's bit speed against the measured, sample by sample: the rms of the
        difference over the measured speed's own rms about its mean (0: the same cycles at
        the same times; 1.4: cycles of the right size at unrelated times). The figures are
        phase-free; this is what holds the replayed cycles to the record's."""
        if not self._compares_waveform:
            return []
        w = self.target.values["bit_speed"]
        scale = max(float(np.std(w)), 1e-9)
        return [float(np.sqrt(np.mean((signals["bit_speed"] - w) ** 2))) / scale * WAVEFORM_WEIGHT]

    def values_of(self, x: np.ndarray) -> dict[str, float]:
        """The parameters at ``x``, each inside its bounds (clipped after the mapping too:
        ``lo + 1.0 * (hi - lo)`` can round past ``hi``, a value the model refuses); a
        parameter of :attr:`Fittable.log_scale` mapped along its logarithm."""
        return {
            n: min(max(_mapped(n, float(np.clip(xi, 0.0, 1.0)), lo, hi), lo), hi)
            for n, xi, (lo, hi) in zip(self.names, x, self.bounds, strict=True)
        }

    def widths_at(self, x: np.ndarray) -> np.ndarray:
        """``d value / d x`` per parameter at ``x`` (a std in ``x`` times it is the value's)."""
        out = []
        for n, xi, (lo, hi) in zip(self.names, x, self.bounds, strict=True):
            v = _mapped(n, float(np.clip(xi, 0.0, 1.0)), lo, hi)
            out.append(v * np.log(hi / lo) if FITTABLE[n].log_scale else hi - lo)
        return np.asarray(out, dtype=np.float64)

    def case_of(self, x: np.ndarray) -> SimulationCase:
        case = apply(self.template, self.values_of(x))
        return replace(case, duration_s=self.warmup_s + self.target.duration_s)

    def run(self, x: np.ndarray) -> SimulationResult:
        output = OutputOptions(
            sample_hz=self.target.sample_hz,
            settled_fraction=self.target.duration_s / (self.warmup_s + self.target.duration_s),
            stick_threshold_rad_s=self.target.threshold_rad_s,
        )
        return simulate(self.case_of(x), solver=self.solver, output=output, method=self.method)

    def simulated_signals(self, result: SimulationResult) -> dict[str, np.ndarray] | None:
        if not result.status.ok or result.series is None:
            return None
        sim = measured_from_run(result, self.sensor)
        t = self.warmup_s + self.target.t_s
        return {s: np.interp(t, sim.t_s, np.asarray(sim.signal(s))) for s in self.target.signals}

    def residuals(self, x: np.ndarray) -> np.ndarray:
        """The residual vector; every entry :data:`FAILED` for a candidate that cannot be
        simulated (a set outside the model such as ``mu_s < mu_c``, a failed run, or any
        error of the simulation: a penalty for that candidate, logged, never the end of the
        calibration)."""
        try:
            signals = self.simulated_signals(self.run(np.asarray(x, dtype=np.float64)))
        except ParameterError:  # e.g. mu_s < mu_c: outside the model, not an error
            signals = None
        except Exception as exc:  # noqa: BLE001 - one candidate's failure, not the job's
            LOG.warning("calibration candidate %s failed: %s: %s",
                        self.values_of(np.asarray(x)), type(exc).__name__, exc)  # fmt: skip
            signals = None
        if signals is None:
            return np.full(self.n_residuals, FAILED)
        r = (self.target.features(signals) - self._measured) / self._scales  # type: ignore[attr-defined]
        r = np.concatenate([r, self._waveform_residual(signals)])
        return np.where(np.isfinite(r), r, FAILED)

    def loss(self, x: np.ndarray) -> float:
        r = self.residuals(x)
        return float(r @ r)

    @property
    def failed_loss(self) -> float:
        """The loss of a candidate that could not be simulated."""
        return self.n_residuals * FAILED**2
