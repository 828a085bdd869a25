"""A run's archive as the viewer is handed it when a topic of it is faster than the viewer
plots: a display copy in the bins of :mod:`.display`.

The run's archive is the run's record (``measure`` reads it, ``/v1/runs/{id}/series``
too), so it stays at its ``sample_hz``; a run archived above the viewer's 60 Hz (a
hindcast at 200 Hz, a calibration's best fit at the record's rate) is opened in the viewer
from a copy made from the archive's own messages, read back with the official ``mcap``
reader: each topic above the limit in bins of ``1 / DISPLAY_HZ`` s, ``/string``'s bins
holding each number's mean (a contact's mode ``stick`` when any sample of the bin is)
with an ``/envelope`` channel beside it holding each number's lowest and highest value
(``speed_rad_s`` -> ``speed_min_rad_s``, ``speed_max_rad_s``, same shape), other topics
above the limit their bin's first message; topics under it (``/tf`` at 5 Hz, the scene,
the events) as they are. The copy carries the archive's metadata and the
``stickslip.display`` record.

The copy is derived: kept in ``<data_dir>/display/`` under the run's archive name, made
on first use, written atomically (temp file and rename, as the run archives are), and
removed with the run's archive (:func:`service.jobs.coordinate.removal.remove_archives`).
"""

from __future__ import annotations

import io
import json
import threading
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
from mcap.reader import make_reader

from .channels import TOPIC_STRING
from .container import ChannelRecord, Messages, SchemaRecord, write_mcap
from .display import METADATA_NAME, Bins, alerts, display_bins, envelope_name, record_rate_hz
from .writer import LIBRARY, archive_filename, save_archive_bytes

DISPLAY_DIR = "display"  # under the data folder: derived files, made again when missing
TOPIC_ENVELOPE = "/envelope"
ENVELOPE_SCHEMA = "stickslip.Envelope"
# a bin's text value from its samples' (the others: the bin's first sample's)
_TEXT_RULES: dict[str, Callable[[list[Any]], Any]] = {
    "mode": lambda values: "stick" if "stick" in values else values[0],
}
_making = threading.Lock()  # one copy made at a time (the viewer's reads come at once)


def display_file(data_dir: Path, run_id: str) -> Path:
    """Where the run's display copy is kept."""
    return data_dir / DISPLAY_DIR / archive_filename(run_id)


def over_limit(archive: Path) -> bool:
    """Whether a topic of ``archive`` raises the viewer's alert, from its summary (each
    channel's message count over the file's span: no channel outlasts it)."""
    with archive.open("rb") as f:
        summary = make_reader(f).get_summary()
    if summary is None or summary.statistics is None:
        return False
    stats = summary.statistics
    span_s = (stats.message_end_time - stats.message_start_time) / 1e9
    if span_s <= 0:
        return False
    for cid, channel in summary.channels.items():
        schema = summary.schemas.get(channel.schema_id)
        count = stats.channel_message_counts.get(cid, 0)
        if alerts((count - 1) / span_s, schema.name if schema else ""):
            return True
    return False


def ensure_display_copy(archive: Path, data_dir: Path, run_id: str) -> Path:
    """The run's display copy, made from ``archive`` if it is not there yet."""
    final = display_file(data_dir, run_id)
    with _making:
        if not final.is_file():
            final.parent.mkdir(parents=True, exist_ok=True)
            save_archive_bytes(display_copy(archive.read_bytes()), final.parent, run_id=run_id)
    return final


def display_copy(archive: bytes) -> bytes:
    """The MCAP bytes of ``archive`` with its topics above the viewer's limit in bins."""
    reader = make_reader(io.BytesIO(archive))
    summary = reader.get_summary()
    assert summary is not None  # our writer always writes one
    by_channel: dict[int, list[Any]] = {cid: [] for cid in summary.channels}
    for _, channel, message in reader.iter_messages(log_time_order=True):
        by_channel[channel.id].append(message)
    schemas = [SchemaRecord(s.id, s.name, s.encoding, s.data)
               for _, s in sorted(summary.schemas.items())]  # fmt: skip
    channels = [ChannelRecord(c.id, c.schema_id, c.topic, c.message_encoding, dict(c.metadata))
                for _, c in sorted(summary.channels.items())]  # fmt: skip
    rows: list[tuple[int, int, bytes]] = []  # (log time, channel id, data)
    shown: Bins | None = None
    for cid, found in sorted(by_channel.items()):
        channel = summary.channels[cid]
        schema = summary.schemas.get(channel.schema_id)
        log = np.array([m.log_time for m in found], dtype=np.int64)
        t_s = (log - log[0]) / 1e9 if len(log) else log.astype(np.float64)
        bins = (
            display_bins(t_s)
            if alerts(record_rate_hz(t_s), schema.name if schema else "")
            else None
        )
        if bins is None:
            rows += [(m.log_time, cid, m.data) for m in found]
            continue
        starts = log[bins.starts].tolist()
        if channel.topic != TOPIC_STRING:  # not a record of numbers: the bin's first message
            rows += [
                (t, cid, found[i].data) for t, i in zip(starts, bins.starts.tolist(), strict=True)
            ]
            continue
        shown = bins
        values = [json.loads(m.data) for m in found]
        means, envelope = _binned(values, bins)
        rows += [(t, cid, _json(v)) for t, v in zip(starts, means, strict=True)]
        eid = max(c.id for c in channels) + 1
        sid = max((s.id for s in schemas), default=0) + 1
        schemas.append(SchemaRecord(sid, ENVELOPE_SCHEMA, "jsonschema",
                                    _json(_envelope_schema(envelope[0]))))  # fmt: skip
        channels.append(ChannelRecord(eid, sid, TOPIC_ENVELOPE, "json",
                                      {"bin_s": f"{1.0 / bins.display_hz:.6g}"}))  # fmt: skip
        rows += [(t, eid, _json(v)) for t, v in zip(starts, envelope, strict=True)]
    rows.sort(key=lambda r: (r[0], r[1]))
    sequence: dict[int, int] = {}
    seqs = []
    for _, cid, _ in rows:
        seqs.append(sequence.get(cid, 0))
        sequence[cid] = seqs[-1] + 1
    log_time = np.array([r[0] for r in rows], dtype=np.uint64)
    messages = Messages(channel_id=np.array([r[1] for r in rows], dtype=np.uint16),
                        sequence=np.array(seqs, dtype=np.uint32), log_time=log_time,
                        publish_time=log_time, data=[r[2] for r in rows])  # fmt: skip
    metadata = [(m.name, dict(m.metadata)) for m in reader.iter_metadata()]
    if shown is not None:
        metadata.append((METADATA_NAME, shown.metadata(
            full_rate="the run's archive (/v1/runs/{id}/mcap): this copy is made from it"
            " for the viewer; the run's figures and series are the archive's")))  # fmt: skip
    out = io.BytesIO()
    write_mcap(out, schemas=schemas, channels=channels, metadata=metadata, messages=messages,
               library=LIBRARY, zstd_level=1)  # fmt: skip
    return out.getvalue()


