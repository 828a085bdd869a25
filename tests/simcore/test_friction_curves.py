"""The friction curves mu(w) (simcore.spec.friction_curve) against truths the code cannot bias.

* the generalised law with ``delta = 1`` and ``v_s = 1 / gamma`` is the Stribeck
  exponential: the same runs to the last bit on every path;
* the settled bit torque of a steady rotation is the closed form ``R_b W mu(w) + c_b w``;
* the implicit path's Newton slope is the finite difference of its friction torque;
* the compiled kernel, the implicit path and the scipy reference agree for every curve;
* a curve flat at rest (``delta = 2``) on a two-inertia rig damped only at the bit is
  unstable exactly where its velocity weakening ``sigma(w) = -R_b W mu'(w)`` beats ``c_b``
  (the energy argument of tests/simcore/test_two_inertia.py): between the two roots of
  ``sigma = c_b``, which for the Gaussian curve are Lambert-W closed forms; slow sliding,
  unstable under the exponential, is stable under it.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
from scipy.special import lambertw

from simcore import (
    Bit,
    ConstantTorqueDrive,
    DrillString,
    Formation,
    InitialState,
    OutputOptions,
    ParameterError,
    SimulationCase,
    SolverOptions,
    SpeedControlledDrive,
    formation_from_dict,
    simulate,
)
from simcore.physics.chain import ChainModel
from simcore.physics.steady import linearised_matrix, steady_rotations
from simcore.solvers.kernel.sdirk import bit_law
from simcore.solvers.kernel.solve import pack_model
from simcore.spec.friction_curve import (
    FRICTION_CURVES,
    GeneralisedStribeckCurve,
    StribeckCurve,
)
from simcore.spec.presets import base_case

R_B, WOB, C_B = 0.02, 500.0, 0.5  # m, N, N m s/rad: N = R_b W = 10 N m
MU_C, MU_S = 0.5, 0.8
N_T = R_B * WOB
V_S = 2.0  # rad/s
GAUSS = GeneralisedStribeckCurve(stribeck_speed_rad_s=V_S, shape_exponent=2.0)
CURVES = {
    "stribeck": StribeckCurve(gamma_s_per_rad=0.9),
    "stribeck_viscous": StribeckCurve(gamma_s_per_rad=0.9, viscous_s_per_rad=0.02),
    "gauss": GAUSS,
    "gauss_viscous": replace(GAUSS, viscous_s_per_rad=0.02),
    "delta_1.5": GeneralisedStribeckCurve(stribeck_speed_rad_s=1.2, shape_exponent=1.5),
    "delta_6": GeneralisedStribeckCurve(stribeck_speed_rad_s=1.5, shape_exponent=6.0),
}
METHODS = ("kernel", "implicit", "reference")


def mu_closed(curve, w: float) -> float:
    """``mu(w)`` for ``w >= 0``, written out from the papers' formulas."""
    if isinstance(curve, StribeckCurve):
        g = math.exp(-curve.gamma_s_per_rad * w)
    else:
        g = math.exp(-((w / curve.stribeck_speed_rad_s) ** curve.shape_exponent))
    return MU_C + (MU_S - MU_C) * g + curve.viscous_s_per_rad * w


def rig(bit_damping: float = C_B, link_damping: float = 0.0) -> DrillString:
    return DrillString.from_lumped(
        drive_inertia_kg_m2=0.5,
        bit_inertia_kg_m2=0.1,
        stiffness_nm_per_rad=[10.0],
        damping_nms_per_rad=[link_damping],
        drive_damping_nms_per_rad=0.0,
        bit=Bit(radius_m=R_B, damping_nms_per_rad=bit_damping),
        name="two-inertia rig",
    )


def formation(curve) -> Formation:
    return Formation("rig", mu_c=MU_C, mu_s=MU_S, curve=curve)


def test_the_table_lists_each_curve_once_with_a_citation() -> None:
    assert set(FRICTION_CURVES) == {"stribeck", "generalised_stribeck"}
    assert len({c.code for c in FRICTION_CURVES.values()}) == len(FRICTION_CURVES)
    for cls in FRICTION_CURVES.values():
        assert cls.citation and cls.kind == cls.__dict__["kind"]


