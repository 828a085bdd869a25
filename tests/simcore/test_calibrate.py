"""Calibration against synthetic measurements of a rig with known parameters: the fitted
values within 5 % of the truth, and the fitted model's period and stick fraction within 5 %
of the measured ones (noise 1 % of range, a 40 Hz sensor filter)."""

from __future__ import annotations

import math
from concurrent.futures import ThreadPoolExecutor
from dataclasses import replace

import pytest

from simcore import Bit, DrillString, ParameterError
from simcore.spec.drive import ConstantTorqueDrive, MotorLineDrive
from simcore.spec.friction_curve import FRICTION_CURVES, GeneralisedStribeckCurve
from simcore.spec.friction_law import Bristles
from simcore.spec.model_plain import case_from_model, model_from_dict, model_to_dict
from simcore.studies.calibrate import CalibrationOptions, calibrate, figures_dict
from simcore.studies.calibrate_equations import linear_fit
from simcore.studies.calibrate_linear import CURVE_SHAPE
from simcore.studies.calibrate_params import (
    FITTABLE,
    apply,
    check_fit,
    default_bounds,
    resolve_bounds,
)
from simcore.studies.lab_rig import TRUE, measure, rig_case
from tests.helpers import start_from_guess

WINDOW = (6.0, 10.0)  # 4 s of the settled cycle (about 6.6 periods)


QUICK = CalibrationOptions(popsize=6, maxiter=8, local_nfev=10)


def assert_recovered(cal, fit: list[str]) -> None:
    for f in cal.fitted:
        assert f.value == pytest.approx(TRUE[f.name], rel=0.05), f.name
        assert f.std > 0 and math.isfinite(f.std), f.name
    assert [f.name for f in cal.fitted] == fit
    m, s = cal.comparison["measured"], cal.comparison["simulated"]
    assert s["period_s"] == pytest.approx(m["period_s"], rel=0.05)
    if m["stick_fraction"] is not None:
        assert s["stick_fraction"] == pytest.approx(m["stick_fraction"], rel=0.05)
    for key in ("period_s", "stick_fraction", "bit_speed_mean_rad_s", "bit_speed_max_rad_s"):
        assert key in m and s[key] is not None


def test_all_signals_give_the_linear_parameters_from_the_equations_of_motion() -> None:
    fit = ["mu_s", "mu_c", "stiffness", "drive_inertia", "bit_inertia"]
    cal = calibrate(start_from_guess(fit), measure(rig_case(), WINDOW), fit=fit, options=QUICK)
    assert {f.stage for f in cal.fitted} == {"linear"}
    assert cal.evaluations == 1  # no search: one run of the fitted model for the comparison
    assert_recovered(cal, fit)
    # the truth's own figures (no noise, no filter) agree with the fitted model's too
    truth = measure(rig_case(), WINDOW, noise=0.0)
    clean = figures_dict(truth, QUICK.stick_threshold_rad_s)
    assert cal.comparison["simulated"]["stick_fraction"] == pytest.approx(
        clean["stick_fraction"], rel=0.05
    )


def test_surface_signals_only_are_fitted_by_the_search() -> None:
    fit = ["mu_s", "mu_c"]
    measured = measure(rig_case(), WINDOW, surface_only=True)
    assert measured.signals == ("top_speed", "surface_torque")
    cal = calibrate(start_from_guess(fit), measured, fit=fit, options=QUICK)
    assert {f.stage for f in cal.fitted} == {"search"}
    assert cal.comparison["measured"]["stick_fraction"] is None  # no bit speed measured
    assert_recovered(cal, fit)
    truth = measure(rig_case(), WINDOW, noise=0.0)
    clean = figures_dict(truth, QUICK.stick_threshold_rad_s)  # the bit the rig did not log
    assert cal.comparison["simulated"]["stick_fraction"] == pytest.approx(
        clean["stick_fraction"], rel=0.05
    )


def test_all_signals_give_stiffness_from_the_top_and_ki_from_the_drive_law() -> None:
    fit = ["mu_s", "mu_c", "stiffness", "ki"]
    cal = calibrate(start_from_guess(fit), measure(rig_case(), WINDOW), fit=fit, options=QUICK)
    assert cal.linear.equation == {"mu_s": "bit", "mu_c": "bit", "stiffness": "top", "ki": "drive"}
    assert_recovered(cal, fit)


