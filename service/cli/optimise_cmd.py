"""``stickslip optimise`` and ``stickslip case-study``: grids, boundary and recommendations.

Grid values are given in kN m (``--torque-knm``) or N m (``--torque-nm``), rad/s
(``--speed-rad-s``) or r/min (``--speed-rpm``), kN (``--wob-kn``) or N (``--wob-n``), the
same options in every command (:mod:`service.cli.spellings`), converted once to SI here
through :mod:`simcore.units`. A range's STEP
carries its direction (``93:58:-7``). Text output is in drillers' units (kN m, kN, r/min);
the JSON output is SI throughout.
"""

from __future__ import annotations

import argparse
import json
import math
import re
import sys
from collections.abc import Callable
from pathlib import Path
from types import ModuleType

from simcore import (
    DrillString,
    Formation,
    Grid,
    Limits,
    OptimisationRequest,
    OptimisationResult,
    ParameterError,
    SimulationCase,
    SweepCell,
    formation_preset,
    run_request,
    stepped,
    string_preset,
)
from simcore.results.plain import json_safe
from simcore.spec.drive import DRIVE_LAWS, grid_drive
from simcore.spec.presets import case_study, case_study_of
from simcore.studies.paper_compare import compare_with_paper
from simcore.studies.selection import STRATEGIES
from simcore.units import kn_to_n, knm_to_nm, n_to_kn, nm_to_knm, rad_s_to_rpm, rpm_to_rad_s

from ..convert import formation_of
from ..schemas.inputs import FORMATION, read_json
from . import CliError
from .model_option import HELP as MODEL_HELP
from .paper_output import format_comparison
from .simulate_cmd import is_json, model_case, string_from
from .spellings import UNITS_HELP


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "optimise",
        help="sweep torque (or speed) x WOB for a formation and recommend a point",
        epilog=UNITS_HELP,
    )
    p.add_argument(
        "--formation",
        metavar="NAME|JSON",
        help="formation: a preset (soft, medium_hard, hard, wang2023_base) or the API's object;"
        " or --model",
    )
    p.add_argument("--model", metavar="NAME|JSON", help=f"{MODEL_HELP} (instead of"
                   " --formation and --string; give the grid): a speed grid keeps the model's"
                   " PI gains")  # fmt: skip
    p.add_argument(
        "--string",
        metavar="NAME|JSON",
        help="the string: a preset (default: wang2023_case_study for a case-study formation) or"
        ' the API\'s object {"kind": "lumped", ...}',
    )
    ctl = p.add_mutually_exclusive_group()
    ctl.add_argument(
        "--torque-knm",
        dest="torque",
        metavar="START:STOP:STEP",
        help="constant-torque grid [kN m] (default: the paper's); STEP < 0 runs downwards",
    )
    ctl.add_argument("--torque-nm", metavar="START:STOP:STEP", help="constant-torque grid [N m]")
    ctl.add_argument(
        "--speed-rad-s",
        dest="speed",
        metavar="START:STOP:STEP",
        help="speed-controlled drive grid [rad/s]",
    )
    ctl.add_argument(
        "--speed-rpm", metavar="START:STOP:STEP", help="speed-controlled drive grid [r/min]"
    )
    p.add_argument(
        "--drive",
        dest="drive_kind",
        choices=[d.kind for d in DRIVE_LAWS],
        help="the drive of every cell, its control set by the grid (default: constant_torque"
        " for a torque grid, speed_pi for a speed grid; imposed_speed and motor_line take a"
        " speed grid, which is a motor line's no-load speed)",
    )
    p.add_argument(
        "--stall-torque-knm",
        type=float,
        metavar="KN_M",
        help="a motor_line drive's stall torque [kN m]",
    )
    wob = p.add_mutually_exclusive_group()
    wob.add_argument(
        "--wob-kn",
        dest="wob",
        metavar="START:STOP:STEP",
        help="WOB grid [kN] (default: the paper's), e.g. 93:58:-7",
    )
    wob.add_argument("--wob-n", metavar="START:STOP:STEP", help="WOB grid [N]")
    p.add_argument(
        "--duration", type=float, default=300.0, metavar="S", help="simulated time per cell [s]"
    )
    _common(p)
    p.add_argument(
        "--target-rop",
        type=float,
        metavar="M_PER_H",
        help="ROP target [m/h] (min_change default: current ROP; paper default: none)",
    )
    p.add_argument(
        "--current",
        metavar="X,WOB",
        help="current point: the grid's control in the grid's unit (kN m after --torque-knm,"
        " N m after --torque-nm, rad/s after --speed-rad-s, r/min after --speed-rpm), WOB [kN]",
    )
    p.add_argument("--max-torque-knm", dest="max_torque", type=float, metavar="KN_M",
                   help="maximum surface torque [kN m]")  # fmt: skip
    p.add_argument(
        "--min-wob-kn", dest="min_wob", type=float, metavar="KN", help="minimum WOB [kN]"
    )
    p.add_argument(
        "--max-wob-kn", dest="max_wob", type=float, metavar="KN", help="maximum WOB [kN]"
    )
    p.add_argument("--max-bit-speed-rad-s", dest="max_bit_speed", type=float, metavar="RAD_S",
                   help="maximum bit speed [rad/s]")  # fmt: skip
    p.add_argument(
        "--margin",
        type=float,
        help="safety margin every strategy keeps above the boundary, in the grid's unit (kN m"
        " after --torque-knm, r/min after --speed-rpm; default: 5 %% of the grid's largest"
        " value; none for --strategy paper, as in the paper)",
    )
    p.add_argument(
        "--tolerance", type=float, help="boundary bisection tolerance, in the grid's unit"
    )
    p.add_argument("--plot", type=Path, metavar="FILE", help="also draw the map (.svg or .png)")
    p.set_defaults(func=run_optimise)

    c = sub.add_parser(
        "case-study", help="the paper's three formations on its grids (Wang et al. 2023, Section 4)"
    )
    _common(c)
    c.add_argument(
        "--string",
        default="wang2023_case_study",
        choices=("wang2023_case_study", "wang2023_case_study_light"),
        help="the string: Table 1's (default) or the light link damping that reproduces the "
        "paper's time histories (docs/validation.md)",
    )
    c.add_argument(
        "--plot", type=Path, metavar="DIR", help="also draw each formation's map (svg and png)"
    )
    c.set_defaults(func=run_case_study)


