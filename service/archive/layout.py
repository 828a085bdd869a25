"""The suggested viewer layout (Foxglove / Lichtblick layout JSON) for a run's archive.

Plots of the drive and bit speed, of the bit torques and of the ROP, the 3D panel following
the ``well`` frame, and the log of slip/stick events. ``service/layouts/stickslip.json`` is
this layout for the 4-element string of the paper; the HTTP layer serves
:func:`suggested_layout` for the run's own string.
"""

from __future__ import annotations

import copy
import json
from collections.abc import Sequence
from importlib import resources
from typing import Any

from .channels import TOPIC_CONTACT, TOPIC_EVENTS, TOPIC_ROP, TOPIC_SCENE, WELL_FRAME, element_topic

LAYOUT_FILE = "stickslip.json"
_PALETTE = ["#4e98e2", "#f5774d", "#f7df71", "#5cd6a9", "#b49bf6", "#dc7bb7", "#61cbff", "#a0a0a0"]


def _path(value: str, color: str, label: str, *, enabled: bool = True) -> dict[str, Any]:
    return {
        "value": value,
        "enabled": enabled,
        "color": color,
        "label": label,
        "timestampMethod": "receiveTime",
    }


def _plot(title: str, paths: list[dict[str, Any]], y_label: str) -> dict[str, Any]:
    return {
        "title": title,
        "paths": paths,
        "showXAxisLabels": True,
        "showYAxisLabels": True,
        "showLegend": True,
        "legendDisplay": "floating",
        "showPlotValuesInLegend": True,
        "isSynced": True,
        "xAxisVal": "timestamp",
        "yAxisLabel": y_label,
        "sidebarDimension": 240,
    }


def suggested_layout(elements: int | Sequence[str] | None = None) -> dict[str, Any]:
    """The layout as a dict, ready to be served as JSON.

    Args:
        elements: the run's element names (``case.string.element_names()``), or just their
            number; the interior elements' speeds are added to the speed plot, hidden.

    Raises:
        ValueError: fewer than 4 elements (drive, a pipe, a collar, bit).
    """
    if elements is None:
        names: list[str] = ["drive", "bit"]
    elif isinstance(elements, int):
        if elements < 4:
            raise ValueError(f"a string has at least 4 elements, got {elements}")
        names = ["drive", "bit"]
    else:
        names = [str(n) for n in elements]
        if len(names) < 4:
            raise ValueError(f"a string has at least 4 elements, got {len(names)}")
    speed_paths = [
        _path("/string/drive.speed_rad_s", _PALETTE[0], "drive speed [rad/s]"),
        _path("/string/bit.speed_rad_s", _PALETTE[1], "bit speed [rad/s]"),
    ]
    for i, name in enumerate(names[1:-1], start=1):
        topic = element_topic(names, i)
        speed_paths.append(
            _path(
                f"{topic}.speed_rad_s", _PALETTE[2 + i % 6], f"{name} speed [rad/s]", enabled=False
            )
        )
    torque_paths = [
        _path(f"{TOPIC_CONTACT}.transmitted_torque_nm", _PALETTE[0], "torque into the bit [N m]"),
        _path(f"{TOPIC_CONTACT}.friction_torque_nm", _PALETTE[1], "bit-rock torque [N m]"),
        _path(f"{TOPIC_CONTACT}.static_limit_nm", _PALETTE[7], "static limit [N m]"),
        _path("/string/drive.motor_torque_nm", _PALETTE[3], "motor torque [N m]", enabled=False),
    ]
    config_by_id = {
        "Plot!speed": _plot("Drive and bit speed", speed_paths, "rad/s"),
        "Plot!torque": _plot("Bit torque", torque_paths, "N m"),
        "Plot!rop": _plot(
            "Rate of penetration",
            [_path(f"{TOPIC_ROP}.rop_m_per_h", _PALETTE[3], "ROP [m/h]")],
            "m/h",
        ),
        "3D!string": {
            "followTf": WELL_FRAME,
            "followMode": "follow-pose",
            "scene": {"transforms": {"showLabel": False, "axisScale": 0.3}},
            "cameraState": {
                "perspective": True,
                "distance": 2.5,
                "phi": 75,
                "thetaOffset": 30,
                "targetOffset": [0, 0, -0.5],
                "target": [0, 0, 0],
                "targetOrientation": [0, 0, 0, 1],
                "fovy": 45,
                "near": 0.01,
                "far": 5000,
            },
            "topics": {TOPIC_SCENE: {"visible": True}},
            "transforms": {},
            "layers": {},
            "publish": {"type": "point"},
            "imageMode": {},
        },
        "RosOut!events": {"topicToRender": TOPIC_EVENTS, "searchTerms": [], "minLogLevel": 1},
    }
    return {
        "configById": config_by_id,
        "globalVariables": {},
        "userNodes": {},
        "linkedGlobalVariables": [],
        "playbackConfig": {"speed": 1},
        "layout": {
            "first": {
                "first": "Plot!speed",
                "second": {
                    "first": "Plot!torque",
                    "second": "Plot!rop",
                    "direction": "column",
                    "splitPercentage": 60,
                },
                "direction": "column",
                "splitPercentage": 45,
            },
            "second": {
                "first": "3D!string",
                "second": "RosOut!events",
                "direction": "column",
                "splitPercentage": 70,
            },
            "direction": "row",
            "splitPercentage": 55,
        },
    }


def bundled_layout() -> dict[str, Any]:
    """The layout shipped as ``service/layouts/stickslip.json`` (the paper's 4-element string)."""
    text = resources.files("service").joinpath("layouts", LAYOUT_FILE).read_text(encoding="utf-8")
    return copy.deepcopy(json.loads(text))
