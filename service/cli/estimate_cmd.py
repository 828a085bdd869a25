"""``stickslip estimate FILE --model NAME|JSON --map ...``: the bit's speed, torque
on bit and twist estimated from the surface signals (top speed, surface torque), with a band.

The model's string is what the estimator uses (:mod:`simcore.estimate`; the method is chosen
from it, ``--method`` overrides). The figures of the estimated bit speed are ``measure``'s;
where the map also has a downhole signal (bit speed, bit torque) they are compared. Text in
drillers' units (r/min, kN m); ``--json`` in SI.
"""

from __future__ import annotations

import argparse
import json
import math
import re
import sys
import time
from pathlib import Path

import numpy as np

from service.measured import default_map, parse_map, read_measured
from service.measured.options import parse_window, with_motor_line
from service.schemas.estimates import STATIC_TORQUE_HELP, estimate_options
from simcore.errors import ParameterError
from simcore.estimate import Estimate, estimate
from simcore.estimate.options import METHOD_NAMES
from simcore.results.figures import MeasuredFigures
from simcore.results.threshold import STICK_THRESHOLD_RPM
from simcore.spec.drillstring import DrillString
from simcore.spec.model_plain import model_from_dict
from simcore.units import RAD_S_PER_RPM

from .model_option import HELP as MODEL_HELP
from .model_option import model_plain


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "estimate", help="the bit's speed and torque from the surface signals, with a model"
    )
    p.add_argument("file", help="the measurement: .csv, .parquet, .mat or .mcap")
    p.add_argument("--map", action="append", default=[], metavar="SIGNAL=COLUMN:UNIT",
                   help="as for `stickslip measure`; needs top_speed and surface_torque (or "
                   "--motor-line); bit_speed/bit_torque, if mapped, are compared")  # fmt: skip
    p.add_argument("--model", required=True, metavar="NAME|JSON", help=MODEL_HELP)
    p.add_argument("--data-dir", default=None, help="the service's data dir (default ./data)")
    p.add_argument("--motor-line", metavar="A:B", help="no surface torque recorded: take it "
                   "from the motor's line T = A (B - w_top) [A in N m s/rad, B in rad/s]")  # fmt: skip
    p.add_argument("--method", choices=METHOD_NAMES, default="auto",
                   help="kalman (lumped chain), wave (distributed string), auto: by the string")  # fmt: skip
    p.add_argument("--sensor-tau", type=float, default=0.0, metavar="S",
                   help="the surface sensors' first-order filter time constant [s]")  # fmt: skip
    p.add_argument("--speed-noise-rpm", type=float, metavar="RPM",
                   help="top speed's noise std (default: read off the record)")  # fmt: skip
    p.add_argument("--torque-noise-nm", type=float, metavar="NM",
                   help="surface torque's noise std [N m] (default: read off the record)")  # fmt: skip
    p.add_argument("--cutoff-hz", type=float, metavar="HZ", help="wave inversion's cutoff")
    p.add_argument("--band-sigma", type=float, default=2.0, help="band half-width in std")
    p.add_argument("--sample-hz", type=float, metavar="HZ", help="rate, without a time column")
    p.add_argument("--window", metavar="A:B", help="only A <= t <= B [s]")
    p.add_argument("--stick-threshold-rpm", type=float, default=STICK_THRESHOLD_RPM,
                   metavar="RPM")  # fmt: skip
    static = p.add_mutually_exclusive_group()
    static.add_argument("--static-torque-knm", type=float, metavar="KN_M",
                        help=f"{STATIC_TORQUE_HELP} [kN m]")  # fmt: skip
    static.add_argument("--static-torque-nm", type=float, metavar="N_M",
                        help="--static-torque-knm in N m (a laboratory rig's torques)")  # fmt: skip
    header = p.add_mutually_exclusive_group()
    header.add_argument("--header", dest="header", action="store_true", default=None)
    header.add_argument("--no-header", dest="header", action="store_false")
    p.add_argument("--archive", metavar="DIR", help="also write DIR/estimate-<name>.mcap: "
                   "surface signals, the estimate with its band, any measured downhole signal")  # fmt: skip
    p.add_argument("--json", action="store_true", help="print one JSON object (SI)")
    p.set_defaults(func=run)


def model_string(args: argparse.Namespace) -> DrillString:
    return model_from_dict(model_plain(args.model, args.data_dir))[0]


def _positive(name: str, value: float | None, unit: str) -> None:
    if value is not None and not (math.isfinite(value) and value >= 0):
        raise ParameterError(name, value, ">= 0", unit)


