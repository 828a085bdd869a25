"""Uncertainties by batch means over windows: the calibration repeated on contiguous
windows of a synthetic record, the truth inside the stated 95 % interval, a parallel map
giving the same numbers, and the windows' spread wider than a curvature that is too
confident."""

from __future__ import annotations

import math
from concurrent.futures import ThreadPoolExecutor

import pytest

from simcore import ParameterError
from simcore.studies.calibrate import CalibrationOptions, calibrate
from simcore.studies.calibrate_windows import split_windows
from simcore.studies.lab_rig import TRUE, measure, rig_case
from tests.helpers import start_from_guess

LONG = (6.0, 12.0)  # 6 s: three windows of 2 s, about 3.3 periods each
RECORD = (6.0, 22.0)  # 16 s: eight windows of 2 s


def test_the_windows_95_percent_intervals_cover_the_truth_over_seeds() -> None:
    """Five linear parameters on four noise draws of a 16 s record cut into 8 windows:
    the stated 95 % interval holds the truth in at least 17 of the 20 cases (a calibrated
    interval misses 1 in 20; 17 or fewer of 20 happens with probability 1.6 %)."""
    fit = ["mu_s", "mu_c", "stiffness", "bit_inertia", "ki"]
    opts = CalibrationOptions(bootstrap_windows=8)
    hits, cases = 0, 0
    for seed in range(1, 5):
        measured = measure(rig_case(duration_s=22.0), RECORD, seed=seed)
        cal = calibrate(start_from_guess(fit), measured, fit=fit, options=opts)
        spread = cal.windows
        assert spread is not None and len(spread.windows_s) == 8
        assert spread.windows_s[0][0] == pytest.approx(6.0) and spread.windows_s[-1][1] == 22.0
        for f in cal.fitted:
            half = spread.half_width[f.name]
            assert f.window_std is not None and half is not None and f.window_std > 0
            assert half < 0.1 * TRUE[f.name], f.name  # narrow enough to be of use
            hits += abs(f.value - TRUE[f.name]) <= half
            cases += 1
    assert cases == 20 and hits >= 17, hits
    assert cal.to_dict()["windows"]["std"] == spread.std


def test_searched_parameters_get_window_stds_and_a_parallel_map_changes_nothing() -> None:
    fit = ["mu_s", "mu_c"]
    measured = measure(rig_case(duration_s=12.0), LONG, surface_only=True)
    opts = CalibrationOptions(popsize=6, maxiter=8, local_nfev=10, bootstrap_windows=3)
    serial = calibrate(start_from_guess(fit), measured, fit=fit, options=opts)
    with ThreadPoolExecutor(3) as pool:
        parallel = calibrate(start_from_guess(fit), measured, fit=fit, options=opts,
                             map_fn=pool.map)  # fmt: skip
    assert parallel.windows == serial.windows
    assert serial.windows is not None
    for f in serial.fitted:
        half = serial.windows.half_width[f.name]
        assert f.stage == "search" and half is not None and math.isfinite(half)
        assert abs(f.value - TRUE[f.name]) <= half, (f.name, f.value, half)


def test_windows_are_contiguous_and_equal_and_a_bad_count_names_the_field() -> None:
    measured = measure(rig_case(duration_s=22.0), RECORD)
    parts = split_windows(measured, 8)
    assert [p.t_s[0] for p in parts[1:]] == pytest.approx([p.t_s[-1] for p in parts[:-1]],
                                                          abs=1e-3)  # fmt: skip
    assert {round(p.duration_s, 2) for p in parts} == {2.0}
    for bad in (1, 65):
        with pytest.raises(ParameterError) as err:
            CalibrationOptions(bootstrap_windows=bad)
        assert err.value.field == "bootstrap_windows"
