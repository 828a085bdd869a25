"""Calibration on the UFRJ rig's real record, and prediction of its other windows.

The record and the rig: ``../shared/data/ufrj-rig/NOTE.md`` (F.F. Real, D.M. Lobo, T.G. Ritto,
F.A.N.C. Pinto, J. Petroleum Sci. Eng. 170 (2018) 755-762; D.M. Lobo, T.G. Ritto, D.A.
Castello, M.L.M. de Souza, Int. J. Mech. Sci. 177 (2020) 105578). The template is the rig as
NOTE.md describes it (two inertias on a 3.2 N m/rad shaft damped by 0.046 N m s/rad, a
0.003 kg m^2 bit of radius 0.05 m, a generalised Stribeck curve). The calibration is a
hindcast: every run replays the record's measured top speed (the drive imposed) and WOB,
so the motor leaves the fit; the friction curve and the bit inertia come from the bit's
equation of motion, the shaft's stiffness and damping from the search, on 0.5-7.5 s. The
other windows are predicted by replaying their own measured top speed and WOB with the
calibrated string and friction: nothing else of them enters. Stick: bit speed below
2 r/min.
"""

from __future__ import annotations

import json
from dataclasses import replace
from functools import cache

import pytest

from simcore.results.figures import measured_from_result
from simcore.solvers.dispatch import simulate
from simcore.spec.drive import ImposedSpeedDrive
from simcore.spec.model_plain import case_from_model
from simcore.spec.options import OutputOptions
from simcore.studies.calibrate import CalibrationOptions, calibrate
from simcore.studies.calibrate_hindcast import hindcast_case
from simcore.studies.calibrate_quality import window_figures
from simcore.units import rpm_to_rad_s
from tests.real_data import UFRJ_MAP, ufrj_rig_csv

THRESHOLD = rpm_to_rad_s(2.0)
TEMPLATE = {
    "string": {"lumped": {"name": "ufrj-rig", "drive_inertia_kg_m2": 0.03,
                          "bit_inertia_kg_m2": 0.003, "stiffness_nm_per_rad": [3.2],
                          "damping_nms_per_rad": [0.046], "drive_damping_nms_per_rad": 0.0,
                          "bit_radius_m": 0.05, "bit_damping_nms_per_rad": 0.0}},
    # break-away 3.0 N m and a slip level falling to 0.8 N m at 552 N (NOTE.md)
    "formation": {"name": "ufrj", "mu_s": 0.109, "mu_c": 0.03,
                  "curve": {"kind": "generalised_stribeck", "stribeck_speed_rad_s": 10.0,
                            "shape_exponent": 2.0}},
    "drive": {"kind": "motor_line", "stall_torque_nm": 3.84, "no_load_speed_rad_s": 18.3},
    "wob_n": 552.0,
}  # fmt: skip
# the hindcast's template: the measured top speed imposed (the motor leaves the fit)
IMPOSED = {**TEMPLATE, "drive": {"kind": "imposed_speed", "speed_rad_s": 8.5}}
FIT = ("mu_s", "mu_c", "stribeck_speed", "shape_exponent", "bit_inertia", "stiffness",
       "link_damping")  # fmt: skip
OPTIONS = CalibrationOptions(popsize=5, maxiter=5, local_nfev=6, warmup_s=1.0,
                             stick_threshold_rad_s=THRESHOLD, replay_inputs=True)  # fmt: skip
WARMUP_S = 3.0


@cache
def record():  # noqa: ANN201
    from service.measured import parse_map, read_measured

    return read_measured(ufrj_rig_csv(), parse_map([UFRJ_MAP]))


@cache
def calibration():  # noqa: ANN201
    template = case_from_model(IMPOSED, 1.0)
    return calibrate(template, record().window(0.5, 7.5), fit=list(FIT), options=OPTIONS)


def _run(case, warmup_s: float = WARMUP_S):  # noqa: ANN001, ANN202
    run = simulate(case, output=OutputOptions(sample_hz=1000.0, stick_threshold_rad_s=THRESHOLD))
    return measured_from_result(run).window(warmup_s, None)


