"""The paper's case-study choice beside the product's, on one optimisation (no simulation).

Wang et al. (2023), Section 4, choose an operating point by a rule of their own (the
``paper`` strategy of :mod:`simcore.studies.selection`) and report its gain against the
unoptimised run's ROP peak. The product's default (``min_change`` with the default safety margin,
5 % of the largest torque swept, robust points only) may choose another point. :func:`compare_with_paper` applies
both to the same sweep, robustness checks and boundary, sets them beside what the paper
published (:data:`simcore.spec.presets.PAPER_OPTIMA`) and says, in words, why they differ.
docs/validation.md ("The paper's case study") records the figures and what the model does not
reproduce.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..results.plain import finite_or_none
from ..spec.drive import CONTROL_UNITS
from ..spec.presets import PaperOptimum
from .optimise import OptimisationResult
from .selection import Recommendation, Selection


@dataclass(frozen=True)
class PaperComparison:
    """The paper's rule and the product's strategy on one sweep, and the published figures.

    Attributes:
        formation: the formation's name.
        published: what the paper reports (its point, peaks, steady state, gain).
        paper_rule: the ``paper`` strategy on this sweep, with the paper's ROP target.
        product: the request's own strategy (the product's default: ``min_change``).
        unoptimised_bit_speed_peak_rad_s, unoptimised_rop_peak_m_per_h: the current point's
            peaks over its settled window (the stick-slip cycle, not the start-up).
        differences: why the two choices (or the gains) differ, one sentence each.
    """

    formation: str
    published: PaperOptimum
    paper_rule: Selection
    product: Selection
    unoptimised_bit_speed_peak_rad_s: float
    unoptimised_rop_peak_m_per_h: float | None
    differences: tuple[str, ...]

    def to_dict(self) -> dict[str, object]:
        p = self.published

        def rec(s: Selection) -> dict[str, object] | None:
            return s.recommendation.to_dict() if s.recommendation else None

        return {
            "formation": self.formation,
            "published": {
                "current": {"torque_nm": p.current[0], "wob_n": p.current[1]},
                "current_bit_speed_peak_rad_s": p.current_bit_speed_peak_rad_s,
                "current_rop_peak_m_per_h": p.current_rop_peak_m_per_h,
                "target_rop_m_per_h": p.target_rop_m_per_h,
                "target_rop_floor_m_per_h": p.target_floor_m_per_h,
                "choice": {"torque_nm": p.choice[0], "wob_n": p.choice[1]},
                "steady_bit_speed_rad_s": p.steady_bit_speed_rad_s,
                "steady_rop_m_per_h": p.steady_rop_m_per_h,
                "transient_s": p.transient_s,
                "transient_bit_speed_peak_rad_s": p.transient_bit_speed_peak_rad_s,
                "transient_rop_peak_m_per_h": p.transient_rop_peak_m_per_h,
                "rop_gain_vs_current_peak_pct": p.rop_gain_pct,
            },
            "paper_rule": rec(self.paper_rule),
            "paper_rule_reason": self.paper_rule.reason,
            "product": rec(self.product),
            "product_reason": self.product.reason,
            "unoptimised_bit_speed_peak_rad_s": finite_or_none(
                self.unoptimised_bit_speed_peak_rad_s
            ),
            "unoptimised_rop_peak_m_per_h": finite_or_none(self.unoptimised_rop_peak_m_per_h),
            "differences": list(self.differences),
        }


def compare_with_paper(result: OptimisationResult, published: PaperOptimum) -> PaperComparison:
    """Apply the paper's rule (its ROP target as printed, no margin) beside ``result``'s own
    choice. The target is compared as the paper's tables compare it, on printed values: 0.57
    m/h is met from 0.565 (:attr:`PaperOptimum.target_floor_m_per_h`); the paper's own
    medium-hard choice, 6.2 kN m, is 0.567 m/h here and "0.57" in its table."""
    ruled = result.reselect("paper", target_rop_m_per_h=published.target_floor_m_per_h)
    cur = result.current
    return PaperComparison(
        formation=result.request.template.formation.name,
        published=published,
        paper_rule=ruled,
        product=result.selection,
        unoptimised_bit_speed_peak_rad_s=cur.bit_speed_max_rad_s,
        unoptimised_rop_peak_m_per_h=cur.rop_peak_m_per_h,
        differences=_differences(result, published, ruled),
    )


def _differences(
    result: OptimisationResult, published: PaperOptimum, ruled: Selection
) -> tuple[str, ...]:
    out: list[str] = []
    unit = CONTROL_UNITS[result.sweep.control]
    scale, shown = (1e-3, "kN m") if unit == "N m" else (1.0, unit)
    paper_rec, mine = ruled.recommendation, result.selection.recommendation

    def at(r: Recommendation) -> str:
        return f"{r.value * scale:g} {shown}, {r.wob_n / 1e3:g} kN"

    if paper_rec is None:
        out.append(f"the paper's rule finds no cell on this sweep: {ruled.reason}")
    elif (paper_rec.value, paper_rec.wob_n) != published.choice:
        out.append(
            f"the paper's rule picks {at(paper_rec)} on this sweep, the paper "
            f"{published.choice[0] * scale:g} {shown}, {published.choice[1] / 1e3:g} kN"
        )
    if paper_rec is not None and mine is not None and mine.cell.key != paper_rec.cell.key:
        margin = result.request.margin
        dist = paper_rec.boundary_distance
        if dist is not None and dist < margin:
            out.append(
                f"{at(paper_rec)} is only {dist * scale:.3g} {shown} above the {result.boundary.criterion}"
                f" boundary at its WOB, inside the product's safety margin of {margin * scale:g}"
                f" {shown}: a point that close slips back into stick-slip when"
                " the formation or the set point drifts"
            )
        if mine.wob_n != paper_rec.wob_n:
            out.append(
                f"the product's {mine.strategy} may change the WOB as well as the torque: "
                f"{at(mine)} is the eligible cell nearest the current point in grid steps "
                f"({mine.distance_grid_steps:.2f}); the paper keeps the WOB"
            )
        target = result.request.target_rop_m_per_h
        cur_rop = result.current.rop_mean_m_per_h
        if target is None and cur_rop is not None and cur_rop < published.target_rop_m_per_h:
            out.append(
                f"the product's ROP target is the current time-mean ROP ({cur_rop:.3g} m/h), "
                f"the paper's {published.target_rop_m_per_h:g} m/h"
            )
    peak = result.current.rop_peak_m_per_h
    if peak is not None and abs(peak - published.current_rop_peak_m_per_h) > 0.05 * peak:
        out.append(
            f"the gain against the peak differs because the unoptimised run's ROP peak does: "
            f"{peak:.3g} m/h over this model's settled stick-slip cycle, about "
            f"{published.current_rop_peak_m_per_h:g} m/h in the paper's figure "
            "(docs/validation.md, 'The paper's case study')"
        )
    return tuple(out)
