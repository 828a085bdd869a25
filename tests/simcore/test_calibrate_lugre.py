"""Calibration with the LuGre law (friction with memory): the bristles' fittable rows, their
physical default ranges, the log-scale search and a fit that recovers a known bristle."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from simcore import ParameterError
from simcore.results.figures import measured_from_result
from simcore.results.measured import MeasuredSeries
from simcore.solvers.dispatch import simulate
from simcore.spec.friction_law import Bristles
from simcore.spec.options import OutputOptions, SolverOptions
from simcore.studies.calibrate import CalibrationOptions, calibrate
from simcore.studies.calibrate_loss import Objective, Target
from simcore.studies.calibrate_params import (
    FIRST_BRISTLE_DAMPING_RATIO,
    FIRST_PRESLIDING_RAD,
    FITTABLE,
    PRESLIDING_RAD,
    check_fit,
    default_bounds,
    resolve_bounds,
    with_first_bristles,
)
from simcore.studies.lab_rig import rig_case

LUGRE = SolverOptions(friction="lugre")
WINDOW = (6.0, 10.0)


def bristled(stiffness_per_rad: float = 40.0, damping_s_per_rad: float = 0.01):  # noqa: ANN201
    case = rig_case()
    b = Bristles(stiffness_per_rad=stiffness_per_rad, damping_s_per_rad=damping_s_per_rad)
    return replace(case, formation=replace(case.formation, bristles=b))


def test_the_bristles_default_ranges_are_the_presliding_angle_and_damping_ratio() -> None:
    """sigma0: break-away presliding angles mu_s / sigma0 from 1e-4 to 1e-1 rad; sigma1:
    damping ratio 0 to 2 of the bristle spring R W sigma0 on the bit's inertia."""
    case = bristled()
    mu_s = case.formation.mu_s
    lo, hi = default_bounds("bristle_stiffness", case)
    assert (mu_s / lo, mu_s / hi) == pytest.approx((PRESLIDING_RAD[1], PRESLIDING_RAD[0]))
    rw, j_bit = case.string.bit.radius_m * case.wob_n, case.string.inertia_kg_m2[-1]
    critical = 2.0 * math.sqrt(rw * 40.0 * j_bit) / rw  # 2 sqrt(k J) in units of R W
    assert default_bounds("bristle_damping", case) == pytest.approx((0.0, 2.0 * critical))


def test_a_template_without_bristles_gets_the_first_guess_and_says_so() -> None:
    case, note = with_first_bristles(rig_case(), "lugre")
    b = case.formation.bristles
    assert b is not None
    assert case.formation.mu_s / b.stiffness_per_rad == pytest.approx(FIRST_PRESLIDING_RAD)
    zeta_hi = default_bounds("bristle_damping", case)[1] / 2.0  # the bound is ratio 2
    assert b.damping_s_per_rad == pytest.approx(FIRST_BRISTLE_DAMPING_RATIO * zeta_hi)
    assert note is not None and "presliding angle" in note
    # another law, or bristles already there: unchanged, no note
    assert with_first_bristles(rig_case(), "hybrid") == (rig_case(), None)
    assert with_first_bristles(bristled(), "lugre") == (bristled(), None)


def test_the_bristles_are_refused_under_a_law_without_them_naming_the_field() -> None:
    with pytest.raises(ParameterError, match="lugre") as err:
        check_fit(["mu_s", "bristle_stiffness"], bristled(), "hybrid")
    assert err.value.field == "fit"
    assert check_fit(["bristle_stiffness"], bristled(), "lugre") == ("bristle_stiffness",)
    # a range from 0 is cut to the open limit: above 0, so a log scale is defined on it
    ((lo, hi),) = resolve_bounds(
        ["bristle_stiffness"], bristled(), {"bristle_stiffness": (0.0, 10.0)}
    )
    assert 0.0 < lo < 1e-6 and hi == 10.0


def test_the_stiffness_is_searched_on_a_log_scale() -> None:
    case = bristled()
    t = np.linspace(0.0, 4.0, 2001)  # a window of 4 cycles is all a target needs here
    target = Target.of(MeasuredSeries(t, bit_speed_rad_s=1.5 + np.sin(2 * np.pi * t)), 0.05)
    names = ("bristle_stiffness", "mu_s")
    bounds = ((1.0, 1e4), (0.5, 1.0))
    obj = Objective(case, names, bounds, target, 1.0, LUGRE)
    v = obj.values_of(np.array([0.5, 0.5]))
    assert v["bristle_stiffness"] == pytest.approx(100.0)  # the geometric middle
    assert v["mu_s"] == pytest.approx(0.75)  # a linear one, linear
    w = obj.widths_at(np.array([0.5, 0.5]))
    assert w == pytest.approx([100.0 * math.log(1e4), 0.5])  # d value / d x
    assert FITTABLE["bristle_stiffness"].log_scale and not FITTABLE["mu_s"].log_scale


@pytest.mark.slow
def test_a_lugre_calibration_recovers_the_bristle_stiffness_of_its_own_record() -> None:
    """A record made with soft bristles (presliding angle 20 mrad: the bit creeps in
    stick), the template without bristles: the fit starts from the first guess (1 mrad),
    says so, and lands within 10 % of the truth with the figures reproduced. (The truth's
    damping is the first guess's, the one value not fitted.)"""
    guess = with_first_bristles(rig_case(), "lugre")[0]
    assert guess.formation.bristles is not None
    truth = bristled(40.0, guess.formation.bristles.damping_s_per_rad)
    run = simulate(replace(truth, duration_s=WINDOW[1]), solver=LUGRE,
                   output=OutputOptions(sample_hz=500.0))  # fmt: skip
    record = measured_from_result(run).window(*WINDOW)
    options = CalibrationOptions(popsize=4, maxiter=4, local_nfev=6, solver=LUGRE)
    cal = calibrate(rig_case(), record, fit=["bristle_stiffness"], options=options)
    assert cal.friction_law == "lugre" and cal.to_dict()["friction_law"] == "lugre"
    assert cal.notes and cal.notes[0].startswith("bristles: none on the template")
    assert cal.values["bristle_stiffness"] == pytest.approx(40.0, rel=0.10)
    m, s = cal.comparison["measured"], cal.comparison["simulated"]
    assert s["period_s"] == pytest.approx(m["period_s"], rel=0.02)
    assert s["stick_fraction"] == pytest.approx(m["stick_fraction"], abs=0.01)