def _common(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--strategy", default="min_change", choices=sorted(STRATEGIES), help="selection strategy"
    )
    p.add_argument(
        "--allow-non-robust",
        action="store_true",
        help="also recommend bistable (non-robust) points",
    )
    p.add_argument("--method", choices=("kernel", "reference"), default=None, help="integrator")
    p.add_argument("--workers", type=int, default=None, help="processes (default: all cores)")
    p.add_argument("--json", action="store_true", help="print one JSON object")


# -- parsing -------------------------------------------------------------------------------


def parse_range(
    field: str, text: str, to_si: Callable[[float], float], unit: str
) -> tuple[float, ...]:
    """``START:STOP:STEP``, one value, or a comma list ``A,B,C`` in display units -> SI
    values (the grid syntax of ``optimise`` and ``submit optimise`` alike)."""
    if "," in text:
        try:
            listed = [float(x) for x in text.split(",") if x.strip()]
        except ValueError:
            raise CliError(f"{field} = {text!r} is not a comma list of numbers in {unit}") from None
        if not listed or not all(math.isfinite(v) for v in listed):
            raise ParameterError(field, text, "finite numbers", unit)
        return tuple(round(to_si(v), 6) for v in listed)
    parts = text.split(":")
    try:
        nums = [float(x) for x in parts]
    except ValueError:
        raise CliError(f"{field} = {text!r} is not START:STOP:STEP in {unit}") from None
    if len(nums) == 1:
        nums = [nums[0], nums[0], 1.0]
    if len(nums) != 3:
        raise CliError(f"{field} = {text!r} is not START:STOP:STEP in {unit}")
    if not all(math.isfinite(v) for v in nums):
        raise ParameterError(field, text, "finite numbers", unit)
    start, stop, step = nums
    # A descending range runs as the paper's tables do (93:58:-7 kN). A positive step is a
    # size and runs either way (93:79:14 has always worked); a negative one also says
    # "downwards", so with STOP > START it is a typo, refused rather than guessed at.
    if step == 0:
        raise ParameterError(f"{field}.step", step, "!= 0", unit)
    if step < 0 and stop > start:
        need = f"> 0 {unit} (STOP {stop:g} > START {start:g})"
        raise ParameterError(f"{field}.step", step, need)
    return tuple(
        round(to_si(v), 6) for v in stepped(start, stop, abs(step), field_name=field, unit=unit)
    )


def _positive(field: str, value: float | None, unit: str, *, zero_ok: bool = False) -> None:
    if value is None:
        return
    if not math.isfinite(value) or value < 0 or (value == 0 and not zero_ok):
        raise ParameterError(field, value, ">= 0" if zero_ok else "> 0", unit)


