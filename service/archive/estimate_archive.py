"""An estimate as an MCAP archive: the surface signals, the estimate with its band, and the
record's own downhole signals where it has them, on one clock, so a viewer overlays them.

JSON messages with a JSON Schema per topic (the encoding Foxglove and Lichtblick plot
directly); written with the official ``mcap`` writer, chunked and indexed:

* ``/estimate/surface``: ``top_speed_rpm``, ``surface_torque_knm`` (as the estimator used them);
* ``/estimate/bit``: ``bit_speed_rpm`` with ``bit_speed_lo_rpm``/``_hi_rpm`` (the band),
  ``bit_torque_knm`` with its band, ``twist_rad`` with its band;
* ``/estimate/measured``: ``bit_speed_rpm``, ``bit_torque_knm`` measured (only those present);
* ``/estimate/figures``: one message, the estimate's figures and comparisons (SI).
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
from mcap.writer import CompressionType, Writer

from simcore.estimate import Estimate
from simcore.results.measured import MeasuredSeries
from simcore.units import RAD_S_PER_RPM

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
    for signal in ("bit_speed", "bit_torque"):
        x = series.signal(signal)
        if x is not None:
            stem, factor = DISPLAY[signal]
            measured[stem] = np.interp(est.t_s, series.t_s, x) * factor
    tables = {"/estimate/surface": surface, "/estimate/bit": bit}
    if measured:
        tables["/estimate/measured"] = measured
    return tables


def save_estimate_archive(
    est: Estimate, series: MeasuredSeries, directory: str | Path, *, run_id: str, epoch_ns: int
) -> Path:
    """Write ``estimate-<run_id>.mcap`` in ``directory`` (made if missing); the record's time
    ``t`` is at ``epoch_ns + t`` (ns)."""
    out_dir = Path(directory)
    out_dir.mkdir(parents=True, exist_ok=True)
    path = out_dir / f"estimate-{run_id}.mcap"
    tables = estimate_tables(est, series)
    stamps = epoch_ns + np.round((est.t_s - est.t_s[0]) * 1e9).astype(np.int64)
    with path.open("wb") as fh:
        writer = Writer(fh, compression=CompressionType.ZSTD)
        writer.start(profile="", library="stickslip")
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
        fig_ch = writer.register_channel(
            topic="/estimate/figures", message_encoding="json", schema_id=fsid
        )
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
    return path


def _finite(v: float) -> float | None:
    return float(v) if np.isfinite(v) else None
