"""One live stream: the online filter of its model, its counts, its subscribers, its advice.

Everything here runs in the API process's event loop (the routes are ``async``): a batch is
a few hundred microseconds of filtering, so no thread or lock is needed, and each event
reaches every subscriber's queue in order. The stream starts at its first batch on a
provisional filter (one Riccati equation, made here); the one long step, the full design
from the first ``FIRST_SAMPLES`` samples, runs on the designer's thread (:mod:`.design`)
while the batches go on through the provisional filter, and the stream moves onto it at the
first batch after it is ready (``refined_from_s``: the first sample it estimated; the
``design`` event). So no sample waits for a design. A subscriber that falls behind by more
than ``QUEUE_EVENTS`` events loses the oldest ones, counted (``dropped_events``): a slow
viewer never holds up the stream or the server's memory.
"""

from __future__ import annotations

import asyncio
import contextlib
import time
import uuid
from concurrent.futures import Future
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from simcore.estimate import EstimateOptions
from simcore.estimate.online import OnlineBatch, OnlineFilter, OnlineState, carry_state, step
from simcore.results.measured import MeasuredSeries
from simcore.spec.drillstring import DrillString
from simcore.units import RAD_S_PER_RPM, Unit

from .body import Batch
from .design import Designer

QUEUE_EVENTS = 1000
# the full design reads noise levels and the random walk's time off the first samples
FIRST_SAMPLES = 32
# samples kept for it at most: a design that fails on every one of them is not tried again
DESIGN_SAMPLES_KEPT = 8 * FIRST_SAMPLES


@dataclass
class Counts:
    """Every sample accounted for: ``received = used + repeated + late + incomplete +
    waiting`` (``waiting``: held while no filter could be made of them, used once one is)."""

    received: int = 0
    used: int = 0
    repeated: int = 0
    out_of_order: int = 0  # steps backwards inside a batch (sorted, then used)
    late: int = 0  # at or before a sample already used: a filter does not go back
    incomplete: int = 0
    missing: int = 0  # grid samples that never came (predicted without a measurement)
    batches: int = 0

    def to_dict(self, waiting: int) -> dict[str, int]:
        return {**self.__dict__, "waiting": waiting}


