"""The archive's topic layout: which channel carries what, and the frames of the 3D view.

/string   stickslip.StringState     per sample: every element, motor torque, contact, ROP
/events   foxglove.Log              one message per slip / stick
/tf       foxglove.FrameTransforms  well -> <element name>, at ArchiveOptions.tf_hz
/scene    foxglove.SceneUpdate      the drawn string (frame-locked)
/rig      stickslip.RigState        a measured log's only: activity, severity in time

One wide message per sample, not a channel per element: each message costs 16 uncompressed
bytes of message index and a 31-byte record header, which for ~6 narrow messages a sample
were most of the file. Viewer message paths reach into it: ``/string.speed_rad_s[0]``.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import dataclass, field

WELL_FRAME = "well"
TOPIC_STRING = "/string"
TOPIC_EVENTS = "/events"
TOPIC_TF = "/tf"
TOPIC_SCENE = "/scene"
TOPIC_RIG = "/rig"


@dataclass(frozen=True)
class ChannelSpec:
    """One channel: its topic, the name of its JSON Schema and string-valued metadata."""

    topic: str
    schema: str
    metadata: dict[str, str] = field(default_factory=dict)


def element_frame(name: str) -> str:
    """Frame id of an element in the 3D view (a child of :data:`WELL_FRAME`)."""
    return name


def string_channel(
    names: Sequence[str], depths: Sequence[float], field_keys: dict[str, list[str]] | None = None
) -> ChannelSpec:
    """``/string``: its metadata names the elements in the order of its arrays, and gives
    the keys, in array order, of each per-element field written as an object keyed by name
    (``field_keys``, only when there is one: a measurement with an element unmeasured)."""
    meta = {
        "element_names": json.dumps([str(n) for n in names]),
        "element_depths": json.dumps([float(d) for d in depths]),
        "frame_ids": json.dumps([element_frame(str(n)) for n in names]),
    }
    if field_keys:
        meta["field_keys"] = json.dumps(field_keys)
    return ChannelSpec(TOPIC_STRING, "stickslip.StringState", meta)


EVENTS_CHANNEL = ChannelSpec(TOPIC_EVENTS, "foxglove.Log")
TF_CHANNEL = ChannelSpec(TOPIC_TF, "foxglove.FrameTransforms")
SCENE_CHANNEL = ChannelSpec(TOPIC_SCENE, "foxglove.SceneUpdate")


@dataclass(frozen=True)
class ExtraChannel:
    """A channel a result brings of its own (a measured log's ``/rig``): written beside the
    run's, each message at ``t_s`` [s from the run's start] (``result.extra_channels``)."""

    spec: ChannelSpec
    schema: dict[str, object]
    t_s: Sequence[float]
    data: Sequence[bytes]


def rig_state_schema() -> dict[str, object]:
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
