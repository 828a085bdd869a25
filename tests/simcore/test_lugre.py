"""The LuGre law (Canudas de Wit et al. 1995) on every integrator, against truths it cannot bias.

* steady sliding: the torque is the friction curve itself, ``R_b W mu(w)``, and the bristle
  sits at ``z_ss = mu(w) / sigma0``;
* presliding under a slow torque ramp: the bit is a spring, ``phi_b = T / (R_b W sigma0)``
  well below break-away, and ``phi_b = -(mu_s / sigma0) ln(1 - T / (R_b W mu_s))`` (the
  bristle equation's quasi-static solution at ``w ~ 0``) up to near it;
* the compiled explicit and implicit paths and scipy's Radau agree on a stick-slip cycle;
* the hybrid law is LuGre's rigid-bristle limit: as ``sigma0`` grows, period and stick
  fraction approach the hybrid run's;
* passivity: the friction's work exceeds the bristle's stored energy change.

The spec's own checks (JSON round trip, bounds, the law without bristles) come first.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from simcore.errors import ParameterError
from simcore.physics.chain import ChainModel
from simcore.results.threshold import STICK_THRESHOLD_RAD_S
from simcore.solvers.dispatch import resolve_method, simulate
from simcore.spec.case import SimulationCase
from simcore.spec.drillstring import Bit, DrillString
from simcore.spec.drive import ConstantTorqueDrive
from simcore.spec.formation import Formation
from simcore.spec.friction_law import FRICTION_LAWS, Bristles
from simcore.spec.options import OutputOptions, SolverOptions
from simcore.spec.plain import formation_from_dict
from simcore.spec.schedule import Schedule
from simcore.studies.lab_rig import rig_case
from tests.helpers import sliding_case

LUGRE = SolverOptions(friction="lugre")
COMPILED = ("kernel", "implicit")


def with_bristles(case: SimulationCase, sigma0: float, sigma1: float) -> SimulationCase:
    f = replace(case.formation, bristles=Bristles(sigma0, sigma1))
    return replace(case, formation=f)


# -- the spec -------------------------------------------------------------------------------


def test_bristles_round_trip_through_json_and_are_absent_when_none() -> None:
    f = Formation("rig", mu_c=0.5, mu_s=0.8, bristles=Bristles(2.5e3, 0.3))
    d = f.to_dict()
    assert d["bristles"] == {"stiffness_per_rad": 2.5e3, "damping_s_per_rad": 0.3}
    assert formation_from_dict(d) == f
    plain = Formation("rig", mu_c=0.5, mu_s=0.8)
    assert "bristles" not in plain.to_dict()  # stored formations keep their keys


@pytest.mark.parametrize(
    ("body", "field"),
    [
        ({"stiffness_per_rad": 0.0, "damping_s_per_rad": 0.1}, "stiffness_per_rad"),
        ({"stiffness_per_rad": 1e9, "damping_s_per_rad": 0.1}, "stiffness_per_rad"),
        ({"stiffness_per_rad": 1e3, "damping_s_per_rad": -1.0}, "damping_s_per_rad"),
    ],
)
def test_bristles_out_of_bounds_name_their_field(body: dict, field: str) -> None:
    with pytest.raises(ParameterError, match=f"formation.bristles.{field}"):
        formation_from_dict({"mu_c": 0.5, "mu_s": 0.8, "bristles": body})


def test_unknown_bristle_key_is_refused_with_the_field() -> None:
    with pytest.raises(ParameterError, match="formation.bristles"):
        formation_from_dict({"mu_c": 0.5, "mu_s": 0.8, "bristles": {"sigma0": 1.0}})


@pytest.mark.parametrize("method", ["kernel", "implicit", "reference"])
def test_lugre_without_bristles_names_formation_bristles(method: str) -> None:
    with pytest.raises(ParameterError, match="formation.bristles"):
        simulate(rig_case(duration_s=1.0), solver=LUGRE, method=method)


def test_the_options_literal_is_the_tables_laws() -> None:
    """``FrictionModel`` is written out for the type checker: it must name the table's rows."""
    import typing

    from simcore.spec.options import FrictionModel

    assert set(typing.get_args(FrictionModel)) == set(FRICTION_LAWS)


