"""Draw a stick-slip map (SVG or PNG) with matplotlib's object API (no pyplot, no GUI).

The grid is drawn as one rectangle per cell, coloured by regime and labelled with its
time-mean ROP; the bisected boundary is a line through its points; the current point and
the recommendation are marked. In the SVG every cell is the group ``cell-<index>`` (index
in the result's row-major order), the boundary ``boundary``, the marks ``current`` and
``recommendation``: the tests and the dashboard find them by id.

Figures are built with ``matplotlib.figure.Figure`` directly: pyplot keeps global state
and is not thread-safe, and the service renders in its request threads.
"""

from __future__ import annotations

import io
import textwrap
from collections.abc import Sequence

import matplotlib
import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Patch, Rectangle

from .map_data import REGIME_LABELS, REGIMES, WOB_UNIT, MapData
from .plain_text import plain_text

REGIME_COLOURS: dict[str, str] = {
    "stuck": "#4a4a4a",
    "stick_slip": "#d7301f",
    "bistable": "#fdae61",
    "smooth": "#1a9850",
    "failed": "#d9d9d9",
}
_TEXT_ON = {"stuck": "white", "stick_slip": "white", "bistable": "black", "smooth": "white",
            "failed": "black"}  # fmt: skip
BOUNDARY_COLOUR = "#000000"
RECOMMENDATION_COLOUR = "#ffd700"
MEDIA_TYPES: dict[str, str] = {"svg": "image/svg+xml", "png": "image/png"}
PNG_DPI = 100
# Above this many cells a number per cell is unreadable: ROP is drawn as labelled contours.
MAX_LABELLED_CELLS = 400
MAX_TICKS = 12
FIGSIZE_IN = (10.0, 7.0)


def edges(values: Sequence[float]) -> list[float]:
    """Cell edges around sorted grid values: midway between neighbours, the outer cells as
    wide as their inner neighbour's half-gap (a single value gets +-5 %)."""
    v = sorted(values)
    if len(v) == 1:
        half = abs(v[0]) * 0.05 or 0.5
        return [v[0] - half, v[0] + half]
    mids = [(a + b) / 2 for a, b in zip(v, v[1:], strict=False)]
    return [v[0] - (mids[0] - v[0]), *mids, v[-1] + (v[-1] - mids[-1])]


def _span(values: Sequence[float], edge: list[float], value: float) -> tuple[float, float]:
    i = sorted(values).index(value)
    return edge[i], edge[i + 1]


