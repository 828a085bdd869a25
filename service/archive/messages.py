"""What the archive says about a run: the messages of every channel, and the run's metadata.

Each function turns part of a :class:`simcore.SimulationResult` into encoded JSON messages;
:mod:`service.archive.writer` puts them into the MCAP container in time order.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from simcore import MODEL_VERSION, SimulationResult
from simcore.physics.chain import ChainModel

from . import encode

# 3: one wide /string message per sample (every element, the drive's torque, the bit-rock
#    contact and the ROP) instead of one channel per element; values at a fixed resolution
#    per unit; /tf at 5 Hz. 2: no nulls (absent fields), resisting torque, /rop only with a model.
ARCHIVE_FORMAT = "stickslip-archive/3"
WELL_FRAME = "well"  # the 3D view's root frame; every element's frame is its child
LOG_INFO = 2
LOG_WARNING = 3
# Colours of the drawn string: drive, pipe, collar, bit (RGBA, 0..1).
_COLORS = {
    "drive": (0.55, 0.57, 0.6, 1.0),
    "pipe": (0.2, 0.45, 0.85, 1.0),
    "collar": (0.95, 0.6, 0.15, 1.0),
    "bit": (0.85, 0.15, 0.15, 1.0),
}
_MARK_COLOR = (1.0, 1.0, 1.0, 1.0)


@dataclass(frozen=True)
class Resolution:
    """Decimal places of each sampled quantity, by unit: about the resolution of a rig's
    sensors or finer (1e-3 rad is 0.06 deg, an encoder of 6283 counts a turn; 1e-3 rad/s is
    0.01 r/min; 0.1 N m is 1e-5 of a 10 kN m drive torque). Rounded values are far shorter
    than float reprs and compress several times better (bench/bench_archive.py)."""

    angle_rad: int = 3
    speed_rad_s: int = 3
    accel_rad_s2: int = 3
    torque_nm: int = 1
    rop_m_per_h: int = 3

    def __post_init__(self) -> None:
        for name, places in asdict(self).items():
            if not 0 <= int(places) <= 12:
                raise ValueError(f"resolution.{name} must be 0..12 decimal places, got {places!r}")

    def step(self, quantity: str) -> float:
        """The resolution of ``quantity`` in its SI unit (``10**-places``)."""
        return 10.0 ** -int(getattr(self, quantity))

    def describe(self) -> dict[str, str]:
        return {name: f"{10.0**-places:g}" for name, places in asdict(self).items()}


@dataclass(frozen=True)
class ArchiveOptions:
    """How the archive is written.

    Attributes:
        resolution: decimal places of the sampled values (:class:`Resolution`); ``None``
            writes the shortest repr that round-trips every float exactly.
        tf_hz: rate of the 3D view's ``/tf`` (it only moves the drawing, and the viewer
            interpolates between transforms; ``/string`` carries every sample). ``None``:
            every sample.
        tf_digits: significant digits of the ``/tf`` quaternions (5: below 1e-4 rad).
        scene_period_s: the drawn string is re-published this often, so a viewer that seeks
            finds it without a backfill.
        chunk_size_bytes: uncompressed size at which a chunk is closed.
        zstd_level: compression level of the chunks. 1, not zstd's default of 3: on the
            paper's case (300 s) it wrote 13 % faster at 50 Hz and 10 % at 10 Hz, and the
            files came out 1-2 % smaller (rounded decimals leave little for a deeper search).
    """

    resolution: Resolution | None = Resolution()
    tf_hz: float | None = 5.0
    tf_digits: int | None = 5
    scene_period_s: float = 10.0
    chunk_size_bytes: int = 4 << 20
    zstd_level: int = 1

    def __post_init__(self) -> None:
        if self.tf_digits is not None and not 1 <= int(self.tf_digits) <= 17:
            raise ValueError(f"tf_digits must be None or in [1, 17], got {self.tf_digits!r}")
        if self.tf_hz is not None and not self.tf_hz > 0:
            raise ValueError(f"tf_hz must be None or > 0 Hz, got {self.tf_hz!r}")
        if not self.scene_period_s > 0:
            raise ValueError(f"scene_period_s must be > 0 s, got {self.scene_period_s!r}")
        if not self.chunk_size_bytes >= 1024:
            raise ValueError(f"chunk_size_bytes must be >= 1024, got {self.chunk_size_bytes!r}")
        if not 1 <= int(self.zstd_level) <= 22:
            raise ValueError(f"zstd_level must be in [1, 22], got {self.zstd_level!r}")


def element_frame(name: str) -> str:
    """Frame id of an element in the 3D view (a child of :data:`WELL_FRAME`)."""
    return name


def to_ns(epoch_ns: int, t_s: np.ndarray | float) -> np.ndarray:
    """Log time of simulated time ``t_s``: the run's epoch plus ``t_s``, in integer ns."""
    return np.int64(epoch_ns) + np.rint(np.asarray(t_s, dtype=np.float64) * 1e9).astype(np.int64)