@pytest.mark.parametrize("gamma", [0.5, 0.8])
@pytest.mark.parametrize("method", METHODS)
def test_delta_one_is_the_stribeck_exponential_to_the_last_bit(gamma: float, method: str) -> None:
    assert 1.0 / (1.0 / gamma) == gamma  # the rate the generalised law encodes is gamma
    base = base_case()
    runs = []
    for curve in (
        StribeckCurve(gamma_s_per_rad=gamma),
        GeneralisedStribeckCurve(stribeck_speed_rad_s=1.0 / gamma, shape_exponent=1.0),
    ):
        case = replace(base, formation=replace(base.formation, curve=curve), duration_s=30.0)
        runs.append(simulate(case, output=OutputOptions(sample_hz=20.0), method=method))
    a, b = runs
    assert a.status.ok and len(a.events) > 2  # stick-slip: the curve is used in earnest
    assert a.events == b.events
    assert a.series is not None and b.series is not None
    np.testing.assert_array_equal(a.series.speed_rad_s, b.series.speed_rad_s)
    np.testing.assert_array_equal(a.series.bit_friction_torque_nm, b.series.bit_friction_torque_nm)


@pytest.mark.parametrize("name", sorted(CURVES))
@pytest.mark.parametrize("method", ("kernel", "implicit"))
def test_steady_slip_torque_is_the_closed_form(name: str, method: str) -> None:
    """A speed loop holding the rig at 6 rad/s, above every curve's onset (link damping 0.2
    settles it): the bit torque is ``R_b W mu(w) + c_b w`` of the closed form."""
    w = 6.0
    t0 = N_T * MU_C + C_B * w  # a start near, not at, the answer
    case = SimulationCase(
        rig(link_damping=0.2),
        formation(CURVES[name]),
        SpeedControlledDrive(speed_rad_s=w, kp_nms_per_rad=2.0, ki_nm_per_rad=4.0,
                             torque_limit_nm=50.0),
        WOB,
        40.0,
        initial=InitialState.steady_rotation(rig(link_damping=0.2), w, t0, t0, 1),
    )  # fmt: skip
    r = simulate(case, solver=SolverOptions(rtol=1e-10, atol=1e-12),
                 output=OutputOptions(sample_hz=10.0), method=method)  # fmt: skip
    assert r.status.ok and r.events == ()
    assert r.series is not None
    wb = r.series.speed_rad_s[-1, -1]
    assert wb == pytest.approx(w, rel=1e-6)
    expected = N_T * mu_closed(CURVES[name], wb) + C_B * wb
    assert -r.series.bit_friction_torque_nm[-1] == pytest.approx(expected, rel=1e-9)
    (rot,) = steady_rotations(case.string, case.formation, WOB, case.drive)
    assert rot.link_torque_nm == pytest.approx(N_T * mu_closed(CURVES[name], w) + C_B * w,
                                               rel=1e-12)  # fmt: skip


@pytest.mark.parametrize("name", sorted(CURVES))
@pytest.mark.parametrize("s", [1.0, -1.0])
def test_the_newton_slope_is_the_finite_difference_of_the_friction(name: str, s: float) -> None:
    case = SimulationCase(rig(), formation(CURVES[name]), ConstantTorqueDrive(5.0), WOB, 1.0)
    fp = pack_model(ChainModel.from_case(case))
    for w in (0.05, 0.3, 1.0, 1.4, 2.5, 7.0):
        wb = s * w
        tf, slope = bit_law(fp, s, wb, 0.0)  # at t = 0 (no WOB schedule: any time)
        assert tf == pytest.approx(-s * N_T * mu_closed(CURVES[name], w) - C_B * wb, rel=1e-13)
        h = 1e-6
        fd = (bit_law(fp, s, wb + h, 0.0)[0] - bit_law(fp, s, wb - h, 0.0)[0]) / (2 * h)
        assert slope == pytest.approx(fd, rel=1e-7, abs=1e-8), (w, slope, fd)


@pytest.mark.parametrize("name", sorted(CURVES))
def test_kernel_implicit_and_reference_agree_for_every_curve(name: str) -> None:
    """Stick-slip of Table 1's string under each curve: the same event sequence and times on
    the three paths, to a small multiple of the tolerance (25 s, before chaos spreads)."""
    base = base_case()
    curve = CURVES[name]
    if isinstance(curve, GeneralisedStribeckCurve):  # field speeds: a 1 rad/s Stribeck speed
        curve = replace(curve, stribeck_speed_rad_s=1.0)
    case = replace(base, formation=replace(base.formation, curve=curve), duration_s=25.0)
    tight = SolverOptions(rtol=1e-10, atol=1e-12)
    runs = {m: simulate(case, solver=tight, output=OutputOptions(sample_hz=10.0), method=m)
            for m in METHODS}  # fmt: skip
    ref = runs["reference"]
    assert ref.status.ok and len(ref.events) >= 2  # a slip and a stick at least
    for m in ("kernel", "implicit"):
        r = runs[m]
        assert [e.kind for e in r.events] == [e.kind for e in ref.events], m
        for e, f in zip(r.events, ref.events, strict=True):
            assert e.t_s == pytest.approx(f.t_s, abs=1e-5), (m, e, f)
        assert r.series is not None and ref.series is not None
        scale = float(np.max(np.abs(ref.series.speed_rad_s)))
        err = float(np.max(np.abs(r.series.speed_rad_s - ref.series.speed_rad_s)))
        assert err <= 1e-5 * scale, (m, err)


