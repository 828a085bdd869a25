"""The map drawn from a real optimisation, read back from its SVG and PNG: one cell per grid
point coloured by regime, the boundary through the bisected points between the right
cells, the current point and the recommendation on their cells, units and title."""

from __future__ import annotations

import math

import pytest

import simcore
from service.plots import REGIME_COLOURS, map_data, render_map
from service.plots.stickslip_map import PNG_DPI
from tests.service.plots.map_svg import MapSvg, png_fill, scale, ticks


def expected_regime(cell: dict) -> str:
    # the map's classes, stated here independently of the code under test
    if cell["regime"] == "smooth":
        return {True: "smooth", False: "bistable"}[cell["robust"]]
    return cell["regime"]


@pytest.fixture(scope="module")
def drawn(small_result: dict) -> tuple[MapSvg, bytes]:
    data = map_data(small_result)
    return MapSvg.parse(render_map(data, "svg")), render_map(data, "png")


def test_one_cell_per_grid_point_coloured_by_regime(small_result: dict, drawn) -> None:
    svg, png = drawn
    cells = svg.cells()
    assert sorted(cells) == list(range(len(small_result["cells"]))) and len(cells) == 6
    regimes = [expected_regime(c) for c in small_result["cells"]]
    assert {"stick_slip", "bistable", "smooth"} <= set(regimes)  # the test can tell them apart
    for i, regime in enumerate(regimes):
        assert cells[i].fill == REGIME_COLOURS[regime], (i, regime)
        assert png_fill(png, cells[i], PNG_DPI / 72.0) == REGIME_COLOURS[regime], (i, regime)


def test_cells_sit_where_their_torque_and_wob_are(small_result: dict, drawn) -> None:
    cells = drawn[0].cells()
    by_point = {(c["torque_nm"], c["wob_n"]): cells[i] for i, c in enumerate(small_result["cells"])}
    torques = sorted({t for t, _ in by_point})
    wobs = sorted({w for _, w in by_point})
    for w in wobs:  # left to right with the torque, no overlap
        row = [by_point[(t, w)] for t in torques]
        assert all(a.x1 <= b.x0 + 1e-6 for a, b in zip(row, row[1:], strict=False))
    for t in torques:  # a higher WOB is drawn higher up (smaller SVG y)
        col = [by_point[(t, w)] for w in wobs]
        assert all(a.y0 >= b.y1 - 1e-6 for a, b in zip(col, col[1:], strict=False))


def test_boundary_passes_between_the_cells_it_separates(small_result: dict, drawn) -> None:
    svg = drawn[0]
    cells = svg.cells()
    x_of, y_of = scale(ticks(svg, "x")), scale(ticks(svg, "y"))  # kN m and kN -> pt
    bisected = [p for p in small_result["boundary"] if p["status"] == "bisected"]
    assert bisected, "the small grid has a boundary inside it"
    vertices = svg.line("boundary")
    assert len(vertices) == len(bisected) == len(svg.marks("boundary"))
    for p, (x, y) in zip(sorted(bisected, key=lambda p: p["wob_n"]), vertices, strict=True):
        assert math.isclose(x, x_of(p["torque_nm"] / 1000), abs_tol=0.01)
        assert math.isclose(y, y_of(p["wob_n"] / 1000), abs_tol=0.01)
        row = sorted(
            ((c["torque_nm"], cells[i], c) for i, c in enumerate(small_result["cells"])
             if c["wob_n"] == p["wob_n"]), key=lambda r: r[0],
        )  # fmt: skip
        # between the last cell that is not robustly smooth and the next one up
        k = max(j for j, (_, _, c) in enumerate(row) if c["robust"] is not True)
        assert row[k][0] <= p["torque_nm"] <= row[k + 1][0]
        assert row[k][1].x0 < x < row[k + 1][1].x1 and row[k][1].y0 < y < row[k][1].y1


