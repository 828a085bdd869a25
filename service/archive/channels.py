"""The archive's channels, one object each: topic, schema, encoder, metadata, message paths.

/string   stickslip.StringState     per sample: every element, motor torque, contact, ROP
/tf       foxglove.FrameTransforms  well -> <element name>, at ArchiveOptions.tf_hz
/events   foxglove.Log              one message per slip / stick
/scene    foxglove.SceneUpdate      the drawn string (frame-locked)
/rig      stickslip.RigState        a measured log's only: activity, severity in time

One wide message per sample, not a channel per element: each message costs 16 uncompressed
bytes of message index and a 31-byte record header, which for ~6 narrow messages a sample
were most of the file. Viewer message paths reach into it: ``STRING.path("speed_rad_s[0]")``
is ``/string.speed_rad_s[0]``.

:data:`CHANNELS` is the table the writer (:mod:`service.archive.writer`) and the viewer
layout (:mod:`service.archive.layout`) read: the writer numbers the channels (and their
schemas) in its order, encodes each and interleaves their messages in time. Adding a
channel takes its messages' encoder (:mod:`service.archive.messages`), its schema
(:mod:`service.archive.schemas`) and one :class:`Channel` in :data:`CHANNELS` here; a
panel in :mod:`service.archive.layout` if the viewer is to show it. A result may bring a
channel of its own (:class:`ExtraChannel`, a measured log's ``/rig``), written after these.
"""

from __future__ import annotations

import json
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from simcore import SimulationResult

from . import messages
from .messages import ArchiveOptions, element_frame
from .schemas import FOXGLOVE_SCHEMAS, Schema, string_state

TOPIC_STRING = "/string"
TOPIC_EVENTS = "/events"
TOPIC_TF = "/tf"
TOPIC_SCENE = "/scene"
TOPIC_RIG = "/rig"


@dataclass(frozen=True)
class RunView:
    """What every channel's encoder reads of one run being archived."""

    result: SimulationResult
    epoch_ns: int
    times_ns: np.ndarray  # the samples' log times
    options: ArchiveOptions
    keyed: dict[str, list[str]]  # /string's fields written by element name (keyed_fields)
    check: Callable[[], None]  # raises to stop a long write (a cancelled job)


@dataclass(frozen=True)
class Encoded:
    """A channel's messages: log times [ns] and their JSON, in the channel's own order."""

    log_ns: np.ndarray
    data: list[bytes]


@dataclass(frozen=True)
class Channel:
    """One channel of a run's archive.

    ``tie_rank`` orders messages of different channels at one log time (lower first): the
    scene is drawn before the events, the events come before the sample they fall on, and
    the sample before its transforms.
    """

    topic: str
    schema_name: str
    schema: Callable[[RunView], Schema]
    encode: Callable[[RunView], Encoded]
    tie_rank: int
    metadata: Callable[[RunView], dict[str, str]] = lambda run: {}

    def path(self, field_path: str) -> str:
        """A viewer's message path into this channel's messages."""
        return f"{self.topic}.{field_path}"


def _string_schema(run: RunView) -> Schema:
    rop = messages.has_rop(run.result)
    return string_state(run.options.resolution, rop=rop, keyed=run.keyed)


def _string_messages(run: RunView) -> Encoded:
    data = messages.string_messages(
        run.result, run.options.resolution, between=run.check, keyed=run.keyed
    )
    return Encoded(run.times_ns, data)


def _string_metadata(run: RunView) -> dict[str, str]:
    """The elements in the order of the arrays, and the keys, in array order, of each
    per-element field written as an object keyed by name (``field_keys``, only when there
    is one: a measurement with an element unmeasured)."""
    string = run.result.case.string
    names = [str(n) for n in string.element_names()]
    meta = {
        "element_names": json.dumps(names),
        "element_depths": json.dumps([float(d) for d in string.element_depths_m()]),
        "frame_ids": json.dumps([element_frame(n) for n in names]),
    }
    if run.keyed:
        meta["field_keys"] = json.dumps(run.keyed)
    return meta


