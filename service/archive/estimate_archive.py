"""An estimate as an MCAP archive: the surface signals, the estimate with its band, and the
record's own downhole signals where it has them, on one clock, so a viewer overlays them.

JSON messages with a JSON Schema per topic (the encoding Foxglove and Lichtblick plot
directly); written with the official ``mcap`` writer, chunked and indexed:

* ``/estimate/surface``: ``top_speed_rpm``, ``surface_torque_knm`` (as the estimator used them);
* ``/estimate/bit``: ``bit_speed_rpm`` with ``bit_speed_lo_rpm``/``_hi_rpm`` (the band),
  ``bit_torque_knm`` with its band, ``twist_rad`` with its band;
* ``/estimate/measured``: ``bit_speed_rpm``, ``bit_torque_knm`` measured (only those present);
* ``/estimate/figures``: one message, the estimate's figures and comparisons (SI).

A record faster than the viewer plots (:mod:`.display`: above 50 Hz) is written in bins of
20 ms: each column the bin's mean, but the band's edges its lowest low and highest high,
and beside each other column its bin's lowest and highest value (``bit_speed_min_rpm``,
``bit_speed_max_rpm``: a measured stop shorter than a bin still reaches zero); the
``stickslip.display`` metadata record says so. The full-rate estimate is the job's result
with ``series`` (``stickslip estimate --json``); its figures are computed at full rate.
"""

from __future__ import annotations

import io
import json
from pathlib import Path
from typing import Any

import numpy as np
from mcap.writer import CompressionType, Writer

from simcore.estimate import Estimate
from simcore.results.measured import MeasuredSeries
from simcore.units import RAD_S_PER_RPM

from .display import METADATA_NAME, Bins, display_bins, envelope_name
from .layout import _path, _plot, _split, layout_document
from .writer import _atomic_write

TOPIC_SURFACE = "/estimate/surface"
TOPIC_BIT = "/estimate/bit"
TOPIC_MEASURED = "/estimate/measured"
TOPIC_FIGURES = "/estimate/figures"
MEASURED = ("bit_speed", "bit_torque")  # the downhole signals a record may hold
# plot id -> (estimated quantity, (surface field, its label), label, unit)
SPEED_PLOT, TORQUE_PLOT = "Plot!estimate_speed", "Plot!estimate_torque"
PLOTS = {
    SPEED_PLOT: ("bit_speed", ("top_speed_rpm", "top speed"), "Bit speed", "r/min"),
    TORQUE_PLOT: ("bit_torque", ("surface_torque_knm", "surface torque"), "Torque on bit",
                  "kN m"),
}  # fmt: skip
# estimate, its band, the surface signal, the measurement
PLOT_COLOURS = ("#4e98e2", "#9ec5ee", "#a0a0a0", "#f5774d")

# quantity -> (field stem, factor from SI)
DISPLAY = {
    "bit_speed": ("bit_speed_rpm", 1.0 / RAD_S_PER_RPM),
    "bit_torque": ("bit_torque_knm", 1e-3),
    "twist": ("twist_rad", 1.0),
}


def _schema(title: str, names: list[str]) -> bytes:
    props = {"timestamp": {"type": "object"}} | {n: {"type": "number"} for n in names}
    return json.dumps({"title": title, "type": "object", "properties": props}).encode()


def estimate_tables(est: Estimate, series: MeasuredSeries) -> dict[str, dict[str, np.ndarray]]:
    """Per topic, the columns to write (display units), on the estimate's times."""
    surface = {
        "top_speed_rpm": est.surface["top_speed"] / RAD_S_PER_RPM,
        "surface_torque_knm": est.surface["surface_torque"] * 1e-3,
    }
    bit: dict[str, np.ndarray] = {}
    for q, (stem, factor) in DISPLAY.items():
        lo, hi = est.band(q)
        base = stem.rsplit("_", 1)
        bit[stem] = est.values[q] * factor
        bit[f"{base[0]}_lo_{base[1]}"] = lo * factor
        bit[f"{base[0]}_hi_{base[1]}"] = hi * factor
    measured: dict[str, np.ndarray] = {}
    for signal in MEASURED:
        x = series.signal(signal)
        if x is not None:
            stem, factor = DISPLAY[signal]
            measured[stem] = np.interp(est.t_s, series.t_s, x) * factor
    tables = {TOPIC_SURFACE: surface, TOPIC_BIT: bit}
    if measured:
        tables[TOPIC_MEASURED] = measured
    return tables


def display_tables(
    est: Estimate, series: MeasuredSeries
) -> tuple[np.ndarray, dict[str, dict[str, np.ndarray]], Bins | None]:
    """The times and columns the archive holds: :func:`estimate_tables`'s, in bins with
    their envelope when the estimate is faster than the viewer plots (bins None: as is)."""
    tables = estimate_tables(est, series)
    bins = display_bins(est.t_s)
    if bins is None:
        return est.t_s, tables, None
    shown: dict[str, dict[str, np.ndarray]] = {}
    for topic, cols in tables.items():
        out: dict[str, np.ndarray] = {}
        for name, x in cols.items():
            if "_lo_" in name:  # the band stays a bound of every sample in the bin
                out[name] = bins.low(x)
            elif "_hi_" in name:
                out[name] = bins.high(x)
            else:
                low, high = envelope_name(name)
                out[name], out[low], out[high] = bins.mean(x), bins.low(x), bins.high(x)
        shown[topic] = out
    return bins.first(est.t_s), shown, bins