def test_the_table_prefers_the_implicit_path_and_auto_takes_it() -> None:
    assert FRICTION_LAWS["lugre"].integrators[0] == "implicit"
    case = with_bristles(rig_case(duration_s=1.0), 1e3, 0.2)
    assert resolve_method("auto", LUGRE, case) == "implicit"
    assert resolve_method("kernel", LUGRE, case) == "kernel"
    audit = SolverOptions(friction="lugre", energy_audit=True)
    assert resolve_method("implicit", audit, case) == "reference"


# -- (a) steady sliding ---------------------------------------------------------------------


@pytest.mark.parametrize("method", [*COMPILED, "reference"])
def test_steady_sliding_carries_the_curve_and_the_bristle_sits_at_z_ss(method: str) -> None:
    w = 3.0
    case = sliding_case(w)
    r = simulate(case, solver=LUGRE, output=OutputOptions(sample_hz=10.0), method=method)
    assert r.status.value == "success"
    assert r.final.speed_rad_s[-1] == pytest.approx(w, rel=1e-6)
    f, nt = case.formation, 0.02 * 500.0
    mu = float(f.friction_coefficient(w))  # the whole curve, its viscous term included
    expected = nt * mu + 0.3 * w  # + the bit's own damping c_b w
    assert r.final.link_torque_nm[-1] == pytest.approx(expected, rel=1e-6)
    assert r.series is not None
    # the series' torque holds sigma1 dz/dt, which amplifies the state's error in z (atol
    # 1e-9 rad) by R W sigma1 sigma0 |w| / g ~ 8e4 N m/rad here: 1e-4 N m
    assert -r.series.bit_friction_torque_nm[-1] == pytest.approx(expected, abs=2e-4)
    m = ChainModel.from_case(case, "lugre")
    g = mu - 0.05 * w  # the curve without its viscous term
    if method != "reference":  # the compiled paths' final state holds the bristle
        from simcore.solvers.dispatch import SOLVERS

        raw = SOLVERS[(method, "lugre")](case, LUGRE, OutputOptions(sample_hz=0.0))
        # z to the run's atol (1e-9 rad on 2e-4)
        assert raw.final_y[m.bristle_index] == pytest.approx(g / 2e3, abs=2e-9)


# -- (b) presliding -------------------------------------------------------------------------


def ramp_case(fraction: float, duration_s: float = 40.0) -> SimulationCase:
    """The bit at rest under a drive torque ramped from 0 to ``fraction`` of break-away
    ``R_b W mu_s`` over the run: slow against the presliding spring's period."""
    string = DrillString.from_lumped(
        drive_inertia_kg_m2=0.5,
        bit_inertia_kg_m2=0.1,
        stiffness_nm_per_rad=[10.0],
        damping_nms_per_rad=[1.0],
        drive_damping_nms_per_rad=0.0,
        bit=Bit(radius_m=0.02, damping_nms_per_rad=0.0),
    )
    f = Formation("ramp", mu_c=0.5, mu_s=0.8, bristles=Bristles(1e3, 2.0))
    top = fraction * 0.02 * 500.0 * 0.8
    sched = Schedule((0.0, duration_s), (1e-9, top), "drive.torque_nm")
    drive = ConstantTorqueDrive(1e-9, schedule=sched)
    return SimulationCase(string, f, drive, 500.0, duration_s)


@pytest.mark.parametrize("method", COMPILED)
def test_presliding_well_below_break_away_is_a_linear_spring(method: str) -> None:
    case = ramp_case(0.05)
    r = simulate(case, solver=LUGRE, output=OutputOptions(sample_hz=20.0), method=method)
    assert r.series is not None
    s = r.series
    later = s.t_s > 5.0
    phi_b = s.angle_rad[later, -1]
    spring = s.link_torque_nm[later, -1] / (0.02 * 500.0 * 1e3)
    # z = T / (R W sigma0) to first order in T / (R W mu_s) = 0.05: 2.6 % at the ramp's top
    np.testing.assert_allclose(phi_b, spring, rtol=0.03)
    assert r.summary.stick_fraction == 1.0 and r.summary.regime == "stuck"


@pytest.mark.parametrize("method", COMPILED)
def test_presliding_follows_the_bristles_quasi_static_solution(method: str) -> None:
    case = ramp_case(0.6)
    r = simulate(case, solver=LUGRE, output=OutputOptions(sample_hz=20.0), method=method)
    assert r.series is not None
    s = r.series
    later = s.t_s > 5.0
    t_e = s.link_torque_nm[later, -1]
    closed = -(0.8 / 1e3) * np.log1p(-t_e / (0.02 * 500.0 * 0.8))
    np.testing.assert_allclose(s.angle_rad[later, -1], closed, rtol=2e-3)
    assert np.max(np.abs(s.speed_rad_s[:, -1])) < STICK_THRESHOLD_RAD_S  # never released


