"""Field-scale strings on the implicit path against the explicit kernel, same run.

Cases (all PI speed control, from rest, 50 Hz sampling, rtol 1e-6 / atol 1e-9):

* ``field_N``: the issue's chain, 3,000 m of 5-in pipe and 200 m of 6.5-in collars, an
  8.5-in bit, 100 r/min, 80 kN, 60 s, ``c = 0.2 s k``, N elements in all;
* ``field_1000``: a 5 km string (4,800 m of pipe, 200 m of collars), 1,000 elements;
* ``lab_rig``: a 6 mm rod of four light elements under a stiff speed loop, 40 s;
* ``preset``: ``field_5in_8half`` (four sections, distributed damping) at 30 r/min.

Each line: CPU time of ``simulate`` (median of repeats) on the implicit path and on the
explicit kernel; where the kernel would take minutes it runs a shorter span and its cost
is given per simulated second (``kernel_per_s``), the ratio taken on that. Lines starting
with ``#`` are notes.
"""

from __future__ import annotations

import statistics
import time
from dataclasses import replace

import numpy as np

from simcore import (
    Bit,
    Formation,
    OutputOptions,
    Section,
    SimulationCase,
    SolverOptions,
    SpeedControlledDrive,
    simulate,
)
from simcore.solvers.dispatch import INTEGRATORS, default_method
from simcore.spec.damping import StiffnessProportional
from simcore.spec.geometry import from_sections
from simcore.spec.presets import string_preset, wang2023_base

TARGETS_S = {"field_202": 0.3, "field_1000": 2.0, "lab_rig": 0.5}


def field(n: int, pipe_m: float = 3000.0, duration_s: float = 60.0) -> SimulationCase:
    n_collar = max(1, (n - 2) // 10)
    string = from_sections(
        sections=[
            Section(pipe_m, 0.127, 0.1086, n - 2 - n_collar, label="pipe"),
            Section(200.0, 0.1651, 0.0714, n_collar, label="collar"),
        ],
        drive_inertia_kg_m2=930.0,
        bit_inertia_kg_m2=100.0,
        bit=Bit(0.10795, 50.0),
        drive_damping_nms_per_rad=425.0,
    )
    return SimulationCase(
        string, wang2023_base(), SpeedControlledDrive.from_rpm(100.0), 80_000.0, duration_s
    )


def lab_rig(duration_s: float = 40.0) -> SimulationCase:
    string = from_sections(
        sections=[Section(1.0, 0.006, 0.0, 4, label="rod")],
        drive_inertia_kg_m2=2e-3,
        bit_inertia_kg_m2=0.02,
        bit=Bit(0.05, 1e-4),
        drive_damping_nms_per_rad=1e-4,
        damping=StiffnessProportional(0.002),
    )
    return SimulationCase(
        string,
        Formation("lab", mu_c=0.5, mu_s=0.8, stribeck_gamma_s_per_rad=3.0),
        SpeedControlledDrive(1.0, kp_nms_per_rad=1.0, ki_nm_per_rad=5.0, torque_limit_nm=5.0),
        40.0,
        duration_s,
    )


def cpu(case: SimulationCase, method: str, repeats: int) -> tuple[float, object]:
    simulate(case, method=method)  # warm: compiled code, caches
    times, result = [], None
    for _ in range(repeats):
        c0 = time.process_time()
        result = simulate(case, method=method)
        times.append(time.process_time() - c0)
    return statistics.median(times), result


def line(name: str, case: SimulationCase, kernel_span_s: float | None, repeats: int = 3) -> float:
    """Print one comparison; returns the implicit path's CPU seconds per simulated second."""
    t_new, new = cpu(case, "implicit", repeats)
    if kernel_span_s is None:
        t_old, old = cpu(case, "kernel", 1 if case.string.n_elements > 60 else repeats)
        per_s = t_old / case.duration_s
        kernel = f"kernel_s={t_old:.3f}"
    else:
        t_old, old = cpu(replace(case, duration_s=kernel_span_s), "kernel", 1)
        per_s = t_old / kernel_span_s
        kernel = f"kernel_per_s={per_s:.3f} (over {kernel_span_s:g} s)"
    target = TARGETS_S.get(name)
    verdict = f" target<={target:g}s {'met' if t_new <= target else 'MISSED'}" if target else ""
    print(
        f"{name}: N={case.string.n_elements} T={case.duration_s:g}s implicit_s={t_new:.4f} "
        f"{kernel} speedup={per_s * case.duration_s / t_new:.0f} "
        f"steps={new.solver.steps}/{old.solver.steps} events={len(new.events)}/{len(old.events)} "
        f"regime={new.summary.regime}{verdict}",
        flush=True,
    )
    return t_new / case.duration_s


def bench_field() -> None:
    for n in (5, 12, 22, 52, 102, 202):
        line(f"field_{n}", field(n), None)
    line("field_1000", field(1000, pipe_m=4800.0), 0.5)
    line("lab_rig", lab_rig(), 1.0)


def solver_cpu(case: SimulationCase, output: OutputOptions, repeats: int = 5) -> float:
    """CPU seconds of the implicit integrator alone (no summary, no derived series)."""
    default_method()  # loads the compiled integrators
    run = INTEGRATORS["implicit"]
    run(case, SolverOptions(), output)
    times = []
    for _ in range(repeats):
        c0 = time.process_time()
        run(case, SolverOptions(), output)
        times.append(time.process_time() - c0)
    return statistics.median(times)


def bench_scaling() -> None:
    sizes = (102, 202, 502, 1002)
    rows = {
        "solver": [solver_cpu(field(n), OutputOptions(sample_hz=0.0)) / 60.0 for n in sizes],
        "solver_50Hz": [solver_cpu(field(n), OutputOptions()) / 60.0 for n in sizes],
        "simulate_50Hz": [cpu(field(n), "implicit", 3)[0] / 60.0 for n in sizes],
    }
    for what, per_s in rows.items():
        slope = float(np.polyfit(np.log(sizes), np.log(per_s), 1)[0])
        costs = " ".join(f"N={n}:{c * 1e3:.3f}ms/s" for n, c in zip(sizes, per_s, strict=True))
        print(f"scaling_{what}: {costs} slope={slope:.2f}", flush=True)
    print(
        "# scaling: CPU per simulated second of the implicit path on field_N, fitted "
        "cost ~ N^slope (the target: slope <= 1). solver = the integrator without samples; "
        "_50Hz with the 50 Hz series it keeps; simulate_50Hz adds the derived series and "
        "summary (simcore.results.assemble: O(T N), on the samples' own layout)",
        flush=True,
    )


def bench_preset() -> None:
    case = SimulationCase(
        string_preset("field_5in_8half"),
        wang2023_base(),
        SpeedControlledDrive.from_rpm(30.0),
        80_000.0,
        60.0,
    )
    t, r = cpu(case, "auto", 3)
    print(
        f"preset_field_5in_8half_30rpm: N={case.string.n_elements} auto={r.solver.method} "
        f"cpu_s={t:.3f} steps={r.solver.steps} events={len(r.events)} "
        f"regime={r.summary.regime} damping=({r.case.string.damping})",
        flush=True,
    )


def main() -> None:
    print("# CPU seconds of simulate(), medians of 3 (kernel: 1 run above 60 elements)")
    bench_field()
    bench_scaling()
    bench_preset()


if __name__ == "__main__":
    main()
