"""A measured run as an archive that opens *beside* a simulated run's, for overlays.

Lichtblick opens several files as one source and merges topics of the same name, so a
measurement on ``/string`` would interleave with the simulation's ``/string`` into one
zig-zag series. This archive carries the measurement's ``/string`` and ``/events`` under
:data:`MEASURED_TOPICS` (``/measured/string``, ``/measured/events``), its schema renamed
(the viewer names a message's types after its schema: two different ``StringState``
definitions would collide), and no ``/tf`` or ``/scene`` (the 3D view is the simulation's;
the measurement's frames ``drive`` and ``bit`` would fight over the same names). The
messages are the ones :func:`service.measured.archive.save_measured_archive` writes, byte
for byte: only the channels are renamed.

A record faster than the viewer plots (a 1 kHz rig record: :mod:`service.archive.display`)
is written in 20 ms bins: ``/measured/string`` holds each bin's means (the bit counted stuck
when any of its samples is), ``/measured/envelope`` each bin's lowest and highest value of
every quantity measured, ``/measured/events`` the stick and slip events at the record's own
times, and the ``stickslip.display`` metadata record says so. The full-rate record is the
one this archive is made from (the job's stored measurement, the user's file), and the
figures are the full-rate record's.
"""

from __future__ import annotations

import dataclasses
import io
import json
from collections.abc import Mapping, Sequence
from typing import cast

import numpy as np
from mcap.reader import make_reader

from service.archive.channels import TOPIC_EVENTS, TOPIC_STRING, ChannelSpec, ExtraChannel
from service.archive.container import ChannelRecord, Messages, SchemaRecord, write_mcap
from service.archive.display import METADATA_NAME, Bins, display_bins
from service.archive.writer import LIBRARY, write_run_archive
from simcore import OutputOptions, SimulationResult
from simcore.results.result import Series

from .archive import MeasuredRun, measured_paths

TOPIC_ENVELOPE = "/envelope"
MEASURED_TOPICS = {TOPIC_STRING: "/measured/string", TOPIC_EVENTS: "/measured/events",
                   TOPIC_ENVELOPE: "/measured/envelope"}  # fmt: skip
SCHEMA_NAMES = {"stickslip.StringState": "stickslip.MeasuredStringState",
                "stickslip.Envelope": "stickslip.MeasuredEnvelope"}  # fmt: skip
# quantity (service.archive.layout.OVERLAID) -> (its series in a Series, SI unit's suffix)
ENVELOPED = {
    "drive_speed": (lambda s: s.speed_rad_s[:, 0], "rad_s"),
    "bit_speed": (lambda s: s.speed_rad_s[:, -1], "rad_s"),
    "surface_torque": (lambda s: s.drive_torque_nm, "nm"),
    "bit_torque": (lambda s: s.link_torque_nm[:, -1], "nm"),
}


def envelope_fields(quantity: str) -> tuple[str, str]:
    """The envelope's fields of ``quantity``: ``bit_speed_min_rad_s``, ``bit_speed_max_rad_s``."""
    unit = ENVELOPED[quantity][1]
    return f"{quantity}_min_{unit}", f"{quantity}_max_{unit}"


def display_run(run: MeasuredRun) -> tuple[MeasuredRun, Bins | None]:
    """``run`` as the viewer is handed it: as it is when no faster than the bins' rate,
    else in bins (means on the string's fields, the bit stuck in a bin when any of its
    samples is, the angle at the bin's first sample) with an envelope channel."""
    s = run.series
    bins = display_bins(s.t_s)
    if bins is None:
        return run, None
    binned = Series(
        t_s=bins.first(s.t_s),
        angle_rad=bins.first(s.angle_rad),  # the integral: exact at its own sample
        speed_rad_s=bins.mean(s.speed_rad_s),
        accel_rad_s2=bins.mean(s.accel_rad_s2),
        link_torque_nm=bins.mean(s.link_torque_nm),
        drive_torque_nm=bins.mean(s.drive_torque_nm),
        bit_friction_torque_nm=bins.mean(s.bit_friction_torque_nm),
        mode=np.minimum.reduceat(np.asarray(s.mode), bins.starts).astype(np.int8),
        rop_m_per_h=bins.mean(s.rop_m_per_h),
    )
    columns: dict[str, np.ndarray] = {}
    for quantity, (values, _) in ENVELOPED.items():
        x = np.asarray(values(s), dtype=np.float64)
        if np.isfinite(x).any():
            low, high = envelope_fields(quantity)
            columns[low], columns[high] = bins.low(x), bins.high(x)
    rows = [{k: float(v[i]) for k, v in columns.items() if np.isfinite(v[i])}
            for i in range(len(bins.starts))]  # fmt: skip
    envelope = ExtraChannel(
        ChannelSpec(TOPIC_ENVELOPE, "stickslip.Envelope",
                    {"bin_s": f"{1.0 / bins.display_hz:.6g}"}),
        _envelope_schema(list(columns)),
        binned.t_s.tolist(),
        [json.dumps(r, separators=(",", ":"), allow_nan=False).encode() for r in rows],
    )  # fmt: skip
    message = (f"{run.message} ({bins.record_hz:.6g} Hz, shown in {1e3 / bins.display_hz:g} ms"
               " bins: means on the string, lowest and highest on the envelope)")  # fmt: skip
    shown = dataclasses.replace(
        run, series=binned, extra_channels=(*run.extra_channels, envelope), message=message,
        output_options=OutputOptions(sample_hz=bins.display_hz),
    )  # fmt: skip
    return shown, bins


