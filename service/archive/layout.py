"""The suggested viewer layout (Lichtblick / Foxglove layout JSON) for a run's archive.

Plots of the drive and bit speed, of the bit torques and of the ROP (only for a formation
with an ROP model: ``/string`` has no ROP field otherwise), the 3D panel following the
``well`` frame with its camera fitted to the string's depth scale, and the log of
slip/stick events. ``service/layouts/stickslip.json`` is this layout for the paper's
string; the HTTP layer serves :func:`suggested_layout` for the run's own string, and
:func:`overlay_layout` for the run opened with a measurement of it (each measured series on
the axes of the simulated one).
"""

from __future__ import annotations

import copy
import json
from importlib import resources
from typing import Any, Protocol

from .channels import EVENTS, SCENE, STRING
from .messages import WELL_FRAME

LAYOUT_FILE = "stickslip.json"
# Each viewer reads its own key for a panel's title ("title" is ignored by both).
TITLE_KEYS = ("lichtblickPanelTitle", "foxglovePanelTitle")
_PALETTE = ["#4e98e2", "#f5774d", "#f7df71", "#5cd6a9", "#9b6cf0", "#dc7bb7", "#61cbff", "#a0a0a0"]


class StringGeometry(Protocol):
    """What the layout needs of a drill string (``simcore.DrillString`` has it)."""

    def element_names(self) -> tuple[str, ...]: ...

    def element_depths_m(self) -> tuple[float, ...]: ...


def _path(value: str, color: str, label: str, *, line_size: float = 1.5) -> dict[str, Any]:
    return {
        "value": value,
        "enabled": True,
        "color": color,
        "label": label,
        "lineSize": line_size,
        "timestampMethod": "receiveTime",
    }


def _titled(title: str, config: dict[str, Any]) -> dict[str, Any]:
    return {**{key: title for key in TITLE_KEYS}, **config}


def _plot(title: str, paths: list[dict[str, Any]], y_label: str) -> dict[str, Any]:
    # The legend sits above the plot: "floating" (the default) covers its top-left corner.
    return _titled(
        title,
        {
            "paths": paths,
            "showXAxisLabels": True,
            "showYAxisLabels": True,
            "showLegend": True,
            "legendDisplay": "top",
            "showPlotValuesInLegend": True,
            "isSynced": True,
            "xAxisVal": "timestamp",
            "xAxisLabel": "time [s]",
            "yAxisLabel": y_label,
            "sidebarDimension": 240,
        },
    )


def _three_d(depth_scale: float) -> dict[str, Any]:
    """The 3D panel: the whole string in view, seen from the side and a little above."""
    return _titled(
        "String (twist: each element's white mark turns with it)",
        {
            "followTf": WELL_FRAME,
            "followMode": "follow-pose",
            "scene": {
                # /tf is published at 5 Hz: preloading lets a seek show the right twist
                "transforms": {"showLabel": False, "axisScale": 0.3, "enablePreloading": True},
                "labelScaleFactor": 1,
            },
            "cameraState": {
                "perspective": True,
                "distance": 1.9 * depth_scale,
                "phi": 70,
                "thetaOffset": 30,
                "targetOffset": [0, 0, -0.5 * depth_scale],
                "target": [0, 0, 0],
                "targetOrientation": [0, 0, 0, 1],
                "fovy": 45,
                "near": 0.001 * depth_scale,
                "far": 100 * depth_scale,
            },
            "topics": {SCENE.topic: {"visible": True}},
            "transforms": {},
            "layers": {},
            "publish": {"type": "point"},
            "imageMode": {},
        },
    )


def panel_topics(layout: dict[str, Any]) -> set[str]:
    """Every topic a layout's panels read (plotted paths, the 3D scene, the log)."""
    topics: set[str] = set()
    for config in layout["configById"].values():
        # a message path is the topic, then fields: /string.speed_rad_s[0]
        topics |= {p["value"].split(".", 1)[0] for p in config.get("paths", [])}
        topics |= {t for t, v in config.get("topics", {}).items() if v.get("visible")}
        if "topicToRender" in config:
            topics.add(config["topicToRender"])
    return topics


