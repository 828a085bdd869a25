"""``stickslip calibrate FILE --map ... --window A:B --fit mu_s,mu_c,...``: fit the model.

The template (structure, first guess and every value not fitted) is given as for
``stickslip simulate`` (``--model`` or the string, formation and drive options). The
result's ``model`` runs unchanged with ``stickslip simulate --model``. ``--workers N``
runs each generation's simulations in N processes (simcore gets the pool's ``map``).
"""

from __future__ import annotations

import argparse
import json
import math
import re
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any

from service.measured import default_map, parse_map, read_measured
from service.schemas.calibrations import calibration_options
from simcore.errors import ParameterError
from simcore.results.threshold import STICK_THRESHOLD_RPM
from simcore.spec.friction_law import FRICTION_LAWS
from simcore.studies.calibrate import Calibration, calibrate
from simcore.studies.calibrate_equations import EQUATIONS
from simcore.studies.calibrate_params import FITTABLE
from simcore.studies.calibrate_sensor import BIT_TORQUE_SENSORS

from .measure_cmd import parse_window
from .simulate_cmd import add_case_arguments, case_from_args
from .spellings import UNITS_HELP

MAX_WORKERS = 64


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "calibrate", help="fit the model's parameters to a measured run", epilog=UNITS_HELP
    )
    p.add_argument("file", help="the measurement: .csv, .parquet, .mat or .mcap")
    p.add_argument("--map", action="append", default=[], metavar="SIGNAL=COLUMN:UNIT",
                   help="as for `stickslip measure`")  # fmt: skip
    p.add_argument("--sample-hz", type=float, metavar="HZ", help="rate, without a time column")
    p.add_argument("--window", metavar="A:B", help="fit on A <= t <= B [s] (the settled cycle)")
    p.add_argument(
        "--fit",
        required=True,
        metavar="NAMES",
        help=f"comma-separated parameters to fit, of: {', '.join(FITTABLE)}",
    )
    p.add_argument("--bounds", action="append", default=[], metavar="NAME=LO:HI",
                   help="search range of a fitted parameter (SI; default: a factor 3 or 10 "
                   "either side of the template's value by parameter, inside its physical "
                   "limits); repeatable")  # fmt: skip
    add_case_arguments(p)
    p.add_argument("--popsize", type=int, default=10, help="differential evolution: population "
                   "per fitted parameter")  # fmt: skip
    p.add_argument("--maxiter", type=int, default=20, help="differential evolution: generations")
    p.add_argument("--local-nfev", type=int, default=20, help="local least squares: budget")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--windows", type=int, default=0, metavar="K",
                   help="also repeat the fit on K contiguous windows of the record: a std "
                   "from the data (batch means; 0: curvature only)")  # fmt: skip
    p.add_argument("--warmup", type=float, default=6.0, metavar="S",
                   help="simulated time before the compared window [s]")  # fmt: skip
    p.add_argument("--replay-inputs", action="store_true",
                   help="drive every run with the record's WOB and, with --drive-kind "
                   "imposed_speed, its top speed (a hindcast: the drive leaves the fit)")  # fmt: skip
    p.add_argument("--workers", type=int, default=1, help="processes for the simulations")
    p.add_argument("--stick-threshold-rpm", type=float, default=None, metavar="RPM",
                   help="a fixed stick threshold (default: measure's, 3 x the bit speed's "
                   f"noise floor, at least {STICK_THRESHOLD_RPM:g} r/min)")  # fmt: skip
    p.add_argument("--bit-torque-sensor", choices=sorted(BIT_TORQUE_SENSORS),
                   default="above_bit", help="where the record's torque on bit was read: "
                   "the string above the bit, or the contact below the bit's inertia")  # fmt: skip
    p.add_argument("--friction-law", choices=sorted(FRICTION_LAWS), default=None,
                   help="the bit's friction law in every run (default: the template "
                   "formation's, lugre when it has bristles, else hybrid); lugre (friction with memory) "
                   "makes bristle_stiffness and bristle_damping fittable, from a first guess "
                   "where the template's formation has no bristles")  # fmt: skip
    p.add_argument("--equations", metavar="E,...", help="the equations of motion the linear "
                   f"stage may use, of {','.join(EQUATIONS)} (default: all; the rest goes to "
                   "the search)")  # fmt: skip
    header = p.add_mutually_exclusive_group()
    header.add_argument("--header", dest="header", action="store_true", default=None)
    header.add_argument("--no-header", dest="header", action="store_false")
    p.add_argument("--archive", metavar="DIR", help="write the measured window and the best "
                   "fit's run as MCAP archives in DIR, side by side")  # fmt: skip
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(func=run, duration=1.0)


def parse_bounds(entries: list[str]) -> dict[str, tuple[float, float]]:
    out: dict[str, tuple[float, float]] = {}
    for entry in entries:
        name, eq, span = entry.partition("=")
        lo, colon, hi = span.partition(":")
        try:
            if not (eq and colon):
                raise ValueError
            out[name.strip()] = (float(lo), float(hi))
        except ValueError:
            raise ParameterError("bounds", entry, "NAME=LO:HI with numbers") from None
    return out


