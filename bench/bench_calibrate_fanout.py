"""A calibration job fanned out over workers, against serial ``calibrate()``.

The measurement and the fit are :mod:`bench.bench_calibrate`'s (the synthetic lab rig, 4 s
at 1 kHz, surface signals only: the friction by differential evolution then least squares,
``ki`` by the drive's law), sent as a job spec (the CSV in base64, as ``POST
/v1/calibrations`` stores it) to the service's own coordinator (``FanOut``: it reads the
measurement, fits the linear stage and keeps the search's books in this process; every
simulation, the best fit's run and its archive's encoding run on the workers) over (a) the
local pool of 2 processes and (b) a real ``dask scheduler`` with 1, then 2, ``dask worker
--nworkers 1 --nthreads 1`` processes on loopback. The baseline is ``calibrate()`` in this
process, serially, measured in the same run beside each executor's runs (the load of a
shared machine drifts). Medians of ``REPEATS``; every job's fitted values, loss and
evaluation count are checked equal to the baseline's.

``coordinator_cpu_s``: the CPU time this process (the API's part) spent per job, every
thread of it (the coordinator, the pool's feeder, the Dask client's event loop); the
workers' CPU is not in it. ``thread_cpu_s``: the coordinator thread's alone, as the job's
``result.execution.coordinator_cpu_s`` reports it.

A lab-rig simulation is short (~15 ms): a generation of 16 runs is 8 chunks of 2, so the
cost of a task (a pickled objective, a round trip, the cancel flag) weighs against the
work more than it does for an optimisation's cells.
"""

from __future__ import annotations

import base64
import io
import os
import statistics
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from bench.bench_calibrate import FIT, GUESS, OPTIONS, WINDOW
from bench.bench_fanout import on_each_executor
from simcore.studies.lab_rig import measure, rig_case

REPEATS = 3
PORT = 8920
MAP = ["time=t:s", "top_speed=top:rad/s", "surface_torque=tq:N.m"]


def job_spec(warmup_s: float = OPTIONS.warmup_s) -> dict[str, Any]:
    """The request of bench_calibrate's fit, as the service stores it."""
    from dataclasses import replace

    from service.schemas.calibrations import CalibrationRequest
    from simcore.spec.model_plain import model_to_dict
    from simcore.studies.calibrate_params import apply

    m = measure(rig_case(), (WINDOW[0] - 1.0, WINDOW[1]), surface_only=True)
    out = io.StringIO()
    table = np.column_stack([m.t_s, m.top_speed_rad_s, m.surface_torque_nm])
    np.savetxt(out, table, delimiter=",", header="t,top,tq", comments="", fmt="%.9g")
    model = model_to_dict(replace(apply(rig_case(), GUESS), duration_s=1.0))
    body = {
        "name": "bench-rig",
        "measurement": {"format": "csv", "map": MAP,
                        "data_base64": base64.b64encode(out.getvalue().encode()).decode()},
        "window": f"{WINDOW[0]:g}:{WINDOW[1]:g}",
        "model": {k: model[k] for k in ("string", "formation", "drive", "wob_n")},
        "fit": FIT, "popsize": OPTIONS.popsize, "maxiter": OPTIONS.maxiter,
        "local_nfev": OPTIONS.local_nfev, "seed": OPTIONS.seed, "warmup_s": warmup_s,
    }  # fmt: skip
    return CalibrationRequest.model_validate(body).model_dump(mode="json", exclude_none=True)


