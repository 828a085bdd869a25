"""What an estimate hands back: the downhole series with their band, and their figures."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from ..results.figures import MeasuredFigures

# estimated quantity -> (unit, what it is)
QUANTITIES: dict[str, tuple[str, str]] = {
    "bit_speed": ("rad/s", "the bit's rotary speed"),
    "bit_torque": ("N m", "torque in the string just above the bit (as a downhole sub reads it)"),
    "rock_torque": ("N m", "the bit-rock torque resisting the bit"),
    "twist": ("rad", "total twist of the string, drive minus bit angle"),
}


@dataclass(frozen=True)
class Comparison:
    """The estimate beside a measured downhole signal over the same window."""

    signal: str
    measured: MeasuredFigures
    correlation: float
    rms_error: float
    band_coverage: float  # fraction of samples whose measurement is inside the band

    def to_dict(self) -> dict[str, Any]:
        return {
            "signal": self.signal,
            "measured": self.measured.to_dict(),
            "correlation": _finite(self.correlation),
            "rms_error": _finite(self.rms_error),
            "band_coverage": _finite(self.band_coverage),
        }


@dataclass(frozen=True)
class Estimate:
    """Downhole quantities estimated from the surface signals of a record.

    Attributes:
        t_s: the (uniform) times of the estimate [s], the record's own clock, inside the
            valid window (the wave inversion drops its travel time at each end).
        values, std: per quantity of :data:`QUANTITIES`, the estimate and its standard
            deviation per sample (SI); the band is ``values +- band_sigma * std``.
        method: ``"kalman"`` or ``"wave"``, and ``method_reason`` why.
        figures: the stick-slip figures of the estimated bit speed, by ``measure``'s code,
            with ``stick_threshold_rad_s`` raised to the band where it is wider (a
            threshold below the estimate's noise counts stops that are not there).
        comparisons: per downhole signal the record also holds (bit speed, bit torque).
        surface: the surface signals as the estimator used them (uniform time base).
        noise: the white-noise levels used for the surface speed and torque.
        details: the method's own numbers (cutoff, travel time, passes).
    """

    t_s: np.ndarray
    values: dict[str, np.ndarray]
    std: dict[str, np.ndarray]
    method: str
    method_reason: str
    band_sigma: float
    figures: MeasuredFigures
    comparisons: tuple[Comparison, ...]
    surface: dict[str, np.ndarray]
    noise: dict[str, float]
    details: dict[str, float]
    string_name: str
    source: str

    def band(self, name: str) -> tuple[np.ndarray, np.ndarray]:
        half = self.band_sigma * self.std[name]
        return self.values[name] - half, self.values[name] + half

    def to_dict(self, series: bool = False) -> dict[str, Any]:
        """Plain data, SI; with ``series`` the sampled estimate and band too."""
        out: dict[str, Any] = {
            "source": self.source,
            "string": self.string_name,
            "method": self.method,
            "method_reason": self.method_reason,
            "window_s": [float(self.t_s[0]), float(self.t_s[-1])],
            "samples": len(self.t_s),
            "band_sigma": self.band_sigma,
            "noise": {k: _finite(v) for k, v in self.noise.items()},
            "details": {k: _finite(v) for k, v in self.details.items()},
            "std_median": {k: _finite(float(np.median(v))) for k, v in self.std.items()},
            "figures": self.figures.to_dict(),
            "comparisons": [c.to_dict() for c in self.comparisons],
        }
        if series:
            out["series"] = (
                {"t_s": self.t_s.tolist()}
                | {k: v.tolist() for k, v in self.values.items()}
                | {f"{k}_std": v.tolist() for k, v in self.std.items()}
            )
        return out


def _finite(v: float | None) -> float | None:
    return None if v is None or not np.isfinite(v) else float(v)