def _tf_step(run: RunView) -> int:
    """Every how many samples /tf is published (``tf_hz`` None or above the sample rate: 1)."""
    hz = run.result.output_options.sample_hz
    tf_hz = run.options.tf_hz
    if tf_hz is None or tf_hz >= hz:
        return 1
    return max(1, int(round(hz / tf_hz)))


def _tf_messages(run: RunView) -> Encoded:
    index = np.arange(0, len(run.times_ns), _tf_step(run))
    log = run.times_ns[index]
    return Encoded(log, messages.tf_messages(run.result, index, log, run.options.tf_digits))


def _event_messages(run: RunView) -> Encoded:
    events = messages.event_messages(run.result, run.epoch_ns)
    return Encoded(np.asarray([t for t, _ in events], dtype=np.int64), [d for _, d in events])


def _scene_messages(run: RunView) -> Encoded:
    """The drawn string at the first sample, then again every ``scene_period_s``."""
    first, last = int(run.times_ns[0]), int(run.times_ns[-1])
    step = int(round(run.options.scene_period_s * 1e9))
    times = list(range(first, last + 1, step))
    return Encoded(np.asarray(times, dtype=np.int64), messages.scene_messages(run.result, times))


def _foxglove(name: str) -> Callable[[RunView], Schema]:
    return lambda run: FOXGLOVE_SCHEMAS[name]


STRING = Channel(
    TOPIC_STRING, "stickslip.StringState", _string_schema, _string_messages, tie_rank=2,
    metadata=_string_metadata,
)  # fmt: skip
TF = Channel(TOPIC_TF, "foxglove.FrameTransforms", _foxglove("foxglove.FrameTransforms"),
             _tf_messages, tie_rank=3)  # fmt: skip
EVENTS = Channel(TOPIC_EVENTS, "foxglove.Log", _foxglove("foxglove.Log"), _event_messages,
                 tie_rank=1)  # fmt: skip
SCENE = Channel(TOPIC_SCENE, "foxglove.SceneUpdate", _foxglove("foxglove.SceneUpdate"),
                _scene_messages, tie_rank=0)  # fmt: skip
# The channels of every run, numbered in this order (the first is most of the encoding).
CHANNELS: tuple[Channel, ...] = (STRING, TF, EVENTS, SCENE)


@dataclass(frozen=True)
class ChannelSpec:
    """A result's own channel: its topic, the name of its JSON Schema, string metadata."""

    topic: str
    schema: str
    metadata: dict[str, str] = field(default_factory=dict)


@dataclass(frozen=True)
class ExtraChannel:
    """A channel a result brings of its own (a measured log's ``/rig``): written beside the
    run's, each message at ``t_s`` [s from the run's start] (``result.extra_channels``)."""

    spec: ChannelSpec
    schema: dict[str, object]
    t_s: Sequence[float]
    data: Sequence[bytes]

    def channel(self) -> Channel:
        """This channel as one of the table's, after all of theirs at one log time."""

        def encoded(run: RunView) -> Encoded:
            log = messages.to_ns(run.epoch_ns, np.asarray(self.t_s, dtype=np.float64))
            return Encoded(log, list(self.data))

        def schema(run: RunView) -> Schema:
            return dict(self.schema)

        return Channel(self.spec.topic, self.spec.schema, schema, encoded,
                       tie_rank=len(CHANNELS), metadata=lambda run: dict(self.spec.metadata))  # fmt: skip


def rig_state_schema() -> dict[str, Any]:
    """``stickslip.RigState``: one message per sample of a measured log."""
    number = {"type": ["number", "null"]}
    return {
        "type": "object",
        "title": "stickslip.RigState",
        "properties": {
            "activity": {
                "type": "string",
                "description": "what the rig was doing (docs/model.md, Rig activities)",
            },
            "activity_code": {
                "type": "integer",
                "description": "the activity's index in simcore.results.activities.KINDS",
            },
            "torque_index": {
                **number,
                "description": "surface-torque index (T_max - T_min) / T_mean over the window",
            },
            "speed_ssi": {
                **number,
                "description": "bit speed SSI (w_max - w_min) / (2 w_mean) over the window",
            },
        },
        "required": ["activity", "activity_code"],
    }