def test_the_model_json_is_the_fitted_case_and_reads_back() -> None:
    fit = ["mu_s", "mu_c", "bit_inertia"]
    cal = calibrate(start_from_guess(fit), measure(rig_case(), WINDOW), fit=fit, options=QUICK)
    data = cal.to_dict()
    string, formation, drive, wob = model_from_dict(data["model"])
    assert formation.mu_s == cal.values["mu_s"] and formation.mu_c == cal.values["mu_c"]
    assert string.inertia_kg_m2[-1] == cal.values["bit_inertia"]
    assert string == cal.case.string and drive == cal.case.drive and wob == cal.case.wob_n
    assert case_from_model(model_to_dict(cal.case), 3.0).formation == cal.case.formation
    assert set(data["fitted"]["mu_s"]) == {
        "value", "std", "identified", "window_std", "unit", "stage", "bounds"}  # fmt: skip


@pytest.mark.parametrize(
    ("fit", "bounds", "field"),
    [
        (["mu_x"], {}, "fit"),
        (["mu_s", "mu_s"], {}, "fit"),
        (["torque"], {}, "fit"),  # the rig's drive is speed-controlled
        (["mu_s"], {"mu_s": (0.9, 0.3)}, "bounds.mu_s"),
        (["mu_s"], {"mu_c": (0.1, 0.3)}, "bounds.mu_c"),
    ],
)
def test_bad_requests_name_the_field(fit, bounds, field) -> None:
    with pytest.raises(ParameterError) as err:
        calibrate(rig_case(), measure(rig_case(), WINDOW), fit=fit, bounds=bounds)
    assert err.value.field == field


def test_every_fittable_parameter_reads_and_sets_its_value() -> None:
    stribeck = rig_case()
    flat = GeneralisedStribeckCurve(stribeck_speed_rad_s=2.0, shape_exponent=2.0)
    generalised = replace(stribeck, formation=replace(stribeck.formation, curve=flat))
    motor = replace(stribeck, drive=MotorLineDrive(stall_torque_nm=12.0, no_load_speed_rad_s=3.0),
                    initial=None)  # fmt: skip
    four = replace(stribeck, string=DrillString.from_lumped(
        drive_inertia_kg_m2=0.5, pipe_inertia_kg_m2=[0.2, 0.3], bit_inertia_kg_m2=0.1,
        stiffness_nm_per_rad=[10.0, 10.0, 10.0], damping_nms_per_rad=[0.05] * 3,
        drive_damping_nms_per_rad=0.1, bit=Bit(radius_m=0.02, damping_nms_per_rad=0.5)),
        initial=None)  # fmt: skip
    bristles = Bristles(stiffness_per_rad=100.0, damping_s_per_rad=0.01)
    lugre = replace(stribeck, formation=replace(stribeck.formation, bristles=bristles))
    cases = {"stribeck_speed": generalised, "shape_exponent": generalised,
             "bristle_stiffness": lugre, "bristle_damping": lugre,
             "stall_torque": motor, "no_load_speed": motor, "string_inertia": four,
             "torque": replace(stribeck, drive=ConstantTorqueDrive(torque_nm=5.0), initial=None)}  # fmt: skip
    for name, f in FITTABLE.items():
        case = cases.get(name, stribeck)
        v = f.get(case) or 0.01  # the viscous term is 0 on the template
        assert f.get(f.set(case, 1.1 * v)) == pytest.approx(1.1 * v), name
        lo, hi = default_bounds(name, case)
        assert f.limits[0] <= lo < hi <= f.limits[1], name  # physical, whatever the spread


def test_a_range_past_the_physical_limits_is_cut_to_them() -> None:
    flat = GeneralisedStribeckCurve(stribeck_speed_rad_s=2.0, shape_exponent=2.0)
    case = replace(rig_case(), formation=replace(rig_case().formation, curve=flat))
    (shape,) = resolve_bounds(["shape_exponent"], case, {"shape_exponent": (0.5, 20.0)})
    assert shape == (1.0, 10.0)  # the bounds table's [1, 10]
    (inertia,) = resolve_bounds(["bit_inertia"], case, {"bit_inertia": (-1.0, 0.2)})
    assert 0.0 < inertia[0] < 1e-8 and inertia[1] == 0.2
    with pytest.raises(ParameterError, match="overlapping the physical range") as err:
        resolve_bounds(["shape_exponent"], case, {"shape_exponent": (11.0, 20.0)})
    assert err.value.field == "bounds.shape_exponent"


def test_a_curve_parameter_of_another_curve_is_refused_naming_it() -> None:
    with pytest.raises(ParameterError, match="friction curve \\(stribeck\\)") as err:
        check_fit(["shape_exponent"], rig_case())
    assert err.value.field == "fit"


def test_every_friction_curve_has_its_shape_parameters_for_the_linear_stage() -> None:
    assert set(CURVE_SHAPE) == set(FRICTION_CURVES)
    assert all(n in FITTABLE for names in CURVE_SHAPE.values() for n in names)


def test_a_window_without_an_oscillation_cannot_be_searched() -> None:
    smooth = measure(rig_case(speed_rad_s=4.0, duration_s=30.0), (26.0, 30.0), surface_only=True)
    with pytest.raises(ParameterError) as err:
        calibrate(rig_case(speed_rad_s=4.0), smooth, fit=["mu_s"], options=QUICK)
    assert err.value.field == "window"


