"""A measured run: time series from a rig or a well, in SI, checked once.

Any subset of the five signals may be present: surface-only logs (top speed and surface
torque, as on most rigs) are as valid as a laboratory rig's downhole channels. Readers of
files live in the service (:mod:`service.measured`); they hand the core a
:class:`simcore.results.log.MeasuredLog` (missing values, gaps), whose stretches without a
gap are MeasuredSeries: a MeasuredSeries holds no missing value, ever.
"""

from __future__ import annotations

from dataclasses import dataclass, fields, replace

import numpy as np

from ..errors import ParameterError

# signal name -> (field of MeasuredSeries, quantity in simcore.units)
SIGNALS: dict[str, tuple[str, str]] = {
    "bit_speed": ("bit_speed_rad_s", "angular_speed"),
    "top_speed": ("top_speed_rad_s", "angular_speed"),
    "bit_torque": ("bit_torque_nm", "torque"),
    "surface_torque": ("surface_torque_nm", "torque"),
    "wob": ("wob_n", "force"),
}

# The rig's channels: not stick-slip signals, but what tells what the rig was doing
# (:mod:`simcore.results.activities`). A log carries them (:mod:`simcore.results.log`); a
# MeasuredSeries does not.
RIG_SIGNALS: dict[str, tuple[str, str]] = {
    "hook_load": ("hook_load_n", "force"),
    "block_height": ("block_height_m", "length"),
    "bit_depth": ("bit_depth_m", "length"),
    "hole_depth": ("hole_depth_m", "length"),
    "standpipe_pressure": ("standpipe_pressure_pa", "pressure"),
    "flow_in": ("flow_in_m3_s", "flow_rate"),
    "flow_out": ("flow_out_m3_s", "flow_rate"),
}

# Every signal a column map may name.
MAP_SIGNALS: dict[str, tuple[str, str]] = {**SIGNALS, **RIG_SIGNALS}


@dataclass(frozen=True)
class MeasuredSeries:
    """Measured signals on one time base. Arrays are float64, read-only, SI.

    Attributes:
        t_s: sample times, strictly increasing [s] (need not start at 0, need not be uniform).
        bit_speed_rad_s, top_speed_rad_s: downhole and surface rotary speed [rad/s].
        bit_torque_nm, surface_torque_nm: torque on bit and at the top drive [N m].
        wob_n: weight on bit [N].
        source: where it came from (a file name), for messages and archives.

    Raises:
        ParameterError: fewer than 2 samples, times not finite or not increasing, a signal
            of another length or with a non-finite value (naming the signal and sample), or
            no signal at all.
    """

    t_s: np.ndarray
    bit_speed_rad_s: np.ndarray | None = None
    top_speed_rad_s: np.ndarray | None = None
    bit_torque_nm: np.ndarray | None = None
    surface_torque_nm: np.ndarray | None = None
    wob_n: np.ndarray | None = None
    source: str = ""

    def __post_init__(self) -> None:
        t = _frozen(self.t_s)
        object.__setattr__(self, "t_s", t)
        where = f" in {self.source}" if self.source else ""
        if t.ndim != 1 or len(t) < 2:
            raise ParameterError(f"time{where}", f"{t.size} samples", "at least 2 samples")
        _check_finite(f"time{where}", t, "s")
        steps = np.diff(t)
        if np.any(steps <= 0):
            i = int(np.argmax(steps <= 0)) + 1
            raise ParameterError(
                f"time[{i}]{where}", float(t[i]), f"> time[{i - 1}] = {float(t[i - 1])!r}", "s"
            )
        present = 0
        for name, (attr, _) in SIGNALS.items():
            arr = getattr(self, attr)
            if arr is None:
                continue
            arr = _frozen(arr)
            object.__setattr__(self, attr, arr)
            if arr.shape != t.shape:
                raise ParameterError(
                    f"{name}{where}", f"{arr.shape} samples", f"as many samples as time {t.shape}"
                )
            _check_finite(f"{name}{where}", arr, "")
            present += 1
        if present == 0:
            raise ParameterError(f"signals{where}", "none", f"one of {list(SIGNALS)}")

    @property
    def signals(self) -> tuple[str, ...]:
        """Names of the signals present, in :data:`SIGNALS` order."""
        return tuple(n for n, (attr, _) in SIGNALS.items() if getattr(self, attr) is not None)

    def signal(self, name: str) -> np.ndarray | None:
        return getattr(self, SIGNALS[name][0])

    @property
    def duration_s(self) -> float:
        return float(self.t_s[-1] - self.t_s[0])

    def window(self, start_s: float | None = None, end_s: float | None = None) -> MeasuredSeries:
        """The samples with ``start_s <= t <= end_s`` (either end open when None).

        Raises:
            ParameterError: the window is empty or holds fewer than 2 samples.
        """
        keep = window_mask(self.t_s, start_s, end_s)
        changes: dict[str, object] = {"t_s": self.t_s[keep]}
        for f in fields(self):
            arr = getattr(self, f.name)
            if f.name != "t_s" and isinstance(arr, np.ndarray):
                changes[f.name] = arr[keep]
        return replace(self, **changes)  # type: ignore[arg-type]


def window_mask(t_s: np.ndarray, start_s: float | None, end_s: float | None) -> np.ndarray:
    """Which samples of ``t_s`` lie in ``start_s <= t <= end_s`` (either end open when None):
    the one rule of a window, for a series and a log alike.

    Raises:
        ParameterError: ``start_s >= end_s``, or fewer than 2 samples inside.
    """
    lo = -np.inf if start_s is None else float(start_s)
    hi = np.inf if end_s is None else float(end_s)
    if not lo < hi:
        raise ParameterError("window", f"{start_s}:{end_s}", "start < end", "s")
    keep = (t_s >= lo) & (t_s <= hi)
    if int(np.count_nonzero(keep)) < 2:
        raise ParameterError(
            "window",
            f"{start_s}:{end_s}",
            f"at least 2 samples inside the record [{float(t_s[0]):g}, {float(t_s[-1]):g}]",
            "s",
        )
    return keep


def _frozen(values: np.ndarray) -> np.ndarray:
    arr = np.array(values, dtype=np.float64)  # a copy: the caller's array stays writeable
    arr.flags.writeable = False
    return arr


def _check_finite(field: str, arr: np.ndarray, unit: str) -> None:
    bad = ~np.isfinite(arr)
    if np.any(bad):
        i = int(np.argmax(bad))
        raise ParameterError(f"{field}[{i}]", float(arr[i]), "a finite number", unit)