def run(args: argparse.Namespace) -> int:
    if not 1 <= args.workers <= MAX_WORKERS:
        raise ParameterError("workers", args.workers, f"in [1, {MAX_WORKERS}]")
    entries = args.map or default_map(args.file)
    if not entries:
        raise ParameterError("map", "", "a column map (--map signal=column:unit)")
    columns = parse_map(entries, sample_hz=args.sample_hz)
    read = read_measured(args.file, columns, header=args.header, drop_empty=not args.map)
    series = read.window(*parse_window(args.window))
    template = case_from_args(args)
    options = calibration_options(
        popsize=args.popsize,
        maxiter=args.maxiter,
        local_nfev=args.local_nfev,
        seed=args.seed,
        warmup_s=args.warmup,
        stick_threshold_rpm=args.stick_threshold_rpm,
        bit_torque_sensor=args.bit_torque_sensor,
        friction_law=args.friction_law,
        equations=None
        if args.equations is None
        else tuple(e.strip() for e in args.equations.split(",") if e.strip()),
        bootstrap_windows=args.windows,
        replay_inputs=args.replay_inputs,
    )
    fit = [n.strip() for n in args.fit.split(",") if n.strip()]
    kwargs: dict[str, Any] = {"fit": fit, "bounds": parse_bounds(args.bounds), "options": options}
    start = time.perf_counter()
    if args.workers > 1:
        with ProcessPoolExecutor(args.workers) as pool:
            cal = calibrate(template, series, map_fn=pool.map, **kwargs)
    else:
        cal = calibrate(template, series, **kwargs)
    out = cal.to_dict()
    out["wall_time_s"] = time.perf_counter() - start
    if args.archive:
        out["archive"] = write_archives(cal, series, args.archive, Path(args.file).stem)
    if args.json:
        print(json.dumps(out, allow_nan=False))
    else:
        print(format_calibration(cal))
    return 0


def write_archives(cal: Calibration, series: Any, directory: str, stem: str) -> dict[str, str]:
    """The measured window and the best fit's run as MCAP archives in one directory."""
    from service.archive import save_run_archive
    from service.measured.archive import measured_run, save_measured_archive
    from simcore.results.figures import measured_figures

    Path(directory).mkdir(parents=True, exist_ok=True)
    name = re.sub(r"[^A-Za-z0-9_-]", "_", stem)[:100]
    epoch_ns = time.time_ns() // 1_000_000_000 * 1_000_000_000
    measured = save_measured_archive(
        measured_run(series, measured_figures(series)),
        directory,
        run_id=f"measured-{name}",
        epoch_ns=epoch_ns,
    )
    fitted = save_run_archive(cal.best, directory, run_id=f"calibrated-{name}", epoch_ns=epoch_ns)
    return {"measured": str(measured), "calibrated": str(fitted)}


def _fmt(v: float | None) -> str:
    return "-" if v is None or not math.isfinite(v) else f"{v:.5g}"


def format_calibration(cal: Calibration) -> str:
    """The verdict on the first line, then the fitted values, what the stages said, each
    figure against the data's spread, and the parameters the data cannot tell apart."""
    lines = [cal.verdict,
             f"calibrated on {cal.window_s[0]:g} .. {cal.window_s[1]:g} s, "
             f"{cal.evaluations} simulations, loss {_fmt(cal.loss)}, friction law "
             f"{cal.friction_law}"]  # fmt: skip
    for f in cal.fitted:
        windows = "" if cal.windows is None else f", windows +- {_fmt(f.window_std)}"
        lines.append(f"{f.name:16s} {_fmt(f.value):>10s} +- {_fmt(f.std):<10s} {f.unit:10s} "
                     f"({f.stage}{windows})")  # fmt: skip
    lines += [f"note: {n}" for n in cal.notes]
    if cal.quality is not None and cal.quality.figures:
        lines.append(f"{'':24s}{'measured':>12s}{'spread':>12s}{'simulated':>12s}{'error/spread':>14s}"
                     f"   ({cal.quality.cycles} cycles)")  # fmt: skip
        for fig in cal.quality.figures:
            lines.append(f"{fig.name:24s}{_fmt(fig.measured):>12s}{_fmt(fig.spread):>12s}"
                         f"{_fmt(fig.simulated):>12s}{_fmt(fig.error_in_spread):>14s}")  # fmt: skip
    pairs = sorted({(a, b, r) for a, row in cal.correlation.items() for b, r in row.items()
                    if a < b and abs(r) >= 0.9}, key=lambda p: -abs(p[2]))  # fmt: skip
    for a, b, r in pairs:
        lines.append(f"correlated: {a} and {b} ({r:+.3f}): the data hardly tell them apart")
    return "\n".join(lines)


if __name__ == "__main__":
    from service.cli import main

    sys.exit(main(["calibrate", *sys.argv[1:]]))