def _template(args: argparse.Namespace) -> tuple[SimulationCase | None, DrillString, Formation]:
    """The model given (``--model``), or None, and the string and formation to use."""
    if args.model:
        for name in ("formation", "string"):
            if getattr(args, name) is not None:
                raise ParameterError(name, getattr(args, name), "not given with --model")
        model = model_case(args.model, args.duration, getattr(args, "data_dir", None))
        return model, model.string, model.formation
    if args.formation is None:
        raise CliError("--formation or --model is required")
    if is_json(args.formation):
        formation = formation_of(read_json(FORMATION, "formation", "--formation", args.formation))
        return None, string_from(args.string, formation.name, None), formation
    formation = formation_preset(args.formation)
    return None, string_from(args.string, formation.name, args.formation), formation


# the options behind the fields simcore.spec.drive.grid_drive names in its errors
GRID_DRIVE_FLAGS = {"speed_rad_s": "--speed-rad-s", "drive_kind": "--drive",
                    "stall_torque_nm": "--stall-torque-knm"}  # fmt: skip


def grid_unit_of(args: argparse.Namespace) -> tuple[Callable[[float], float], str]:
    """The grid option's unit (to SI, name): what --current, --margin, --tolerance take."""
    if args.speed_rpm is not None:
        return rpm_to_rad_s, "r/min"
    if args.speed is not None:
        return float, "rad/s"
    if args.torque_nm is not None:
        return float, "N m"
    return knm_to_nm, "kN m"


def request_from_args(args: argparse.Namespace) -> OptimisationRequest:
    model, string, formation = _template(args)
    paper = None if model is not None else case_study_of(formation.name)
    what = f"formation {formation.name!r}" if model is None else "a model"
    if args.speed is not None:
        torques, speeds = None, parse_range("--speed-rad-s", args.speed, float, "rad/s")
    elif args.speed_rpm is not None:
        torques, speeds = None, parse_range("--speed-rpm", args.speed_rpm, rpm_to_rad_s, "r/min")
    elif args.torque is not None:
        torques, speeds = parse_range("--torque-knm", args.torque, knm_to_nm, "kN m"), None
    elif args.torque_nm is not None:
        torques, speeds = parse_range("--torque-nm", args.torque_nm, float, "N m"), None
    elif paper is not None:
        torques, speeds = paper.grid.values, None
    else:
        raise CliError(
            f"a grid (--torque-knm, --torque-nm, --speed-rpm or --speed-rad-s) is required for"
            f" {what} (no paper grid)"
        )
    if args.wob is not None:
        wobs = parse_range("--wob-kn", args.wob, kn_to_n, "kN")
    elif args.wob_n is not None:
        wobs = parse_range("--wob-n", args.wob_n, float, "N")
    elif paper is not None:
        wobs = paper.grid.wobs_n
    else:
        raise CliError(f"--wob-kn or --wob-n is required for {what} (no paper grid)")
    # --current, --margin and --tolerance are in the grid's own unit (r/min after --speed-rpm)
    to_si, grid_unit = grid_unit_of(args)
    current = None
    if args.current:
        bits = args.current.split(",")
        try:
            x, w = (float(b) for b in bits)
        except ValueError:
            raise CliError(f"--current = {args.current!r} is not X,WOB ({grid_unit}, kN)") from None
        current = (to_si(x), kn_to_n(w))
    for name, v, unit in (
        ("--max-torque-knm", args.max_torque, "kN m"),
        ("--max-bit-speed-rad-s", args.max_bit_speed, "rad/s"),
        ("--margin", args.margin, grid_unit),
        ("--tolerance", args.tolerance, grid_unit),
    ):
        _positive(name, v, unit, zero_ok=name == "--margin")
    limits = Limits(
        max_torque_nm=knm_to_nm(args.max_torque) if args.max_torque is not None else None,
        min_wob_n=kn_to_n(args.min_wob) if args.min_wob is not None else None,
        max_wob_n=kn_to_n(args.max_wob) if args.max_wob is not None else None,
        max_bit_speed_rad_s=args.max_bit_speed,
    )
    values = speeds if speeds is not None else torques or ()
    if model is not None and (args.drive_kind or args.stall_torque_knm is not None):
        raise CliError("--drive and --stall-torque-knm: the model's drive is moved to the grid")
    stall = (
        {}
        if args.stall_torque_knm is None
        else {"stall_torque_nm": knm_to_nm(args.stall_torque_knm)}
    )
    try:
        drive = grid_drive("speed" if speeds is not None else "torque", values[0],
                           kind=args.drive_kind, like=model.drive if model else None, **stall)  # fmt: skip
    except ParameterError as exc:  # named by the option that sets it
        flag = GRID_DRIVE_FLAGS.get(exc.field)
        if flag is None:
            raise
        raise CliError(f"{flag} ({exc.field}): must be {exc.bound}") from None
    return OptimisationRequest(
        template=SimulationCase(string, formation, drive, wobs[0], args.duration),
        grid=Grid(values, wobs),
        strategy=args.strategy,
        target_rop_m_per_h=args.target_rop,
        current=current,
        limits=limits,
        boundary_tolerance=to_si(args.tolerance) if args.tolerance is not None else None,
        safety_margin=to_si(args.margin) if args.margin is not None else None,
        robust_only=not args.allow_non_robust,
    )


