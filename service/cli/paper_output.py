"""``case-study`` text: the paper's choice beside the product's, per formation.

The comparison itself is simcore's (:func:`simcore.studies.paper_compare.compare_with_paper`);
this only lays it out in drillers' units (kN m, kN, rad/s as the paper quotes its speeds, m/h).
"""

from __future__ import annotations

from simcore.studies.paper_compare import PaperComparison
from simcore.studies.selection import Recommendation
from simcore.units import n_to_kn, nm_to_knm


def _point(r: Recommendation | None) -> str:
    if r is None:
        return "none"
    return f"{nm_to_knm(r.value):g} kN m, {n_to_kn(r.wob_n):g} kN"


def _num(v: float | None, fmt: str) -> str:
    return "-" if v is None else format(v, fmt)


def _pct(v: float | None) -> str:
    return "-" if v is None else f"{v:+.1f} %"


def _of(r: Recommendation | None, field: str) -> float | None:
    """A figure of a recommendation or of its cell, None without one."""
    if r is None:
        return None
    return getattr(r, field) if hasattr(r, field) else getattr(r.cell, field)


def format_comparison(c: PaperComparison) -> str:
    p = c.published
    ruled, mine = c.paper_rule.recommendation, c.product.recommendation
    name = mine.strategy if mine else c.product.strategy
    rows = [
        ("", "paper (published)", "paper's rule, this model", f"product ({name})"),
        (
            "point",
            f"{nm_to_knm(p.choice[0]):g} kN m, {n_to_kn(p.choice[1]):g} kN",
            _point(ruled),
            _point(mine),
        ),
        (
            "steady bit speed",
            f"{p.steady_bit_speed_rad_s:g} rad/s",
            _num(_of(ruled, "bit_speed_mean_rad_s"), ".3g") + " rad/s",
            _num(_of(mine, "bit_speed_mean_rad_s"), ".3g") + " rad/s",
        ),
        (
            "steady ROP",
            f"{p.steady_rop_m_per_h:g} m/h",
            _num(_of(ruled, "rop_mean_m_per_h"), ".3f") + " m/h",
            _num(_of(mine, "rop_mean_m_per_h"), ".3f") + " m/h",
        ),
        (
            "gain vs peak ROP (paper's)",
            f"{p.rop_gain_pct:+.1f} %",
            _pct(_of(ruled, "rop_gain_vs_peak_pct")),
            _pct(_of(mine, "rop_gain_vs_peak_pct")),
        ),
        (
            "gain vs mean ROP (product's)",
            "-",
            _pct(_of(ruled, "rop_gain_vs_mean_pct")),
            _pct(_of(mine, "rop_gain_vs_mean_pct")),
        ),
        (
            "safety margin",
            "none",
            "-" if ruled is None else f"{nm_to_knm(ruled.safety_margin):g} kN m",
            "-" if mine is None else f"{nm_to_knm(mine.safety_margin):g} kN m",
        ),
    ]
    widths = [max(len(r[i]) for r in rows) for i in range(4)]
    lines = [
        f"the paper's choice beside the product's (Wang et al. 2023, Section 4; target ROP {p.target_rop_m_per_h:g} m/h):"
    ]
    lines += [
        "  " + "  ".join(cell.ljust(w) for cell, w in zip(r, widths, strict=True)).rstrip()
        for r in rows
    ]
    lines.append(
        f"  unoptimised {nm_to_knm(p.current[0]):g} kN m, {n_to_kn(p.current[1]):g} kN: bit speed peak "
        f"about {p.current_bit_speed_peak_rad_s:g} rad/s and ROP peak about {p.current_rop_peak_m_per_h:g} m/h "
        f"in the paper; {c.unoptimised_bit_speed_peak_rad_s:.3g} rad/s and "
        f"{_num(c.unoptimised_rop_peak_m_per_h, '.3g')} m/h here (settled window)"
    )
    if ruled is None:
        lines.append(f"  paper's rule: {c.paper_rule.reason}")
    lines += [f"  why: {d}" for d in c.differences] or ["  the two choices agree"]
    return "\n".join(lines)