# -- (c) the three paths agree on stick-slip ------------------------------------------------


@pytest.fixture(scope="module")
def rig_runs() -> dict[str, object]:
    case = with_bristles(rig_case(duration_s=10.0), 1e3, 0.2)
    out = OutputOptions(sample_hz=500.0)
    return {m: simulate(case, solver=LUGRE, output=out, method=m) for m in (*COMPILED, "reference")}


def test_explicit_implicit_and_reference_agree_on_the_rigs_stick_slip(rig_runs: dict) -> None:
    ref = rig_runs["reference"]
    assert ref.summary.regime == "stick_slip" and ref.summary.stick_fraction > 0.2
    for m in COMPILED:
        r = rig_runs[m]
        assert r.solver.method == m and r.solver.events == 0
        # all three at rtol 1e-6: the figures agree far inside what the threshold rule resolves
        assert r.summary.stick_fraction == pytest.approx(ref.summary.stick_fraction, abs=1e-4)
        assert r.summary.period_s == pytest.approx(ref.summary.period_s, rel=1e-4)
        assert r.summary.bit_speed_mean_rad_s == pytest.approx(
            ref.summary.bit_speed_mean_rad_s, rel=1e-5
        )
        np.testing.assert_allclose(
            r.series.speed_rad_s[:, -1], ref.series.speed_rad_s[:, -1], atol=2e-3
        )


def test_a_presliding_bit_counts_as_stuck_under_the_threshold(rig_runs: dict) -> None:
    r = rig_runs["implicit"]
    s = r.series
    w = s.speed_rad_s[:, -1]
    # a simulated bit's creep is no noise: a bristled run's default is the 1 r/min floor
    thr = r.summary.stick_threshold_rad_s
    assert thr == STICK_THRESHOLD_RAD_S
    slow = np.abs(w) < thr
    moving = s.t_s > 0.0  # (it starts at rest)
    assert np.all(w[slow & moving] != 0.0)  # never exactly at rest: it creeps on its bristles
    # the law has no stick mode: the series' stick is the threshold's
    assert np.all(s.mode[slow] == 0)
    window = s.t_s >= r.summary.settled_window_s[0]
    counted = float(np.mean(slow[window]))  # the samples' own count, 500 Hz
    assert r.summary.stick_fraction == pytest.approx(counted, abs=0.01)
    assert r.summary.cycles_stuck and r.summary.cycles_stuck >= 5


# -- (d) the rigid-bristle limit ------------------------------------------------------------


def test_stiffer_bristles_approach_the_hybrid_law() -> None:
    """The bristle's compliance lets the bit creep ~ mu_s / sigma0 before it breaks away
    and delays its stick: both vanish as sigma0 grows (sigma1 ~ sigma0^-1/2 keeps the
    presliding spring's damping ratio). Tolerance at sigma0 = 1e5: 1e-3 of the period and
    0.005 of stick fraction (the threshold rule at 1 kHz resolves ~0.002)."""
    case = rig_case(duration_s=20.0)
    # one fixed threshold (2 r/min, the record's definition) for both laws: the default
    # rule would read the bristle's presliding ringing as noise and raise LuGre's
    out = OutputOptions(sample_hz=1000.0, stick_threshold_rad_s=2.0 * STICK_THRESHOLD_RAD_S)
    hybrid = simulate(case, output=out, method="kernel").summary
    errors = []
    for s0 in (1e2, 1e3, 1e4, 1e5):
        lug = simulate(
            with_bristles(case, s0, 0.2 / math.sqrt(s0 / 1e3)),
            solver=LUGRE,
            output=out,
            method="implicit",
        ).summary
        assert lug.regime == "stick_slip"
        errors.append(
            (abs(lug.period_s - hybrid.period_s), abs(lug.stick_fraction - hybrid.stick_fraction))
        )
    period_err = [e[0] for e in errors]
    assert all(a > b for a, b in zip(period_err, period_err[1:], strict=False))
    assert period_err[-1] < 1e-3 * hybrid.period_s
    assert errors[0][1] > 0.1  # the soft bristle is another model: the test can tell
    assert errors[-1][1] < 0.005 and errors[-2][1] < 0.01


# -- (e) passivity --------------------------------------------------------------------------


