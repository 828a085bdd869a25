"""A formation with bristles runs under the LuGre law on every path that sets no law, and
its figures do not depend on whether a series is kept.

* the law is the formation's by default: a bristled formation runs LuGre (the same numbers
  as ``friction="lugre"``, not those of ``"hybrid"``), a plain one hybrid (the options a
  result records read ``"hybrid"`` as before); a named law still wins;
* a run kept without a series and a sweep's cell count LuGre's sticks on every step under
  the same threshold rule as the sampled series (:mod:`simcore.solvers.kernel.threshold`):
  the stick fraction, the period and the regime of the unsampled run are the sampled run's;
* a stick-slip map cell of a bristled formation is stick-slip.
"""

from __future__ import annotations

from dataclasses import replace

import pytest

from simcore.solvers.batch import run_batch
from simcore.solvers.dispatch import resolve_method, simulate
from simcore.spec.case import SimulationCase
from simcore.spec.friction_law import Bristles
from simcore.spec.options import OutputOptions, SolverOptions
from simcore.studies.lab_rig import rig_case

COMPILED = ("kernel", "implicit")
UNSAMPLED = OutputOptions(sample_hz=0.0)
FINE = OutputOptions(sample_hz=1000.0)
# the series' rule is linear between samples, the step's count between eight points of each
# step: at 1 kHz the two agree to 1e-3 of stick fraction (measured 0.2227 both), at the
# default 50 Hz to 0.01 (0.2174); the period is the series' oscillation against the mean
# of the counted break-aways' intervals (0.6001 s against 0.6007 s)
STICK_FRACTION_TOL = 1e-3
COARSE_STICK_FRACTION_TOL = 0.01
PERIOD_REL_TOL = 2e-3


def bristled(case: SimulationCase, sigma0: float = 1e3, sigma1: float = 0.2) -> SimulationCase:
    return replace(case, formation=replace(case.formation, bristles=Bristles(sigma0, sigma1)))


@pytest.fixture(scope="module")
def rig() -> SimulationCase:
    return bristled(rig_case(duration_s=10.0))


def test_the_default_law_is_the_formations() -> None:
    plain = rig_case(duration_s=1.0)
    options = SolverOptions()
    assert options.friction is None
    assert options.law_for(plain.formation) == "hybrid"
    assert options.law_for(bristled(plain).formation) == "lugre"
    assert options.law_for(None) == "hybrid"
    assert SolverOptions(friction="hybrid").law_for(bristled(plain).formation) == "hybrid"
    assert options.for_formation(plain.formation) == SolverOptions(friction="hybrid")


@pytest.mark.parametrize("method", COMPILED)
def test_a_bristled_formation_runs_lugre_by_default(rig: SimulationCase, method: str) -> None:
    default = simulate(rig, method=method)
    lugre = simulate(rig, solver=SolverOptions(friction="lugre"), method=method)
    hybrid = simulate(rig, solver=SolverOptions(friction="hybrid"), method=method)
    assert default.solver_options.friction == "lugre"
    assert default.final.speed_rad_s == lugre.final.speed_rad_s
    assert default.summary == lugre.summary
    # the hybrid law locks the bit: its stuck speed is exactly 0, LuGre's creeps
    assert hybrid.summary != lugre.summary
    assert hybrid.final.angle_rad != lugre.final.angle_rad


def test_a_plain_formation_still_runs_hybrid_and_records_it() -> None:
    case = rig_case(duration_s=3.0)
    default = simulate(case, method="kernel")
    hybrid = simulate(case, solver=SolverOptions(friction="hybrid"), method="kernel")
    assert default.solver_options == hybrid.solver_options
    assert default.solver_options.friction == "hybrid"
    assert default.summary == hybrid.summary
    assert default.final == hybrid.final


def test_auto_picks_an_integrator_that_solves_the_formations_law(rig: SimulationCase) -> None:
    # LuGre's table row lists its integrators, the implicit path first
    assert resolve_method(None, SolverOptions(), rig) == "implicit"


@pytest.mark.parametrize("method", COMPILED)
def test_unsampled_lugre_run_has_the_sampled_runs_sticks(rig: SimulationCase, method: str) -> None:
    sampled = simulate(rig, output=FINE, method=method).summary
    coarse = simulate(rig, method=method).summary
    unsampled = simulate(rig, output=UNSAMPLED, method=method).summary
    assert sampled.regime == "stick_slip" and sampled.stick_fraction > 0.2
    assert unsampled.regime == "stick_slip"
    assert unsampled.stick_fraction == pytest.approx(sampled.stick_fraction, abs=STICK_FRACTION_TOL)
    assert unsampled.stick_fraction == pytest.approx(
        coarse.stick_fraction, abs=COARSE_STICK_FRACTION_TOL
    )
    assert sampled.period_s is not None and unsampled.period_s is not None
    assert unsampled.period_s == pytest.approx(sampled.period_s, rel=PERIOD_REL_TOL)
    assert unsampled.first_slip_s == pytest.approx(sampled.first_slip_s, abs=0.02)
    assert unsampled.stick_threshold_rad_s == sampled.stick_threshold_rad_s