def test_surface_signals_give_ki_from_the_drive_law_the_friction_by_search_maps_agree() -> None:
    # the search alone put ki 41 % off here: the limit cycle's figures barely move with it
    fit = ["mu_s", "mu_c", "ki"]
    measured = measure(rig_case(), WINDOW, surface_only=True)
    cal = calibrate(start_from_guess(fit), measured, fit=fit, options=QUICK)
    assert [f.stage for f in cal.fitted] == ["search", "search", "linear"]
    with ThreadPoolExecutor(2) as pool:
        parallel = calibrate(
            start_from_guess(fit), measured, fit=fit, options=QUICK, map_fn=pool.map
        )
    assert parallel.values == cal.values and parallel.evaluations == cal.evaluations
    assert cal.linear.equation == {"ki": "drive"}
    assert_recovered(cal, fit)
    ki = cal.fitted[2]
    assert abs(ki.value - TRUE["ki"]) < 3 * ki.std < 0.1 * TRUE["ki"]  # honest and useful


def test_the_drive_law_is_exact_on_clean_signals_and_its_error_follows_its_std() -> None:
    template = apply(rig_case(), {"ki": 1.5, "kp": 0.5})
    clean = measure(rig_case(), WINDOW, noise=0.0, surface_only=True)
    lin = linear_fit(template, clean, ("kp", "ki"), QUICK.stick_threshold_rad_s)
    # exact but for the trapezoid integral of e at 1 kHz and the sensor filter's start
    assert lin.values["kp"] == pytest.approx(0.8, rel=1e-4)
    assert lin.values["ki"] == pytest.approx(2.0, rel=1e-4)
    z = [
        (fit.values["ki"] - TRUE["ki"]) / fit.std["ki"]
        for fit in (
            linear_fit(
                template, measure(rig_case(), WINDOW, surface_only=True, seed=s), ("kp", "ki"), 0.1
            )
            for s in range(1, 6)
        )
    ]
    assert max(abs(x) for x in z) < 3.0, z


def test_a_flat_friction_curve_is_recovered_from_the_bit_signals() -> None:
    """A rig whose rock follows the Gaussian curve (flat at rest) with a viscous term: the
    bit equation recovers both levels, the curve's shape (variable projection over v_s and
    delta) and the viscous term, from a template that has all five wrong."""
    truth_curve = GeneralisedStribeckCurve(
        stribeck_speed_rad_s=1.0, shape_exponent=2.0, viscous_s_per_rad=0.02
    )
    base = rig_case()
    truth = replace(base, formation=replace(base.formation, curve=truth_curve))
    wrong = GeneralisedStribeckCurve(
        stribeck_speed_rad_s=1.4, shape_exponent=1.5, viscous_s_per_rad=0.005
    )
    template = replace(truth, formation=replace(truth.formation, mu_s=0.7, mu_c=0.55, curve=wrong))
    fit = ["mu_s", "mu_c", "stribeck_speed", "shape_exponent", "viscous_friction"]
    cal = calibrate(
        template, measure(truth, WINDOW), fit=fit, options=QUICK,
        bounds={"viscous_friction": (0.0, 0.1)},
    )  # fmt: skip
    expected = {"mu_s": 0.8, "mu_c": 0.5, "stribeck_speed": 1.0, "shape_exponent": 2.0,
                "viscous_friction": 0.02}  # fmt: skip
    for f in cal.fitted:
        assert f.stage == "linear", f.name
        assert f.value == pytest.approx(expected[f.name], rel=0.05), f.name
        assert f.std > 0 and math.isfinite(f.std), f.name
    assert cal.case.formation.curve == replace(
        truth_curve, **{k: cal.values[n] for k, n in (("stribeck_speed_rad_s", "stribeck_speed"),
                        ("shape_exponent", "shape_exponent"),
                        ("viscous_s_per_rad", "viscous_friction"))}
    )  # fmt: skip


def test_a_parameter_the_data_cannot_see_is_flagged_not_reported_exact() -> None:
    # the rig's motor torque stays near 7 N m: a limit anywhere in 10-14 N m never acts
    measured = measure(rig_case(), WINDOW, surface_only=True)
    cal = calibrate(rig_case(), measured, fit=["torque_limit"], options=QUICK,
                    bounds={"torque_limit": (10.0, 14.0)})  # fmt: skip
    (limit,) = cal.fitted
    assert limit.stage == "search" and limit.std == math.inf
    assert cal.to_dict()["fitted"]["torque_limit"] == {**cal.fitted[0].to_dict(),
                                                       "std": None, "identified": False}  # fmt: skip