def _binned(values: list[Any], bins: Bins) -> tuple[list[Any], list[Any]]:
    """Per bin, the messages' means (text by :data:`_TEXT_RULES`) and their envelope."""
    means = _means(values, bins, key="")
    envelope = _envelope(values, bins)
    return means, envelope


def _numbers(values: list[Any]) -> np.ndarray:
    return np.array([np.nan if v is None else v for v in values], dtype=np.float64)


def _is_number(v: Any) -> bool:
    return v is None or (isinstance(v, int | float) and not isinstance(v, bool))


def _means(values: list[Any], bins: Bins, *, key: str) -> list[Any]:
    first = values[0]
    if isinstance(first, dict):
        parts = {k: _means([v[k] for v in values], bins, key=k) for k in first}
        return [{k: p[i] for k, p in parts.items()} for i in range(len(bins.starts))]
    if isinstance(first, list) and all(_is_number(x) for x in first):
        m = bins.mean(np.array([_numbers(v) for v in values]))
        return [[_finite(x) for x in row] for row in m.tolist()]
    if _is_number(first):
        return [_finite(x) for x in bins.mean(_numbers(values)).tolist()]
    rule = _TEXT_RULES.get(key, lambda group: group[0])
    edges = [*bins.starts.tolist(), len(values)]
    return [rule(values[a:b]) for a, b in zip(edges[:-1], edges[1:], strict=True)]


def _envelope(values: list[Any], bins: Bins) -> list[Any]:
    """Each number's (or array's) lowest and highest per bin, under its envelope names;
    text and fields not named by their unit are left out."""
    first = values[0]
    parts: dict[str, list[Any]] = {}
    for k, v in first.items():
        column = [m[k] for m in values]
        if isinstance(v, dict):
            parts[k] = _envelope(column, bins)
            continue
        numeric = _is_number(v) or (isinstance(v, list) and all(_is_number(x) for x in v))
        if not numeric or "_" not in k:
            continue
        x = np.array([_numbers(c) if isinstance(c, list) else _numbers([c])[0] for c in column])
        low, high = envelope_name(k)
        parts[low] = [_finite_tree(r) for r in bins.low(x).tolist()]
        parts[high] = [_finite_tree(r) for r in bins.high(x).tolist()]
    return [{k: p[i] for k, p in parts.items()} for i in range(len(bins.starts))]


def _finite(x: float) -> float | None:
    return x if np.isfinite(x) else None


def _finite_tree(x: Any) -> Any:
    return [_finite(v) for v in x] if isinstance(x, list) else _finite(x)


def _envelope_schema(example: dict[str, Any]) -> dict[str, Any]:
    def of(v: Any) -> dict[str, Any]:
        if isinstance(v, dict):
            return {"type": "object", "properties": {k: of(x) for k, x in v.items()}}
        if isinstance(v, list):
            return {"type": "array", "items": {"type": "number"}}
        return {"type": "number"}  # the viewer reads no union type (a bin of none: null)

    return {"title": ENVELOPE_SCHEMA, "description": "a bin of the run's /string: its lowest"
            " (_min_) and highest (_max_) sample of each number", **of(example)}  # fmt: skip


def _json(value: Any) -> bytes:
    return json.dumps(value, separators=(",", ":"), allow_nan=False).encode()


def enveloped_layout(layout: dict[str, Any]) -> dict[str, Any]:
    """``layout`` with, after each plotted ``/string`` series, its envelope's lowest and
    highest per bin, thin in the series' colour (as the overlay draws a measurement's)."""
    out = json.loads(json.dumps(layout))
    prefix = f"{TOPIC_STRING}."
    for pid, config in out.get("configById", {}).items():
        if not pid.startswith("Plot!"):
            continue
        paths: list[dict[str, Any]] = []
        for p in config["paths"]:
            paths.append(p)
            if not p["value"].startswith(prefix):
                continue
            field, _, index = p["value"][len(prefix) :].partition("[")
            *parents, leaf = field.split(".")
            for name, word in zip(envelope_name(leaf), ("lowest", "highest"), strict=True):
                value = (
                    f"{TOPIC_ENVELOPE}."
                    + ".".join([*parents, name])
                    + (f"[{index}" if index else "")
                )
                paths.append({**p, "value": value, "label": f"{p['label']}, {word} per bin",
                              "lineSize": 0.75})  # fmt: skip
        config["paths"] = paths
    return out
