"""A stored run's time series for plotting: read from its MCAP archive, sampled down.

The archive is read with the ``mcap`` package's reader (CRCs checked), so what is plotted
is what Foxglove or Lichtblick would show. A 300 s run at 50 Hz has 15,000 samples per
channel; a browser plot needs a few thousand points at most. Decimation keeps the minimum
and the maximum of each bucket, in time order: a plain stride would step over the short
zero-speed stick phases and the torque peaks that make stick-slip what it is.

Runs are of several kinds, each with its own archive: a simulation's (or a hindcast's)
``/string``, an estimate's ``/estimate/*`` (in display units, r/min and kN m), a live
stream's ``/surface`` and ``/estimate`` (SI). :data:`ARCHIVE_KINDS` holds, per kind, how
its archive is recognised, where its clock starts and its series table; the API's series
are SI whatever the archive holds. To add a kind: one entry there.
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from mcap.exceptions import McapError
from mcap.reader import McapReader, make_reader

from simcore.units import RAD_S_PER_RPM, knm_to_nm

from ..archive.channels import TOPIC_STRING
from ..archive.estimate_archive import DISPLAY, TOPIC_BIT, TOPIC_MEASURED, TOPIC_SURFACE

RUN_METADATA = "stickslip.run"
STREAM_METADATA = "stickslip.stream"


class NotARunArchive(ValueError):
    """The file is not an MCAP archive of any kind of run :data:`ARCHIVE_KINDS` knows."""


@dataclass(frozen=True)
class SeriesSpec:
    topic: str
    field: str
    unit: str
    description: str
    index: int | None = None  # an element of an array field (-1: the bit or its link)
    to_si: float = 1.0  # the archive's value times this is the SI value in ``unit``


# The series a dashboard plots, by name (units in the names, as everywhere in the API), all
# from the one /string message per sample (archive format 3).
SERIES: dict[str, SeriesSpec] = {
    "drive_speed_rad_s": SeriesSpec(TOPIC_STRING, "speed_rad_s", "rad/s", "drive speed", 0),
    "bit_speed_rad_s": SeriesSpec(TOPIC_STRING, "speed_rad_s", "rad/s", "bit speed", -1),
    # the string's torque just above the bit (the last link's): what a downhole sub measures
    # as torque on bit (the contact's resisting torque is the same in stick)
    "bit_torque_nm": SeriesSpec(
        TOPIC_STRING, "link_torque_nm", "N m", "torque reaching the bit", -1
    ),
    "drive_torque_nm": SeriesSpec(TOPIC_STRING, "motor_torque_nm", "N m", "motor torque"),
    "rop_m_per_h": SeriesSpec(TOPIC_STRING, "rop_m_per_h", "m/h", "rate of penetration"),
}


def _estimate_series() -> dict[str, SeriesSpec]:
    """An estimate archive's columns (service/archive/estimate_archive.py) in SI: the bit's
    factors are the inverse of that module's own display factors, so the two cannot drift."""
    out = {
        "top_speed_rad_s": SeriesSpec(
            TOPIC_SURFACE, "top_speed_rpm", "rad/s", "top speed", to_si=RAD_S_PER_RPM
        ),
        "surface_torque_nm": SeriesSpec(
            TOPIC_SURFACE, "surface_torque_knm", "N m", "surface torque", to_si=knm_to_nm(1.0)
        ),
    }
    # SI name stem, the archive's quantity, unit suffix of the SI name, SI unit, what it is
    for stem, quantity, si, unit, what in (
        ("bit_speed", "bit_speed", "rad_s", "rad/s", "bit speed"),
        ("bit_torque", "bit_torque", "nm", "N m", "torque on bit"),
    ):
        field, factor = DISPLAY[quantity]
        base, shown = field.rsplit("_", 1)
        to_si = 1.0 / factor
        out[f"{stem}_{si}"] = SeriesSpec(TOPIC_BIT, field, unit, f"{what}, estimated", to_si=to_si)
        for edge in ("lo", "hi"):
            out[f"{stem}_{edge}_{si}"] = SeriesSpec(
                TOPIC_BIT, f"{base}_{edge}_{shown}", unit, f"{what}, band {edge}", to_si=to_si
            )
        out[f"measured_{stem}_{si}"] = SeriesSpec(
            TOPIC_MEASURED, field, unit, f"{what}, measured", to_si=to_si
        )
    return out


STREAM_SERIES: dict[str, SeriesSpec] = {
    "top_speed_rad_s": SeriesSpec("/surface", "top_speed_rad_s", "rad/s", "top speed"),
    "surface_torque_nm": SeriesSpec("/surface", "surface_torque_nm", "N m", "surface torque"),
    "bit_speed_rad_s": SeriesSpec("/estimate", "bit_speed_rad_s", "rad/s", "bit speed (estimate)"),
    "bit_speed_std_rad_s": SeriesSpec(
        "/estimate", "bit_speed_std_rad_s", "rad/s", "bit speed estimate's standard deviation"
    ),
    "bit_torque_nm": SeriesSpec("/estimate", "bit_torque_nm", "N m", "torque on bit (estimate)"),
}


@dataclass(frozen=True)
class ArchiveKind:
    """A kind of run archive: recognised by a metadata record it writes (``metadata``) or,
    if it writes none of its own, by a channel only it has (``topic``); ``epoch`` gives the
    log time [ns] of t = 0 from the archive's metadata and its first log time."""

    series: dict[str, SeriesSpec]
    topic: str
    epoch: Callable[[dict[str, dict[str, str]], int], int]
    metadata: str | None = None


def _first(_meta: dict[str, dict[str, str]], first_ns: int) -> int:
    return first_ns


