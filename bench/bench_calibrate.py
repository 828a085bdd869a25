"""Cost of a calibration on 4 s of 1 kHz data, serial against parallel, and how
well a model calibrated on one window predicts another operating point.

The measurement is the synthetic lab rig of the tests (``simcore/studies/lab_rig.py``: noise
1 % of range, a 40 Hz sensor filter), surface signals only, so the friction goes through the search (differential evolution
then least squares; ``ki`` comes from the drive's law, no simulation): the case where the
simulations are the cost. Parallel is a process pool's ``map`` handed to simcore. Times are
wall-clock medians of repeats (the machine is shared). Lines starting with ``#`` are notes.
"""

from __future__ import annotations

import os
import statistics
import time
from concurrent.futures import ProcessPoolExecutor

from simcore.studies.calibrate import CalibrationOptions, calibrate, figures_dict
from simcore.studies.calibrate_params import apply
from simcore.studies.lab_rig import TRUE, measure, rig_case

WINDOW = (6.0, 10.0)
FIT = ["mu_s", "mu_c", "ki"]  # the friction by search, ki by the drive's law
GUESS = {"mu_s": 0.65, "mu_c": 0.6, "ki": 1.5}
OPTIONS = CalibrationOptions(popsize=8, maxiter=10, local_nfev=10)
REPEATS = 2


def timed(fn) -> tuple[float, object]:
    times, out = [], None
    for _ in range(REPEATS):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times), out


def main() -> None:
    measured = measure(rig_case(), WINDOW, surface_only=True)
    template = apply(rig_case(), GUESS)
    print(f"# {len(measured.t_s)} samples ({measured.duration_s:g} s at 1 kHz), surface only, "
          f"fit {FIT}; {os.cpu_count()} CPUs")  # fmt: skip
    serial_s, cal = timed(lambda: calibrate(template, measured, fit=FIT, options=OPTIONS))
    workers = max(2, min(4, os.cpu_count() or 2))
    with ProcessPoolExecutor(workers) as pool:
        pool_map = pool.map
        calibrate(template, measured, fit=FIT, options=OPTIONS, map_fn=pool_map)  # warm workers
        parallel_s, par = timed(
            lambda: calibrate(template, measured, fit=FIT, options=OPTIONS, map_fn=pool_map)
        )
    print(f"calibration serial      {serial_s:8.2f} s  ({cal.evaluations} simulations)")
    print(f"calibration {workers} processes {parallel_s:8.2f} s  speed-up {serial_s / parallel_s:.2f}x"
          f" (same values: {par.values == cal.values})")  # fmt: skip
    for f in cal.fitted:
        err = 100 * (f.value / TRUE[f.name] - 1)
        print(f"fitted {f.name:6s} {f.value:.4f} +- {f.std:.4f} (true {TRUE[f.name]:g}, "
              f"error {err:+.2f} %)")  # fmt: skip
    # prediction at other operating points (speed set point, WOB) with the fitted model,
    # against that point's synthetic measurement; the first guess (the template) beside it
    threshold = OPTIONS.stick_threshold_rad_s
    for speed, wob in ((1.2, 500.0), (1.5, 560.0), (1.8, 450.0), (1.0, 600.0)):
        other = rig_case(speed_rad_s=speed, wob_n=wob, duration_s=20.0)
        m = figures_dict(measure(other, (16.0, 20.0)), threshold)
        for label, values in (("fitted", cal.values), ("guess ", GUESS)):
            p = figures_dict(measure(apply(other, values), (16.0, 20.0), noise=0.0), threshold)
            print(f"predict {label} speed {speed:g} rad/s, WOB {wob:g} N: "
                  + "; ".join(_compare(key, p[key], m[key]) for key in PREDICTED))  # fmt: skip


PREDICTED = ("period_s", "stick_fraction", "bit_speed_mean_rad_s", "bit_speed_max_rad_s")


def _compare(key: str, predicted: float | None, measured: float | None) -> str:
    def v(x: float | None) -> str:
        return "none (smooth)" if x is None else f"{x:.3f}"

    if predicted is None or measured is None or not measured:
        return f"{key} {v(predicted)} vs {v(measured)}"
    return f"{key} {v(predicted)} vs {v(measured)} ({100 * (predicted / measured - 1):+.1f} %)"


if __name__ == "__main__":
    main()