def gauss_onsets() -> tuple[float, float]:
    """The roots of ``sigma(w) = c_b`` for ``mu = mu_c + dmu exp(-(w / v_s)^2)``:
    ``sigma = 2 N dmu (w / v_s^2) exp(-(w / v_s)^2)``; with ``u = w / v_s``,
    ``u exp(-u^2) = k``, ``k = c_b v_s / (2 N dmu)``, so ``-2 u^2 = W(-2 k^2)`` on the two
    real branches of Lambert's W."""
    k = C_B * V_S / (2.0 * N_T * (MU_S - MU_C))
    lo, hi = (math.sqrt(-lambertw(-2.0 * k * k, b).real / 2.0) * V_S for b in (0, -1))
    return lo, hi


def leading_growth(curve, w: float) -> float:
    a = linearised_matrix(rig(), formation(curve), WOB, w, ConstantTorqueDrive(1.0))
    return float(np.max(np.linalg.eigvals(a).real))


def test_the_flat_curves_onsets_are_the_closed_form_velocity_weakening_criterion() -> None:
    lo, hi = gauss_onsets()
    assert lo == pytest.approx(0.3433, abs=1e-4) and hi == pytest.approx(2.9542, abs=1e-4)
    for w in (lo, hi):  # sigma = c_b there, to rounding
        slope = float(formation(GAUSS).friction_slope_s_per_rad(w))
        assert -N_T * slope == pytest.approx(C_B, rel=1e-12)
    # stable below the lower onset, unstable between, stable above the upper one
    for w, unstable in ((0.97 * lo, False), (1.03 * lo, True), (0.97 * hi, True),
                        (1.03 * hi, False)):  # fmt: skip
        assert (leading_growth(GAUSS, w) > 0.0) == unstable, w
    # the exponential through the same v_s is unstable at every slow speed
    assert leading_growth(StribeckCurve(gamma_s_per_rad=1.0 / V_S), 0.5 * lo) > 0.0


def kicked(curve, speed: float, duration_s: float, kick: float = 1e-3) -> SimulationCase:
    bit_torque = N_T * mu_closed(curve, speed) + C_B * speed
    init = InitialState.steady_rotation(rig(), speed, bit_torque, bit_speed_rad_s=speed + kick)
    return SimulationCase(
        rig(), formation(curve), ConstantTorqueDrive(bit_torque), WOB, duration_s, initial=init
    )


@pytest.mark.parametrize(
    ("where", "unstable"),
    [("below_lower", False), ("between", True), ("above_upper", False)],
)
@pytest.mark.parametrize("method", ("kernel", "implicit"))
def test_kicked_sliding_grows_only_between_the_onsets(
    where: str, unstable: bool, method: str
) -> None:
    lo, hi = gauss_onsets()
    speed = {"below_lower": 0.6 * lo, "between": math.sqrt(lo * hi), "above_upper": 1.6 * hi}[where]
    kick = 1e-3 * speed
    r = simulate(kicked(GAUSS, speed, 30.0, kick), solver=SolverOptions(rtol=1e-10, atol=1e-12),
                 output=OutputOptions(sample_hz=20.0), method=method)  # fmt: skip
    assert r.status.ok and r.series is not None
    dev = np.abs(r.series.speed_rad_s[:, -1] - speed)
    late = float(np.max(dev[r.series.t_s >= 25.0]))
    if unstable:
        assert late > 10.0 * kick or any(e.kind == "stick" for e in r.events), late
    else:
        assert r.events == () and late < kick, late


def test_three_steady_speeds_of_a_flat_curve_each_balance_the_torque() -> None:
    """Under the Gaussian curve the steady torque rises from ``T_s``, dips and rises again:
    a torque between ``T_s`` (and the dip) and the hump has three steady speeds."""
    s, f = rig(), formation(GAUSS)
    lo, hi = gauss_onsets()  # with c_r = 0 these are the hump and the dip of the torque

    def torque(w: float) -> float:
        return N_T * mu_closed(GAUSS, w) + C_B * w

    t_m = 0.5 * (max(torque(0.0), torque(hi)) + torque(lo))  # above T_s, below the hump
    rots = steady_rotations(s, f, WOB, ConstantTorqueDrive(t_m))
    assert len(rots) == 3
    speeds = [r.speed_rad_s for r in rots]
    assert speeds[0] < lo < speeds[1] < hi < speeds[2]
    for w in speeds:
        assert torque(w) == pytest.approx(t_m, rel=1e-12)
    assert [r.stable for r in rots] == [True, False, True]


