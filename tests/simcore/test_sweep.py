"""Grid sweeps: the case-study grids' structure, agreement with single runs, kept series."""

from __future__ import annotations

import math

import pytest

from simcore import (
    ConstantTorqueDrive,
    Grid,
    OutputOptions,
    ParameterError,
    SimulationCase,
    SpeedControlledDrive,
    case_study,
    presets,
    simulate,
    sweep,
)
from tests.helpers import eq6


def soft_template(duration_s: float, drive=None) -> SimulationCase:
    return SimulationCase(
        presets.wang2023_case_study(),
        presets.soft(),
        drive or ConstantTorqueDrive(3000.0),
        93e3,
        duration_s,
    )


@pytest.fixture(scope="module")
def case_study_sweeps():
    """The paper's three grids (docs/model.md section 7), 300 s per cell, from rest."""
    return [sweep(study.template, study.grid) for study in case_study()]


def _free(cell) -> bool:
    return cell.ok and cell.regime == "smooth"


def test_case_study_grids_start_in_stick_slip(case_study_sweeps) -> None:
    for s in case_study_sweeps:
        assert len(s.cells) == 36
        start = s.cell(min(s.values), max(s.wobs_n))
        assert start.regime == "stick_slip", s.formation.name
        assert all(c.ok for c in s.cells)


def test_more_torque_and_less_wob_do_not_bring_stick_slip_back(case_study_sweeps) -> None:
    for s in case_study_sweeps:
        for c in s.cells:
            if not _free(c):
                continue
            for d in s.cells:
                if d.value >= c.value and d.wob_n <= c.wob_n:
                    assert _free(d), (s.formation.name, c.key, d.key, d.regime)
        # and the grid is not trivially free: some cell of each grid does stick-slip
        assert any(c.regime == "stick_slip" for c in s.cells)
        assert any(_free(c) for c in s.cells)


def test_rop_rises_with_torque_among_free_cells(case_study_sweeps) -> None:
    for s in case_study_sweeps:
        for w in s.wobs_n:
            rops = [c.rop_mean_m_per_h for c in s.row(w) if _free(c)]
            assert all(b > a for a, b in zip(rops, rops[1:], strict=False)), (
                s.formation.name,
                w,
                rops,
            )
            # smooth rotation: the peak is the mean, and the bit turns faster with more torque
            for c in s.row(w):
                if _free(c):
                    assert c.rop_peak_m_per_h == pytest.approx(c.rop_mean_m_per_h, rel=1e-4)
                    assert c.ssi is not None and c.ssi < 1e-3


def test_rop_falls_with_formation_hardness(case_study_sweeps) -> None:
    soft, medium, hard = case_study_sweeps
    # at 93 kN and the highest torque of each grid the bit turns smoothly: each formation's
    # ROP is eq. 6 written out by hand at the cell's mean speed (harder rock drills slower)
    r = []
    for name, s in zip(("soft", "medium_hard", "hard"), (soft, medium, hard), strict=True):
        c = s.cell(max(s.values), 93e3)
        assert c.regime == "smooth" and c.rop_mean_m_per_h is not None
        n_rpm = c.bit_speed_mean_rad_s * 60.0 / (2.0 * math.pi)
        assert c.rop_mean_m_per_h == pytest.approx(float(eq6(name, 93.0, n_rpm)), rel=1e-4)
        r.append(c.rop_mean_m_per_h)
    assert r[0] > r[1] > r[2] > 0


def test_cells_match_single_runs_and_progress_counts() -> None:
    string, formation = presets.wang2023_case_study(), presets.soft()
    calls = []
    s = sweep(
        soft_template(60.0),
        Grid((3000.0, 4200.0), (93e3, 58e3)),
        progress=lambda d, t: calls.append((d, t)),
        workers=1,
    )
    assert [c.key for c in s.cells] == [
        (3000.0, 93e3),
        (4200.0, 93e3),
        (3000.0, 58e3),
        (4200.0, 58e3),
    ]
    assert calls[-1] == (4, 4) and [d for d, _ in calls] == sorted(d for d, _ in calls)
    for c in s.cells:
        one = simulate(
            SimulationCase(
                string=string,
                formation=formation,
                drive=ConstantTorqueDrive(c.value),
                wob_n=c.wob_n,
                duration_s=60.0,
            ),
            output=OutputOptions(sample_hz=0.0),
        )
        assert c.regime == one.summary.regime
        assert c.rop_mean_m_per_h == pytest.approx(one.summary.rop_mean_m_per_h, rel=1e-9)
        assert c.initial_state == "rest"
    assert s.results == ()


def test_sample_hz_keeps_each_cells_full_result() -> None:
    s = sweep(
        soft_template(20.0), Grid((3000.0, 4200.0), (93e3,)), output=OutputOptions(sample_hz=10.0)
    )
    assert len(s.results) == 2
    for c, r in zip(s.cells, s.results, strict=True):
        assert r.series is not None and len(r.series) == 201
        assert r.case.drive.torque_nm == c.value and r.summary.regime == c.regime


def test_speed_sweep_and_json_keys() -> None:
    s = sweep(
        soft_template(300.0, SpeedControlledDrive(speed_rad_s=1.0)), Grid((2.0, 6.0), (80e3,))
    )
    assert s.control == "speed"
    d = s.cells[0].to_dict()
    assert "speed_rad_s" in d and "torque_nm" not in d
    # a PI speed loop at 6 rad/s settles to smooth rotation at its set point; 2 rad/s does not
    fast = s.cell(6.0, 80e3)
    assert fast.regime == "smooth"
    assert fast.bit_speed_mean_rad_s == pytest.approx(6.0, rel=1e-3)
    assert s.cell(2.0, 80e3).regime == "stick_slip"


@pytest.mark.parametrize(
    ("values", "wobs", "field"),
    [
        ([], [9e4], "grid.values"),
        (["3000"], [9e4], "grid.values[0]"),
        ([3000.0], [9e4, -5.0], "grid.wobs_n[1]"),
        ([3000.0, 3000.0], [9e4], "grid.values"),
    ],
)
def test_bad_grids_raise_naming_the_field(values, wobs, field) -> None:
    with pytest.raises(ParameterError) as err:
        Grid(values, wobs)
    assert err.value.field == field


def test_a_control_value_the_drive_cannot_take_names_grid_and_drive_field() -> None:
    with pytest.raises(ParameterError) as err:
        sweep(soft_template(1.0, SpeedControlledDrive(1.0)), Grid((1.0, 500.0), (9e4,)))
    assert err.value.field == "grid.values[1] (speed_rad_s)" and err.value.unit == "rad/s"


def test_the_sweep_s_output_options_set_the_settled_window() -> None:
    """Bug fixed: sweep() took no output options, so its settled window could not change."""
    grid = Grid((3900.0,), (86e3,))
    half = sweep(soft_template(30.0), grid, workers=1).cells[0]
    tail = sweep(
        soft_template(30.0),
        grid,
        output=OutputOptions(sample_hz=0.0, settled_fraction=0.1),
        workers=1,
    ).cells[0]
    case = SimulationCase(
        presets.wang2023_case_study(), presets.soft(), ConstantTorqueDrive(3900.0), 86e3, 30.0
    )
    one = simulate(case, output=OutputOptions(sample_hz=0.0, settled_fraction=0.1))
    assert tail.bit_speed_mean_rad_s == pytest.approx(one.summary.bit_speed_mean_rad_s, rel=1e-12)
    assert tail.bit_speed_mean_rad_s != half.bit_speed_mean_rad_s