def figure(data: MapData) -> Figure:
    """The map as a matplotlib Figure (not attached to any GUI)."""
    fig = Figure(figsize=FIGSIZE_IN, layout="constrained")
    ax = fig.add_subplot()
    x_edges, y_edges = edges(data.xs), edges(data.wobs_kn)
    edge_width = 1.5 if len(data.cells) <= MAX_LABELLED_CELLS else 0.3
    for i, c in enumerate(data.cells):
        x0, x1 = _span(data.xs, x_edges, c.x)
        y0, y1 = _span(data.wobs_kn, y_edges, c.wob_kn)
        rect = Rectangle((x0, y0), x1 - x0, y1 - y0, facecolor=REGIME_COLOURS[c.regime],
                         edgecolor="white", linewidth=edge_width)  # fmt: skip
        rect.set_gid(f"cell-{i}")
        ax.add_patch(rect)
        if not c.settled:  # an overlay, so that the cell's own fill stays its regime colour
            hatch = Rectangle((x0, y0), x1 - x0, y1 - y0, facecolor="none", edgecolor="black",
                              linewidth=0, hatch="//")  # fmt: skip
            hatch.set_gid(f"unsettled-{i}")
            ax.add_patch(hatch)
        if c.rop_m_per_h is not None and len(data.cells) <= MAX_LABELLED_CELLS:
            # in the upper part of the cell: the marks sit on the operating point, its centre
            ax.text(c.x, y0 + 0.78 * (y1 - y0), f"{c.rop_m_per_h:.3g}", ha="center", va="center",
                    color=_TEXT_ON[c.regime], fontsize=9)  # fmt: skip
    if len(data.cells) > MAX_LABELLED_CELLS:
        _rop_contours(ax, data)
    handles: list[Patch | Line2D] = [
        Patch(facecolor=REGIME_COLOURS[r], label=REGIME_LABELS[r])
        for r in REGIMES
        if r != "failed" or any(c.regime == "failed" for c in data.cells)
    ]
    if any(not c.settled for c in data.cells):
        handles.append(Patch(facecolor="white", edgecolor="black", hatch="//",
                             label="not settled by the end of the run"))  # fmt: skip
    if data.boundary:
        (line,) = ax.plot([m.x for m in data.boundary], [m.wob_kn for m in data.boundary],
                          color=BOUNDARY_COLOUR, linewidth=2.0, marker="o", markersize=5,
                          label=f"boundary ({data.boundary_criterion or 'bisected'})")  # fmt: skip
        line.set_gid("boundary")
        handles.append(line)
    if data.current is not None:
        (cur,) = ax.plot([data.current.x], [data.current.wob_kn], linestyle="none", marker="X",
                         markersize=13, color="white", markeredgecolor="black",
                         markeredgewidth=1.5, label="current point", zorder=4)  # fmt: skip
        cur.set_gid("current")
        handles.append(cur)
    if data.recommendation is not None:
        r = data.recommendation
        rop = "" if r.rop_m_per_h is None else f", ROP {r.rop_m_per_h:.3g} m/h"
        (rec,) = ax.plot([r.x], [r.wob_kn], linestyle="none", marker="*", markersize=22,
                         color=RECOMMENDATION_COLOUR, markeredgecolor="black", markeredgewidth=1.2,
                         zorder=3,
                         label=f"recommended ({r.strategy}): {r.x:.4g} {data.axis.unit},"
                               f" {r.wob_kn:.4g} {WOB_UNIT}{rop}")  # fmt: skip
        rec.set_gid("recommendation")
        handles.append(rec)
    ax.set_xlim(x_edges[0], x_edges[-1])
    ax.set_ylim(y_edges[0], y_edges[-1])
    if len(data.xs) <= MAX_TICKS:  # a tick per grid value while they fit, else matplotlib's
        ax.set_xticks(list(data.xs), [f"{x:.4g}" for x in data.xs])
    if len(data.wobs_kn) <= MAX_TICKS:
        ax.set_yticks(list(data.wobs_kn), [f"{w:.4g}" for w in data.wobs_kn])
    ax.set_xlabel(f"{data.axis.label} [{data.axis.unit}]")
    ax.set_ylabel(f"weight on bit [{WOB_UNIT}]")
    fig.suptitle(data.title, fontsize=12)
    note = "cell values: time-mean ROP [m/h] of the settled state"
    if len(data.cells) > MAX_LABELLED_CELLS:
        note = "contours: time-mean ROP [m/h] of the settled state"
    subtitle = note if data.recommendation else f"{note}; no recommendation: {data.reason}"
    # wrapped at words to the axes' width (about 105 characters at 9 pt), never cut mid-word
    ax.set_title("\n".join(textwrap.wrap(subtitle, 105)), fontsize=9, loc="left")
    fig.legend(handles=handles, loc="outside lower center", ncols=3, fontsize=9, frameon=False)
    return fig


def _rop_contours(ax: Axes, data: MapData) -> None:
    rop = np.full((len(data.wobs_kn), len(data.xs)), np.nan)
    col = {x: i for i, x in enumerate(data.xs)}
    row = {w: j for j, w in enumerate(data.wobs_kn)}
    for c in data.cells:
        if c.rop_m_per_h is not None:
            rop[row[c.wob_kn], col[c.x]] = c.rop_m_per_h
    if np.isfinite(rop).sum() < 4 or np.nanmin(rop) == np.nanmax(rop):
        return
    cs = ax.contour(data.xs, data.wobs_kn, np.ma.masked_invalid(rop), levels=8, colors="black",
                    linewidths=0.8)  # fmt: skip
    cs.set_gid("rop-contours")
    ax.clabel(cs, fmt="%.3g m/h", fontsize=8)


def render_map(data: MapData, fmt: str) -> bytes:
    """The map as ``svg`` or ``png`` bytes.

    Raises:
        ValueError: an unknown format.
    """
    if fmt not in MEDIA_TYPES:
        raise ValueError(f"format must be one of {sorted(MEDIA_TYPES)}, got {fmt!r}")
    # SVGs are deterministic: no date, the same ids for the same map, text kept as text
    with matplotlib.rc_context(
        {"svg.hashsalt": "stickslip-map", "svg.fonttype": "none", "font.size": 10.0,
         "text.usetex": False}
    ):  # fmt: skip
        fig = plain_text(figure(data))
        buf = io.BytesIO()
        metadata = {"Date": None} if fmt == "svg" else {"Software": None}
        fig.savefig(buf, format=fmt, dpi=PNG_DPI, metadata=metadata)
    return buf.getvalue()