def test_a_viscous_term_gives_an_undamped_string_a_least_torque() -> None:
    """Without any damper the exponential's torque falls for ever (no least torque); a
    viscous term ``mu_v`` makes it ``N (mu_c + mu_v w* + dmu e^{-gamma w*})``, with
    ``w* = ln(dmu gamma / mu_v) / gamma``."""
    from simcore.physics.steady import min_steady_speed_rad_s

    s = rig(bit_damping=0.0)
    plain = formation(StribeckCurve(gamma_s_per_rad=0.9))
    assert math.isinf(min_steady_speed_rad_s(s, plain, WOB))
    mu_v = 0.02
    viscous = formation(StribeckCurve(gamma_s_per_rad=0.9, viscous_s_per_rad=mu_v))
    w_star = math.log((MU_S - MU_C) * 0.9 / mu_v) / 0.9
    assert min_steady_speed_rad_s(s, viscous, WOB) == pytest.approx(w_star, rel=1e-10)


def test_formation_json_keeps_the_old_form_and_takes_a_curve() -> None:
    old = {"name": "rig", "mu_c": 0.5, "mu_s": 0.8, "stribeck_gamma_s_per_rad": 0.3, "rop": None}
    f = formation_from_dict(old)
    assert f.curve == StribeckCurve(gamma_s_per_rad=0.3) and f.to_dict() == old
    assert formation_from_dict({"mu_c": 0.5, "mu_s": 0.8}).curve == StribeckCurve(0.9)
    new = {"name": "rig", "mu_c": 0.5, "mu_s": 0.8, "rop": None,
           "curve": {"kind": "generalised_stribeck", "stribeck_speed_rad_s": 2.0,
                     "shape_exponent": 2.0, "viscous_s_per_rad": 0.01}}  # fmt: skip
    g = formation_from_dict(new)
    assert g.curve == replace(GAUSS, viscous_s_per_rad=0.01)
    assert formation_from_dict(g.to_dict()) == g and g.to_dict() == new


@pytest.mark.parametrize(
    ("body", "field"),
    [
        ({"curve": {"kind": "coulomb"}}, "formation.curve.kind"),
        ({"curve": {"kind": "stribeck", "delta": 2}}, "formation.curve.delta"),
        ({"curve": {"kind": "generalised_stribeck", "stribeck_speed_rad_s": 0.0}},
         "formation.curve.stribeck_speed_rad_s"),
        ({"curve": {"kind": "generalised_stribeck", "stribeck_speed_rad_s": 1.0,
                    "shape_exponent": 0.5}}, "formation.curve.shape_exponent"),
        ({"curve": {"kind": "stribeck", "viscous_s_per_rad": -1.0}},
         "formation.curve.viscous_s_per_rad"),
        ({"curve": {"kind": "stribeck"}, "stribeck_gamma_s_per_rad": 0.9},
         "formation.stribeck_gamma_s_per_rad"),
        ({"curve": "gauss"}, "formation.curve"),
    ],
)  # fmt: skip
def test_bad_curves_name_the_field(body: dict, field: str) -> None:
    with pytest.raises(ParameterError) as err:
        formation_from_dict({"mu_c": 0.5, "mu_s": 0.8, **body})
    assert err.value.field == field


def test_the_shorthand_gamma_is_only_for_the_stribeck_curve() -> None:
    with pytest.raises(ParameterError) as err:
        Formation("x", mu_c=0.5, mu_s=0.8, stribeck_gamma_s_per_rad=0.5, curve=GAUSS)
    assert err.value.field == "formation.stribeck_gamma_s_per_rad"
    f = Formation("x", mu_c=0.5, mu_s=0.8, stribeck_gamma_s_per_rad=0.5)
    assert replace(f, mu_s=0.9).curve == StribeckCurve(0.5)
    assert replace(f, curve=GAUSS).curve == GAUSS


@pytest.mark.parametrize("method", METHODS)
def test_the_break_away_is_the_static_limit_whatever_the_curve(method: str) -> None:
    """From rest the bit holds until the torque reaching it is ``T_s = mu_s R_b W``: the stuck
    phase never reads the curve, so the first slip is at the same time for every curve, and
    the slip law at rest is ``mu_s`` for every curve."""
    base = replace(base_case(), duration_s=8.0)
    first = {}
    for name, curve in CURVES.items():
        case = replace(base, formation=replace(base.formation, curve=curve))
        m = ChainModel.from_case(case)
        assert m.static_limit == pytest.approx(case.formation.mu_s * m.normal_torque, rel=1e-15)
        assert float(case.formation.friction_coefficient(0.0)) == case.formation.mu_s
        r = simulate(case, output=OutputOptions(sample_hz=0.0), method=method)
        first[name] = r.events[0]
    assert {e.kind for e in first.values()} == {"slip"}
    assert len({e.t_s for e in first.values()}) == 1, first