def test_current_point_and_recommendation_are_marked_on_their_cells(small_result, drawn) -> None:
    svg = drawn[0]
    cells = svg.cells()
    x_of, y_of = scale(ticks(svg, "x")), scale(ticks(svg, "y"))
    rec = small_result["recommendation"]
    assert rec is not None
    for gid, point in (("recommendation", rec), ("current", rec["current"])):
        (mark,) = svg.marks(gid)
        at = (x_of(point["torque_nm"] / 1000), y_of(point["wob_n"] / 1000))
        assert math.dist(mark, at) < 0.05, (gid, mark, at)
        (i,) = [i for i, c in enumerate(small_result["cells"])
                if (c["torque_nm"], c["wob_n"]) == (point["torque_nm"], point["wob_n"])]  # fmt: skip
        assert cells[i].holds(*mark)


def test_units_legend_and_title(drawn) -> None:
    text = drawn[0].texts()
    assert "drive torque [kN m]" in text and "weight on bit [kN]" in text
    assert f"formation soft, string wang2023_case_study ({simcore.MODEL_VERSION})" in text
    for label in ("stuck", "stick-slip", "bistable", "smooth", "boundary (robust)",
                  "current point", "recommended (min_change)"):  # fmt: skip
        assert label in text
    for tick in ("3", "3.9", "4.5", "72", "93"):  # kN m and kN, not N m and N
        assert f">{tick}<" in drawn[0].xml()


def test_speed_maps_are_in_revolutions_per_minute(small_result: dict) -> None:
    # the same grid as if it were set speeds [rad/s]: the axis must read r/min
    def as_speed(d: dict) -> dict:
        out = {k: v for k, v in d.items() if k != "torque_nm"}
        out["speed_rad_s"] = d["torque_nm"] / 1000.0
        return out

    provenance = {k: v for k, v in small_result["provenance"].items() if k != "grid"}
    speed = {"control": "speed", "cells": [as_speed(c) for c in small_result["cells"]],
             "boundary": [], "recommendation": None, "provenance": provenance}  # fmt: skip
    data = map_data(speed)
    assert data.axis.unit == "r/min"
    assert data.xs == pytest.approx([v * 60 / (2 * math.pi) for v in (3.0, 3.9, 4.5)])
    svg = MapSvg.parse(render_map(data, "svg"))
    assert "drive set speed [r/min]" in svg.texts() and len(svg.cells()) == 6


def test_unknown_format_is_refused(small_result: dict) -> None:
    with pytest.raises(ValueError, match="format must be one of"):
        render_map(map_data(small_result), "pdf")


def test_large_grids_draw_rop_as_contours(small_result: dict) -> None:
    # 30 x 20 cells: too many for a number in each; ROP rises with torque and WOB
    cells = [{"torque_nm": 3000.0 + 50 * i, "wob_n": 93000.0 - 1500 * j, "status": "success",
              "regime": "smooth", "robust": True, "rop_mean_m_per_h": 0.5 + 0.1 * i + 0.05 * j}
             for j in range(20) for i in range(30)]  # fmt: skip
    big = {**small_result, "cells": cells, "boundary": [], "recommendation": None}
    svg = MapSvg.parse(render_map(map_data(big), "svg"))
    assert len(svg.cells()) == 600
    assert svg.group("rop-contours") is not None and "m/h" in svg.texts()
    assert "0.5 " not in svg.texts() and ">0.5<" not in svg.xml()  # no per-cell labels


@pytest.mark.parametrize("name", ["$\\undefinedmacro{$", "$x$ and $", "a$b", "\\$\\frac{1}{0}$"])
def test_a_stored_name_is_drawn_as_it_is(small_result: dict, name: str) -> None:
    """No stored value is parsed as math-text: ``$\\undefinedmacro{$`` as a string name made
    every drawing of the map fail (a 500 for that job for good)."""
    from dataclasses import replace

    data = replace(map_data(small_result), string=name, reason=name)
    svg = render_map(data, "svg").decode()
    assert f"string {name}" in svg.replace("&amp;", "&").replace("&lt;", "<")
    assert render_map(data, "png")[:8] == b"\x89PNG\r\n\x1a\n"
