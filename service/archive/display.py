"""A record faster than a viewer plots, as the viewer is handed it: bins with an envelope.

Lichtblick raises "High frequency topics detected" for any topic whose messages come
faster than 60 Hz, counted as ``(n - 1) / (last - first log time)`` over the topic's
messages (``isTopicHighFrequency`` and ``calculateStaticItemFrequency`` in
``packages/suite-base/src/players/utils/`` and ``util/``, ``FREQUENCY_LIMIT = 60``; log
schemas such as ``foxglove.Log`` are exempt). A 1 kHz rig record on one topic passes it 16
times over. So an archive meant for the viewer carries such a record in bins of
``1 / DISPLAY_HZ`` s: each bin's mean, where its first sample is, and the bin's lowest and
highest value (an envelope), so a stop shorter than a bin still shows as the envelope's low
edge reaching zero, and a spike as its high edge. The full-rate record stays where it is
read from (the job's stored measurement, the user's file) and the figures are computed
from it, not from the bins.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

VIEWER_LIMIT_HZ = 60.0  # Lichtblick's FREQUENCY_LIMIT: a topic above it raises the alert
DISPLAY_HZ = 50.0  # the bins' rate: under the limit with room for a record's jitter
METADATA_NAME = "stickslip.display"
EXEMPT_SCHEMAS = frozenset({"foxglove.Log"})  # the viewer counts no log topic's rate
# units written in more than one word (the envelope's names go before the unit)
_UNITS = ("rad_s2", "rad_s", "m_per_h")


@dataclass(frozen=True)
class Bins:
    """Consecutive samples grouped by ``1 / display_hz`` s of time: ``starts[k]`` is the
    index of bin ``k``'s first sample (the bins cover every sample, in order)."""

    starts: np.ndarray
    n: int
    record_hz: float
    display_hz: float

    @property
    def counts(self) -> np.ndarray:
        return np.diff(np.append(self.starts, self.n))

    def first(self, x: np.ndarray) -> np.ndarray:
        return np.asarray(x)[self.starts]

    def mean(self, x: np.ndarray) -> np.ndarray:
        """Each bin's mean of its finite values (NaN for a bin with none)."""
        x = np.asarray(x, dtype=np.float64)
        finite = np.isfinite(x)
        sums = np.add.reduceat(np.where(finite, x, 0.0), self.starts, axis=0)
        counts = np.add.reduceat(finite.astype(np.int64), self.starts, axis=0)
        with np.errstate(invalid="ignore", divide="ignore"):
            return np.where(counts > 0, sums / np.maximum(counts, 1), np.nan)

    def low(self, x: np.ndarray) -> np.ndarray:
        """Each bin's lowest finite value (NaN for a bin with none)."""
        return np.fmin.reduceat(np.asarray(x, dtype=np.float64), self.starts, axis=0)

    def high(self, x: np.ndarray) -> np.ndarray:
        """Each bin's highest finite value (NaN for a bin with none)."""
        return np.fmax.reduceat(np.asarray(x, dtype=np.float64), self.starts, axis=0)

    def metadata(self, **where: str) -> dict[str, str]:
        """The ``stickslip.display`` metadata record: rates, the bins' rule, and ``where``
        (what is where, e.g. ``full_rate=...``), every value a string."""
        return {
            "record_hz": f"{self.record_hz:.6g}",
            "display_hz": f"{self.display_hz:.6g}",
            "bin_s": f"{1.0 / self.display_hz:.6g}",
            "bins": str(len(self.starts)),
            "rule": "each bin: the mean of its samples at its first sample's time; its lowest"
            " and highest sample as the envelope (the *_min_* and *_max_* fields)",
            "viewer_limit_hz": f"{VIEWER_LIMIT_HZ:g}",
            **where,
        }


def record_rate_hz(t_s: np.ndarray) -> float:
    """Samples per second as the viewer counts a topic's: ``(n - 1) / span`` (0 for fewer
    than two samples or no span)."""
    t = np.asarray(t_s, dtype=np.float64)
    span = float(t[-1] - t[0]) if len(t) >= 2 else 0.0
    return (len(t) - 1) / span if span > 0 else 0.0


def alerts(rate_hz: float, schema_name: str = "") -> bool:
    """Whether the viewer raises its alert for a topic at ``rate_hz`` of that schema."""
    return schema_name not in EXEMPT_SCHEMAS and rate_hz > VIEWER_LIMIT_HZ


def binned(rate_hz: float, display_hz: float = DISPLAY_HZ) -> bool:
    """Whether a record at ``rate_hz`` is shown in bins (a record logged at the bins' own
    rate, its times rounded in a file, is not)."""
    return rate_hz > display_hz * (1.0 + 1e-6)


def display_bins(t_s: np.ndarray, *, display_hz: float = DISPLAY_HZ) -> Bins | None:
    """The bins of ``t_s`` (sorted), or None when it is no faster than ``display_hz`` (it
    is shown as it is)."""
    t = np.asarray(t_s, dtype=np.float64)
    rate = record_rate_hz(t)
    if not binned(rate, display_hz):
        return None
    k = np.floor((t - t[0]) * display_hz + 1e-9).astype(np.int64)
    starts = np.flatnonzero(np.diff(k, prepend=k[0] - 1) != 0)
    return Bins(starts=starts, n=len(t), record_hz=rate, display_hz=display_hz)


def envelope_name(column: str) -> tuple[str, str]:
    """The envelope's field names of a column whose name ends in its unit:
    ``bit_speed_rpm`` -> ``bit_speed_min_rpm``, ``bit_speed_max_rpm``."""
    unit = next((u for u in _UNITS if column.endswith(f"_{u}")), None)
    if unit is None:
        stem, unit = column.rsplit("_", 1)
    else:
        stem = column[: -len(unit) - 1]
    return f"{stem}_min_{unit}", f"{stem}_max_{unit}"