def suggested_layout(string: StringGeometry, *, rop: bool = True) -> dict[str, Any]:
    """The layout as a dict, ready to be served as JSON.

    Args:
        string: the run's drill string; its depths scale the 3D camera.
        rop: whether the run's formation has an ROP model (``formation.rop is not None``);
            without one there is no ROP plot (``/string`` has no ROP field).

    Raises:
        ValueError: fewer than 2 elements (a drive and a bit: a lumped rig's string has
            just these, a field string a pipe and a collar between them).
    """
    names = [str(n) for n in string.element_names()]
    if len(names) < 2:
        raise ValueError(f"a string has at least 2 elements (a drive and a bit), got {len(names)}")
    depth_scale = max((abs(float(d)) for d in string.element_depths_m()), default=1.0) or 1.0
    # Only the series shown: the legend sits above the plot and lists every path, hidden or
    # not (one line per element of a long string would push the curves out of the panel).
    bit, last_link = len(names) - 1, len(names) - 2
    speed_paths = [
        _path(STRING.path("speed_rad_s[0]"), _PALETTE[0], "drive speed [rad/s]"),
        _path(STRING.path(f"speed_rad_s[{bit}]"), _PALETTE[1], "bit speed [rad/s]"),
    ]
    # While the bit is stuck the rock's torque equals the torque into the bit: it is drawn
    # wider, under it (the viewer draws the first series on top), so both stay visible.
    torque_paths = [
        _path(STRING.path(f"link_torque_nm[{last_link}]"), _PALETTE[0],
              "torque into the bit [N m]"),
        _path(STRING.path("contact.resisting_torque_nm"), _PALETTE[1],
              "rock's torque on it [N m]", line_size=3),
        _path(STRING.path("contact.static_limit_nm"), _PALETTE[4], "static limit [N m]"),
    ]  # fmt: skip
    return _assemble(
        ("Drive and bit speed", speed_paths),
        ("Bit torque against the static limit", torque_paths),
        depth_scale,
        rop=rop,
    )


def measured_layout(
    speeds: list[tuple[str, str]],
    torques: list[tuple[str, str]],
    severity: list[tuple[str, str]] | None = None,
    activity: str | None = None,
) -> dict[str, Any]:
    """The layout of a measured run's archive (:mod:`service.measured.archive`): the same
    panels as a simulated run's, with the series that were measured, each a pair
    ``(message path, label)``; the 3D view at the measurement's normalised depth (0..1).
    A log's archive adds, on the right under the 3D view, a plot of the ``severity`` series
    and the rig's ``activity`` (a message path of a string) as state transitions in time.

    Raises:
        ValueError: nothing to plot (no speed and no torque).
    """
    if not speeds and not torques:
        raise ValueError("a measured layout needs a speed or a torque to plot")
    layout = _assemble(
        (
            "Measured speeds",
            [_path(v, _PALETTE[i], label) for i, (v, label) in enumerate(speeds)],
        ),
        (
            "Measured torques",
            [_path(v, _PALETTE[i], label) for i, (v, label) in enumerate(torques)],
        ),
        1.0,
        rop=False,
    )
    if not severity and activity is None:
        return layout
    config = layout["configById"]
    below: Any = "RosOut!events"
    if activity is not None:
        config["StateTransitions!activity"] = _titled(
            "Rig activity",
            {"paths": [{"value": activity, "timestampMethod": "receiveTime"}], "isSynced": True},
        )
        below = _split("StateTransitions!activity", below, "column", 50)
    if severity:
        config["Plot!severity"] = _plot(
            "Stick-slip severity in time",
            [_path(v, _PALETTE[i + 2], label) for i, (v, label) in enumerate(severity)],
            "index [-]",
        )
        below = _split("Plot!severity", below, "column", 55)
    layout["layout"] = _split(layout["layout"]["first"], _split("3D!string", below, "column", 35),
                              "row", 55)  # fmt: skip
    return layout


# The quantities an overlay pairs, each with the simulated run's message path (from the
# number of elements n) and its legend label; a measurement's torque on bit is the torque in
# the string just above the bit, as a downhole sub (and simcore's measured_from_result) sees
# it, so it is paired with the torque into the bit.
OVERLAID = {
    "drive_speed": (lambda n: STRING.path("speed_rad_s[0]"), "drive speed", "rad/s"),
    "bit_speed": (lambda n: STRING.path(f"speed_rad_s[{n - 1}]"), "bit speed", "rad/s"),
    "surface_torque": (lambda n: STRING.path("motor_torque_nm"), "surface torque", "N m"),
    "bit_torque": (lambda n: STRING.path(f"link_torque_nm[{n - 2}]"), "torque on bit", "N m"),
}
# a measured quantity's envelope, for a record shown in bins (service/archive/display.py)
ENVELOPE_KEYS = frozenset(f"{q}_{e}" for q in OVERLAID for e in ("min", "max"))
# (simulated, measured) colours of a plot's first and second pair: four hues at least 50
# degrees apart, so each series is told from the others (and found in a screenshot)
PAIR_COLOURS = [("#4e98e2", "#9b6cf0"), ("#f5774d", "#5cd6a9")]


