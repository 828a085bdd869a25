"""``stickslip simulate``: one run of the model, printed as a summary or as JSON.

Inputs in SI (``--torque-nm``, ``--wob-n``, ``--speed-rad-s``) or drillers' units
(``--torque-knm``, ``--wob-kn``, ``--speed-rpm``), the same options in every command
(:mod:`service.cli.spellings`), converted through :mod:`simcore.units`; the summary speaks kN
and r/min, ``--json`` is SI.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from dataclasses import replace
from typing import Any

from simcore import OutputOptions, SimulationCase, SolverOptions, simulate
from simcore.errors import ParameterError
from simcore.results.figures import figures_of_result
from simcore.results.result import SimulationResult
from simcore.results.threshold import STICK_THRESHOLD_RPM
from simcore.spec.drillstring import DrillString
from simcore.spec.friction_curve import curve_from_dict
from simcore.spec.model_plain import case_from_model
from simcore.spec.presets import (
    BASE_DURATION_S,
    BASE_WOB_N,
    default_string_for,
    formation_preset,
    string_preset,
)
from simcore.units import kn_to_n, n_to_kn, rad_s_to_rpm, rpm_to_rad_s

from ..advice import case_warnings
from ..convert import formation_of, string_of
from ..schemas.hindcast import DEFAULT_SAMPLE_HZ as HINDCAST_SAMPLE_HZ
from ..schemas.inputs import CURVE, FORMATION, STRING, read_json
from .drive_args import (
    DRIVE_OPTIONS,
    add_drive_arguments,
    drive_from_args,
    drive_text,
    wob_schedule_from_args,
)
from .model_option import HELP as MODEL_HELP
from .model_option import model_plain
from .spellings import UNITS_HELP


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "simulate", help="simulate one run (defaults: the paper's base case)", epilog=UNITS_HELP
    )
    add_case_arguments(p)
    p.add_argument(
        "--duration",
        type=float,
        default=BASE_DURATION_S,
        metavar="S",
        help="simulated time [s], <= 86400",
    )
    p.add_argument(
        "--sample-hz",
        type=float,
        default=None,
        metavar="HZ",
        help=f"sample rate of the kept series [Hz] (default {SIMULATE_SAMPLE_HZ:g}; a hindcast's "
        f"{HINDCAST_SAMPLE_HZ:g}, as the API's: its figures are compared with the record's, "
        "and a stick shorter than a sample is not seen)",
    )
    p.add_argument(
        "--stick-threshold-rpm",
        type=float,
        default=None,
        metavar="RPM",
        help="the stick fraction counts the bit as stuck below this fixed speed, as a "
        "measured run's (default: 3 x the sampled speed's noise floor, at least "
        f"{STICK_THRESHOLD_RPM:g} r/min, which a simulated speed gets; applied to the sampled "
        "series)",
    )
    p.add_argument("--rtol", type=float, default=1e-6, help="relative tolerance")
    p.add_argument("--atol", type=float, default=1e-9, help="absolute tolerance")
    p.add_argument("--method", choices=("kernel", "reference"), default=None, help="integrator")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    hind = p.add_argument_group("hindcast: replay a record's measured inputs")
    hind.add_argument("--inputs", metavar="FILE", help="a measurement (.csv, .parquet, .mat, "
                      ".mcap) whose WOB, and with --drive-kind imposed_speed its top speed, "
                      "drive the run; its bit speed is compared with the run's")  # fmt: skip
    hind.add_argument("--map", action="append", default=[], metavar="SIGNAL=COLUMN:UNIT",
                      help="the inputs' column map, as for `stickslip measure`")  # fmt: skip
    hind.add_argument("--window", metavar="A:B", help="replay A <= t <= B [s] of the record")
    hind.add_argument("--warmup", type=float, default=3.0, metavar="S",
                      help="simulated time before the replayed part, inputs held [s]")  # fmt: skip
    hind.add_argument("--archive", metavar="DIR", help="write the run and the replayed window "
                      "(on /measured/* topics) as MCAP archives in DIR, on one clock (the run's "
                      "warm-up before the record's start), and their overlay's layout: open "
                      "both in Lichtblick/Foxglove with it to overlay them")  # fmt: skip
    p.set_defaults(func=run)


def add_case_arguments(p: argparse.ArgumentParser) -> None:
    """The model's options (string, formation, drive, WOB), shared with ``calibrate``."""
    p.add_argument(
        "--model", metavar="NAME|JSON", help=f"{MODEL_HELP} (instead of the options below)"
    )
    p.add_argument(
        "--string",
        metavar="NAME|JSON",
        help="the string, as the API's string: a preset (wang2023, wang2023_case_study) or "
        '{"kind": "lumped", ...} or {"kind": "geometry", ...}',
    )
    p.add_argument(
        "--formation",
        metavar="NAME|JSON",
        help="the formation, as the API's: a preset (wang2023_base, soft, medium_hard, hard) or "
        '{"name": ..., "mu_c": ..., "mu_s": ..., "curve": {"kind": ...}, "rop": {...}}',
    )
    p.add_argument(
        "--friction-curve",
        metavar="JSON",
        help="the formation's friction curve mu(w), replacing its own: "
        "{'kind': 'stribeck', 'gamma_s_per_rad': G} or {'kind': 'generalised_stribeck', "
        "'stribeck_speed_rad_s': V, 'shape_exponent': D}, either with 'viscous_s_per_rad'",
    )
    add_drive_arguments(p)
    wob = p.add_mutually_exclusive_group()
    wob.add_argument(
        "--wob-n",
        dest="wob",
        type=float,
        default=None,
        metavar="N",
        help=f"weight on bit [N] (default {BASE_WOB_N:g})",
    )
    wob.add_argument("--wob-kn", type=float, metavar="KN", help="weight on bit [kN]")


