"""``stickslip optimise`` and ``stickslip case-study``."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest

from service.cli import main
from tests.service.helpers import stickslip


def _strict_json(text: str) -> object:
    def bad(name: str) -> object:
        raise AssertionError(f"non-JSON constant {name}")

    return json.loads(text, parse_constant=bad)


def test_optimise_json_is_si_and_has_the_shape(capsys: pytest.CaptureFixture[str]) -> None:
    rc = main(
        [
            "optimise",
            "--formation",
            "soft",
            "--torque-knm",
            "3.0:4.2:0.6",
            "--wob-kn",
            "93:79:14",
            "--duration",
            "100",
            "--json",
        ]
    )
    out = capsys.readouterr()
    assert rc == 0, out.err
    assert out.err == ""  # no progress bar when stderr is not a terminal
    d = _strict_json(out.out)
    assert d["formation"] == "soft"
    assert sorted(c["torque_nm"] for c in d["cells"]) == [
        3000.0,
        3000.0,
        3600.0,
        3600.0,
        4200.0,
        4200.0,
    ]
    assert {c["wob_n"] for c in d["cells"]} == {93000.0, 79000.0}
    for c in d["cells"]:
        assert c["regime"] in ("stuck", "stick_slip", "smooth")
        assert "rop_mean_m_per_h" in c and "stick_slip_ended_s" in c and "ssi" in c
    assert {b["wob_n"] for b in d["boundary"]} == {93000.0, 79000.0}
    rec = d["recommendation"]
    assert rec["torque_nm"] in (3600.0, 4200.0) and rec["wob_n"] in (93000.0, 79000.0)
    assert rec["rop_mean_m_per_h"] > d["cells"][0]["rop_mean_m_per_h"]
    assert d["provenance"]["model_version"].startswith("stickslip-model/")
    assert d["provenance"]["drive"]["kind"] == "constant_torque"


def test_optimise_table_like_the_papers(capsys: pytest.CaptureFixture[str]) -> None:
    rc = main(
        [
            "optimise",
            "--formation",
            "soft",
            "--torque-knm",
            "3.0:4.2:0.6",
            "--wob-kn",
            "93:79:14",
            "--duration",
            "100",
            "--strategy",
            "max_rop",
            "--max-torque-knm",
            "4",
            "--margin",
            "0.1",
        ]
    )
    out = capsys.readouterr().out
    assert rc == 0
    lines = out.splitlines()
    header = next(line for line in lines if line.startswith("WOB kN"))
    assert header.split()[-3:] == ["3", "3.6", "4.2"]
    row93 = next(line for line in lines if line.startswith("93 "))
    assert row93.split()[1] == "stick-slip"
    # 4.2 kN m is over the 4 kN m limit; 3.6 kN m at 93 kN is bistable; at 79 kN it is robust
    assert "recommendation (max_rop): 3.6 kN m, WOB 79 kN" in out
    assert "above the robust boundary" in out


@pytest.mark.parametrize(
    ("args", "needle"),
    [
        (["--torque-knm", "3:4:0"], "--torque-knm.step"),
        (["--torque-knm", "3:x:1"], "--torque-knm"),
        (["--wob-kn", "79:93:-7"], "--wob-kn.step = -7.0 is out of range: must be > 0 kN"),
        (["--wob-kn", "93:79:0"], "--wob-kn.step = 0.0 kN is out of range: must be != 0 kN"),
        (["--torque", "3:4:0"], "--torque-knm.step"),  # the old spelling, read as before
        (["--torque-nm", "3000:3600:-300"], "--torque-nm.step"),
        (["--speed-rpm", "40:60:-5"], "--speed-rpm.step = -5.0 is out of range: must be > 0 r/min"),
        (["--target-rop", "-1"], "target_rop_m_per_h"),
        (["--max-torque-knm", "0"], "--max-torque-knm"),
        (["--current", "3"], "--current"),
    ],
)
def test_bad_input_exits_2_naming_the_field(
    capsys: pytest.CaptureFixture[str], args, needle
) -> None:
    rc = main(["optimise", "--formation", "soft", "--duration", "10", *args])
    err = capsys.readouterr().err
    assert rc == 2
    assert needle in err


def test_unknown_formation_exits_2_and_max_rop_says_why_it_has_no_answer(
    capsys: pytest.CaptureFixture[str],
) -> None:
    assert main(["optimise", "--formation", "granite"]) == 2
    assert "formation" in capsys.readouterr().err
    assert (
        main(
            [
                "optimise",
                "--formation",
                "soft",
                "--torque-knm",
                "3:3.6:0.6",
                "--wob-kn",
                "93",
                "--duration",
                "30",
                "--strategy",
                "max_rop",
                "--margin",
                "0.6",
            ]
        )
        == 0
    )
    # the reason in the text's unit (kN m, as --margin was read)
    out = capsys.readouterr().out
    assert "no recommendation: no eligible cell" in out and "0.6 kN m" in out, out
    assert " N m" not in out.split("no recommendation:")[1]


def test_case_study_json_through_the_console_script(tmp_path: Path) -> None:
    out = stickslip("case-study", "--json", "--plot", str(tmp_path / "maps"))
    assert out.returncode == 0, out.stderr
    assert out.stderr == ""
    d = _strict_json(out.stdout)
    forms = d["formations"]
    assert [f["formation"] for f in forms] == ["soft", "medium_hard", "hard"]
    maps = sorted(p.name for p in (tmp_path / "maps").iterdir())
    assert maps == sorted(
        f"{f}.{x}" for f in ("soft", "medium_hard", "hard") for x in ("svg", "png")
    )
    assert (tmp_path / "maps" / "hard.svg").read_text().count('<g id="cell-') == 36
    for f in forms:
        assert len(f["cells"]) == 36 and len(f["boundary"]) == 6
        rec = f["recommendation"]
        assert rec is not None and rec["robust"] is True and rec["regime"] == "smooth"
        assert rec["rop_gain_vs_current_mean_pct"] > 0
        assert rec["current"]["torque_nm"] == min(c["torque_nm"] for c in f["cells"])
        assert rec["current"]["wob_n"] == 93000.0 and rec["current"]["regime"] == "stick_slip"


def test_case_study_table(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["case-study", "--allow-non-robust"]) == 0
    out = capsys.readouterr().out
    assert out.count("WOB kN \\ T kN m") == 3
    assert out.count("recommendation (min_change)") == 3
    assert "not robust" in out  # without the robustness requirement bistable points can be chosen


def _readme_optimise_example() -> list[str]:
    readme = (Path(__file__).parents[2] / "README.md").read_text()
    line = next(
        x
        for x in readme.splitlines()
        if x.startswith("stickslip optimise --formation soft --torque")
    )
    return line.split("#")[0].split()[1:]


def test_the_readmes_descending_example_runs_and_keeps_the_margin(
    capsys: pytest.CaptureFixture[str],
) -> None:
    args = _readme_optimise_example()
    assert "93:58:-7" in args and "--json" in args
    # the README's command as written, with shorter cells to keep the suite fast
    rc = main([*args, "--duration", "60"])
    out = capsys.readouterr()
    assert rc == 0, out.err
    d = _strict_json(out.out)
    # the paper's order: WOB from 93 kN down to 58 kN in 7 kN steps
    assert d["provenance"]["grid"]["wobs_n"] == [93e3, 86e3, 79e3, 72e3, 65e3, 58e3]
    assert {c["torque_nm"] for c in d["cells"]} == {3000.0, 3300.0, 3600.0, 3900.0, 4200.0, 4500.0}
    rec = d["recommendation"]
    assert rec is not None
    # default margin: 5 % of the largest torque (225 N m), said in the output, kept against
    # the bisected boundary value of the chosen row
    assert rec["safety_margin"] == pytest.approx(225.0)
    assert "safety margin of 225 N m" in rec["note"]
    row = next(b for b in d["boundary"] if b["wob_n"] == rec["wob_n"])
    edge = row["torque_nm"] if row["status"] == "bisected" else row["upper_torque_nm"]
    assert rec["torque_nm"] - edge >= 225.0


def test_a_user_margin_moves_the_choice_away_from_the_bisected_boundary(
    capsys: pytest.CaptureFixture[str],
) -> None:
    base = [
        "optimise",
        "--formation",
        "soft",
        "--torque-knm",
        "3.0:4.5:0.3",
        "--wob-kn",
        "93:79:-7",
    ]
    base += ["--duration", "60", "--json"]
    for margin_knm in (0.0, 0.6):
        assert main([*base, "--margin", str(margin_knm)]) == 0
        d = _strict_json(capsys.readouterr().out)
        rec = d["recommendation"]
        assert rec is not None and rec["safety_margin"] == pytest.approx(1000 * margin_knm)
        row = next(b for b in d["boundary"] if b["wob_n"] == rec["wob_n"])
        assert row["status"] == "bisected"
        assert rec["torque_nm"] - row["torque_nm"] >= 1000 * margin_knm


def test_unit_options_agree_with_si_ones_exactly(capsys: pytest.CaptureFixture[str]) -> None:
    from service.cli import build_parser
    from service.cli.optimise_cmd import request_from_args

    def request(*grid: str):
        return request_from_args(
            build_parser().parse_args(["optimise", "--formation", "soft", *grid])
        )

    knm = request("--torque-knm", "4.5:3.0:-0.3", "--wob-kn", "93:58:-7")
    nm = request("--torque-nm", "4500:3000:-300", "--wob-n", "93000:58000:-7000")
    old = request("--torque-knm", "4.5:3.0:-0.3", "--wob-kn", "93:58:-7")
    unsigned = request("--torque-knm", "4.5:3.0:0.3", "--wob-kn", "93:58:7")  # a step as a size
    assert knm.grid == nm.grid == old.grid == unsigned.grid
    assert knm.grid.values == (4500.0, 4200.0, 3900.0, 3600.0, 3300.0, 3000.0)
    rpm = request("--speed-rpm", "60:90:15", "--wob-kn", "93")
    rad = request(
        "--speed-rad-s",
        f"{2 * 3.141592653589793:.12f}:{3 * 3.141592653589793:.12f}:{0.5 * 3.141592653589793:.12f}",
        "--wob-kn",
        "93",
    )
    assert rpm.grid.values == rad.grid.values
    assert rpm.grid.values == (6.283185, 7.853982, 9.424778)  # 60, 75, 90 r/min in rad/s


def test_simulate_unit_options_agree_with_si_ones_exactly() -> None:
    from service.cli import build_parser
    from service.cli.simulate_cmd import case_from_args
    from service.cli.spellings import respell

    def case(*opts: str):
        argv = respell(["simulate", "--formation", "soft", *opts])
        return case_from_args(build_parser().parse_args(argv))

    old = case("--torque", "4200", "--wob", "93000")  # simulate's old spelling: N m, N
    assert case("--torque-knm", "4.2", "--wob-kn", "93") == old
    assert case("--torque-nm", "4200", "--wob-n", "93000") == old
    assert (
        case("--speed-rpm", "90").drive == case("--speed-rad-s", str(3 * 3.141592653589793)).drive
    )


def test_submit_unit_options_agree_with_si_ones_exactly() -> None:
    from service.cli import build_parser
    from service.cli.server_cmd import _optimisation_body, _simulation_body

    def args(*opts: str):
        return build_parser().parse_args(["submit", *opts])

    knm = _optimisation_body(args("optimise", "--torque-knm", "3,3.6", "--wob-kn", "93,86"))
    nm = _optimisation_body(args("optimise", "--torque-nm", "3000,3600", "--wob-n", "93000,86000"))
    assert knm == nm == {"torque_nm": [3000.0, 3600.0], "wob_n": [93000.0, 86000.0]}
    rpm = _optimisation_body(args("optimise", "--speed-rpm", "60,90"))
    assert rpm == {"speed_rad_s": [2 * math.pi, 3 * math.pi]}
    assert _simulation_body(args("simulate", "--wob-kn", "93", "--torque-knm", "4.2")) == {
        "torque_nm": 4200.0,
        "wob_n": 93000.0,
    }


def test_optimise_runs_the_cells_under_the_drive_asked_for(
    capsys: pytest.CaptureFixture[str],
) -> None:
    rc = main(["optimise", "--formation", "soft", "--drive", "motor_line", "--stall-torque-knm",
               "30", "--speed-rad-s", "10:14:4", "--wob-kn", "93:79:14", "--duration", "150", "--json"])  # fmt: skip
    out = json.loads(capsys.readouterr().out)
    assert rc == 0 and out["control"] == "speed"
    drive = out["provenance"]["drive"]
    assert drive["kind"] == "motor_line" and drive["stall_torque_nm"] == 30000.0
    # the grid is the line's no-load speed: a loaded bit turns below it (a PI loop or an
    # imposed speed would hold it there on average)
    assert all(c["bit_speed_mean_rad_s"] < 0.95 * c["speed_rad_s"] for c in out["cells"])


@pytest.mark.parametrize(
    ("args", "field"),
    [(["--drive", "motor_line", "--speed-rad-s", "8:10:2"], "stall_torque_nm"),
     (["--drive", "imposed_speed", "--torque-knm", "3:4:1"], "drive_kind")],
)  # fmt: skip
def test_optimise_a_drive_the_grid_cannot_set_exits_2_naming_it(
    args: list[str], field: str, capsys: pytest.CaptureFixture[str]
) -> None:
    rc = main(["optimise", "--formation", "soft", *args, "--wob-kn", "93:79:14"])
    assert rc == 2 and field in capsys.readouterr().err


def test_case_study_sets_the_papers_choice_beside_the_products(capsys) -> None:
    """Wang et al. 2023, Section 4: 4.2, 6.2 and 7.2 kN m at 93 kN; the paper's rule finds
    them on this model, the product's default does not, and the output says why."""
    assert main(["case-study"]) == 0
    out = capsys.readouterr().out
    assert out.count("the paper's choice beside the product's") == 3
    for point in ("4.2 kN m, 93 kN", "6.2 kN m, 93 kN", "7.2 kN m, 93 kN"):
        row = next(
            line for line in out.splitlines() if line.strip().startswith("point") and point in line
        )
        assert row.count(point) == 2, row  # published, and the paper's rule on this model
    assert out.count("inside the product's safety margin") == 3
    assert main(["case-study", "--json"]) == 0
    formations = json.loads(capsys.readouterr().out)["formations"]
    for f in formations:
        paper = f["paper"]
        rule = paper["paper_rule"]
        assert (rule["torque_nm"], rule["wob_n"]) == (
            paper["published"]["choice"]["torque_nm"],
            paper["published"]["choice"]["wob_n"],
        )
        assert rule["safety_margin"] == 0.0 and rule["strategy"] == "paper"
        assert paper["differences"]


def test_margin_on_an_rpm_grid_is_read_in_rpm_and_said_in_rpm() -> None:
    from service.cli import build_parser
    from service.cli.optimise_cmd import _driller_units, request_from_args
    from simcore.studies.selection import default_safety_margin
    from simcore.units import rpm_to_rad_s

    def request(*opts: str):
        argv = ["optimise", "--formation", "soft", "--speed-rpm", "60:120:30", "--wob-kn", "93"]
        return request_from_args(build_parser().parse_args([*argv, *opts]))

    assert request("--margin", "5").margin == pytest.approx(rpm_to_rad_s(5.0))
    # the default: 5 % of 120 r/min, whatever the grid's step
    assert request().margin == pytest.approx(default_safety_margin(request().values))
    assert request().margin == pytest.approx(rpm_to_rad_s(6.0))
    # simcore's reasons (SI) in the text's units: no "rad/s" beside "r/min"
    reason = f"within the {rpm_to_rad_s(6.0):g} rad/s safety margin of the boundary"
    assert _driller_units(reason) == "within the 6 r/min safety margin of the boundary"
