"""Streams' filters designed off the event loop, each model's plan computed once.

A filter's full design is CPU work: five Riccati equations and their likelihoods on the
first samples (:func:`simcore.estimate.online.open_filter`), milliseconds alone and hundreds
of them when BLAS threads contend on a loaded machine. Run in the event loop it held every
other stream's batches while it ran (50 streams opening together: p99 1.4 s). It runs here on
one worker thread instead; one thread, because designs of streams opening together gain
nothing from sharing two cores with the loop. No sample waits for it: a stream starts at its
first batch on the provisional filter (one Riccati equation, under a millisecond, made in
the loop: :meth:`Designer.provisional`) and moves onto the full design when it is ready.

What the model and the rate fix alone (:class:`simcore.estimate.online.FilterPlan`: the
chain's discrete model) is kept per string, rate and sensor and shared by every stream of
that model; the rest of the design reads the stream's own first samples (their noise and
scales), so it is each stream's own.
"""

from __future__ import annotations

import threading
from collections import OrderedDict
from concurrent.futures import Future, ThreadPoolExecutor
from typing import Any

import numpy as np

from simcore.estimate import EstimateOptions
from simcore.estimate.online import (
    FilterPlan,
    OnlineFilter,
    OnlineState,
    filter_plan,
    open_filter,
    provisional_filter,
)
from simcore.estimate.online_loop import filter_run
from simcore.results.measured import MeasuredSeries
from simcore.spec.drillstring import DrillString

PLANS_KEPT = 64  # distinct models at once: a plan is a few small matrices

PlanKey = tuple[DrillString, float, float]


def _warm() -> None:
    one = np.ones((1, 1))
    filter_run(one, np.ones((2, 1)), np.ones((1, 2)), np.ones(1), np.ones((1, 2)), one.copy())


class Designer:
    """Designs streams' filters on one worker thread; keeps the plans by model and rate."""

    def __init__(self, plans_kept: int = PLANS_KEPT) -> None:
        self.pool = ThreadPoolExecutor(1, thread_name_prefix="stickslip-stream-design")
        self.plans: OrderedDict[PlanKey, FilterPlan] = OrderedDict()
        self.plans_kept = plans_kept
        self.lock = threading.Lock()
        self.plan_hits = 0
        self.plan_misses = 0
        self.designs = 0
        # the filter's compiled loop loaded (numba's disk cache, or compiled) here, not in
        # the event loop at the first stream's first batch
        self.pool.submit(_warm)

    def plan(self, string: DrillString, sample_hz: float, sensor_s: float) -> FilterPlan:
        key = (string, float(sample_hz), float(sensor_s))
        with self.lock:
            found = self.plans.get(key)
            if found is not None:
                self.plans.move_to_end(key)
                self.plan_hits += 1
                return found
        # outside the lock: two threads may make the same plan, both right
        made = filter_plan(string, sample_hz, sensor_s)
        with self.lock:
            self.plan_misses += 1
            self.plans[key] = made
            while len(self.plans) > self.plans_kept:
                self.plans.popitem(last=False)
        return made

    def _open(self, string: DrillString, sample_hz: float, first: MeasuredSeries,
              options: EstimateOptions, window_s: float) -> tuple[OnlineFilter, OnlineState]:  # fmt: skip
        plan = self.plan(string, sample_hz, options.sensor_time_constant_s)
        out = open_filter(string, sample_hz, first, options, window_s=window_s, plan=plan)
        with self.lock:
            self.designs += 1
        return out

    def provisional(self, string: DrillString, sample_hz: float, first: MeasuredSeries,
                    options: EstimateOptions, window_s: float) -> tuple[OnlineFilter, OnlineState]:  # fmt: skip
        """:func:`provisional_filter` with the model's shared plan, in the caller's thread
        (the loop's: one Riccati equation of the chain's few states)."""
        plan = self.plan(string, sample_hz, options.sensor_time_constant_s)
        return provisional_filter(string, sample_hz, first, options, window_s=window_s, plan=plan)

    def submit(self, string: DrillString, sample_hz: float, first: MeasuredSeries,
               options: EstimateOptions, window_s: float) -> Future[Any]:  # fmt: skip
        """:func:`open_filter` on the worker thread, with the model's shared plan: a future
        of ``(OnlineFilter, OnlineState)``."""
        return self.pool.submit(self._open, string, sample_hz, first, options, window_s)

    def stats(self) -> dict[str, int]:
        with self.lock:
            return {"designs": self.designs, "plans": len(self.plans),
                    "plan_hits": self.plan_hits, "plan_misses": self.plan_misses}  # fmt: skip

    def close(self) -> None:
        self.pool.shutdown(wait=False, cancel_futures=True)