def _stamp(ns: int) -> dict[str, int]:
    return {"sec": int(ns) // 1_000_000_000, "nsec": int(ns) % 1_000_000_000}


# -- the sampled channel -------------------------------------------------------------------


def has_rop(result: SimulationResult) -> bool:
    """Whether the run's formation has an ROP model (else ``/string`` has no ROP field)."""
    return result.case.formation.rop is not None


# /string's per-element fields: (field, attribute of the series, Resolution field)
ELEMENT_FIELDS = (
    ("angle_rad", "angle_rad", "angle_rad"),
    ("speed_rad_s", "speed_rad_s", "speed_rad_s"),
    ("accel_rad_s2", "accel_rad_s2", "accel_rad_s2"),
    ("link_torque_nm", "link_torque_nm", "torque_nm"),
)


def keyed_fields(result: SimulationResult) -> dict[str, list[str]]:
    """The per-element fields of ``/string`` written as objects keyed by name, with their keys.

    A field is an array (``speed_rad_s[1]``) when each of its rows is all finite or all
    missing: a simulation's always are. One with a row in which some values are finite and
    others not (a measurement of the surface only: the drive's speed, not the bit's) is an
    object keyed by element name (``speed_rad_s.drive``), each value left out where it is
    not finite, so what was measured is kept and what was not is left out. The keys of a
    link torque are the names of the elements above the links."""
    s = result.series
    assert s is not None
    names = [str(n) for n in result.case.string.element_names()]
    out = {}
    for name, attribute, _ in ELEMENT_FIELDS:
        finite = np.isfinite(np.atleast_2d(np.asarray(getattr(s, attribute), dtype=np.float64).T).T)
        if np.any(finite.any(axis=1) & ~finite.all(axis=1)):
            out[name] = names[: finite.shape[1]]
    return out


def string_messages(
    result: SimulationResult,
    resolution: Resolution | None,
    between: Callable[[], None] | None = None,
    block: int = 20_000,
    keyed: dict[str, list[str]] | None = None,
) -> list[bytes]:
    """``stickslip.StringState`` per sample: per-element arrays (drive first, bit last), the
    link torques, the drive's motor torque, the bit-rock contact and, with an ROP model, the
    ROP. Arrays per quantity, not an object per element: the keys are written once a
    message (measured 12 % smaller compressed).

    The rock's torque is written as the torque it holds against the bit (minus simcore's
    friction torque, which acts on the bit), so that it has the sign of the transmitted
    torque it balances while stuck and of the static limit it is compared with. The torque
    into the bit is the last link's (written once).

    ``between()`` is called before each array quantity is rounded and before each ``block``
    of samples is formatted (it may raise to stop: a 3600 s run at 100 Hz takes seconds).
    ``keyed``: the fields written as objects keyed by name (:func:`keyed_fields`)."""
    s = result.series
    assert s is not None
    columns: list[Any] = []  # lists, or arrays that encode.fill formats whole

    def places(quantity: str) -> int | None:
        return None if resolution is None else int(getattr(resolution, quantity))

    keys = keyed_fields(result) if keyed is None else keyed

    def array(name: str, attribute: str, quantity: str) -> tuple[str, str]:
        if between is not None:  # rounding a quantity of a long run takes a while too
            between()
        values = getattr(s, attribute)
        if name in keys:
            placeholder, cols = encode.rounded_by_name(values, places(quantity), keys[name])
        else:
            placeholder, cols = encode.rounded_array(values, places(quantity))
        columns.extend(cols)
        return name, placeholder

    def scalar(values: np.ndarray, quantity: str) -> str:
        placeholder, col = encode.rounded_column(values, places(quantity))
        columns.append(col)
        return placeholder

    pairs = [array(*f) for f in ELEMENT_FIELDS]
    pairs.append(("motor_torque_nm", scalar(s.drive_torque_nm, "torque_nm")))
    limit_placeholder, limit = encode.rounded_column(
        np.array([result.case.static_limit_nm]), places("torque_nm")
    )
    resisting = scalar(-np.asarray(s.bit_friction_torque_nm), "torque_nm")
    if result.case.wob_schedule is None:
        # at the samples' resolution: its full repr (3713.4800000000005) reads as noise in
        # the legend; the metadata record keeps the exact value
        static_limit = limit_placeholder % tuple(limit)
    else:  # a WOB schedule moves T_s = mu_s R_b W(t): written per sample
        model = ChainModel.from_case(result.case)
        static_limit = scalar(np.asarray(model.conditions(s.t_s).static_limit), "torque_nm")
    contact = [
        ("resisting_torque_nm", resisting),
        ("static_limit_nm", static_limit),
        ("mode", "%s"),
    ]
    columns.append(np.where(np.asarray(s.mode) == 1, '"slip"', '"stick"'))  # str array
    pairs.append(("contact", encode.obj(contact)))
    if has_rop(result):  # a formation without ROP model: no ROP field, no empty plot
        pairs.append(("rop_m_per_h", scalar(s.rop_m_per_h, "rop_m_per_h")))
    template, out = encode.obj(pairs), []
    for start in range(0, len(s), block):
        if between is not None:
            between()
        rows = [c[start : start + block] for c in columns]
        out += encode.fill(template, rows, len(rows[0]) if rows else 0)
    return out


def tf_messages(
    result: SimulationResult, index: np.ndarray, times_ns: np.ndarray, digits: int | None
) -> list[bytes]:
    """``foxglove.FrameTransforms`` at samples ``index``: each element turned about the well
    axis by its angle, at its depth below the ``well`` frame."""
    s = result.series
    assert s is not None
    names = result.case.string.element_names()
    depth, _ = _geometry(result)
    sec = (times_ns // 1_000_000_000).tolist()
    nsec = (times_ns % 1_000_000_000).tolist()
    parts, cols = [], []
    for i, name in enumerate(names):
        half = 0.5 * _hold_finite(np.asarray(s.angle_rad[:, i], dtype=np.float64))[index]
        qz, qw = (
            encode.float_column(np.sin(half), digits),
            encode.float_column(np.cos(half), digits),
        )
        parts.append(
            '{"timestamp":{"sec":%d,"nsec":%d},'
            f'"parent_frame_id":{encode.literal(WELL_FRAME)},"child_frame_id":{encode.literal(element_frame(name))},'
            f'"translation":{{"x":0,"y":0,"z":{encode.format_float(-depth[i], None)}}},'
            f'"rotation":{{"x":0,"y":0,"z":{qz[0]},"w":{qw[0]}}}}}'
        )
        cols += [sec, nsec, qz[1], qw[1]]
    return encode.fill('{"transforms":[' + ",".join(parts) + "]}", cols, len(index))


def _hold_finite(x: np.ndarray) -> np.ndarray:
    """``x`` with each non-finite value replaced by the last finite one before it (else 0):
    the 3D view is only a drawing, and foxglove.FrameTransforms has no null."""
    finite = np.isfinite(x)
    if finite.all():
        return x
    last = np.maximum.accumulate(np.where(finite, np.arange(len(x)), -1))
    return np.where(last >= 0, x[np.maximum(last, 0)], 0.0)


# -- the drawn string ----------------------------------------------------------------------


def _geometry(result: SimulationResult) -> tuple[list[float], str]:
    """Depth of each element for the 3D view and its unit (``m``, or ``normalized`` 0..1)."""
    string = result.case.string
    return list(string.element_depths_m()), ("m" if string.depth_m is not None else "normalized")


def _color(rgba: tuple[float, float, float, float]) -> dict[str, float]:
    return dict(zip("rgba", rgba, strict=True))


def _pose(x: float = 0.0, y: float = 0.0, z: float = 0.0) -> dict[str, object]:
    return {
        "position": {"x": x, "y": y, "z": z},
        "orientation": {"x": 0.0, "y": 0.0, "z": 0.0, "w": 1.0},
    }


def scene_message(result: SimulationResult, stamp_ns: int) -> bytes:
    """``foxglove.SceneUpdate``: a cylinder per element, locked to its frame, with a white mark
    on its rim so that its rotation shows; a static axis and labels in the well frame."""
    names = result.case.string.element_names()
    depth, _ = _geometry(result)
    # Drawn at the string's own depth scale: the radius is a fixed share of the string's
    # length (a share of the smallest gap made a geometry string's elements specks), each
    # element as tall as most of the gap to its nearest neighbour.
    length = max(depth[-1] - depth[0], 1e-9)
    radius = 0.07 * length
    heights = [0.7 * _nearest_gap(depth, i, length) for i in range(len(depth))]
    stamp, forever = _stamp(stamp_ns), {"sec": 0, "nsec": 0}
    empty: dict[str, list[object]] = {
        "metadata": [],
        "arrows": [],
        "spheres": [],
        "lines": [],
        "triangles": [],
        "texts": [],
        "models": [],
    }
    labelled = _labelled(names)
    entities = []
    for i, name in enumerate(names):
        kind = name.split("_")[0]
        height = heights[i]
        entities.append(
            {
                **empty,
                "timestamp": stamp,
                "frame_id": element_frame(name),
                "id": f"element/{name}",
                "lifetime": forever,
                "frame_locked": True,
                "metadata": [{"key": "element", "value": name}, {"key": "index", "value": str(i)}],
                "cylinders": [
                    {
                        "pose": _pose(),
                        "size": {"x": 2 * radius, "y": 2 * radius, "z": height},
                        "bottom_scale": 1.0,
                        "top_scale": 1.0,
                        "color": _color(_COLORS.get(kind, _COLORS["pipe"])),
                    }
                ],
                "cubes": [
                    {
                        "pose": _pose(x=radius),
                        "size": {"x": 0.8 * radius, "y": 0.3 * radius, "z": 1.02 * height},
                        "color": _color(_MARK_COLOR),
                    }
                ],
            }
        )
    axis = {
        **empty,
        "timestamp": stamp,
        "frame_id": WELL_FRAME,
        "id": "well/axis",
        "lifetime": forever,
        "frame_locked": True,
        "cubes": [],
        "cylinders": [],
        "lines": [
            {
                "type": 0,
                "pose": _pose(),
                "thickness": 2.0,
                "scale_invariant": True,
                "points": [{"x": 0.0, "y": 0.0, "z": -d} for d in depth],
                "color": _color((0.7, 0.7, 0.7, 1.0)),
                "colors": [],
                "indices": [],
            }
        ],
        "texts": [
            {
                # beside the element, clear of its body and of the mark turning on its rim
                # (a label nearer is partly hidden behind them)
                "pose": _pose(x=4.0 * radius, z=-d),
                "billboard": True,
                "font_size": 14.0,
                "scale_invariant": True,
                "color": _color((1.0, 1.0, 1.0, 1.0)),
                "text": name,
            }
            for name, d in zip(names, depth, strict=True)
            if name in labelled
        ],
    }
    return encode.dumps({"deletions": [], "entities": [*entities, axis]}).encode()


def _nearest_gap(depth: list[float], i: int, default: float) -> float:
    gaps = [abs(depth[j] - depth[i]) for j in (i - 1, i + 1) if 0 <= j < len(depth)]
    gaps = [g for g in gaps if g > 0]
    return min(gaps) if gaps else default


def _labelled(names: tuple[str, ...]) -> set[str]:
    """Elements named in the 3D view: all of a short string; of a long one the drive, the
    bit and the first pipe and collar element (one label per element would overlap)."""
    if len(names) <= 8:
        return set(names)
    return {"drive", "bit", "pipe_1", "collar_1"} & set(names)


def scene_messages(result: SimulationResult, stamps_ns: list[int]) -> list[bytes]:
    """:func:`scene_message` at each time; built once, only the stamps differ."""
    if not stamps_ns:
        return []
    first = scene_message(result, stamps_ns[0])
    marker = encode.dumps(_stamp(stamps_ns[0])).encode()
    return [first.replace(marker, encode.dumps(_stamp(t)).encode()) for t in stamps_ns]


# -- events and metadata -------------------------------------------------------------------


def event_messages(result: SimulationResult, epoch_ns: int) -> list[tuple[int, bytes]]:
    """``(log_time_ns, foxglove.Log)`` at every slip and stick transition, in time order."""
    out = []
    for event in result.events:
        ns = int(to_ns(epoch_ns, event.t_s))
        if event.kind == "slip":
            level, text = LOG_INFO, "slip: the bit breaks away"
        else:
            level, text = LOG_WARNING, "stick: the bit comes to rest"
        msg = {
            "timestamp": _stamp(ns),
            "level": level,
            "message": f"{text} at t = {event.t_s:.6f} s",
            "name": "stickslip",
            "file": "",
            "line": 0,
        }
        out.append((ns, encode.dumps(msg).encode()))
    out.sort(key=lambda pair: pair[0])
    return out


def run_metadata(
    result: SimulationResult, *, run_id: str, epoch_ns: int, options: ArchiveOptions
) -> dict[str, str]:
    """The ``stickslip.run`` metadata record: every value a string (JSON for structures)."""
    case = result.case
    depth, depth_unit = _geometry(result)
    fields: dict[str, object] = {
        "archive_format": ARCHIVE_FORMAT,
        "model_version": MODEL_VERSION,
        "run_id": run_id,
        "epoch_ns": str(int(epoch_ns)),
        "status": result.status.value,
        "message": result.message,
        "drive": case.drive.to_dict(),
        "drive_description": case.drive.describe(),
        "formation": case.formation.to_dict(),
        "string": case.string.to_dict(),
        "wob_n": case.wob_n,
        **({} if case.wob_schedule is None else {"wob_schedule": case.wob_schedule.to_dict()}),
        "duration_s": case.duration_s,
        "static_limit_nm": case.static_limit_nm,
        "initial_state": case.initial_state.to_dict(),
        "summary": result.summary.to_dict(),
        "solver": result.solver.to_dict(),
        "solver_options": asdict(result.solver_options),
        "output_options": asdict(result.output_options),
        "element_names": list(case.string.element_names()),
        "element_depths": depth,
        "depth_unit": depth_unit,
        "value_resolution": (
            "full" if options.resolution is None else options.resolution.describe()
        ),
        "n_events": len(result.events),
    }
    return {k: v if isinstance(v, str) else _text(v) for k, v in fields.items()}


def _text(value: object) -> str:
    if isinstance(value, float) and not math.isfinite(value):
        return "null"
    return encode.dumps(value)