SIMULATE_SAMPLE_HZ = 50.0
CASE_OPTIONS = ("string", "formation", "friction_curve", "wob_kn", *DRIVE_OPTIONS)


def is_json(text: str | None) -> bool:
    """A ``NAME|JSON`` option's value is the API's object when it is one."""
    return text is not None and text.lstrip().startswith("{")


def string_from(text: str | None, formation: str, preset_formation: str | None) -> DrillString:
    """``--string NAME|JSON``: a preset (default: the formation's own string) or the API's
    object, read through its schema."""
    if is_json(text):
        return string_of(read_json(STRING, "string", "--string", text or ""), formation)
    return string_preset(text or default_string_for(preset_formation))


def model_case(text: str, duration_s: float, data_dir: str | None = None) -> SimulationCase:
    """``--model``: a stored model's name or the API's model object (:mod:`.model_option`)."""
    return case_from_model(model_plain(text, data_dir), duration_s)


def case_from_args(args: argparse.Namespace) -> SimulationCase:
    """The case the options describe; the JSON options read through the API's schemas
    (:mod:`service.schemas.inputs`), so both refuse the same keys the same way."""
    if args.model:
        given = [n for n in CASE_OPTIONS if getattr(args, n) is not None]
        if given or args.wob is not None:
            name = given[0] if given else "wob"
            raise ParameterError(name, getattr(args, name), "not given with --model")
        return model_case(args.model, args.duration, getattr(args, "data_dir", None))
    formation_name = args.formation if not is_json(args.formation) else None
    if is_json(args.formation):
        formation_spec = read_json(FORMATION, "formation", "--formation", args.formation)
        formation = formation_of(formation_spec)
    else:
        formation = formation_preset(args.formation or "wang2023_base")
    if args.friction_curve:
        curve_spec = read_json(CURVE, "friction_curve", "--friction-curve", args.friction_curve)
        curve = curve_from_dict(curve_spec.model_dump(), "friction_curve")
        formation = replace(formation, curve=curve)
    string = string_from(args.string, formation.name, formation_name)
    drive = drive_from_args(args)
    if args.wob_kn is not None:
        wob_n = kn_to_n(args.wob_kn)
    else:
        wob_n = args.wob if args.wob is not None else BASE_WOB_N
    return SimulationCase(
        string=string,
        formation=formation,
        drive=drive,
        wob_n=wob_n,
        duration_s=args.duration,
        wob_schedule=wob_schedule_from_args(args),
    )


def warn(command: str, lines: list[str]) -> None:
    for line in lines:
        print(f"stickslip {command}: warning: {line}", file=sys.stderr)


