"""The suggested viewer layout: it points at channels and fields the archive really has."""

from __future__ import annotations

import json

import pytest

from service.archive import suggested_layout, write_run_archive
from service.archive.layout import bundled_layout
from simcore import SimulationResult, presets

from .conftest import EPOCH_NS, read_archive


def _panels(layout: dict) -> dict[str, dict]:
    return layout["configById"]


def _leaves(node: object) -> list[str]:
    if isinstance(node, str):
        return [node]
    assert isinstance(node, dict)
    return _leaves(node["first"]) + _leaves(node["second"])


def test_layout_has_the_requested_panels(stick_slip_run: SimulationResult) -> None:
    layout = suggested_layout(stick_slip_run.case.string.element_names())
    json.dumps(layout, allow_nan=False)
    panels = _panels(layout)
    assert sorted(_leaves(layout["layout"])) == sorted(panels)
    kinds = sorted(p.split("!")[0] for p in panels)
    assert kinds == ["3D", "Plot", "Plot", "Plot", "RosOut"]
    speed = [p["value"] for p in panels["Plot!speed"]["paths"] if p["enabled"]]
    assert speed == ["/string/drive.speed_rad_s", "/string/bit.speed_rad_s"]
    assert "/string/bit/contact.friction_torque_nm" in [
        p["value"] for p in panels["Plot!torque"]["paths"]
    ]
    assert panels["3D!string"]["followTf"] == "well"
    assert panels["3D!string"]["topics"]["/scene"]["visible"] is True
    assert panels["RosOut!events"]["topicToRender"] == "/events"


def test_every_plotted_path_exists_in_the_archive(stick_slip_run: SimulationResult) -> None:
    archive = read_archive(write_run_archive(stick_slip_run, run_id="l", epoch_ns=EPOCH_NS) or b"")
    layout = suggested_layout(stick_slip_run.case.string.element_names())
    for panel_id, config in _panels(layout).items():
        for path in config.get("paths", []):
            topic, field = path["value"].rsplit(".", 1)
            assert topic in archive.schemas, f"{panel_id}: no channel {topic}"
            assert field in archive.schemas[topic]["properties"], (
                f"{panel_id}: {topic} has no {field}"
            )
            assert field in archive.decoded(topic)[0]


def test_interior_elements_are_offered_hidden() -> None:
    names = ["drive", "pipe_1", "pipe_2", "collar_1", "bit"]
    paths = _panels(suggested_layout(names))["Plot!speed"]["paths"]
    hidden = [p["value"] for p in paths if not p["enabled"]]
    assert hidden == [f"/string/elements/{n}.speed_rad_s" for n in names[1:-1]]
    assert suggested_layout(6) == suggested_layout(None)


def test_bundled_layout_is_the_generated_one() -> None:
    assert bundled_layout() == suggested_layout(presets.wang2023().element_names())


@pytest.mark.parametrize("bad", [3, ["drive", "pipe_1", "bit"]])
def test_too_few_elements_is_refused(bad: object) -> None:
    with pytest.raises(ValueError, match="at least 4"):
        suggested_layout(bad)  # type: ignore[arg-type]
