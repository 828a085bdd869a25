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
"""

from __future__ import annotations

import io
from collections.abc import Mapping
from typing import cast

import numpy as np
from mcap.reader import make_reader

from service.archive.channels import TOPIC_EVENTS, TOPIC_STRING
from service.archive.container import ChannelRecord, Messages, SchemaRecord, write_mcap
from service.archive.writer import LIBRARY, write_run_archive
from simcore import SimulationResult

from .archive import MeasuredRun, measured_paths

MEASURED_TOPICS = {TOPIC_STRING: "/measured/string", TOPIC_EVENTS: "/measured/events"}
SCHEMA_NAMES = {"stickslip.StringState": "stickslip.MeasuredStringState"}


def overlay_archive(run: MeasuredRun, *, run_id: str, epoch_ns: int) -> bytes:
    """The MCAP bytes of ``run`` on :data:`MEASURED_TOPICS`; its time 0 at ``epoch_ns``
    (where the simulated run it is compared with has the measurement's start).

    Raises:
        ValueError: as :func:`service.archive.writer.write_run_archive`.
    """
    whole = write_run_archive(cast(SimulationResult, run), run_id=run_id, epoch_ns=epoch_ns)
    assert whole is not None
    return retopic(whole, MEASURED_TOPICS, SCHEMA_NAMES)


def overlay_paths(run: MeasuredRun) -> dict[str, str]:
    """:func:`service.measured.archive.measured_paths` on the overlay's string topic."""
    return measured_paths(run, MEASURED_TOPICS[TOPIC_STRING])


def retopic(archive: bytes, topics: Mapping[str, str], schema_names: Mapping[str, str]) -> bytes:
    """``archive`` with only the channels of ``topics``' keys, renamed to its values, and
    their schemas renamed by ``schema_names``; messages, metadata and times unchanged."""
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
    out = io.BytesIO()
    write_mcap(out, schemas=schemas, channels=channels, metadata=metadata, messages=messages,
               library=LIBRARY)  # fmt: skip
    return out.getvalue()