def serial(spec: dict[str, Any]) -> Callable[[], Any]:
    """``calibrate()`` in this process on the job's own measurement and template."""
    from service.jobs.work.calibration import read_window
    from service.schemas.calibrations import CalibrationRequest
    from simcore.spec.model_plain import case_from_model
    from simcore.studies.calibrate import CalibrationOptions, calibrate
    from simcore.units import rpm_to_rad_s

    req = CalibrationRequest.model_validate(spec)
    series = read_window(req)
    template = case_from_model(req.model, 1.0)
    options = CalibrationOptions(
        popsize=req.popsize, maxiter=req.maxiter, local_nfev=req.local_nfev, seed=req.seed,
        warmup_s=req.warmup_s, stick_threshold_rad_s=rpm_to_rad_s(req.stick_threshold_rpm),
    )  # fmt: skip
    return lambda: calibrate(template, series, fit=req.fit, bounds=req.bounds, options=options)


def fanned(executor: Any, spec: dict[str, Any]) -> Callable[[], tuple[Any, float]]:
    from service.jobs.coordinate.fanout import FanOut
    from service.jobs.work.job import JobSpec

    fan = FanOut(executor, Path(tempfile.mkdtemp(prefix="bench-calibrate-")), owns_base=False)

    def run() -> tuple[Any, float]:
        job = JobSpec(job_id=f"bench{time.monotonic_ns()}", kind="calibration", spec=spec,
                      epoch_ns=0)  # fmt: skip
        cpu0 = time.process_time()
        try:
            outcome = fan.submit(job).result()
        finally:
            fan.forget(job.job_id)
        assert outcome.ok, outcome.error
        return outcome, time.process_time() - cpu0

    return run


def same(outcome: Any, cal: Any) -> bool:
    r = outcome.result
    return bool(
        {n: f["value"] for n, f in r["fitted"].items()} == cal.values
        and r["loss"] == cal.loss
        and r["evaluations"] == cal.evaluations
    )


def main(argv: list[str] | None = None) -> None:
    """``--warmup-s S``: simulated time before the window in every run (default 6 s, as
    bench_calibrate): longer runs, the same number of them."""
    import argparse

    parser = argparse.ArgumentParser(prog="python -m bench calibrate_fanout")
    parser.add_argument("--warmup-s", type=float, default=OPTIONS.warmup_s)
    args = parser.parse_args(argv or [])
    spec = job_spec(args.warmup_s)
    baseline = serial(spec)
    cal = baseline()  # compile/load the kernel here first
    print(f"# calibration: fit {FIT}, popsize {OPTIONS.popsize}, maxiter {OPTIONS.maxiter},"
          f" local_nfev {OPTIONS.local_nfev}, warm-up {args.warmup_s:g} s:"
          f" {cal.evaluations} simulations; median of {REPEATS}; {os.cpu_count()} CPUs")  # fmt: skip
    print(f"# load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores", flush=True)
    walls: dict[str, float] = {}

    def measure_on(label: str, executor: Any) -> None:
        run = fanned(executor, spec)
        run()  # warm: the workers import and load the kernel
        fan, base, cpu, thread = [], [], [], []
        for _ in range(REPEATS):
            t0 = time.perf_counter()
            outcome, used = run()
            fan.append(time.perf_counter() - t0)
            cpu.append(used)
            thread.append(outcome.result["execution"]["coordinator_cpu_s"])
            assert same(outcome, cal), label
            t0 = time.perf_counter()
            assert baseline().values == cal.values
            base.append(time.perf_counter() - t0)
        wall, beside = statistics.median(fan), statistics.median(base)
        walls[label] = wall
        execution = outcome.result["execution"]
        print(f"calibration_s {label} {wall:.2f} baseline_beside {beside:.2f}"
              f" ratio_vs_baseline {beside / wall:.2f} tasks {execution['tasks']}"
              f" coordinator_cpu_s {statistics.median(cpu):.3f}"
              f" thread_cpu_s {statistics.median(thread):.3f} same_values True",
              flush=True)  # fmt: skip

    on_each_executor(measure_on, PORT)
    print(f"# load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    print(f"ratio dask_2_worker_vs_1_worker {walls['dask_1_worker'] / walls['dask_2_worker']:.2f}")


if __name__ == "__main__":
    import sys

    main(sys.argv[1:])