def _envelope_schema(names: Sequence[str]) -> dict[str, object]:
    return {
        "type": "object",
        "title": "stickslip.Envelope",
        "description": "a bin of the record: its lowest (_min_) and highest (_max_) sample",
        "properties": {n: {"type": "number"} for n in names},
    }


def overlay_archive(run: MeasuredRun, *, run_id: str, epoch_ns: int) -> bytes:
    """The MCAP bytes of ``run`` on :data:`MEASURED_TOPICS` (in bins with an envelope when
    faster than the viewer plots: :func:`display_run`); its time 0 at ``epoch_ns`` (where
    the simulated run it is compared with has the measurement's start).

    Raises:
        ValueError: as :func:`service.archive.writer.write_run_archive`.
    """
    shown, bins = display_run(run)
    whole = write_run_archive(cast(SimulationResult, shown), run_id=run_id, epoch_ns=epoch_ns)
    assert whole is not None
    extra = [] if bins is None else [(METADATA_NAME, bins.metadata(
        full_rate="the record this archive was made from (a run's job keeps it); the"
        " figures in stickslip.run's summary are the full-rate record's",
    ))]  # fmt: skip
    return retopic(whole, MEASURED_TOPICS, SCHEMA_NAMES, extra_metadata=extra)


def overlay_paths(run: MeasuredRun) -> dict[str, str]:
    """:func:`service.measured.archive.measured_paths` on the overlay's string topic, and
    for a record shown in bins each quantity's envelope (``<quantity>_min``, ``_max``)."""
    paths = measured_paths(run, MEASURED_TOPICS[TOPIC_STRING])
    if display_bins(run.series.t_s) is None:
        return paths
    for quantity in list(paths):
        low, high = envelope_fields(quantity)
        paths[f"{quantity}_min"] = f"{MEASURED_TOPICS[TOPIC_ENVELOPE]}.{low}"
        paths[f"{quantity}_max"] = f"{MEASURED_TOPICS[TOPIC_ENVELOPE]}.{high}"
    return paths


def retopic(
    archive: bytes,
    topics: Mapping[str, str],
    schema_names: Mapping[str, str],
    *,
    extra_metadata: Sequence[tuple[str, dict[str, str]]] = (),
) -> bytes:
    """``archive`` with only the channels of ``topics``' keys, renamed to its values, and
    their schemas renamed by ``schema_names``; messages, metadata and times unchanged
    (``extra_metadata`` records added after its own)."""
    reader = make_reader(io.BytesIO(archive))
    summary = reader.get_summary()
    assert summary is not None  # our writer always writes one
    kept = {cid: c for cid, c in summary.channels.items() if c.topic in topics}
    used = {c.schema_id for c in kept.values()}
    schemas = [
        SchemaRecord(s.id, schema_names.get(s.name, s.name), s.encoding, s.data)
        for sid, s in sorted(summary.schemas.items())
        if sid in used
    ]
    channels = [
        ChannelRecord(c.id, c.schema_id, topics[c.topic], c.message_encoding, dict(c.metadata))
        for _, c in sorted(kept.items())
    ]
    rows = [m for _, _, m in reader.iter_messages(topics=list(topics), log_time_order=True)]
    messages = Messages(
        channel_id=np.array([m.channel_id for m in rows], dtype=np.uint16),
        sequence=np.array([m.sequence for m in rows], dtype=np.uint32),
        log_time=np.array([m.log_time for m in rows], dtype=np.uint64),
        publish_time=np.array([m.publish_time for m in rows], dtype=np.uint64),
        data=[m.data for m in rows],
    )
    metadata = [(m.name, dict(m.metadata)) for m in reader.iter_metadata()]
    metadata += list(extra_metadata)
    out = io.BytesIO()
    write_mcap(out, schemas=schemas, channels=channels, metadata=metadata, messages=messages,
               library=LIBRARY)  # fmt: skip
    return out.getvalue()