def run(args: argparse.Namespace) -> int:
    for name, unit in (("stick_threshold_rpm", "rpm"), ("sensor_tau", "s")):
        _positive(name, getattr(args, name), unit)
    string = model_string(args)
    entries = args.map or default_map(args.file)
    if not entries:
        raise ParameterError("map", "", "a column map (--map signal=column:unit)")
    columns = parse_map(entries, sample_hz=args.sample_hz)
    read = read_measured(args.file, columns, header=args.header, drop_empty=not args.map)
    series = with_motor_line(read.window(*parse_window(args.window)), args.motor_line)
    options = estimate_options(
        method=args.method,
        sensor_time_constant_s=args.sensor_tau,
        speed_noise_rpm=args.speed_noise_rpm,
        torque_noise_nm=args.torque_noise_nm,
        cutoff_hz=args.cutoff_hz,
        band_sigma=args.band_sigma,
        stick_threshold_rpm=args.stick_threshold_rpm,
        static_torque_nm=args.static_torque_nm,
        static_torque_knm=args.static_torque_knm,
    )
    est = estimate(string, series, options=options)
    out = est.to_dict()
    if args.archive:
        from service.archive.estimate_archive import save_estimate_archive

        name = re.sub(r"[^A-Za-z0-9_-]", "_", Path(args.file).stem)[:100]
        epoch_ns = time.time_ns() // 1_000_000_000 * 1_000_000_000
        out["archive"] = str(
            save_estimate_archive(est, series, args.archive, run_id=name, epoch_ns=epoch_ns)
        )
    if args.json:
        print(json.dumps(out, allow_nan=False))
    else:
        print(format_estimate(est))
        if args.archive:
            print(f"archive              {out['archive']}")
    return 0


def _rpm(v: float | None) -> str:
    return "-" if v is None or not math.isfinite(v) else f"{v / RAD_S_PER_RPM:.4g} r/min"


def _num(v: float | None, unit: str = "") -> str:
    return "-" if v is None or not math.isfinite(v) else f"{v:.4g} {unit}".rstrip()


def _torque(v: float | None) -> str:
    """kN m, a rig's unit; N m below 1 kN m (a laboratory rig's torques)."""
    if v is None or not math.isfinite(v):
        return "-"
    return f"{v * 1e-3:.4g} kN m" if abs(v) >= 1000.0 else f"{v:.4g} N m"


def _figure_lines(label: str, f: MeasuredFigures) -> list[str]:
    s = f.bit
    if s is None:
        return [f"{label:10s} no bit speed"]
    return [
        f"{label:10s} regime {s.regime}, stick fraction {_num(s.stick_fraction)}, "
        f"period {_num(s.period_s, 's')} (oscillation {_num(f.oscillation_period_s, 's')}), "
        f"SSI {_num(s.ssi)}, mean {_rpm(s.bit_speed_mean_rad_s)}, max {_rpm(s.bit_speed_max_rad_s)}"
    ]


def format_estimate(e: Estimate) -> str:
    w = e.values["bit_speed"]
    stuck = e.figures.bit.stick_fraction if e.figures.bit else float("nan")
    lines = [
        f"{e.source or 'record'}: {e.t_s[0]:.6g} .. {e.t_s[-1]:.6g} s, {len(e.t_s)} samples; "
        f"string {e.string_name}",
        f"method               {e.method} ({e.method_reason})",
        f"surface noise        {_rpm(e.noise['speed_rad_s'])}, {_torque(e.noise['torque_nm'])}",
        f"band                 +-{e.band_sigma:g} sigma: bit speed +-{_rpm(e.band_sigma * float(np.median(e.std['bit_speed'])))}"
        f", torque on bit +-{_torque(e.band_sigma * float(np.median(e.std['bit_torque'])))} (median)",
        f"bit speed            mean {_rpm(float(np.mean(w)))}, min {_rpm(float(np.min(w)))}, "
        f"max {_rpm(float(np.max(w)))}; stuck {_num(stuck)} of the time",
        f"torque on bit        mean {_torque(float(np.mean(e.values['bit_torque'])))}",
        f"twist                mean {_num(float(np.mean(e.values['twist'])), 'rad')} "
        f"({_num(float(np.mean(e.values['twist'])) / (2 * math.pi), 'turns')})",
        *_figure_lines("estimated", e.figures),
    ]
    for c in e.comparisons:
        if c.signal == "bit_speed":
            lines += _figure_lines("measured", c.measured)
        lines.append(
            f"{c.signal:20s} vs measured: correlation {_num(c.correlation)}, RMS error "
            + (_rpm(c.rms_error) if c.signal == "bit_speed" else _torque(c.rms_error))
            + f", inside the band {_num(100 * c.band_coverage, '%')}"
        )
    return "\n".join(lines)


if __name__ == "__main__":
    from service.cli import main

    sys.exit(main(["estimate", *sys.argv[1:]]))