def run(args: argparse.Namespace) -> int:
    case = case_from_args(args)
    if args.inputs:
        return run_hindcast(args, case)
    if args.map or args.window:
        raise ParameterError("map" if args.map else "window", args.map or args.window,
                             "given with --inputs FILE (a hindcast)")  # fmt: skip
    warnings = case_warnings(case)
    warn("simulate", warnings)
    result = simulate(
        case,
        solver=SolverOptions(rtol=args.rtol, atol=args.atol),
        output=OutputOptions(
            sample_hz=SIMULATE_SAMPLE_HZ if args.sample_hz is None else args.sample_hz,
            stick_threshold_rad_s=None
            if args.stick_threshold_rpm is None
            else rpm_to_rad_s(args.stick_threshold_rpm),
        ),
        method=args.method,
    )
    if args.json:
        out = result.to_dict()
        figures = figures_of_result(result)  # as `stickslip measure` reports a measurement
        # one place per figure: the run's own (top level, from the integrator's events) is
        # the answer; the sampled series' bit figures would be a second, different one
        out["figures"] = None if figures is None else figures.to_dict()
        if isinstance(out["figures"], dict):
            out["figures"].pop("bit", None)
        out["warnings"] = warnings
        if not result.status.ok:  # the verdict of a run that did not finish means nothing
            out["regime"], out["settled"] = None, False
        print(json.dumps(out, allow_nan=False, default=_finite))
    else:
        print(format_summary(result))
    return 0 if result.status.ok else 1


def run_hindcast(args: argparse.Namespace, template: SimulationCase) -> int:
    """The model driven by the record's measured inputs; the verdict on the first line
    (:func:`service.hindcast.run_hindcast`, as the API's hindcast job)."""
    from service.hindcast import run_hindcast as hindcast
    from service.measured import default_map, parse_map, read_measured

    from .measure_cmd import parse_window

    entries = args.map or default_map(args.inputs)
    if not entries:
        raise ParameterError("map", "", "a column map for --inputs (--map signal=column:unit)")
    read = read_measured(args.inputs, parse_map(entries), drop_empty=not args.map)
    series = read.window(*parse_window(args.window))
    threshold = None if args.stick_threshold_rpm is None else rpm_to_rad_s(args.stick_threshold_rpm)
    # the API's default: at simulate's 50 Hz the run's stick fraction on the UFRJ rig read
    # 0.027 where at 1 kHz it is 0.048 (a 30 ms stick between two samples), against the
    # record's 0.070 at 1 kHz
    hz = HINDCAST_SAMPLE_HZ if args.sample_hz is None else args.sample_hz
    h = hindcast(template, series, warmup_s=args.warmup, sample_hz=hz,
                 stick_threshold_rad_s=threshold,
                 solver=SolverOptions(rtol=args.rtol, atol=args.atol), method=args.method)  # fmt: skip
    result, quality = h.result, h.quality
    archives = (
        _hindcast_archives(args, series, result, h.stick_threshold_rad_s) if args.archive else None
    )
    if args.json:
        out = result.to_dict()
        if archives is not None:
            out["archive"] = archives
        out["hindcast"] = h.to_dict()
        print(json.dumps(out, allow_nan=False, default=_finite))
    else:
        lines = [quality.verdict, f"replayed {', '.join(h.replayed)} of "
                 f"{series.source or args.inputs} {series.t_s[0]:g} .. {series.t_s[-1]:g} s"]  # fmt: skip
        lines.append(
            f"{'':24s}{'measured':>12s}{'spread':>12s}{'simulated':>12s}{'error/spread':>14s}"
        )
        for f in quality.figures:
            lines.append(f"{f.name:24s}{_fmt(f.measured, ''):>12s}{_fmt(f.spread, ''):>12s}"
                         f"{_fmt(f.simulated, ''):>12s}{_fmt(f.error_in_spread, ''):>14s}")  # fmt: skip
        print("\n".join([*lines, format_summary(result)]))
    return 0 if result.status.ok else 1