@dataclass
class Stream:
    """A stream's live state (mutable: it is the process's, one per open stream)."""

    model_name: str | None
    string: DrillString
    sample_hz: float
    units: dict[str, Unit]
    options: EstimateOptions
    window_s: float
    formation: str | None
    string_for_advice: str | None
    wob_n: float
    id: str = field(default_factory=lambda: uuid.uuid4().hex[:16])
    opened_at: float = field(default_factory=time.time)
    counts: Counts = field(default_factory=Counts)
    filt: OnlineFilter | None = None
    state: OnlineState | None = None
    pending: list[Batch] = field(default_factory=list)
    pending_arrival: list[float] = field(default_factory=list)
    subscribers: list[asyncio.Queue[dict[str, Any]]] = field(default_factory=list)
    dropped_events: int = 0
    recommendation: dict[str, Any] | None = None  # service.recommend's, read at the opening
    advice: dict[str, Any] | None = None
    top_speed_now_rad_s: float | None = None
    last_severity: dict[str, Any] | None = None
    archive: Any = None  # .archive.StreamArchive while it is written
    archive_path: Path | None = None  # the finished archive
    run_id: str | None = None  # its run row, once recorded
    closed: bool = False
    designer: Designer | None = None  # the registry's, set when the stream is added
    design: Future[Any] | None = None  # the full design, while the designer works on it
    design_error: str | None = None
    refined_from_s: float | None = None  # the first sample the full design estimated
    # the batches run on the provisional filter, the full design's samples
    first_batches: list[Batch] = field(default_factory=list)
    failed_at: int = 0  # samples the full design had when it failed: tried again with more

    @property
    def waiting(self) -> int:
        return sum(len(b.t_s) for b in self.pending)

    @property
    def first_kept(self) -> int:
        return sum(len(b.t_s) for b in self.first_batches)

    def view(self) -> dict[str, Any]:
        return {
            "id": self.id,
            "model": self.model_name,
            "string_name": self.string.name,
            "sample_hz": self.sample_hz,
            "units": {k: u.name for k, u in self.units.items()},
            "formation": self.formation,
            "string": self.string_for_advice,
            "severity_window_s": self.window_s,
            "band_sigma": self.options.band_sigma,
            "stick_threshold_rad_s": self.filt.threshold_rad_s if self.filt else None,
            "designing": self.design is not None and not self.design.done(),
            "design": None
            if self.filt is None
            else ("full" if self.refined_from_s is not None else "provisional"),
            "refined_from_s": self.refined_from_s,
            "design_error": self.design_error,
            "counts": self.counts.to_dict(self.waiting),
            "subscribers": len(self.subscribers),
            "dropped_events": self.dropped_events,
            "advice": self.advice,
            "severity": self.last_severity,
            "archive": self.archive_path.name
            if self.archive_path
            else (self.archive.path.name if self.archive is not None else None),
            "closed": self.closed,
            "run_id": self.run_id,
        }

    def publish(self, kind: str, data: dict[str, Any]) -> None:
        event = {"event": kind, "data": data}
        for q in self.subscribers:
            if q.full():
                q.get_nowait()
                self.dropped_events += 1
            q.put_nowait(event)

    def subscribe(self) -> asyncio.Queue[dict[str, Any]]:
        q: asyncio.Queue[dict[str, Any]] = asyncio.Queue(QUEUE_EVENTS)
        self.subscribers.append(q)
        if self.advice is not None:
            q.put_nowait({"event": "advice", "data": self.advice})
        return q

    def unsubscribe(self, q: asyncio.Queue[dict[str, Any]]) -> None:
        if q in self.subscribers:
            self.subscribers.remove(q)

    def accept(self, batch: Batch, arrived_s: float) -> dict[str, int]:
        """Count a tidied batch and run what can run through the filter; publish the
        estimate and the events. Returns the batch's counts."""
        c = self.counts
        c.batches += 1
        c.received += batch.rows
        c.repeated += batch.repeated
        c.out_of_order += batch.out_of_order
        c.incomplete += batch.incomplete
        before = (c.used, c.late, c.missing)
        if len(batch.t_s):
            self.pending.append(batch)
            self.pending_arrival.append(arrived_s)
        if self.design is not None and self.design.done():
            self._refined(self.design)
        if self.filt is None:
            self._open()
        if self.filt is not None:
            self._run_pending()
        self._start_design()
        return {
            "rows": batch.rows,
            "used": c.used - before[0],
            "repeated": batch.repeated,
            "out_of_order": batch.out_of_order,
            "late": c.late - before[1],
            "incomplete": batch.incomplete,
            "missing": c.missing - before[2],
            "waiting": self.waiting,
        }

    def _run_pending(self) -> None:
        for b, at in zip(self.pending, self.pending_arrival, strict=True):
            self._run(b, at)
            if self.refined_from_s is None and self.first_kept < DESIGN_SAMPLES_KEPT:
                self.first_batches.append(b)
        self.pending, self.pending_arrival = [], []

    def _open(self) -> None:
        """The provisional filter from the samples waiting (the first batch, or every batch
        since one could not make it), in the loop: under a millisecond."""
        if not self.pending or self.closed or self.designer is None:
            return
        try:
            self.filt, self.state = self.designer.provisional(
                self.string, self.sample_hz, self._first(self.pending), self.options,
                self.window_s)  # fmt: skip
        except Exception as exc:  # a numerical failure on these samples: held, tried with more
            self.design_error = str(exc)
            self.publish("error", {"detail": f"the filter could not start: {exc}; tried "
                                   "again at the next batch"})  # fmt: skip
            return
        self.design_error = None
        data = {"design": "provisional", "stick_threshold_rad_s": self.filt.threshold_rad_s,
                "bit_torque_time_s": self.filt.design.t_bt}  # fmt: skip
        if self.archive is not None:
            self.archive.add_design(self.filt.t0_s, data)
        self.publish("started", {"t0_s": self.filt.t0_s, **data})

    def _first(self, batches: list[Batch]) -> MeasuredSeries:
        """The samples of ``batches`` tidied (ascending, each time once), from the stream's
        first sample on: a design's first record."""
        t = np.concatenate([b.t_s for b in batches])
        order = np.argsort(t, kind="stable")
        t = t[order]
        keep = np.concatenate([[True], np.diff(t) > 0])
        if self.filt is not None:
            keep &= t >= self.filt.t0_s
        w = np.concatenate([b.top_speed_rad_s for b in batches])[order][keep]
        tq = np.concatenate([b.surface_torque_nm for b in batches])[order][keep]
        return MeasuredSeries(t_s=t[keep], top_speed_rad_s=w, surface_torque_nm=tq)

    def _start_design(self) -> None:
        """The full design on the designer's thread once the provisional filter has run
        ``FIRST_SAMPLES`` samples (``FIRST_SAMPLES`` more after a failed one)."""
        if (self.design is not None or self.closed or self.designer is None
                or self.filt is None or self.refined_from_s is not None):  # fmt: skip
            return
        first = self._first(self.first_batches)
        if len(first.t_s) < self.failed_at + FIRST_SAMPLES:
            return
        fut = self.designer.submit(self.string, self.sample_hz, first, self.options,
                                   self.window_s)  # fmt: skip
        self.design = fut
        loop = asyncio.get_running_loop()

        def done(f: Future[Any]) -> None:
            with contextlib.suppress(RuntimeError):  # that loop is gone: the next batch takes it
                loop.call_soon_threadsafe(self._refined, f)

        fut.add_done_callback(done)

    def _refined(self, fut: Future[Any]) -> None:
        """Take a finished full design (once: from the loop's callback or the next batch):
        the stream goes on with it from the next sample."""
        if self.design is not fut:
            return
        self.design = None
        exc = fut.exception()
        if exc is not None:  # a bad first record (ParameterError) or a numerical failure
            self.design_error = str(exc)
            self.failed_at = len(self._first(self.first_batches).t_s)
            self.publish("error", {"detail": f"the filter's full design failed: {exc}; the "
                                   f"provisional filter goes on, the design is tried again "
                                   f"with {FIRST_SAMPLES} samples more"})  # fmt: skip
            return
        if self.closed or self.filt is None or self.state is None:
            return
        new, _ = fut.result()
        self.state = carry_state(self.filt, self.state, new)
        self.filt, self.design_error, self.first_batches = new, None, []
        self.refined_from_s = new.t0_s + self.state.k_next * new.dt_s
        data = {"design": "full", "stick_threshold_rad_s": new.threshold_rad_s,
                "bit_torque_time_s": new.design.t_bt}  # fmt: skip
        if self.archive is not None:
            self.archive.add_design(self.refined_from_s, data)
        self.publish("design", {"from_s": self.refined_from_s, **data})

    async def settle(self) -> None:
        """Wait for a full design under way and move the stream onto it."""
        fut = self.design
        if fut is not None:
            with contextlib.suppress(Exception):  # its failure is _refined's to report
                await asyncio.wrap_future(fut)
            self._refined(fut)

    def _run(self, b: Batch, arrived_s: float) -> None:
        assert self.filt is not None and self.state is not None
        self.state, out = step(self.filt, self.state, b.t_s, b.top_speed_rad_s,
                               b.surface_torque_nm)  # fmt: skip
        c = self.counts
        c.used += len(out.t_s)
        c.late += out.late
        c.missing += out.missing
        if self.archive is not None:
            self.archive.add(b, out)
        if len(out.t_s):
            self.top_speed_now_rad_s = float(np.mean(b.top_speed_rad_s))
            self.publish("estimate", self._estimate_event(b, out, arrived_s))
        for e in out.events:
            kind = "stick_onset" if e.kind == "onset" else "stick_end"
            self.publish(kind, e.to_dict())
            if e.kind == "onset" and self.recommendation is not None:
                self.advise()  # the change from the speed the stick-slip came at
                assert self.advice is not None
                self.publish("advice", self.advice)
        if out.ssi is not None:
            self.last_severity = {
                "t_s": float(out.t_s[-1]) if len(out.t_s) else None,
                "ssi": out.ssi,
                "stick_fraction": out.stick_fraction,
                "window_s": self.window_s,
            }
            self.publish("severity", self.last_severity)

    def _estimate_event(self, b: Batch, out: OnlineBatch, arrived_s: float) -> dict[str, Any]:
        idx = np.searchsorted(b.t_s, out.t_s)
        idx = np.clip(idx, 0, len(b.t_s) - 1)
        return {
            "t_s": out.t_s.tolist(),
            "bit_speed_rad_s": out.values["bit_speed"].tolist(),
            "bit_speed_std_rad_s": out.std["bit_speed"],
            "bit_torque_nm": out.values["bit_torque"].tolist(),
            "top_speed_rad_s": b.top_speed_rad_s[idx].tolist(),
            "surface_torque_nm": b.surface_torque_nm[idx].tolist(),
            "received_at_s": arrived_s,
            "sent_at_s": time.time(),
        }

    def advise(self) -> None:
        """The advice from the stored recommendation, as a change from the stream's surface
        speed now (the last batch's mean top speed) and its WOB (declared at the opening)."""
        rec = self.recommendation
        if rec is None:
            return
        speed = rec.get("speed_rad_s")
        now = self.top_speed_now_rad_s
        change = None if speed is None or now is None else speed - now
        self.advice = {
            "formation": rec["formation"],
            "string_name": rec["string_name"],
            "strategy": rec["strategy"],
            "speed_rpm": None if speed is None else speed / RAD_S_PER_RPM,
            "torque_nm": rec.get("torque_nm"),
            "wob_kn": rec["wob_n"] / 1e3,
            "change_speed_rpm": None if change is None else change / RAD_S_PER_RPM,
            "change_wob_kn": (rec["wob_n"] - self.wob_n) / 1e3,
            "current_speed_rpm": None if now is None else now / RAD_S_PER_RPM,
            "current_wob_kn": self.wob_n / 1e3,
            "basis": rec["basis"],
        }
