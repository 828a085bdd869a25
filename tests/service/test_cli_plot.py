"""``stickslip optimise --plot FILE``: the map of what the command printed, as SVG or PNG."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from service.cli import main
from service.plots import REGIME_COLOURS
from tests.service.plots.map_svg import MapSvg

ARGS = ["optimise", "--formation", "soft", "--torque-knm", "3.0:4.5:0.75", "--wob-kn", "93:72:21",
        "--duration", "60", "--json"]  # fmt: skip


def test_plot_svg_shows_the_printed_cells(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "soft.svg"
    assert main([*ARGS, "--plot", str(out)]) == 0
    printed = json.loads(capsys.readouterr().out)
    svg = MapSvg.parse(out.read_bytes())
    cells = svg.cells()
    assert len(cells) == len(printed["cells"]) == 6
    for i, c in enumerate(printed["cells"]):
        regime = (
            c["regime"] if c["regime"] != "smooth" else ("smooth" if c["robust"] else "bistable")
        )
        assert cells[i].fill == REGIME_COLOURS[regime]
    assert "drive torque [kN m]" in svg.texts()


def test_plot_png(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "soft.png"
    assert main([*ARGS, "--plot", str(out)]) == 0
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


@pytest.mark.parametrize("name", ["soft.pdf", "missing/soft.svg"])
def test_bad_plot_path_is_refused_before_any_run(tmp_path: Path, capsys, name: str) -> None:
    assert main([*ARGS, "--plot", str(tmp_path / name)]) == 2
    err = capsys.readouterr()
    assert "--plot" in err.err and err.out == ""  # nothing ran, nothing printed
