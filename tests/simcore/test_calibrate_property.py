"""Nothing a calibration computes can crash it: random templates (friction, inertias, drive
laws, gains) fitted on random records (noise, offsets, a missing signal, a short window)
end in a result with a verdict or in a clear input error (:class:`ParameterError`, its
message free of numpy reprs), never another exception.

Few examples on short records with a tiny search budget: the property is about every
stage's handling of what it computes, not about the fit's quality.
"""

from __future__ import annotations

from dataclasses import replace
from functools import cache

import numpy as np
import pytest
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st

from simcore import ParameterError
from simcore.results.measured import MeasuredSeries
from simcore.spec.drive import ImposedSpeedDrive, MotorLineDrive
from simcore.spec.friction_curve import GeneralisedStribeckCurve
from simcore.studies.calibrate import Calibration, CalibrationOptions, calibrate
from simcore.studies.calibrate_params import FITTABLE, apply
from simcore.studies.lab_rig import measure, rig_case

TINY = CalibrationOptions(popsize=1, maxiter=1, local_nfev=1, warmup_s=0.5)
SIGNALS = ("top_speed_rad_s", "surface_torque_nm", "bit_speed_rad_s", "bit_torque_nm")


@cache
def record() -> MeasuredSeries:
    """6 s of the synthetic rig at 200 Hz (its stick-slip cycle is about 0.6 s)."""
    return measure(rig_case(duration_s=6.0), (0.0, 6.0), sample_hz=200.0)


def drive_of(kind: str, case):  # noqa: ANN001, ANN201 - a test helper
    if kind == "motor_line":
        return MotorLineDrive(stall_torque_nm=12.0, no_load_speed_rad_s=3.0)
    if kind == "imposed_speed":
        return ImposedSpeedDrive(speed_rad_s=1.5)
    return case.drive


@st.composite
def templates(draw: st.DrawFn):  # noqa: ANN201
    case = rig_case()
    kind = draw(st.sampled_from(["speed_pi", "motor_line", "imposed_speed"]))
    case = replace(case, drive=drive_of(kind, case), initial=None)
    if draw(st.booleans()):
        curve = GeneralisedStribeckCurve(stribeck_speed_rad_s=draw(st.floats(0.2, 5.0)),
                                         shape_exponent=draw(st.floats(1.0, 10.0)))  # fmt: skip
        case = replace(case, formation=replace(case.formation, curve=curve))
    # within a factor 2.5: a chain this soft stays on the explicit kernel (a stiff one
    # would compile the implicit path, minutes on a busy machine, for no other property)
    factors = {n: draw(st.floats(0.4, 2.5)) for n in ("mu_s", "stiffness", "bit_inertia",
                                                        "drive_inertia")}  # fmt: skip
    values = {n: FITTABLE[n].get(case) * f for n, f in factors.items()}
    values["mu_s"] = min(values["mu_s"], 2.0)
    values["mu_c"] = draw(st.floats(0.05, 1.0)) * values["mu_s"]
    return apply(case, values)


@st.composite
def records(draw: st.DrawFn) -> MeasuredSeries:
    base = record()
    start = draw(st.floats(0.0, 3.0))
    series = base.window(start, start + draw(st.floats(0.3, 2.5)))
    rng = np.random.default_rng(draw(st.integers(0, 2**16)))
    noise = draw(st.sampled_from([0.0, 0.02, 0.3]))
    drop = draw(st.sampled_from([None, *SIGNALS]))
    logged = {}
    for name in SIGNALS:
        x = np.asarray(getattr(series, name))
        if name == drop:
            continue
        offset = draw(st.sampled_from([0.0, 0.1, -2.0])) * float(np.ptp(x) + 1e-9)
        logged[name] = x + offset + noise * float(np.ptp(x)) * rng.standard_normal(len(x))
    return MeasuredSeries(t_s=series.t_s, source="random record", **logged)


def applicable(case) -> list[str]:  # noqa: ANN001
    out = []
    for name, f in FITTABLE.items():
        try:
            f.get(case)
        except ParameterError:
            continue
        out.append(name)
    return out


@pytest.mark.slow
# no shrinking: a failure is reported as found (shrinking would rerun calibrations for minutes)
@settings(max_examples=5, deadline=None, suppress_health_check=list(HealthCheck),
          derandomize=True, phases=(Phase.explicit, Phase.generate))  # fmt: skip
@given(template=templates(), series=records(), data=st.data())
def test_a_calibration_ends_in_a_result_or_a_clear_input_error(template, series, data) -> None:
    names = applicable(template)
    fit = data.draw(st.lists(st.sampled_from(names), min_size=1, max_size=3, unique=True))
    bounds = {}
    if data.draw(st.booleans()):  # a user's range, maybe reaching past the physical limits
        name = fit[0]
        v = FITTABLE[name].get(template) or 1.0
        bounds[name] = (data.draw(st.sampled_from([-v, 0.0, 0.5 * v])), 3.0 * v)
    try:
        cal = calibrate(template, series, fit=fit, bounds=bounds, options=TINY)
    except ParameterError as exc:
        assert "np." not in str(exc) and exc.field, str(exc)
        return
    assert isinstance(cal, Calibration)
    assert cal.verdict.startswith(("fits", "fits partly", "does not fit"))
    for f in cal.fitted:  # every fitted value inside its range, as the model accepts it
        lo, hi = f.bounds
        assert lo <= f.value <= hi, f.name
    assert isinstance(cal.to_dict()["verdict"], str)
