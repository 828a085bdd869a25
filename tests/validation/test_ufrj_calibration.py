"""Calibration on the UFRJ rig's real record, and prediction of its other windows.

The record, the rig and the routes: :mod:`tests.validation.ufrj_calib` (F.F. Real, D.M.
Lobo, T.G. Ritto, F.A.N.C. Pinto, J. Petroleum Sci. Eng. 170 (2018) 755-762; D.M. Lobo,
T.G. Ritto, D.A. Castello, M.L.M. de Souza, Int. J. Mech. Sci. 177 (2020) 105578). Every
run replays the record's WOB; a hindcast its top speed too. The other windows are
predicted by replaying their own measured top speed and WOB with the calibrated string and
friction: nothing else of them enters. Stick: bit speed below 2 r/min.

What holds (docs/validation.md, "Calibration on the UFRJ rig"): the shaft is identified
by its equation of motion (stiffness and bit inertia near NOTE.md's, their ratio closer);
the hindcast, its search holding the bit speed to the record's sample by sample, gets a
shaft of the same frequency, follows the measured cycles and meets the figures on every
window, with a static curve and with LuGre's bristles on it (``hindcast_lugre``); the motor
line, on that string and friction, is checked in the docs' table.
"""

from __future__ import annotations

import json
import math
from dataclasses import replace

import pytest

from simcore.results.figures import measured_from_result
from simcore.solvers.dispatch import simulate
from simcore.spec.drive import ImposedSpeedDrive
from simcore.spec.options import OutputOptions, SolverOptions
from simcore.studies.calibrate_equations import linear_fit
from simcore.studies.calibrate_hindcast import hindcast_case
from simcore.studies.calibrate_params import FITTABLE
from simcore.studies.calibrate_quality import window_figures
from tests.validation.ufrj_calib import (
    FIT_WINDOW,
    SHAFT,
    THRESHOLD,
    calibrated_case,
    calibration,
    first_guess,
    record,
    solver,
)

WARMUP_S = 3.0
# NOTE.md's rig: stiffness 3.2 N m/rad, bit inertia 0.003 kg m^2
NOTE_STIFFNESS, NOTE_BIT_INERTIA = 3.2, 0.003


def _run(case, warmup_s: float = WARMUP_S, solver: SolverOptions | None = None):  # noqa: ANN001, ANN202
    output = OutputOptions(sample_hz=1000.0, stick_threshold_rad_s=THRESHOLD)
    run = simulate(case, solver=solver or SolverOptions(), output=output)
    return measured_from_result(run).window(warmup_s, None)


def replayed(
    model,
    window: tuple[float, float],
    solver: SolverOptions | None = None,  # noqa: ANN001
) -> dict[str, float | None]:
    """The window's figures of ``model`` replaying the window's measured top speed and WOB,
    and the bit speed's waveform correlation with the measured (``solver``: the route's
    friction law)."""
    import numpy as np

    series = record().window(*window)
    imposed = replace(model, drive=ImposedSpeedDrive(speed_rad_s=1.0), initial=None)
    sim = _run(hindcast_case(imposed, series, warmup_s=WARMUP_S), solver=solver)
    out = window_figures(sim, THRESHOLD, None)
    w_sim = np.interp(series.t_s - series.t_s[0] + WARMUP_S, sim.t_s, sim.bit_speed_rad_s)
    out["waveform_correlation"] = float(np.corrcoef(series.bit_speed_rad_s, w_sim)[0, 1])
    return out


def at_operating_point(model, window: tuple[float, float], solver=None):  # noqa: ANN001, ANN201
    """The motor-driven ``model`` at the window's WOB (replayed), its motor's no-load speed
    (the voltage) set so that the simulated top speed's mean is the window's (a secant)."""
    series = record().window(*window)
    target = float(series.top_speed_rad_s.mean())
    base = hindcast_case(replace(model, initial=None, wob_schedule=None), series,
                         warmup_s=WARMUP_S)  # fmt: skip

    def miss(w_nl: float) -> float:
        case = replace(base, drive=replace(base.drive, no_load_speed_rad_s=w_nl))
        return float(_run(case, solver=solver).top_speed_rad_s.mean()) - target

    a, b = base.drive.no_load_speed_rad_s, base.drive.no_load_speed_rad_s + 1.0
    fa, fb = miss(a), miss(b)
    for _ in range(3):
        if fb == fa:
            break
        a, b, fa = b, b - fb * (b - a) / (fb - fa), fb
        fb = miss(b)
    return replace(base, drive=replace(base.drive, no_load_speed_rad_s=b))


def motor_driven(
    model,
    window: tuple[float, float],
    solver: SolverOptions | None = None,  # noqa: ANN001
) -> dict[str, float | None]:
    case = at_operating_point(model, window, solver)
    return window_figures(_run(case, solver=solver), THRESHOLD, None)


def measured(window: tuple[float, float]) -> dict[str, float | None]:
    return window_figures(record().window(*window), THRESHOLD, None)