def at_operating_point(model, window: tuple[float, float]):  # noqa: ANN001, ANN201
    """``model`` at the window's mean WOB, its motor's no-load speed (the voltage) set so
    that the simulated top speed's mean is the window's (a secant on the one number)."""
    series = record().window(*window)
    target = float(series.top_speed_rad_s.mean())
    duration = WARMUP_S + series.duration_s
    base = replace(model, wob_n=float(series.wob_n.mean()), duration_s=duration)

    def miss(w_nl: float) -> float:
        case = replace(base, drive=replace(base.drive, no_load_speed_rad_s=w_nl))
        return float(_run(case).top_speed_rad_s.mean()) - target

    a, b = base.drive.no_load_speed_rad_s, base.drive.no_load_speed_rad_s + 1.0
    fa, fb = miss(a), miss(b)
    for _ in range(3):
        if fb == fa:
            break
        a, b, fa = b, b - fb * (b - a) / (fb - fa), fb
        fb = miss(b)
    return replace(base, drive=replace(base.drive, no_load_speed_rad_s=b))


def at_point(model, window: tuple[float, float]) -> dict[str, float | None]:  # noqa: ANN001
    """The window's figures of the motor-driven ``model`` at the window's top speed and WOB."""
    return window_figures(_run(at_operating_point(model, window)), THRESHOLD, None)


def replayed(model, window: tuple[float, float]) -> dict[str, float | None]:  # noqa: ANN001
    """The window's figures of ``model`` replaying the window's measured top speed and WOB."""
    series = record().window(*window)
    imposed = replace(model, drive=ImposedSpeedDrive(speed_rad_s=1.0), initial=None)
    return window_figures(_run(hindcast_case(imposed, series, warmup_s=WARMUP_S)), THRESHOLD, None)


def measured(window: tuple[float, float]) -> dict[str, float | None]:
    return window_figures(record().window(*window), THRESHOLD, None)


@pytest.mark.slow
def test_the_calibrated_window_is_reproduced() -> None:
    cal = calibration()
    q = cal.quality
    assert q is not None
    period, stick = q.figure("period_s"), q.figure("stick_fraction")
    assert period.simulated == pytest.approx(period.measured, rel=0.10)
    assert stick.simulated == pytest.approx(stick.measured, abs=0.03)


@pytest.mark.slow
def test_the_other_windows_are_predicted() -> None:
    model = calibration().case
    # 8-11 s oscillates without sticking: the prediction oscillates at the measured frequency
    # (the spectrum's first peak; its peak spacing skips a cycle now and then, so the period
    # rule, which asks peaks and autocorrelation to agree, may give none) and never sticks
    smooth, seen = replayed(model, (8.0, 11.0)), measured((8.0, 11.0))
    assert seen["stick_fraction"] == 0.0 and smooth["stick_fraction"] == 0.0
    peak = smooth["spectrum_peak_1_hz"]
    assert peak is not None and peak == pytest.approx(seen["spectrum_peak_1_hz"], rel=0.05)
    m, p = measured((12.0, 27.8)), replayed(model, (12.0, 27.8))
    assert p["period_s"] == pytest.approx(m["period_s"], rel=0.15)
    assert p["stick_fraction"] == pytest.approx(m["stick_fraction"], abs=0.04)


if __name__ == "__main__":  # the table of docs/validation.md
    first = case_from_model(IMPOSED, 1.0)
    cal = calibration()
    print(cal.verdict)
    print(json.dumps(cal.values))
    for w in ((0.5, 7.5), (8.0, 11.0), (12.0, 27.8)):
        m, g, c = measured(w), replayed(first, w), replayed(cal.case, w)
        print(
            w,
            *(
                f"{d['period_s']} {d.get('spectrum_peak_1_hz')} {d['stick_fraction']}"
                for d in (m, g, c)
            ),
            sep=" | ",
        )
