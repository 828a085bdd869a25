"""A measured log as it comes: missing values, repeated and out-of-order times, gaps.

A reader hands :func:`tidy_log` the rows it read (times and signals in SI, every null of the
file already NaN) and gets a :class:`MeasuredLog`:

* rows without a time are dropped (they cannot be placed), counted;
* rows are sorted by time (a stable sort: rows of one time keep their file order), and the
  steps backwards in the file counted (``out_of_order``);
* a time read more than once is kept once: per signal, **the first value read for it that
  is not missing** (a repeated row is most often a logger writing the same sample twice, or
  a second write that fills a null; averaging would invent a value no sensor gave), the
  extra rows counted (``repeated_timestamps``);
* a step longer than ``GAP_FACTOR`` times the log's own step (the median step) is a gap:
  nothing is interpolated across it, and every figure computed from the log is computed on
  the stretches between gaps (:meth:`MeasuredLog.pieces`), never across one.

Missing values stay NaN in the log; a :class:`MeasuredSeries` (what the figures take) is a
stretch without a gap and without a missing value of its stick-slip signals.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass

import numpy as np

from ..errors import ParameterError
from .measured import MAP_SIGNALS, SIGNALS, MeasuredSeries, window_mask

GAP_FACTOR = 1.5  # a step above 1.5 nominal steps: at least one sample is not there


@dataclass(frozen=True)
class Quality:
    """What reading a log found and did (each count in rows of the file).

    Attributes:
        rows_read: data rows in the file (a table's rows, a matrix's, an MCAP topic's).
        rows_without_time: rows dropped for a missing time.
        missing: per signal, the rows where it is missing (a null sentinel, an empty cell,
            NaN) after repeated times are merged.
        repeated_timestamps: rows dropped because their time was read before.
        out_of_order: steps backwards in time in the file (the rows are sorted).
        gaps: steps longer than ``GAP_FACTOR`` nominal steps; ``longest_gap_s`` the longest
            such step (time between the two samples around it), ``gap_total_s`` their sum.
        sample_hz: the log's rate, 1 / (median step) [Hz].
        nulls: the values taken for "missing" besides empty cells and NaN (file units).
    """

    rows_read: int
    rows_without_time: int
    missing: dict[str, int]
    repeated_timestamps: int
    out_of_order: int
    gaps: int
    longest_gap_s: float
    gap_total_s: float
    sample_hz: float
    nulls: tuple[float, ...] = ()

    def to_dict(self) -> dict[str, object]:
        out = asdict(self)
        out["nulls"] = list(self.nulls)
        return out


@dataclass(frozen=True)
class MeasuredLog:
    """A measured log in SI: strictly increasing times, signals with NaN where missing.

    Attributes:
        t_s: sample times, finite and strictly increasing [s].
        values: signal name (of :data:`MAP_SIGNALS`) -> values on ``t_s`` [SI], NaN missing.
        gap_after: per sample, True when the step after it is a gap (last: False).
        quality: what reading found (:class:`Quality`).
    """

    t_s: np.ndarray
    values: Mapping[str, np.ndarray]
    gap_after: np.ndarray
    quality: Quality
    source: str = ""

    @property
    def signals(self) -> tuple[str, ...]:
        return tuple(n for n in MAP_SIGNALS if n in self.values)

    def signal(self, name: str) -> np.ndarray | None:
        return self.values.get(name)

    @property
    def step_s(self) -> float:
        return 1.0 / self.quality.sample_hz

    def window(self, start_s: float | None = None, end_s: float | None = None) -> MeasuredLog:
        """The samples with ``start_s <= t <= end_s``; the quality stays the file's.

        Raises:
            ParameterError: fewer than 2 samples in the window.
        """
        keep = window_mask(self.t_s, start_s, end_s)
        gap = self.gap_after[keep].copy()
        gap[-1] = False
        return MeasuredLog(
            t_s=self.t_s[keep],
            values={k: v[keep] for k, v in self.values.items()},
            gap_after=gap,
            quality=self.quality,
            source=self.source,
        )

    def rows(self, first: int, stop: int) -> MeasuredLog:
        """Samples ``[first, stop)`` (at least 2), the quality the file's."""
        gap = self.gap_after[first:stop].copy()
        gap[-1] = False
        return MeasuredLog(
            t_s=self.t_s[first:stop],
            values={k: v[first:stop] for k, v in self.values.items()},
            gap_after=gap,
            quality=self.quality,
            source=self.source,
        )

    def pieces(self, required: Sequence[str] | None = None) -> list[MeasuredSeries]:
        """The stretches without a gap and without a missing value of ``required`` (default:
        every stick-slip signal of the log), as MeasuredSeries of the stick-slip signals
        (at least 2 samples each), in time order."""
        names = [n for n in SIGNALS if n in self.values]
        need = names if required is None else [n for n in required if n in self.values]
        ok = np.ones(len(self.t_s), dtype=bool)
        for n in need:
            ok &= np.isfinite(self.values[n])
        out = []
        for a, b in _runs(ok, self.gap_after):
            if b - a < 2:
                continue
            arrays = {}
            for n in names:
                x = self.values[n][a:b]
                if np.all(np.isfinite(x)):
                    arrays[SIGNALS[n][0]] = x
            if arrays:
                out.append(MeasuredSeries(t_s=self.t_s[a:b], source=self.source, **arrays))
        return out

    def series(self) -> MeasuredSeries:
        """The whole log as one MeasuredSeries (its stick-slip signals).

        Raises:
            ParameterError: the log has a gap or a missing value in one of them (naming the
                first), so no figure can be computed across it as one record.
        """
        for n in (n for n in SIGNALS if n in self.values):
            bad = ~np.isfinite(self.values[n])
            if np.any(bad):
                i = int(np.argmax(bad))
                raise ParameterError(
                    f"{n} in {self.source}",
                    f"{int(np.count_nonzero(bad))} missing values",
                    f"a signal without missing values (the first is at t = "
                    f"{float(self.t_s[i]):g} s; cut it out with a window)",
                )
        if np.any(self.gap_after):
            i = int(np.argmax(self.gap_after))
            raise ParameterError(
                f"time in {self.source}",
                f"{int(np.count_nonzero(self.gap_after))} gaps",
                f"a record without gaps (the first is from t = {float(self.t_s[i]):g} s to "
                f"{float(self.t_s[i + 1]):g} s; cut it out with a window)",
            )
        arrays = {SIGNALS[n][0]: self.values[n] for n in SIGNALS if n in self.values}
        return MeasuredSeries(t_s=self.t_s, source=self.source, **arrays)


def _runs(ok: np.ndarray, gap_after: np.ndarray) -> list[tuple[int, int]]:
    """``[a, b)`` index ranges where ``ok`` holds, cut after every gap."""
    cut = np.zeros(len(ok) + 1, dtype=bool)
    cut[1:-1] = gap_after[:-1]
    out = []
    start = None
    for i in range(len(ok)):
        if start is not None and (cut[i] or not ok[i]):
            out.append((start, i))
            start = None
        if ok[i] and start is None:
            start = i
    if start is not None:
        out.append((start, len(ok)))
    return out


def tidy_log(
    t_s: np.ndarray,
    values: Mapping[str, np.ndarray],
    *,
    source: str = "",
    nulls: Sequence[float] = (),
) -> MeasuredLog:
    """The log of the rows read: times placed, repeats merged, gaps found (module docstring).

    Args:
        t_s: each row's time [s], NaN where the row has none.
        values: signal name -> its value in each row [SI], NaN where missing.
        nulls: the sentinels the reader took for missing (recorded in the quality only).

    Raises:
        ParameterError: an unknown signal, a signal of another length, or fewer than 2 rows
            with a time; a time that is not finite (infinite) names its row.
    """
    t = np.asarray(t_s, dtype=np.float64)
    rows = len(t)
    where = f" in {source}" if source else ""
    for name, x in values.items():
        if name not in MAP_SIGNALS:
            raise ParameterError(f"signals{where}", name, f"one of {list(MAP_SIGNALS)}")
        if np.shape(x) != t.shape:
            raise ParameterError(
                f"{name}{where}", f"{np.shape(x)} rows", f"as many rows as time {t.shape}"
            )
    if np.any(np.isinf(t)):
        i = int(np.argmax(np.isinf(t)))
        raise ParameterError(f"time[row {i + 1}]{where}", float(t[i]), "a finite time", "s")
    timed = ~np.isnan(t)
    order = np.flatnonzero(timed)
    backwards = int(np.count_nonzero(np.diff(t[order]) < 0))
    order = order[np.argsort(t[order], kind="stable")]
    ts = t[order]
    if len(ts) == 0:
        raise ParameterError(f"time{where}", "no row with a time", "at least 2 timed rows")
    first = np.concatenate([[True], np.diff(ts) > 0])
    starts = np.flatnonzero(first)
    out: dict[str, np.ndarray] = {}
    for name, x in values.items():
        xs = np.asarray(x, dtype=np.float64)[order]
        # within each group of one time, the first value that is not missing
        group = np.cumsum(first) - 1
        pick = np.lexsort((np.arange(len(xs)), np.isnan(xs), group))
        out[name] = xs[pick][np.searchsorted(group[pick], np.arange(len(starts)))]
    t_kept = ts[starts]
    if len(t_kept) < 2:
        raise ParameterError(f"time{where}", f"{len(t_kept)} distinct times", "at least 2 samples")
    steps = np.diff(t_kept)
    nominal = float(np.median(steps))
    gap_step = steps > GAP_FACTOR * nominal
    gap_after = np.concatenate([gap_step, [False]])
    quality = Quality(
        rows_read=rows,
        rows_without_time=int(rows - len(order)),
        missing={n: int(np.count_nonzero(np.isnan(v))) for n, v in out.items()},
        repeated_timestamps=int(len(ts) - len(t_kept)),
        out_of_order=backwards,
        gaps=int(np.count_nonzero(gap_step)),
        longest_gap_s=float(steps[gap_step].max()) if gap_step.any() else 0.0,
        gap_total_s=float(steps[gap_step].sum()),
        sample_hz=1.0 / nominal,
        nulls=tuple(float(v) for v in nulls),
    )
    return MeasuredLog(t_s=t_kept, values=out, gap_after=gap_after, quality=quality, source=source)