@pytest.mark.parametrize("window", [FIT_WINDOW, (12.0, 27.8)])
def test_the_shaft_is_identified(window: tuple[float, float]) -> None:
    """The shaft's equation (torque at the contact) on each stick-slip window: stiffness
    and bit inertia near NOTE.md's, their ratio (the bit's frequency on the shaft, which
    the cycle sees) closer still; the two trade (correlation near 1), and the fit says so."""
    fit = linear_fit(first_guess(), record().window(*window), SHAFT, THRESHOLD, None,
                     sensor="at_contact", equations=("shaft",))  # fmt: skip
    k, j = fit.values["stiffness"], fit.values["bit_inertia"]
    assert k == pytest.approx(NOTE_STIFFNESS, rel=0.3)
    assert j == pytest.approx(NOTE_BIT_INERTIA, rel=0.6)
    assert math.sqrt(k / j) == pytest.approx(math.sqrt(NOTE_STIFFNESS / NOTE_BIT_INERTIA), rel=0.12)
    assert fit.correlation["stiffness"]["bit_inertia"] > 0.8
    # the torque was read below the bit's inertia: its coefficient is 10 stds from zero
    assert j > 10 * fit.std["bit_inertia"]


# the routes that meet the acceptance: a static curve, and LuGre's bristles on it
MET = ("hindcast", "hindcast_lugre")


@pytest.mark.slow
@pytest.mark.parametrize("route", MET)
def test_the_calibrated_window_is_reproduced(route: str) -> None:
    """Period and stick fraction, the bit speed followed cycle by cycle, and a shaft off
    its search range's edges with the bit's frequency on it near NOTE.md's."""
    cal = calibration(route)
    q = cal.quality
    assert q is not None
    period, stick = q.figure("period_s"), q.figure("stick_fraction")
    assert period.simulated == pytest.approx(period.measured, rel=0.10)
    assert stick.simulated == pytest.approx(stick.measured, abs=0.03)
    assert q.figure("waveform_correlation").simulated > 0.8
    assert not any(n.startswith("stiffness") for n in cal.notes)  # not on a bound
    k, j = cal.values["stiffness"], cal.values["bit_inertia"]
    assert math.sqrt(k / j) == pytest.approx(math.sqrt(NOTE_STIFFNESS / NOTE_BIT_INERTIA), rel=0.15)


@pytest.mark.slow
@pytest.mark.parametrize("route", MET)
def test_the_other_windows_are_predicted(route: str) -> None:
    model, law = calibration(route).case, solver(route)
    # 8-11 s oscillates without sticking: the prediction oscillates at the measured frequency
    # (the spectrum's first peak; its peak spacing skips a cycle now and then, so the period
    # rule, which asks peaks and autocorrelation to agree, may give none) and never sticks
    smooth, seen = replayed(model, (8.0, 11.0), law), measured((8.0, 11.0))
    assert seen["stick_fraction"] == 0.0 and smooth["stick_fraction"] == 0.0
    peak = smooth["spectrum_peak_1_hz"]
    assert peak is not None and peak == pytest.approx(seen["spectrum_peak_1_hz"], rel=0.05)
    m, p = measured((12.0, 27.8)), replayed(model, (12.0, 27.8), law)
    assert p["period_s"] == pytest.approx(m["period_s"], rel=0.15)
    assert p["stick_fraction"] == pytest.approx(m["stick_fraction"], abs=0.04)


@pytest.mark.slow
def test_the_calibrated_model_stands_alone() -> None:
    """What other tests take (``calibrated_case``): the fitted values without the fit
    window's replayed inputs, a case that runs on its own."""
    case = calibrated_case("hindcast")
    assert case.wob_schedule is None and case.drive.schedule is None
    assert FITTABLE["stiffness"].get(case) == calibration("hindcast").values["stiffness"]
    run = simulate(replace(case, duration_s=4.0), output=OutputOptions(sample_hz=100.0))
    assert run.status.ok


WINDOWS = (FIT_WINDOW, (8.0, 11.0), (12.0, 27.8))


def _cell(d: dict[str, float | None]) -> str:
    def f(k: str, fmt: str) -> str:
        v = d.get(k)
        return "-" if v is None else format(v, fmt)

    return (f"{f('period_s', '.3f')} s / {f('spectrum_peak_1_hz', '.2f')} Hz / stick "
            f"{f('stick_fraction', '.3f')} / rho {f('waveform_correlation', '.2f')} / "
            f"T {f('bit_torque_mean_nm', '.2f')} N m")  # fmt: skip


if __name__ == "__main__":  # the table of docs/validation.md
    import sys

    routes = sys.argv[1:] or ["hindcast", "hindcast_shaft_equation", "motor_line"]
    for w in WINDOWS:
        print("measured", w, _cell(measured(w)))
    for route in routes:
        cal = calibration(route)
        print(f"## {route}: {cal.verdict}; {cal.evaluations} runs")
        print(json.dumps({k: round(v, 5) for k, v in cal.values.items()}))
        print("notes:", *cal.notes, sep="\n  ")
        run = motor_driven if route.startswith("motor_line") else replayed
        for w in WINDOWS:
            print(w, "first guess", _cell(run(first_guess(route), w, solver(route))))
            print(w, "calibrated ", _cell(run(cal.case, w, solver(route))))
