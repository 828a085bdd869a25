"""``stickslip measure FILE --map ...``: a measured log's quality, activities and figures.

The figures are those of a simulated run, by the same code (:mod:`simcore.results.figures`):
regime, stick fraction (below the stick threshold), period, bit speed mean and max, SSI,
and the levels of every mapped signal; for a log with gaps, over its longest stretch
without one. Beside them (:mod:`simcore.results.log_report`): what reading found
(``quality``), what the rig was doing (``activities``, with the figures per drilling
interval) and the stick-slip severity in time.
"""

from __future__ import annotations

import argparse
import json
import math
import re
import sys
import time
from pathlib import Path

from service.measured import DEFAULT_NULLS, default_map, parse_map
from service.measured.archive import measured_log_run, save_measured_archive, save_measured_layout
from service.measured.columns import ColumnMap
from service.measured.measure import measure_log, measurement_dict
from service.measured.options import parse_window
from simcore.errors import ParameterError
from simcore.results.activities import ActivityRules
from simcore.results.figures import MeasuredFigures
from simcore.results.log_report import LogReport
from simcore.results.severity import DEFAULT_WINDOW_S
from simcore.results.threshold import STICK_THRESHOLD_RPM
from simcore.units import kn_to_n, rad_s_to_rpm, rpm_to_rad_s


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "measure",
        help="a measured log's quality, rig activities and stick-slip figures "
        "(CSV, LAS, Parquet, .mat, MCAP)",
    )
    p.add_argument("file", help="the measurement: .csv, .las, .parquet, .mat or .mcap")
    p.add_argument(
        "--map",
        action="append",
        default=[],
        metavar="SIGNAL=COLUMN:UNIT",
        help="signal=column:unit, repeatable or comma-separated; signals: bit_speed, top_speed, "
        "bit_torque, surface_torque, wob, hook_load, block_height, bit_depth, hole_depth, "
        "standpipe_pressure, flow_in, flow_out, time (unit default s); a column is a name "
        "(a LAS mnemonic) or #N (1-based); e.g. --map bit_speed=Bit_Speed:rpm,surface_torque="
        "TQ:kft lbf,time=Time:s. A LAS file's units are taken when the map gives none "
        "(--map top_speed=RPM). An MCAP run archive of ours needs none.",
    )
    p.add_argument(
        "--null",
        action="append",
        type=float,
        metavar="VALUE",
        help="a value that means 'no value' (repeatable; default "
        f"{', '.join(f'{v:g}' for v in DEFAULT_NULLS)}, and a LAS file's NULL)",
    )
    p.add_argument(
        "--severity-window-s",
        type=float,
        default=DEFAULT_WINDOW_S,
        metavar="S",
        help=f"rolling window of the severity in time (default {DEFAULT_WINDOW_S:g} s)",
    )
    p.add_argument(
        "--rotating-rpm",
        type=float,
        default=rad_s_to_rpm(ActivityRules().rotating_rad_s),
        metavar="RPM",
        help="the string rotates above this top-drive speed (default %(default)g r/min)",
    )
    p.add_argument(
        "--on-bottom-wob-kn",
        type=float,
        default=ActivityRules().on_bottom_wob_n / 1000.0,
        metavar="KN",
        help="without bit and hole depths, on bottom above this WOB (default %(default).3g kN, "
        "1 klbf: a well's; a laboratory rig's bit may carry less than that in all)",
    )
    p.add_argument(
        "--min-activity-s",
        type=float,
        default=ActivityRules().min_duration_s,
        metavar="S",
        help="an activity shorter than this joins its neighbour (default %(default)g s)",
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


# a run archive's times are rounded to whole nanoseconds: its own window is widened by much
# less than a sample so that the samples on its edges stay in
_EDGE_S = 1e-6


def archive_window(
    path: str, columns: ColumnMap
) -> tuple[tuple[float, float], float | None] | None:
    """A run archive's own figures window, on the time base the MCAP reader gives the mapped
    topics (seconds since their first message), and its fixed stick threshold [rad/s] or
    None: the settled window its figures were taken over (``summary.settled_window_s`` of
    the ``stickslip.run`` metadata), so a measure of the archive agrees with the run's
    stored figures. None for any other file."""
    if Path(path).suffix.lower() != ".mcap":
        return None
    from mcap.reader import make_reader

    from service.archive import METADATA_NAME
    from service.measured.mcap_source import split_ref

    try:
        with open(path, "rb") as f:
            reader = make_reader(f)
            meta = next((m for m in reader.iter_metadata() if m.name == METADATA_NAME), None)
            if meta is None:
                return None
            window = json.loads(meta.metadata["summary"])["settled_window_s"]
            epoch_ns = int(meta.metadata["epoch_ns"])
            options = json.loads(meta.metadata.get("output_options", "{}"))
            topics = sorted({split_ref(c.column)[0] for c in columns.signals})
            first = next(reader.iter_messages(topics=topics), None)
    except (OSError, ValueError, KeyError, TypeError, StopIteration):
        return None  # not one of our run archives: read as any MCAP file, whole
    if first is None or window is None or None in window:
        return None
    offset_s = (first[2].log_time - epoch_ns) / 1e9
    lo, hi = float(window[0]) - offset_s - _EDGE_S, float(window[1]) - offset_s + _EDGE_S
    threshold = options.get("stick_threshold_rad_s") if isinstance(options, dict) else None
    return (lo, hi), None if threshold is None else float(threshold)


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
    window = parse_window(args.window)
    threshold = None if fixed is None else rpm_to_rad_s(fixed)
    own = archive_window(args.file, columns) if args.window is None else None
    if own is not None:  # a run archive: its figures' window and threshold, unless told
        window = own[0]
        threshold = own[1] if fixed is None else threshold
    rules = ActivityRules(
        rotating_rad_s=rpm_to_rad_s(args.rotating_rpm),
        on_bottom_wob_n=kn_to_n(args.on_bottom_wob_kn),
        min_duration_s=args.min_activity_s,
    )
    report, figures = measure_log(
        args.file,
        columns,
        header=args.header,
        window=window,
        nulls=DEFAULT_NULLS if args.null is None else tuple(args.null),
        drop_empty=not args.map,
        rules=rules,
        stick_threshold_rad_s=threshold,
        severity_window_s=args.severity_window_s,
    )
    out = measurement_dict(report, figures)
    if own is not None:
        out["window_source"] = "the run archive's settled window (its stored figures')"
    if args.archive:
        run_id = "measured-" + re.sub(r"[^A-Za-z0-9_-]", "_", Path(args.file).stem)[:100]
        epoch_ns = time.time_ns() // 1_000_000_000 * 1_000_000_000
        run = measured_log_run(report, figures)
        path = save_measured_archive(run, args.archive, run_id=run_id, epoch_ns=epoch_ns)
        out["archive"] = str(path)
        out["layout"] = str(save_measured_layout(run, args.archive, run_id=run_id))
    if args.json:
        print(json.dumps(out, allow_nan=False))
    else:
        print(format_quality(report))
        span = (float(report.log.t_s[0]), float(report.log.t_s[-1]))
        if own is not None:
            print(
                f"figures over         {figures.window_s[0]:.6g} .. {figures.window_s[1]:.6g} s "
                "(the run archive's settled window, as its stored figures; --window for another)"
            )
        elif figures.window_s != span:
            print(
                f"figures over         {figures.window_s[0]:.6g} .. {figures.window_s[1]:.6g} s "
                "(the longest stretch without a gap or a missing value)"
            )
        print(format_figures(figures))
        print(format_activities(report))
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


def format_quality(r: LogReport) -> str:
    q = r.quality
    missing = ", ".join(f"{k} {v}" for k, v in q.missing.items() if v) or "none"
    lines = [
        f"rows read            {q.rows_read} at {q.sample_hz:.4g} Hz"
        + (f" ({q.rows_without_time} without a time, dropped)" if q.rows_without_time else ""),
        f"missing values       {missing}"
        + (f" (nulls {', '.join(f'{v:g}' for v in q.nulls)}, empty, NaN)" if q.nulls else ""),
        f"repeated times       {q.repeated_timestamps} (first value kept)"
        f"; out of order {q.out_of_order} (sorted)",
        f"gaps                 {q.gaps}"
        + (f", longest {q.longest_gap_s:.4g} s, total {q.gap_total_s:.4g} s" if q.gaps else ""),
    ]
    return "\n".join(lines)


def _clock(t: float) -> str:
    sign = "-" if t < 0 else ""
    t = abs(t)
    return f"{sign}{int(t // 3600):d}:{int(t % 3600 // 60):02d}:{t % 60:04.1f}"


MAX_LISTED = 40


def format_activities(r: LogReport) -> str:
    """Per kind: intervals, time, share; then each interval with figures, one line each."""
    b = r.basis
    lines = [
        f"activities           from rotation: {b.rotating or '-'}, on bottom: "
        f"{b.on_bottom or 'unknown (no depths, no WOB)'}, circulation: "
        f"{b.circulating or 'unknown (no flow, no standpipe pressure)'}",
    ]
    for kind, t in r.totals().items():
        lines.append(
            f"  {kind:20s} {int(t['intervals']):4d} intervals {t['duration_s'] / 60:9.1f} min "
            f"{100 * t['share']:5.1f} %"
        )
    listed = [a for a in r.activities if a.figures is not None]
    if listed:
        kinds = "/".join(r.figures_kinds)
        lines.append(
            f"{kinds} intervals (torque index (max-min)/mean over {r.severity_window_s:g} s):"
        )
        lines.append(
            "  start       end         min    top r/min  torque N m  TSI mean/max  "
            "regime      stick  SSI"
        )
    shown = sorted(listed, key=lambda a: -a.activity.duration_s)[:MAX_LISTED]
    for a in sorted(shown, key=lambda a: a.activity.start_s):
        f = a.figures
        bit = f.bit if f is not None else None
        rpm = None if a.top_speed_mean_rad_s is None else rad_s_to_rpm(a.top_speed_mean_rad_s)
        lines.append(
            f"  {_clock(a.activity.start_s):11s} {_clock(a.activity.end_s):11s} "
            f"{a.activity.duration_s / 60:6.1f} {_num(rpm, 9)} {_num(a.surface_torque_mean_nm, 11)} "
            f"{_num(a.torque_index_mean, 6, 3)}/{_num(a.torque_index_max, 5, 3)}  "
            f"{(bit.regime if bit else '-'):10s} {_num(bit.stick_fraction if bit else None, 6, 3)} "
            f"{_num(bit.ssi if bit else None, 5, 3)}"
        )
    if len(listed) > len(shown):
        lines.append(f"  ... and {len(listed) - len(shown)} shorter ones (all in --json)")
    return "\n".join(lines)


def _num(value: float | None, width: int, digits: int = 4) -> str:
    if value is None or not math.isfinite(value):
        return "-".rjust(width)
    return f"{value:{width}.{digits}g}"


if __name__ == "__main__":
    from service.cli import main

    sys.exit(main(["measure", *sys.argv[1:]]))
