"""Text drawn from stored values is drawn as it is, never parsed as math-text.

Names, labels, strategies and reasons reach the map's title, legend and notes; a ``$``
in one made matplotlib parse the rest as TeX math, and ``$\\undefinedmacro{$`` made every
drawing of that map fail (a 500 for good, and the dashboard with it). Each text artist of a
figure gets ``parse_math=False`` (with ``text.usetex`` off): a ``$`` is a dollar sign.
"""

from __future__ import annotations

from matplotlib.figure import Figure
from matplotlib.text import Text


def plain_text(fig: Figure) -> Figure:
    """``fig`` with every text artist it holds drawn as plain text (returned for chaining).

    Tick labels the axes make at draw time from numbers are left to their formatter (its
    ``$\\mathdefault{...}$`` is math-text by design, and holds no stored value)."""
    for text in fig.findobj(Text):
        text.set_usetex(False)
        text.set_parse_math(False)
    return fig