def _hindcast_archives(
    args: argparse.Namespace, series: Any, result: SimulationResult, threshold: float
) -> dict[str, str]:
    """The run and the measured window side by side in one directory, as the API's overlay
    serves them: the record on ``/measured/*`` topics (Lichtblick merges same-named topics
    of the files it opens together: on ``/string`` the two would interleave into one
    series), its first sample at the run's warm-up, and the layout plotting each measured
    series against the simulated one."""
    import re
    import time
    from pathlib import Path

    from service.archive import save_run_archive
    from service.archive.layout import overlay_layout
    from service.archive.writer import save_archive_bytes
    from service.measured.archive import measured_run
    from service.measured.overlay import overlay_archive, overlay_paths
    from simcore.results.figures import measured_figures

    name = re.sub(r"[^A-Za-z0-9_-]", "_", Path(args.inputs).stem)[:100]
    epoch_ns = time.time_ns() // 1_000_000_000 * 1_000_000_000
    run_epoch_ns = epoch_ns - int(round(args.warmup * 1e9))
    measured = measured_run(series, measured_figures(series, stick_threshold_rad_s=threshold))
    Path(args.archive).mkdir(parents=True, exist_ok=True)
    data = overlay_archive(measured, run_id=f"measured-{name}", epoch_ns=epoch_ns)
    measured_path = save_archive_bytes(data, args.archive, run_id=f"measured-{name}")
    run = save_run_archive(result, args.archive, run_id=f"hindcast-{name}", epoch_ns=run_epoch_ns)
    layout = overlay_layout(result.case.string, overlay_paths(measured),
                            rop=result.case.formation.rop is not None)  # fmt: skip
    layout_path = Path(args.archive) / f"overlay-{name}.json"
    layout_path.write_text(json.dumps(layout, indent=1), encoding="utf-8")
    return {"measured": str(measured_path), "hindcast": str(run), "layout": str(layout_path)}


def _finite(obj: object) -> object:
    raise TypeError(f"not JSON serialisable: {type(obj).__name__}")


def _fmt(value: float | None, unit: str, digits: int = 4) -> str:
    if value is None or (isinstance(value, float) and not math.isfinite(value)):
        return "-"
    return f"{value:.{digits}g} {unit}".rstrip()


def _rpm(rad_s: float | None) -> float | None:
    return None if rad_s is None else rad_s_to_rpm(rad_s)


def format_summary(r: SimulationResult) -> str:
    s = r.summary
    c = r.case
    lines = [
        f"string {c.string.name} ({c.string.n_elements} elements), formation {c.formation.name}",
        f"friction             mu_s {c.formation.mu_s:g}, mu_c {c.formation.mu_c:g}, "
        f"{c.formation.curve.describe()}",
        f"drive {drive_text(c.drive)}, WOB {n_to_kn(c.wob_n):g} kN{'' if c.wob_schedule is None else ' (scheduled)'}, {c.duration_s:g} s from {c.initial_state.label}",
        f"status {r.status.value}: {r.message}",
        f"regime               {s.regime}"
        + (
            ""
            if s.settled
            else " (not settled: the run ended before the regime showed; run longer)"
        )
        if r.status.ok
        else "regime               none: the run failed; the numbers below cover only the"
        " part it integrated",
        f"first slip           {_fmt(s.first_slip_s, 's')}",
        f"stick-slip ended     {_fmt(s.stick_slip_ended_s, 's')}",
        f"settled window       {s.settled_window_s[0]:.4g} .. {s.settled_window_s[1]:.4g} s",
        f"bit speed mean/max   {_fmt(_rpm(s.bit_speed_mean_rad_s), 'r/min')} / {_fmt(_rpm(s.bit_speed_max_rad_s), 'r/min')}",
        f"SSI                  {_fmt(s.ssi, '')}",
        f"stick fraction       {_fmt(s.stick_fraction, '')} (stuck below {_fmt(_rpm(s.stick_threshold_rad_s), 'r/min')}, {s.stick_threshold_rule or 'exact stick only'})",
        f"period               {_fmt(s.period_s, 's')}",
        f"oscillation period   {_fmt(s.oscillation_period_s, 's')}"
        f" ({'-' if s.cycles is None else s.cycles} cycles,"
        f" {'-' if s.cycles_stuck is None else s.cycles_stuck} stuck)",
        f"drive-bit lag        {_fmt(s.drive_bit_lag_rad, 'rad')}",
        f"ROP mean/peak        {_fmt(s.rop_mean_m_per_h, 'm/h')} / {_fmt(s.rop_peak_m_per_h, 'm/h')}",
        f"events               {len(r.events)} ({sum(e.kind == 'slip' for e in r.events)} slips)",
        f"solver               {r.solver.method}: {r.solver.steps} steps, {r.solver.rhs_evaluations} rhs, "
        f"{r.solver.cpu_time_s * 1e3:.3g} ms CPU",
    ]
    return "\n".join(lines)


if __name__ == "__main__":
    from service.cli import main

    sys.exit(main(["simulate", *sys.argv[1:]]))
