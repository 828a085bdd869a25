"""The implicit path against the explicit kernel on chains both can run, its cost in steps,
the choice of integrator, and the damping rules against closed forms."""

from __future__ import annotations

import numpy as np
import pytest

from simcore import (
    Bit,
    ConstantTorqueDrive,
    Formation,
    OutputOptions,
    ParameterError,
    SimulationCase,
    SolverOptions,
    SpeedControlledDrive,
    simulate,
)
from simcore.solvers.dispatch import INTEGRATORS
from simcore.spec.damping import Distributed, Modal, StiffnessProportional
from simcore.spec.geometry import Section, from_sections
from simcore.spec.plain import string_from_dict
from simcore.spec.presets import string_preset, wang2023, wang2023_base

PIPE_M, COLLAR_M = 3000.0, 200.0


def field_chain(n_pipe: int, n_collar: int, *, rpm: float = 30.0, duration_s: float = 60.0):
    """A field chain: 5-in pipe, 6.5-in collars, 8.5-in bit, PI at ``rpm``, 80 kN."""
    string = from_sections(
        sections=[
            Section(PIPE_M, 0.127, 0.1086, n_pipe, label="pipe"),
            Section(COLLAR_M, 0.1651, 0.0714, n_collar, label="collar"),
        ],
        drive_inertia_kg_m2=930.0,
        bit_inertia_kg_m2=100.0,
        bit=Bit(0.10795, 50.0),
        drive_damping_nms_per_rad=425.0,
    )
    return SimulationCase(
        string, wang2023_base(), SpeedControlledDrive.from_rpm(rpm), 80_000.0, duration_s
    )


def compare(case: SimulationCase, tol_event_s: float) -> tuple[object, object]:
    ref = simulate(case, method="kernel")
    new = simulate(case, method="implicit")
    assert ref.status.ok and new.status.ok
    assert [e.kind for e in new.events] == [e.kind for e in ref.events]
    t_ref = np.array([e.t_s for e in ref.events])
    t_new = np.array([e.t_s for e in new.events])
    assert np.max(np.abs(t_new - t_ref)) < tol_event_s
    a, b = new.summary, ref.summary
    assert a.regime == b.regime
    assert a.bit_speed_mean_rad_s == pytest.approx(b.bit_speed_mean_rad_s, rel=1e-4)
    assert a.bit_speed_max_rad_s == pytest.approx(b.bit_speed_max_rad_s, rel=1e-4)
    assert a.stick_fraction == pytest.approx(b.stick_fraction, abs=1e-4)
    if b.period_s is not None:
        assert a.period_s == pytest.approx(b.period_s, rel=1e-4)
    if b.ssi is not None:
        assert a.ssi == pytest.approx(b.ssi, rel=1e-3)
    return new, ref


@pytest.mark.parametrize(("n_pipe", "n_collar"), [(9, 1), (18, 2)])
def test_stick_slip_of_a_field_chain_agrees_with_the_explicit_kernel(
    n_pipe: int, n_collar: int
) -> None:
    new, ref = compare(field_chain(n_pipe, n_collar), tol_event_s=1e-4)
    assert new.summary.regime == "stick_slip" and len(ref.events) >= 10
    # the same sampled series, to the solvers' tolerance
    assert new.series is not None and ref.series is not None
    scale = float(np.max(np.abs(ref.series.speed_rad_s)))
    assert np.max(np.abs(new.series.speed_rad_s - ref.series.speed_rad_s)) < 1e-3 * scale


def test_the_paper_chain_agrees_with_the_explicit_kernel() -> None:
    case = SimulationCase(wang2023(), wang2023_base(), ConstantTorqueDrive(9400.0), 97_347.0, 100.0)
    new, _ = compare(case, tol_event_s=1e-5)
    assert new.solver.method == "implicit"


def lab_rig(duration_s: float) -> SimulationCase:
    """A lab rig: a 6 mm steel rod of four light elements, a stiff PI loop."""
    string = from_sections(
        sections=[Section(1.0, 0.006, 0.0, 4, label="rod")],
        drive_inertia_kg_m2=2e-3,
        bit_inertia_kg_m2=0.02,
        bit=Bit(0.05, 1e-4),
        drive_damping_nms_per_rad=1e-4,
        damping=StiffnessProportional(0.002),
    )
    return SimulationCase(
        string,
        Formation("lab", mu_c=0.5, mu_s=0.8, stribeck_gamma_s_per_rad=3.0),
        SpeedControlledDrive(1.0, kp_nms_per_rad=1.0, ki_nm_per_rad=5.0, torque_limit_nm=5.0),
        40.0,
        duration_s,
    )


