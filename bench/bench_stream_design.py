"""What a live stream's opening costs the event loop: ``python -m bench stream_design``.

In one process, medians of ``--repeats`` (default 20), for the drive-case rig at 100 Hz
designed on its first 40 samples:

* the filter's design from scratch (:func:`simcore.estimate.online.open_filter` without a
  plan): what each stream's opening ran in the event loop before the designer;
* the same with the model's plan shared (what the designer's thread runs per stream);
* the provisional filter a stream starts on at its first batch, in the event loop
  (:func:`simcore.estimate.online.provisional_filter` with the plan shared);
* the event loop's own share now: the first batch, which makes the provisional filter, runs
  its 40 samples through it and hands the full design to the designer's thread
  (:meth:`service.streams.stream.Stream.accept`).

The BLAS threads are the process's (``OPENBLAS_NUM_THREADS``, read by OpenBLAS when numpy
is imported, here before ``service`` could default it to 1: set it on the command line).
"""

from __future__ import annotations

import asyncio
import os
import sys
import time
from pathlib import Path

import numpy as np

from simcore import OutputOptions, SimulationCase, simulate
from simcore.estimate import EstimateOptions
from simcore.estimate.online import filter_plan, open_filter, provisional_filter
from simcore.results.figures import measured_from_result
from simcore.results.measured import MeasuredSeries
from simcore.spec.drive import MotorLineDrive

HZ = 100.0


def _median_ms(f, repeats: int) -> float:  # type: ignore[no-untyped-def]
    out = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        f()
        out.append(time.perf_counter() - t0)
    return 1e3 * float(np.median(out))


def main(argv: list[str] | None = None) -> None:
    import argparse

    p = argparse.ArgumentParser(prog="python -m bench stream_design")
    p.add_argument("--repeats", type=int, default=20)
    args = p.parse_args(argv or [])
    blas = os.environ.get("OPENBLAS_NUM_THREADS", "unset (OpenBLAS: one per core)")
    from service.streams.body import Batch  # (numpy is imported by now: its BLAS as it was)
    from service.streams.design import Designer
    from service.streams.stream import Stream

    sys.path.append(str(Path(__file__).resolve().parents[1] / "tests" / "simcore"))
    from drive_cases import STRIBECK, WOB, rig

    case = SimulationCase(rig(), STRIBECK, MotorLineDrive(10.0, 3.0), WOB, 10.0)
    m = measured_from_result(simulate(case, output=OutputOptions(sample_hz=HZ))).window(5, 10)
    first = MeasuredSeries(t_s=m.t_s[:40], top_speed_rad_s=m.top_speed_rad_s[:40],
                           surface_torque_nm=m.surface_torque_nm[:40])  # fmt: skip
    options = EstimateOptions(method="kalman")
    plan = filter_plan(case.string, HZ, 0.0)
    fresh = _median_ms(lambda: open_filter(case.string, HZ, first, options), args.repeats)
    shared = _median_ms(lambda: open_filter(case.string, HZ, first, options, plan=plan),
                        args.repeats)  # fmt: skip
    provisional = _median_ms(lambda: provisional_filter(case.string, HZ, first, options,
                                                        plan=plan), args.repeats)  # fmt: skip
    designer = Designer()
    batch = Batch(first.t_s, np.asarray(first.top_speed_rad_s),
                  np.asarray(first.surface_torque_nm), 40, 0, 0, 0)  # fmt: skip

    async def opening() -> float:
        s = Stream(model_name=None, string=case.string, sample_hz=HZ, units={}, options=options,
                   window_s=10.0, formation=None, string_for_advice=None, wob_n=WOB)  # fmt: skip
        s.designer = designer
        t0 = time.perf_counter()
        s.accept(batch, time.time())
        took = time.perf_counter() - t0
        await s.settle()
        assert s.filt is not None
        return took

    loop_share = 1e3 * float(np.median([asyncio.run(opening()) for _ in range(args.repeats)]))
    designer.close()
    print(f"OPENBLAS_NUM_THREADS {blas}; medians of {args.repeats}")
    print(f"  the design from scratch (in the loop before): {fresh:.2f} ms")
    print(f"  with the model's plan shared (the designer's thread): {shared:.2f} ms"
          f" (x{shared / fresh:.2f} of from scratch)")  # fmt: skip
    print(f"  the provisional filter (in the loop, at the first batch): {provisional:.2f} ms"
          f" (x{provisional / shared:.2f} of the full design)")  # fmt: skip
    print(f"  the event loop's share of an opening now: {loop_share:.3f} ms"
          f" (x{loop_share / fresh:.4f} of the design it used to run)")  # fmt: skip


if __name__ == "__main__":
    main(sys.argv[1:])
