"""``stickslip measure FILE --map ...``: a measured run's stick-slip figures.

The figures are those of a simulated run, by the same code (:mod:`simcore.results.figures`):
regime, stick fraction (below the stick threshold), period, bit speed mean and max, SSI,
and the levels of every mapped signal.
"""

from __future__ import annotations

import argparse
import json
import math
import re
import sys
import time
from pathlib import Path

from service.measured import default_map, parse_map, read_measured
from service.measured.archive import measured_run, save_measured_archive, save_measured_layout
from simcore.errors import ParameterError
from simcore.results.figures import MeasuredFigures, measured_figures
from simcore.results.threshold import STICK_THRESHOLD_RPM
from simcore.units import rpm_to_rad_s


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "measure", help="stick-slip figures of a measured run (CSV, Parquet, .mat, MCAP)"
    )
    p.add_argument("file", help="the measurement: .csv, .parquet, .mat or .mcap")
    p.add_argument(
        "--map",
        action="append",
        default=[],
        metavar="SIGNAL=COLUMN:UNIT",
        help="signal=column:unit, repeatable or comma-separated; signals: bit_speed, top_speed, "
        "bit_torque, surface_torque, wob, time (unit default s); a column is a name or #N "
        "(1-based); e.g. --map bit_speed=Bit_Speed:rpm,surface_torque=TQ:kft lbf,time=Time:s. "
        "An MCAP run archive of ours needs none.",
    )
    p.add_argument(
        "--sample-hz", type=float, metavar="HZ", help="sample rate, instead of a time column"
    )
    p.add_argument("--window", metavar="A:B", help="only A <= t <= B [s] (either end may be empty)")
    p.add_argument(
        "--stick-threshold-rpm",
        type=float,
        default=None,
        metavar="RPM",
        help="the bit counts as stuck below this fixed speed (default: 3 x the bit speed's "
        f"noise floor, estimated from the record, at least {STICK_THRESHOLD_RPM:g} r/min)",
    )
    header = p.add_mutually_exclusive_group()
    header.add_argument(
        "--header", dest="header", action="store_true", default=None, help="CSV has a header row"
    )
    header.add_argument(
        "--no-header", dest="header", action="store_false", help="CSV has no header row"
    )
    p.add_argument(
        "--archive",
        metavar="DIR",
        help="also write the run as DIR/run-measured-<name>.mcap, with a simulated run's topics",
    )
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(func=run)


def parse_window(text: str | None) -> tuple[float | None, float | None]:
    if text is None:
        return None, None
    start, colon, end = text.partition(":")
    if not colon:
        raise ParameterError("window", text, "a range A:B in seconds (A or B may be empty)")
    try:
        lo = float(start) if start.strip() else None
        hi = float(end) if end.strip() else None
    except ValueError:
        raise ParameterError("window", text, "a range A:B of numbers in seconds") from None
    return lo, hi


def run(args: argparse.Namespace) -> int:
    fixed = args.stick_threshold_rpm
    if fixed is not None and (fixed < 0 or not math.isfinite(fixed)):
        raise ParameterError("stick_threshold_rpm", fixed, ">= 0", "rpm")
    entries = args.map or default_map(args.file)
    if not entries:
        raise ParameterError(
            "map", "", "a column map (--map signal=column:unit) for this file type"
        )
    columns = parse_map(entries, sample_hz=args.sample_hz)
    read = read_measured(args.file, columns, header=args.header, drop_empty=not args.map)
    series = read.window(*parse_window(args.window))
    figures = measured_figures(
        series, stick_threshold_rad_s=None if fixed is None else rpm_to_rad_s(fixed)
    )
    out = figures.to_dict()  # non-finite values are None already
    if args.archive:
        run_id = "measured-" + re.sub(r"[^A-Za-z0-9_-]", "_", Path(args.file).stem)[:100]
        epoch_ns = time.time_ns() // 1_000_000_000 * 1_000_000_000
        run = measured_run(series, figures)
        path = save_measured_archive(run, args.archive, run_id=run_id, epoch_ns=epoch_ns)
        out["archive"] = str(path)
        out["layout"] = str(save_measured_layout(run, args.archive, run_id=run_id))
    if args.json:
        print(json.dumps(out, allow_nan=False))
    else:
        print(format_figures(figures))
        if args.archive:
            print(f"archive              {out['archive']}")
            print(f"layout               {out['layout']}")
    return 0


def _fmt(value: float | None, unit: str, digits: int = 4) -> str:
    if value is None or not math.isfinite(value):
        return "-"
    return f"{value:.{digits}g} {unit}".rstrip()


def _count(value: int | None) -> str:
    return "-" if value is None else str(value)


def format_figures(f: MeasuredFigures) -> str:
    lines = [
        f"{f.source}: {', '.join(f.signals)}; window {f.window_s[0]:.6g} .. {f.window_s[1]:.6g} s",
        f"stick threshold      {_fmt(f.stick_threshold_rad_s, 'rad/s')} ({f.stick_threshold_rule};"
        f" noise floor {_fmt(f.noise_floor_rad_s, 'rad/s')})",
        f"oscillation period   {_fmt(f.oscillation_period_s, 's')} (of {f.period_signal or '-'};"
        f" {'-' if f.cycles is None else f.cycles} cycles)",
    ]
    s = f.bit
    if s is None:
        lines.append(
            "bit                  no bit speed in the map: no regime, stick fraction or SSI"
        )
    else:
        lines += [
            f"regime               {s.regime}{'' if s.settled else ' (not settled)'}",
            f"first slip           {_fmt(s.first_slip_s, 's')}",
            f"bit speed mean/max   {_fmt(s.bit_speed_mean_rad_s, 'rad/s')} / {_fmt(s.bit_speed_max_rad_s, 'rad/s')}",
            f"SSI                  {_fmt(s.ssi, '')}",
            f"stick fraction       {_fmt(s.stick_fraction, '')}",
            f"stick-slip period    {_fmt(s.period_s, 's')}",
            f"cycles (stuck)       {_count(s.cycles)} ({_count(s.cycles_stuck)})",
            f"events               {s.n_events}",
        ]
    for name, lv in f.levels.items():
        lines.append(f"{name:20s} mean {lv.mean:.4g}, min {lv.min:.4g}, max {lv.max:.4g} (SI)")
    return "\n".join(lines)


if __name__ == "__main__":
    from service.cli import main

    sys.exit(main(["measure", *sys.argv[1:]]))