ARCHIVE_KINDS: dict[str, ArchiveKind] = {
    # a simulation's and a hindcast's: the epoch is in the run's metadata
    "simulation": ArchiveKind(
        SERIES, TOPIC_STRING, lambda m, _: int(m[RUN_METADATA]["epoch_ns"]), RUN_METADATA
    ),
    # the record's first time is the estimate's t = 0 (estimate_archive's clock)
    "estimate": ArchiveKind(_estimate_series(), TOPIC_BIT, _first),
    # log times are the samples' own clock (service/streams/archive.py)
    "stream": ArchiveKind(STREAM_SERIES, "/estimate", lambda _m, _f: 0, STREAM_METADATA),
}


def archive_kind(metadata: dict[str, dict[str, str]], topics: set[str]) -> str:
    """The kind of an archive with these metadata records and channels; a metadata record
    decides before a channel does (a stream's /estimate is not an estimate's /estimate/bit).

    Raises:
        NotARunArchive: no kind matches.
    """
    for name, kind in ARCHIVE_KINDS.items():
        if kind.metadata is not None and kind.metadata in metadata:
            return name
    for name, kind in ARCHIVE_KINDS.items():
        if kind.metadata is None and kind.topic in topics:
            return name
    raise NotARunArchive(
        f"not a run archive of a known kind ({', '.join(ARCHIVE_KINDS)}): metadata"
        f" {sorted(metadata) or 'none'}, channels {sorted(topics) or 'none'}"
    )


@dataclass(frozen=True)
class Sampled:
    t_s: np.ndarray
    values: np.ndarray


@dataclass(frozen=True)
class RunSeriesData:
    kind: str
    n_samples: int
    decimated: bool
    series: dict[str, Sampled]
    specs: dict[str, SeriesSpec]


def read_series(path: Path) -> tuple[str, dict[str, Sampled]]:
    """Every sample of the series its kind's table names in the archive at ``path``, in SI:
    ``(kind, series)``; a series whose field the archive never has is left out.

    Raises:
        NotARunArchive: the file is not an MCAP file, or not a run archive of a known kind.
    """
    try:
        with open(path, "rb") as f:
            return _read(make_reader(f))
    except (McapError, json.JSONDecodeError, KeyError) as exc:
        raise NotARunArchive(f"{path.name} is not a readable run archive: {exc}") from exc


def _read(reader: McapReader) -> tuple[str, dict[str, Sampled]]:
    metadata = {m.name: dict(m.metadata) for m in reader.iter_metadata()}
    summary = reader.get_summary()
    topics = {c.topic for c in summary.channels.values()} if summary else set()
    name = archive_kind(metadata, topics)
    kind = ARCHIVE_KINDS[name]
    fields: dict[str, list[tuple[int, float]]] = {n: [] for n in kind.series}
    by_topic: dict[str, list[tuple[str, SeriesSpec]]] = {}
    for n, spec in kind.series.items():
        by_topic.setdefault(spec.topic, []).append((n, spec))
    seen: set[str] = set()
    first_ns: int | None = None
    for _schema, channel, message in reader.iter_messages(topics=list(by_topic)):
        first_ns = message.log_time if first_ns is None else min(first_ns, message.log_time)
        body = json.loads(message.data)
        for n, spec in by_topic[channel.topic]:
            v = body.get(spec.field)
            if v is not None:
                seen.add(n)
                if spec.index is not None:
                    v = v[spec.index]
            # a field left out of one message (not finite) is a gap
            value = math.nan if v is None else float(v) * spec.to_si
            fields[n].append((message.log_time, value))
    epoch_ns = kind.epoch(metadata, first_ns or 0)
    out = {}
    for n, pairs in fields.items():
        if n not in seen:  # a field the archive never has (no ROP model: no ROP)
            continue
        arr = np.array(pairs, dtype=np.float64).reshape(-1, 2)
        order = np.argsort(arr[:, 0], kind="stable")
        t = (arr[order, 0] - epoch_ns) / 1e9
        out[n] = Sampled(t, arr[order, 1])
    return name, out


def min_max(t: np.ndarray, v: np.ndarray, max_points: int) -> Sampled:
    """At most ``max_points`` samples of ``(t, v)``: every one if they fit, else the minimum
    and maximum of each of ``max_points // 2`` equal-count buckets, in time order (a bucket
    without a finite value keeps its first sample)."""
    n = len(t)
    if n <= max_points:
        return Sampled(t, v)
    buckets = max(max_points // 2, 1)
    bounds = np.linspace(0, n, buckets + 1).astype(np.int64)
    keep: list[int] = []
    for a, b in zip(bounds[:-1], bounds[1:], strict=True):
        chunk = v[a:b]
        finite = np.isfinite(chunk)
        if not finite.any():
            keep.append(int(a))
            continue
        masked_lo = np.where(finite, chunk, np.inf)
        masked_hi = np.where(finite, chunk, -np.inf)
        pair = sorted({int(a + np.argmin(masked_lo)), int(a + np.argmax(masked_hi))})
        keep.extend(pair)
    idx = np.array(keep, dtype=np.int64)
    return Sampled(t[idx], v[idx])


def run_series(path: Path, *, max_points: int) -> RunSeriesData:
    """The series a run archive of any kind has (SI), each at most ``max_points`` long.

    Raises:
        NotARunArchive: the file is not a run archive of a known kind.
    """
    kind, full = read_series(path)
    n = max((len(s.t_s) for s in full.values()), default=0)
    return RunSeriesData(
        kind=kind,
        specs=ARCHIVE_KINDS[kind].series,
        n_samples=n,
        decimated=n > max_points,
        series={k: min_max(s.t_s, s.values, max_points) for k, s in full.items()},
    )
