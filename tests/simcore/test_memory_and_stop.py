"""Working memory that does not grow with the chain's length times a look-ahead grid, and
the stop flag the compiled loop reads (simulate(..., stop=))."""

from __future__ import annotations

import threading
import time
import tracemalloc

import numpy as np

from simcore import (
    ConstantTorqueDrive,
    OutputOptions,
    SimulationCase,
    SpeedControlledDrive,
    Status,
    simulate,
)
from simcore.spec.drillstring import Bit
from simcore.spec.geometry import Section, from_geometry, from_sections
from simcore.spec.presets import wang2023_base


def long_chain_case(n_pipe: int, duration_s: float) -> SimulationCase:
    """Table 1's drive and bit on a 1000 m pipe of ``n_pipe`` elements and 200 m of collars."""
    string = from_geometry(
        pipe=Section(1000.0, 0.127, 0.1086, n_elements=n_pipe, label="pipe"),
        collar=Section(200.0, 0.2, 0.07, n_elements=2, label="collar"),
        drive_inertia_kg_m2=930.0,
        bit_inertia_kg_m2=471.97,
        bit=Bit(0.155, 50.0),
        drive_damping_nms_per_rad=425.0,
    )
    return SimulationCase(
        string, wang2023_base(), ConstantTorqueDrive(9400.0), 97_347.0, duration_s
    )


def test_a_stuck_end_look_ahead_keeps_memory_small() -> None:
    """A run ending stuck is followed on in closed form (simcore.physics.lookahead). The
    torque grid of up to 400,000 points used to be evaluated at once: a (points x states)
    complex matrix, 0.8 GB at 60 elements. In chunks it takes a few megabytes."""
    case = long_chain_case(60, 0.001)  # ends stuck: the look-ahead runs
    simulate(long_chain_case(2, 0.001), output=OutputOptions(sample_hz=0))  # compile/load
    tracemalloc.start()
    try:
        result = simulate(case, output=OutputOptions(sample_hz=0))
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    assert result.status is Status.SUCCESS
    assert peak < 60e6, f"peak {peak / 1e6:.0f} MB"


def test_stop_flag_ends_a_compiled_run_early() -> None:
    case = long_chain_case(40, 600.0)  # minutes of work if nobody stops it
    simulate(long_chain_case(2, 0.001), output=OutputOptions(sample_hz=0))
    flag = np.zeros(1, dtype=np.int8)
    timer = threading.Timer(0.3, flag.__setitem__, (0, 1))
    started = time.monotonic()
    timer.start()
    result = simulate(case, output=OutputOptions(sample_hz=0), stop=flag, method="kernel")
    elapsed = time.monotonic() - started
    assert result.status is Status.STOPPED and "stopped by request" in result.message
    assert 0.3 <= elapsed < 1.3


def field_case(n: int, duration_s: float) -> SimulationCase:
    """A field chain: 4,800 m of 5-in pipe, 200 m of collars, PI speed control."""
    string = from_sections(
        sections=[
            Section(4800.0, 0.127, 0.1086, n - 2 - n // 10, label="pipe"),
            Section(200.0, 0.1651, 0.0714, n // 10, label="collar"),
        ],
        drive_inertia_kg_m2=930.0,
        bit_inertia_kg_m2=100.0,
        bit=Bit(0.10795, 50.0),
        drive_damping_nms_per_rad=425.0,
    )
    drive = SpeedControlledDrive.from_rpm(100.0)
    return SimulationCase(string, wang2023_base(), drive, 80_000.0, duration_s)


def test_stop_flag_ends_an_implicit_run_early() -> None:
    """The implicit path (chosen automatically for a long, stiff string) reads the same
    flag: 1,000 elements over an hour simulated, some 20 s of work, stopped within 1 s."""
    case = field_case(1000, 3600.0)
    simulate(field_case(12, 0.01), output=OutputOptions(sample_hz=0), method="implicit")
    flag = np.zeros(1, dtype=np.int8)
    timer = threading.Timer(0.3, flag.__setitem__, (0, 1))
    started = time.monotonic()
    timer.start()
    result = simulate(case, output=OutputOptions(sample_hz=0), stop=flag)
    elapsed = time.monotonic() - started
    assert result.solver.method == "implicit"
    assert result.status is Status.STOPPED and "stopped by request" in result.message
    assert 0.3 <= elapsed < 1.3
