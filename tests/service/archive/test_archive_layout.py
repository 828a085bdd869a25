"""The suggested viewer layout: it points at channels and fields the archive really has."""

from __future__ import annotations

import json
import re

import pytest

from service.archive import suggested_layout, write_run_archive
from service.archive.layout import TITLE_KEYS, bundled_layout, panel_topics
from simcore import SimulationResult, presets

from .conftest import EPOCH_NS, read_archive

RUNS = ["stick_slip_run", "no_rop_run"]


def _panels(layout: dict) -> dict[str, dict]:
    return layout["configById"]


def _leaves(node: object) -> list[str]:
    if isinstance(node, str):
        return [node]
    assert isinstance(node, dict)
    return _leaves(node["first"]) + _leaves(node["second"])


def _layout(run: SimulationResult) -> dict:
    return suggested_layout(run.case.string, rop=run.case.formation.rop is not None)


@pytest.fixture(params=RUNS)
def run(request: pytest.FixtureRequest) -> SimulationResult:
    return request.getfixturevalue(request.param)


def test_layout_has_the_requested_panels(stick_slip_run: SimulationResult) -> None:
    layout = _layout(stick_slip_run)
    json.dumps(layout, allow_nan=False)
    panels = _panels(layout)
    assert sorted(_leaves(layout["layout"])) == sorted(panels)
    kinds = sorted(p.split("!")[0] for p in panels)
    assert kinds == ["3D", "Plot", "Plot", "Plot", "RosOut"]
    speed = [p["value"] for p in panels["Plot!speed"]["paths"]]
    assert speed == ["/string.speed_rad_s[0]", "/string.speed_rad_s[3]"]  # drive, bit
    torque = [p["value"] for p in panels["Plot!torque"]["paths"]]
    assert torque == [
        "/string.link_torque_nm[2]",  # the last link's: the torque into the bit
        "/string.contact.resisting_torque_nm",
        "/string.contact.static_limit_nm",
    ]
    assert panels["3D!string"]["followTf"] == "well"
    assert panels["3D!string"]["topics"]["/scene"]["visible"] is True
    assert panels["3D!string"]["scene"]["transforms"]["enablePreloading"] is True
    assert panels["RosOut!events"]["topicToRender"] == "/events"


def test_every_panel_is_titled_in_the_viewers_own_key_and_legends_sit_above() -> None:
    for panel_id, config in _panels(suggested_layout(presets.wang2023())).items():
        assert "lichtblickPanelTitle" in TITLE_KEYS
        titles = {config[k] for k in TITLE_KEYS}
        assert len(titles) == 1 and titles != {""}, panel_id
        if panel_id.startswith("Plot!"):
            assert config["legendDisplay"] == "top", panel_id  # floating covers the data


def test_no_rop_plot_without_an_rop_model(no_rop_run: SimulationResult) -> None:
    layout = _layout(no_rop_run)
    assert "Plot!rop" not in _panels(layout)
    assert sorted(_leaves(layout["layout"])) == sorted(_panels(layout))
    assert panel_topics(layout) == {"/string", "/scene", "/events"}
    paths = [p["value"] for c in _panels(layout).values() for p in c.get("paths", [])]
    assert not [p for p in paths if "rop" in p]


def test_every_plotted_path_exists_in_the_archive(run: SimulationResult) -> None:
    archive = read_archive(write_run_archive(run, run_id="l", epoch_ns=EPOCH_NS) or b"")
    layout = _layout(run)
    assert panel_topics(layout) - {"/events"} <= set(archive.schemas)
    first = archive.decoded("/string")[0]
    for panel_id, config in _panels(layout).items():
        for path in config.get("paths", []):
            topic, fields = path["value"].split(".", 1)
            assert topic in archive.schemas, f"{panel_id}: no channel {topic}"
            schema, value = archive.schemas[topic], first
            # a message path: fields joined by '.', an array element as [index]
            for part in re.findall(r"(\w+)(?:\[(\d+)\])?", fields):
                name, index = part
                assert name in schema["properties"], f"{panel_id}: {path['value']}: no {name}"
                schema, value = schema["properties"][name], value[name]
                if index:
                    schema, value = schema["items"], value[int(index)]
            assert schema["type"] == "number" and isinstance(value, int | float), path


class _Deep:
    """A geometry string's shape: element centres in metres (simcore.from_geometry)."""

    def element_names(self) -> tuple[str, ...]:
        return ("drive", "pipe_1", "pipe_2", "collar_1", "bit")

    def element_depths_m(self) -> tuple[float, ...]:
        return (0.0, 700.0, 2100.0, 2900.0, 3000.0)


def test_the_camera_fits_the_strings_depth_scale() -> None:
    normalized = _panels(suggested_layout(presets.wang2023()))["3D!string"]["cameraState"]
    metres = _panels(suggested_layout(_Deep()))["3D!string"]["cameraState"]
    depth = 3000.0
    assert normalized["distance"] == pytest.approx(1.9)
    assert metres["distance"] == pytest.approx(1.9 * depth)
    assert metres["targetOffset"] == [0, 0, pytest.approx(-0.5 * depth)]


def test_plots_list_only_the_series_they_show() -> None:
    # a top legend lists every path: hidden ones would only take the plot's room
    for string in (presets.wang2023(), _Deep()):
        for panel_id, config in _panels(suggested_layout(string)).items():
            assert all(p["enabled"] for p in config.get("paths", [])), panel_id


def test_bundled_layout_is_the_generated_one() -> None:
    # the paper's string on its base-case formation, which has no ROP model
    assert presets.wang2023_base().rop is None
    assert bundled_layout() == suggested_layout(presets.wang2023(), rop=False)


class _Short:
    def element_names(self) -> tuple[str, ...]:
        return ("bit",)

    def element_depths_m(self) -> tuple[float, ...]:
        return (0.0,)


def test_too_few_elements_is_refused() -> None:
    with pytest.raises(ValueError, match="at least 2"):
        suggested_layout(_Short())