# -- output --------------------------------------------------------------------------------


def dumps(obj: object) -> str:
    return json.dumps(json_safe(obj), allow_nan=False)


def _cell_text(c: SweepCell, chosen: bool) -> str:
    if not c.ok:
        text = "failed"
    elif c.regime == "stick_slip":
        text = "stick-slip"
    elif c.regime == "stuck":
        text = "stuck"
    else:
        text = f"{c.rop_mean_m_per_h:.3f}" if c.rop_mean_m_per_h is not None else "smooth"
        if c.robust is False:
            text += "*"
    return f"[{text}]" if chosen else text


def format_table(r: OptimisationResult) -> str:
    """Rows WOB [kN], columns torque [kN m] (or speed [r/min]), like the paper's Tables 3-5."""
    s = r.sweep
    rec = r.recommendation
    chosen = rec.cell.key if rec else None
    torque = s.control == "torque"
    head = "WOB kN \\ T kN m" if torque else "WOB kN \\ w r/min"
    cols = [f"{nm_to_knm(v):g}" if torque else f"{rad_s_to_rpm(v):.4g}" for v in s.values]
    rows = []
    for w in s.wobs_n:
        by_value = {c.value: c for c in s.row(w)}
        rows.append(
            [f"{n_to_kn(w):g}"]
            + [_cell_text(by_value[v], by_value[v].key == chosen) for v in s.values]
        )
    width = max(12, *(len(x) for row in rows for x in row[1:]), *(len(c) for c in cols))
    first = max(len(head), *(len(row[0]) for row in rows))
    lines = [head.ljust(first) + " " + " ".join(c.rjust(width) for c in cols)]
    lines += [row[0].ljust(first) + " " + " ".join(x.rjust(width) for x in row[1:]) for row in rows]
    lines.append(
        "cells: time-mean ROP [m/h] of the settled state; * smooth from rest but not robust "
        "(bistable); [ ] recommended"
    )
    return "\n".join(lines)


def _x(value: float | None, torque: bool) -> str:
    if value is None:
        return "-"
    return f"{nm_to_knm(value):.4g} kN m" if torque else f"{rad_s_to_rpm(value):.4g} r/min"


def format_boundary(r: OptimisationResult) -> str:
    b = r.boundary
    torque = b.control == "torque"
    tol = _x(b.tolerance, torque)
    lines = [f"stick-slip boundary ({b.criterion} criterion, tolerance {tol}):"]
    for p in b.points:
        wob = f"{n_to_kn(p.wob_n):g} kN"
        if p.status == "bisected":
            lines.append(
                f"  {wob}: {_x(p.value, torque)} ({p.below} below, {p.above} above"
                f"{'' if p.monotone else '; row not monotone, last transition'})"
            )
        elif p.status == "below_grid":
            lines.append(f"  {wob}: below the grid ({p.above} from {_x(p.upper, torque)} up)")
        else:
            lines.append(f"  {wob}: above the grid ({p.below} up to {_x(p.lower, torque)})")
    return "\n".join(lines)


_SI_VALUE = re.compile(r"(-?\d+(?:\.\d+)?(?:e[+-]?\d+)?) (rad/s|N m)\b")


def _driller_units(text: str) -> str:
    """simcore's note (SI) in the text's units: rad/s as r/min, N m as kN m."""

    def convert(m: re.Match[str]) -> str:
        v = float(m.group(1))
        return _x(v, m.group(2) == "N m")

    return _SI_VALUE.sub(convert, text)


def _rop(v: float | None) -> str:
    """An ROP in m/h, or why there is none (a formation without an ROP model)."""
    return "n/a (no ROP model)" if v is None else f"{v:.3f} m/h"


def _pct(v: float | None) -> str:
    return "n/a" if v is None else f"{v:+.1f} %"