def test_a_stiff_lab_rig_agrees_with_the_explicit_kernel_and_is_chosen_implicit() -> None:
    new, ref = compare(lab_rig(0.75), tol_event_s=1e-6)
    assert len(ref.events) >= 3
    assert ref.solver.steps > 300 * new.solver.steps  # the explicit kernel crawls here
    assert simulate(lab_rig(0.1)).solver.method == "implicit"  # chosen by itself


def test_steps_do_not_grow_with_the_number_of_elements() -> None:
    """The cost budget of the implicit path: steps set by the dynamics, not by the elements."""
    steps = {
        n: simulate(field_chain(n - 2 - (n - 2) // 10, (n - 2) // 10), method="implicit")
        for n in (22, 102, 402)
    }
    counts = [r.solver.steps for r in steps.values()]
    assert max(counts) < 1.25 * min(counts)
    assert all(r.summary.regime == "stick_slip" for r in steps.values())
    assert all(r.solver.method == "implicit" for r in steps.values())


def test_auto_chooses_the_cheaper_path_and_records_it() -> None:
    paper = simulate(
        SimulationCase(wang2023(), wang2023_base(), ConstantTorqueDrive(9400.0), 97_347.0, 10.0)
    )
    assert paper.solver.method == "kernel"
    field = simulate(field_chain(45, 5, duration_s=5.0))
    assert field.solver.method == "implicit"
    assert field.to_dict()["solver"]["method"] == "implicit"  # type: ignore[index]
    assert field.to_dict()["damping"].startswith("stiffness_proportional")  # type: ignore[union-attr]


def test_wall_damping_takes_the_implicit_path_and_sets_the_free_spinning_speed() -> None:
    """Off bottom a constant torque spins the string up to ``T / (c_r + sum d_i + c_b)``."""
    d_per_m = 1.0
    string = from_sections(
        sections=[Section(1000.0, 0.127, 0.1086, 50, label="pipe")],
        drive_inertia_kg_m2=50.0,
        bit_inertia_kg_m2=10.0,
        bit=Bit(0.10795, 30.0),
        drive_damping_nms_per_rad=20.0,
        damping=Distributed(d_per_m, per_stiffness_s=0.01),
    )
    assert sum(string.wall_damping()) == pytest.approx(1000.0 * d_per_m)
    torque = 5000.0
    case = SimulationCase(string, wang2023_base(), ConstantTorqueDrive(torque), 0.0, 20.0)
    result = simulate(case, output=OutputOptions(sample_hz=0.0))
    assert result.solver.method == "implicit"
    # asked for by name, the explicit kernel hands the wall damping it lacks on
    assert simulate(case, method="kernel", output=OutputOptions(sample_hz=0.0)).solver.method == (
        "implicit"
    )
    with pytest.raises(ParameterError, match="wall"):
        INTEGRATORS["kernel"](case, SolverOptions(), OutputOptions())
    w = np.array(result.final.speed_rad_s)
    assert w == pytest.approx(torque / (20.0 + 1000.0 * d_per_m + 30.0), rel=1e-6)
    # the reference path, which has the same model, agrees
    ref = simulate(
        SimulationCase(string, wang2023_base(), ConstantTorqueDrive(torque), 0.0, 2.0),
        method="reference",
        solver=SolverOptions(rtol=1e-8, atol=1e-10),
    )
    short = simulate(
        SimulationCase(string, wang2023_base(), ConstantTorqueDrive(torque), 0.0, 2.0),
        method="implicit",
    )
    assert np.array(short.final.speed_rad_s) == pytest.approx(
        np.array(ref.final.speed_rad_s), rel=1e-4
    )


def test_modal_damping_meets_its_ratios_in_the_first_two_modes() -> None:
    """The damped chain's eigenvalues ``lambda``: ``zeta = -Re lambda / |lambda|``."""
    string = from_sections(
        sections=[
            Section(2000.0, 0.127, 0.1086, 40, label="pipe"),
            Section(200.0, 0.1651, 0.0714, 10, label="collar"),
        ],
        drive_inertia_kg_m2=930.0,
        bit_inertia_kg_m2=50.0,
        bit=Bit(0.10795, 0.0),
        drive_damping_nms_per_rad=0.0,
        damping=Modal(0.03, 0.06),
    )
    j, k, c = string.arrays()
    d = string.wall_damping()
    n = len(j) - 1  # drive clamped
    kk = np.zeros((n + 1, n + 1))
    cc = np.diag(d)
    for i in range(n):
        for mat, v in ((kk, k[i]), (cc, c[i])):
            mat[i, i] += v
            mat[i + 1, i + 1] += v
            mat[i, i + 1] -= v
            mat[i + 1, i] -= v
    kk, cc, mm = kk[1:, 1:], cc[1:, 1:], np.diag(j[1:])
    a = np.block(
        [[np.zeros((n, n)), np.eye(n)], [-np.linalg.solve(mm, kk), -np.linalg.solve(mm, cc)]]
    )
    lam = np.linalg.eigvals(a)
    lam = lam[lam.imag > 0]
    lam = lam[np.argsort(np.abs(lam))]
    zeta = -lam.real / np.abs(lam)
    assert zeta[:2] == pytest.approx([0.03, 0.06], rel=1e-6)
    assert "modal" in string.damping
    with pytest.raises(ParameterError, match="damping.ratio_2"):
        from_sections(
            sections=[Section(2000.0, 0.127, 0.1086, 40, label="pipe")],
            drive_inertia_kg_m2=930.0,
            bit_inertia_kg_m2=50.0,
            bit=Bit(0.10795, 0.0),
            drive_damping_nms_per_rad=0.0,
            damping=Modal(0.05, 0.001),
        )


def test_sections_json_builds_the_string_the_api_and_cli_take() -> None:
    data = {
        "geometry": {
            "sections": [
                {
                    "label": "dp",
                    "length_m": 3000.0,
                    "outer_diameter_m": 0.127,
                    "inner_diameter_m": 0.1086,
                    "element_length_m": 30.0,
                    "extra_inertia_kg_m2": 78.0,
                },
                {
                    "label": "hwdp",
                    "length_m": 140.0,
                    "outer_diameter_m": 0.127,
                    "inner_diameter_m": 0.0762,
                    "n_elements": 7,
                },
                {
                    "label": "dc",
                    "length_m": 180.0,
                    "outer_diameter_m": 0.1651,
                    "inner_diameter_m": 0.0714,
                    "element_length_m": 9.0,
                },
            ],
            "drive_inertia_kg_m2": 930.0,
            "bit_inertia_kg_m2": 0.5,
            "bit": {"radius_m": 0.10795, "damping_nms_per_rad": 50.0},
            "drive_damping_nms_per_rad": 425.0,
            "damping": {"kind": "distributed", "wall_nms_per_rad_per_m": 0.01},
        }
    }
    s = string_from_dict(data)
    assert s.n_elements == 100 + 7 + 20 + 2
    assert s.element_names()[1] == "dp_1" and s.element_names()[-2] == "dc_20"
    assert s.depth_m is not None and s.depth_m[-1] == pytest.approx(3320.0)
    ip = np.pi * (0.127**4 - 0.1086**4) / 32.0
    assert sum(s.inertia_kg_m2[1:101]) == pytest.approx(7850.0 * ip * 3000.0 + 78.0)
    assert s.damping.startswith("distributed")
    bad = {
        "geometry": {
            **data["geometry"],
            "sections": [{**data["geometry"]["sections"][0], "n_elements": 3}],
        }
    }
    with pytest.raises(ParameterError, match=r"sections\[0\]"):
        string_from_dict(bad)
    with pytest.raises(ParameterError, match="damping.kind"):
        string_from_dict({"geometry": {**data["geometry"], "damping": {"kind": "magic"}}})


def test_the_field_preset_is_a_four_section_string_damped_per_unit_length() -> None:
    s = string_preset("field_5in_8half")
    names = s.element_names()
    assert names[1] == "drill_pipe_1" and "hwdp_1" in names and names[-2].startswith("collars_")
    assert s.depth_m is not None and s.depth_m[-1] == pytest.approx(3320.0)
    assert s.bit.radius_m == pytest.approx(0.10795)
    assert s.wall_damping_nms_per_rad is not None and s.damping.startswith("distributed")


def test_a_mixed_batch_runs_each_cell_on_its_own_path_in_order() -> None:
    from simcore.solvers.batch import run_batch

    paper = SimulationCase(wang2023(), wang2023_base(), ConstantTorqueDrive(9400.0), 97_347.0, 20.0)
    cases = [field_chain(45, 5, duration_s=5.0), paper, field_chain(18, 2, duration_s=5.0)]
    out = run_batch(cases, workers=2)
    assert [o.solver.method for o in out] == ["implicit", "kernel", "implicit"]
    assert [o.case for o in out] == cases
    alone = simulate(cases[2], output=OutputOptions(sample_hz=0.0))
    assert [e.t_s for e in out[2].events] == [e.t_s for e in alone.events]