@pytest.mark.parametrize("method", COMPILED)
def test_a_lugre_batch_cell_is_stick_slip_as_its_sampled_run(
    rig: SimulationCase, method: str
) -> None:
    sampled = simulate(rig, output=FINE, method=method).summary
    (cell,) = run_batch([rig], workers=1, method=method)
    assert cell.solver.method == method
    assert cell.summary.regime == "stick_slip"
    assert cell.summary.stick_fraction == pytest.approx(
        sampled.stick_fraction, abs=STICK_FRACTION_TOL
    )
    assert cell.summary.period_s == pytest.approx(sampled.period_s, rel=PERIOD_REL_TOL)


def test_a_batch_of_mixed_laws_runs_each_cell_under_its_own(rig: SimulationCase) -> None:
    plain = replace(rig, formation=replace(rig.formation, bristles=None))
    cells = run_batch([plain, rig, plain], workers=1, method="kernel")
    alone = [simulate(c, output=UNSAMPLED, method="kernel").summary for c in (plain, rig)]
    assert [c.summary for c in cells] == [alone[0], alone[1], alone[0]]
    assert cells[0].events and cells[0].summary.stick_fraction > 0.2  # hybrid: located events


def test_a_stick_slip_map_cell_of_a_bristled_formation_is_lugre_stick_slip(
    rig: SimulationCase,
) -> None:
    """The map's cells run without samples through the batch: each is its own run's
    figures (LuGre, sticks counted on every step), not the hybrid law's and not smooth."""
    from simcore.spec.grid import Grid
    from simcore.studies.sweep import sweep

    speed = float(rig.drive.to_dict()["speed_rad_s"])  # type: ignore[arg-type]
    swept = sweep(rig, Grid((speed,), (rig.wob_n,)), workers=1)
    (cell,) = swept.cells
    alone = simulate(rig, output=UNSAMPLED).summary
    hybrid = simulate(rig, solver=SolverOptions(friction="hybrid"), output=UNSAMPLED).summary
    assert cell.regime == "stick_slip"
    assert cell.stick_fraction == alone.stick_fraction
    assert cell.stick_fraction == pytest.approx(0.2227, abs=STICK_FRACTION_TOL)
    assert cell.stick_fraction != pytest.approx(hybrid.stick_fraction, abs=STICK_FRACTION_TOL)


@pytest.mark.parametrize("method", [*COMPILED, "reference"])
def test_the_final_state_reports_the_bristles_steady_deflection(method: str) -> None:
    """Sliding at an imposed speed the bristle sits at ``z_ss = g(w) / sigma0`` (the curve
    without its viscous term); a hybrid run has no bristle to report."""
    from tests.helpers import sliding_case

    w = 3.0
    case = sliding_case(w)
    r = simulate(case, output=UNSAMPLED, method=method)
    g = float(case.formation.friction_coefficient(w)) - 0.05 * w
    assert r.final.bristle_deflection_rad == pytest.approx(g / 2e3, abs=2e-9)
    plain = replace(case, formation=replace(case.formation, bristles=None))
    assert simulate(plain, output=UNSAMPLED, method="kernel").final.bristle_deflection_rad is None


def test_the_series_mode_of_a_lugre_run_is_stick_under_the_threshold(rig: SimulationCase) -> None:
    """The series' mode (an archive's mode column) of a LuGre run marks the threshold's
    sticks: the time its samples say stick is the run's stuck time, and every stick sample
    is slower than the release speed (twice the threshold, the hysteresis)."""
    from simcore.results.threshold import RELEASE_OF_THRESHOLD, stuck_intervals

    r = simulate(rig, output=FINE, method="implicit")
    assert r.series is not None
    t, w, mode = r.series.t_s, r.series.speed_rad_s[:, -1], r.series.mode
    thr = r.summary.stick_threshold_rad_s
    stuck = stuck_intervals(t, w, thr)
    assert len(stuck) > 5
    assert set(mode.tolist()) == {0, 1}
    assert abs(w[mode == 0]).max() < RELEASE_OF_THRESHOLD * thr
    assert abs(w[mode == 1]).min() >= thr  # below it, a sample is inside a stuck interval
    # the stick samples' share of time is the summed stuck intervals' (to a sample each)
    dt = float(t[1] - t[0])
    stuck_s = float((stuck[:, 1] - stuck[:, 0]).sum())
    assert dt * (mode == 0).sum() == pytest.approx(stuck_s, abs=2 * dt * len(stuck))