def format_recommendation(r: OptimisationResult) -> str:
    rec = r.recommendation
    if rec is None:
        return f"no recommendation: {_driller_units(r.reason)}"
    torque = rec.cell.control == "torque"
    c, cur = rec.cell, rec.current
    cur_text = "stick-slip" if cur.regime == "stick_slip" else cur.regime
    dist = rec.boundary_distance
    bound = (
        "distance to the boundary unknown"
        if dist is None
        else (
            f"{'>= ' if rec.boundary_distance_is_lower_bound else ''}{_x(dist, torque)} above the "
            f"{r.boundary.criterion} boundary at this WOB"
        )
    )
    return "\n".join(
        [
            f"recommendation ({rec.strategy}): {_x(c.value, torque)}, WOB {n_to_kn(c.wob_n):g} kN -> "
            f"ROP {_rop(c.rop_mean_m_per_h)} ({'robust' if c.robust else 'not robust'})",
            f"  current {_x(cur.value, torque)}, WOB {n_to_kn(cur.wob_n):g} kN ({cur_text}): "
            f"ROP mean {_rop(cur.rop_mean_m_per_h)}, peak {_rop(cur.rop_peak_m_per_h)}",
            f"  gain {_pct(rec.rop_gain_vs_mean_pct)} vs current mean ROP (the product's measure), "
            f"{_pct(rec.rop_gain_vs_peak_pct)} vs current peak ROP (the paper's); "
            f"{rec.distance_grid_steps:.2f} grid steps from the current point; {bound}",
            f"  safety margin {_x(rec.safety_margin, torque)} above the boundary"
            " (change it with --margin)",
            f"  {_driller_units(rec.note)}",
        ]
    )


def format_result(r: OptimisationResult) -> str:
    t = r.request.template
    title = f"formation {t.formation.name} (string {t.string.name}, {r.sweep.initial_state} start, "
    title += f"{t.duration_s:g} s per cell)"
    return "\n".join([title, format_table(r), format_boundary(r), format_recommendation(r)])


def progress_bar(stream=None) -> Callable[[int, int], None] | None:
    """A one-line bar on stderr, only when it is a terminal."""
    stream = stream or sys.stderr
    if not stream.isatty():
        return None

    def show(done: int, total: int) -> None:
        frac = done / total if total else 1.0
        bar = "#" * int(30 * frac)
        stream.write(f"\r[{bar:<30}] {100 * frac:5.1f} %")
        if done >= total:
            stream.write("\n")
        stream.flush()

    return show


# -- commands ------------------------------------------------------------------------------


def _plots() -> ModuleType:
    # matplotlib loads in about half a second: only the commands that draw pay for it
    from . import plot_output

    return plot_output


def run_optimise(args: argparse.Namespace) -> int:
    _positive("--workers", args.workers, "")
    request = request_from_args(args)
    fmt = _plots().plot_format(args.plot) if args.plot else None  # before any simulation
    result = run_request(request, progress=progress_bar(), workers=args.workers, method=args.method)
    print(dumps(result.to_dict()) if args.json else format_result(result))
    if args.plot and fmt:
        _plots().write_map(result, args.plot, fmt)
    return 0


def run_case_study(args: argparse.Namespace) -> int:
    _positive("--workers", args.workers, "")
    studies = case_study(string_preset(args.string))
    requests = [
        OptimisationRequest(
            template=study.template,
            grid=study.grid,
            strategy=args.strategy,
            robust_only=not args.allow_non_robust,
        )
        for study in studies
    ]
    folder = _plots().plot_dir(args.plot) if args.plot else None
    bar = progress_bar()
    results = []
    for i, rq in enumerate(requests):

        def report(done: int, total: int, i: int = i) -> None:
            if bar:  # each formation is a third of the bar; its own total is an estimate
                bar(i * 1000 + round(1000 * done / max(total, 1)), 1000 * len(requests))

        results.append(
            run_request(
                rq, progress=report if bar else None, workers=args.workers, method=args.method
            )
        )
    compared = [
        compare_with_paper(r, study.paper) for r, study in zip(results, studies, strict=True)
    ]
    if args.json:
        formations = [
            r.to_dict() | {"paper": c.to_dict()} for r, c in zip(results, compared, strict=True)
        ]
        print(dumps({"formations": formations}))
    else:
        print(
            "\n\n".join(
                f"{format_result(r)}\n{format_comparison(c)}"
                for r, c in zip(results, compared, strict=True)
            )
        )
    if folder is not None:
        _plots().write_maps(results, folder)
    return 0