def test_friction_work_exceeds_the_bristles_stored_energy() -> None:
    """[BO00]: with sigma1 <= 4 g / |w| the map w -> T is passive with storage
    R W sigma0 z^2 / 2, so the friction's work from 0 to T is at least its change. Here
    g >= mu_c = 0.5, |w| < 4 rad/s: sigma1 = 0.2 < 0.5. The energy audit (reference path)
    must also close the whole balance, which checks it integrates the right friction."""
    case = with_bristles(rig_case(duration_s=6.0), 1e3, 0.2)
    solver = SolverOptions(friction="lugre", energy_audit=True, rtol=1e-8, atol=1e-11)
    r = simulate(case, solver=solver, output=OutputOptions(sample_hz=200.0))
    assert r.solver.method == "reference" and r.energy is not None
    assert r.summary.regime == "stick_slip"
    assert float(np.max(r.series.speed_rad_s[:, -1])) < 4.0
    m = ChainModel.from_case(case, "lugre")
    from simcore.physics.chain import initial_vector
    from simcore.solvers.dispatch import SOLVERS

    raw = SOLVERS[("reference", "lugre")](case, solver, OutputOptions(sample_hz=0.0))
    z0 = initial_vector(case, m)[m.bristle_index]
    z1 = raw.final_y[m.bristle_index]
    nt = 0.02 * 500.0
    stored = nt * 1e3 * (z1**2 - z0**2) / 2.0
    e = r.energy
    assert e.friction_loss_j > 0.0
    assert e.friction_loss_j >= stored - 1e-9
    balance = e.kinetic_change_j + e.elastic_change_j + e.damping_loss_j + e.friction_loss_j
    assert balance == pytest.approx(e.drive_work_j, rel=1e-5)


# -- the implicit stage's bristle -----------------------------------------------------------


@pytest.mark.parametrize("curve", ["stribeck", "gauss"])
def test_the_stages_bristle_solves_its_equation_and_its_slope_is_the_difference(
    curve: str,
) -> None:
    """:func:`sdirk.bristle_law`: ``Z`` solves the stage's ``Z = zb + hg dz/dt(wb, Z)`` and
    the slope the Newton iteration uses is the finite difference of ``T_f(wb)``."""
    from simcore.solvers.kernel.sdirk import bristle_law
    from simcore.solvers.kernel.solve import pack_model

    case = sliding_case(1.0)
    if curve == "stribeck":
        f = Formation("s", mu_c=0.4, mu_s=0.6, bristles=Bristles(2e3, 0.5))
        case = replace(case, formation=f)
    m = ChainModel.from_case(case, "lugre")
    fp = pack_model(m)
    from simcore.physics.chain import lugre_friction

    for hg in (1e-5, 1e-3):
        for wb in (-2.0, -0.3, 1e-4, 0.2, 0.7, 3.0):
            zb = 0.5 * float(m.mu_s) / 2e3 * (1.0 if wb > 0 else -0.3)
            tf, slope, zs = bristle_law(fp, wb, zb, hg, 0.0)
            tf_ref, zdot = lugre_friction(wb, zs, m)
            assert zs == pytest.approx(zb + hg * float(zdot), rel=1e-12, abs=1e-18)
            assert tf == pytest.approx(float(tf_ref), rel=1e-9)
            d = 1e-7 * max(1.0, abs(wb))
            fd = (
                bristle_law(fp, wb + d, zb, hg, 0.0)[0] - bristle_law(fp, wb - d, zb, hg, 0.0)[0]
            ) / (2 * d)
            assert slope == pytest.approx(fd, rel=1e-5), (hg, wb, slope, fd)


def test_the_three_paths_agree_under_a_wob_schedule() -> None:
    """The normalised bristle under a WOB that steps down and ramps up: the normal torque
    moves, z does not jump."""
    base = with_bristles(rig_case(duration_s=6.0), 1e3, 0.2)
    sched = Schedule((0.0, 2.0, 2.0, 4.0), (500.0, 500.0, 350.0, 550.0), "wob_n")
    case = replace(base, wob_schedule=sched)
    out = OutputOptions(sample_hz=200.0)
    runs = {m: simulate(case, solver=LUGRE, output=out, method=m) for m in (*COMPILED, "reference")}
    ref = runs["reference"].series.speed_rad_s[:, -1]
    for m in COMPILED:
        assert runs[m].status.value == "success"
        np.testing.assert_allclose(runs[m].series.speed_rad_s[:, -1], ref, atol=2e-3)