def overlay_layout(
    string: StringGeometry, measured: dict[str, str], *, rop: bool = False
) -> dict[str, Any]:
    """The layout of a simulated run opened together with a measurement of it (a second
    file whose string topic is another, ``/measured/string``): each quantity measured is
    plotted against the simulated one on the same axes, speeds in one plot and torques in
    the other; the 3D view, the events and the ROP are the simulated run's.

    Args:
        string: the simulated run's drill string (its element count and depth scale).
        measured: quantity of :data:`OVERLAID` -> the measured series' message path; for
            a record shown in bins (:mod:`.display`) also ``<quantity>_min`` and
            ``<quantity>_max`` -> its envelope's paths, drawn thin in the measured colour.
        rop: whether the simulated run has an ROP field.

    Raises:
        ValueError: fewer than 2 elements, an unknown quantity, nothing measured.
    """
    names = [str(n) for n in string.element_names()]
    if len(names) < 2:
        raise ValueError(f"a string has at least 2 elements, got {len(names)}")
    unknown = sorted(set(measured) - set(OVERLAID) - ENVELOPE_KEYS)
    if unknown:
        raise ValueError(f"unknown measured quantities {unknown}; known: {sorted(OVERLAID)}")
    if not set(measured) & set(OVERLAID):
        raise ValueError("an overlay needs a measured speed or torque")
    depth_scale = max((abs(float(d)) for d in string.element_depths_m()), default=1.0) or 1.0
    panels: dict[str, list[dict[str, Any]]] = {"rad/s": [], "N m": []}
    pairs = {"rad/s": 0, "N m": 0}
    for quantity, (simulated, label, unit) in OVERLAID.items():
        if quantity not in measured:
            continue
        sim_colour, measured_colour = PAIR_COLOURS[pairs[unit]]
        pairs[unit] += 1
        # the measurement first, thin: the viewer draws the first series on top, so where
        # the two agree the wider simulated line still shows on both sides of it
        panels[unit].append(
            _path(measured[quantity], measured_colour, f"{label}, measured [{unit}]")
        )
        panels[unit] += [_path(measured[f"{quantity}_{e}"], measured_colour,
                               f"{label}, measured {word} per bin [{unit}]", line_size=0.75)
                         for e, word in (("min", "lowest"), ("max", "highest"))
                         if f"{quantity}_{e}" in measured]  # fmt: skip
        panels[unit].append(_path(simulated(len(names)), sim_colour,
                                  f"{label}, simulated [{unit}]", line_size=3))  # fmt: skip
    for unit, paths in panels.items():  # nothing of this unit measured: the simulation's
        if not paths:
            alone = [(q, s) for q, s in OVERLAID.items() if s[2] == unit]
            paths += [_path(s[0](len(names)), PAIR_COLOURS[i][0], f"{s[1]}, simulated [{unit}]")
                      for i, (_, s) in enumerate(alone)]  # fmt: skip
    return _assemble(
        ("Speeds: measured against simulated", panels["rad/s"]),
        ("Torques: measured against simulated", panels["N m"]),
        depth_scale,
        rop=rop,
    )


def _assemble(
    speed: tuple[str, list[dict[str, Any]]],
    torque: tuple[str, list[dict[str, Any]]],
    depth_scale: float,
    *,
    rop: bool,
) -> dict[str, Any]:
    config_by_id = {
        "Plot!speed": _plot(speed[0], speed[1], "rad/s"),
        "Plot!torque": _plot(torque[0], torque[1], "N m"),
        "3D!string": _three_d(depth_scale),
        "RosOut!events": _titled(
            "Slip and stick events",
            {"topicToRender": EVENTS.topic, "searchTerms": [], "minLogLevel": 1},
        ),
    }
    # Left: the two plots every run has, half each. Right: the 3D view over the event log,
    # with the ROP plot between them when there is one (a third plot on the left would be
    # squeezed under its legend).
    below_3d: str | dict[str, Any] = "RosOut!events"
    if rop:
        config_by_id["Plot!rop"] = _plot(
            "Rate of penetration",
            [_path(STRING.path("rop_m_per_h"), _PALETTE[3], "ROP [m/h]")],
            "m/h",
        )
        below_3d = _split("Plot!rop", "RosOut!events", "column", 65)
    return layout_document(
        config_by_id,
        _split(
            _split("Plot!speed", "Plot!torque", "column", 50),
            _split("3D!string", below_3d, "column", 55 if rop else 70),
            "row",
            55,
        ),
    )


def layout_document(config_by_id: dict[str, Any], layout: dict[str, Any]) -> dict[str, Any]:
    """A Lichtblick layout file: its panels by id and how they are split, with the empty
    variables and the playback speed every layout of the product has."""
    return {
        "configById": config_by_id,
        "globalVariables": {},
        "userNodes": {},
        "linkedGlobalVariables": [],
        "playbackConfig": {"speed": 1},
        "layout": layout,
    }


def _split(first: Any, second: Any, direction: str, percent: float) -> dict[str, Any]:
    return {"first": first, "second": second, "direction": direction, "splitPercentage": percent}


def bundled_layout() -> dict[str, Any]:
    """The layout shipped as ``service/layouts/stickslip.json`` (the paper's string)."""
    text = resources.files("service").joinpath("layouts", LAYOUT_FILE).read_text(encoding="utf-8")
    return copy.deepcopy(json.loads(text))