def estimate_archive(est: Estimate, series: MeasuredSeries, *, epoch_ns: int) -> bytes:
    """The MCAP bytes of ``est`` (and the downhole signals ``series`` holds); the record's
    time ``t`` is at ``epoch_ns + t - t0`` (ns), ``t0`` the estimate's first time."""
    if not 0 <= int(epoch_ns) < 2**62:
        raise ValueError(f"epoch_ns must be in [0, 2**62), got {epoch_ns!r}")
    times, tables, bins = display_tables(est, series)
    stamps = int(epoch_ns) + np.round((times - est.t_s[0]) * 1e9).astype(np.int64)
    fh = io.BytesIO()
    writer = Writer(fh, compression=CompressionType.ZSTD)
    writer.start(profile="", library="stickslip")
    if bins is not None:
        writer.add_metadata(METADATA_NAME, bins.metadata(
            full_rate="the job's result with series: true (stickslip estimate --json); the"
            " figures and comparisons (/estimate/figures) are the full-rate estimate's",
        ))  # fmt: skip
    channels: dict[str, int] = {}
    for topic, cols in tables.items():
        sid = writer.register_schema(
            name=topic.strip("/").replace("/", "."),
            encoding="jsonschema",
            data=_schema(topic, list(cols)),
        )
        channels[topic] = writer.register_channel(
            topic=topic, message_encoding="json", schema_id=sid
        )
    fsid = writer.register_schema(
        name="estimate.figures", encoding="jsonschema", data=_schema("figures", [])
    )
    fig_ch = writer.register_channel(topic=TOPIC_FIGURES, message_encoding="json", schema_id=fsid)
    for i, ns in enumerate(stamps):
        stamp = {"sec": int(ns // 1_000_000_000), "nsec": int(ns % 1_000_000_000)}
        for topic, cols in tables.items():
            msg: dict[str, Any] = {"timestamp": stamp}
            msg |= {k: _finite(v[i]) for k, v in cols.items()}
            data = json.dumps(msg, allow_nan=False).encode()
            writer.add_message(
                channel_id=channels[topic], log_time=int(ns), data=data, publish_time=int(ns)
            )
    body = json.dumps(est.to_dict(), allow_nan=False).encode()
    writer.add_message(
        channel_id=fig_ch, log_time=int(stamps[0]), data=body, publish_time=int(stamps[0])
    )
    writer.finish()
    return fh.getvalue()


def save_estimate_archive(
    est: Estimate, series: MeasuredSeries, directory: str | Path, *, run_id: str, epoch_ns: int
) -> Path:
    """Write ``estimate-<run_id>.mcap`` in ``directory`` (made if missing), atomically (the
    run archive's temporary name, fsync and rename: no partial file under the final name)."""
    out_dir = Path(directory)
    out_dir.mkdir(parents=True, exist_ok=True)
    data = estimate_archive(est, series, epoch_ns=epoch_ns)
    return _atomic_write(out_dir / f"estimate-{run_id}.mcap", lambda f: f.write(data))


def estimate_layout(
    measured: tuple[str, ...] | list[str], *, enveloped: bool = False
) -> dict[str, Any]:
    """The viewer layout of an estimate's archive: the estimated bit speed with its band,
    the top speed and (where the record has it) the measured bit speed on one plot; the
    torque on bit with its band, the surface torque and any measured torque on bit on the
    other. ``measured``: the downhole signals the record holds (``bit_speed``,
    ``bit_torque``); ``enveloped``: the archive is in bins (:func:`display_tables`), each
    measured signal is drawn with its bins' lowest and highest value too."""
    unknown = sorted(set(measured) - set(MEASURED))
    if unknown:
        raise ValueError(f"unknown measured signals {unknown}; known: {sorted(MEASURED)}")
    plots = {}
    for key, (quantity, surface, label, unit) in PLOTS.items():
        stem, _ = DISPLAY[quantity]
        base, suffix = stem.rsplit("_", 1)
        colour, band_colour, surface_colour, measured_colour = PLOT_COLOURS
        paths = []
        if quantity in measured:  # first, thin: the viewer draws the first series on top
            paths.append(_path(f"{TOPIC_MEASURED}.{stem}", measured_colour,
                               f"{label}, measured [{unit}]"))  # fmt: skip
            if enveloped:
                low, high = envelope_name(stem)
                paths += [_path(f"{TOPIC_MEASURED}.{low}", measured_colour,
                                f"measured, lowest per bin [{unit}]", line_size=0.75),
                          _path(f"{TOPIC_MEASURED}.{high}", measured_colour,
                                f"measured, highest per bin [{unit}]", line_size=0.75)]  # fmt: skip
        paths += [
            _path(f"{TOPIC_BIT}.{stem}", colour, f"{label}, estimated [{unit}]", line_size=3),
            _path(f"{TOPIC_BIT}.{base}_lo_{suffix}", band_colour, f"band, low [{unit}]", line_size=1),
            _path(f"{TOPIC_BIT}.{base}_hi_{suffix}", band_colour, f"band, high [{unit}]", line_size=1),
            _path(f"{TOPIC_SURFACE}.{surface[0]}", surface_colour, f"{surface[1]} [{unit}]"),
        ]  # fmt: skip
        plots[key] = _plot(f"{label}: estimated (band) against measured", paths, unit)
    return layout_document(plots, _split(SPEED_PLOT, TORQUE_PLOT, "column", 50))


def _finite(v: float) -> float | None:
    return float(v) if np.isfinite(v) else None
