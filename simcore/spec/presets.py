"""Named strings and formations. Each cites its source.

Strings
    ``wang2023``: the 4-element chain of Wang, Chen, Wu, Li and Liu, "Stick-Slip
    Characteristics of Drill Strings and the Related Drilling Parameters Optimization",
    Processes 2023, 11, 2783, Table 1, whose values come from Navarro-Lopez and Cortes,
    J. Sound Vib. 307 (2007). The paper prints the damping units as N m/rad; they are
    N m s/rad. Bit radius 0.155 m (a 12 1/4-inch bit; Navarro-Lopez uses 0.155575 m).

    ``wang2023_case_study``: the same chain with an 8 1/2-inch bit, R_b = 0.10795 m.
    The paper does not state the bit of its case study (Section 4); this radius is
    *inferred*: it is the one for which Table 1's string reproduces the paper's ROP values.

    ``wang2023_case_study_light``: the case-study string with its three link dampers at
    :data:`LIGHT_LINK_DAMPING_FACTOR` (11 %) of Table 1's. Not a documented string: the one
    damping that reproduces the paper's Figures 13-15 (the unoptimised stick-slip peaks within
    3 %, the bit's peak after the change within 7 %, the same steady states and choices), where
    Table 1's own damping gives peaks 27 % lower and a change that ends stick-slip within 2 s.
    The evidence is in docs/validation.md ("The paper's case study"); Table 1's string stays
    the default.

    ``field_5in_8half``: a field string of drill pipe, heavy-weight pipe and collars for an
    8 1/2-inch hole, sized from the API tables (:mod:`simcore.spec.field_string`).

Formations
    ``wang2023_base``: Table 1's friction (mu_c 0.5, mu_s 0.8, gamma 0.9 s/rad), no ROP model.
    ``soft``, ``medium_hard``, ``hard``: the case-study formations of the paper's Section 4
    and Table 2 (friction and eq. 6 coefficients). The paper gives no Stribeck constant for
    them; Table 1's 0.9 s/rad is used.

See docs/model.md section 7.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace

from ..errors import ParameterError
from .case import SimulationCase
from .drillstring import Bit, DrillString
from .drive import ConstantTorqueDrive
from .field_string import field_5in_8half
from .formation import Formation, RopParameters
from .grid import Grid, stepped

BASE_TORQUE_NM = 9400.0
BASE_WOB_N = 97_347.0
BASE_DURATION_S = 100.0
CASE_STUDY_BIT_RADIUS_M = 0.10795


def wang2023() -> DrillString:
    """Table 1 of Wang et al. (2023), from Navarro-Lopez and Cortes (2007)."""
    return DrillString.from_lumped(
        drive_inertia_kg_m2=930.0,
        pipe_inertia_kg_m2=[2782.25],
        collar_inertia_kg_m2=[750.0],
        bit_inertia_kg_m2=471.97,
        stiffness_nm_per_rad=[698.06, 1080.0, 907.48],
        damping_nms_per_rad=[139.61, 190.0, 181.49],
        drive_damping_nms_per_rad=425.0,
        bit=Bit(radius_m=0.155, damping_nms_per_rad=50.0),
        name="wang2023",
    )


def wang2023_case_study() -> DrillString:
    """Table 1's chain with an 8 1/2-inch bit (R_b = 0.10795 m, inferred; see module doc)."""
    return wang2023().with_bit(
        Bit(radius_m=CASE_STUDY_BIT_RADIUS_M, damping_nms_per_rad=50.0), "wang2023_case_study"
    )


# The link damping, as a fraction of Table 1's, at which the case-study string reproduces the
# paper's time histories (Figs. 13-15): docs/validation.md, "The paper's case study".
LIGHT_LINK_DAMPING_FACTOR = 0.11


def wang2023_case_study_light() -> DrillString:
    """The case-study string with :data:`LIGHT_LINK_DAMPING_FACTOR` of Table 1's link damping."""
    s = wang2023_case_study()
    return replace(
        s,
        damping_nms_per_rad=tuple(LIGHT_LINK_DAMPING_FACTOR * c for c in s.damping_nms_per_rad),
        name="wang2023_case_study_light",
    )


def wang2023_base() -> Formation:
    """Table 1's bit-rock friction; the base case has no ROP coefficients."""
    return Formation("wang2023_base", mu_c=0.5, mu_s=0.8, stribeck_gamma_s_per_rad=0.9)


def _case_study(
    name: str, mu_c: float, mu_s: float, m_kn: float, c2: float, h: float, k_r: float
) -> Formation:
    rop = RopParameters(
        drillability_k_r=k_r,
        threshold_wob_kn=m_kn,
        rotary_exponent=0.68,
        tooth_wear_coefficient=c2,
        tooth_wear=h,
        pressure_coefficient=1.0,
        hydraulics_coefficient=1.0,
    )
    return Formation(name, mu_c=mu_c, mu_s=mu_s, stribeck_gamma_s_per_rad=0.9, rop=rop)


def soft() -> Formation:
    """Mudstone, sandstone, pebbled sandstone (drillability 4.19): Wang et al. 2023, Table 2."""
    return _case_study("soft", 0.15, 0.4, 10.0, 3.26, 0.7, 0.0038)


def medium_hard() -> Formation:
    """Siliceous limestone (drillability 7): Wang et al. 2023, Table 2."""
    return _case_study("medium_hard", 0.35, 0.6, 20.0, 3.82, 0.75, 0.0020)


def hard() -> Formation:
    """Quartzite (drillability 11): Wang et al. 2023, Table 2."""
    return _case_study("hard", 0.45, 0.7, 30.0, 4.68, 0.8, 0.0008)


STRINGS: dict[str, Callable[[], DrillString]] = {
    "field_5in_8half": field_5in_8half,
    "wang2023": wang2023,
    "wang2023_case_study": wang2023_case_study,
    "wang2023_case_study_light": wang2023_case_study_light,
}
FORMATIONS: dict[str, Callable[[], Formation]] = {
    "wang2023_base": wang2023_base,
    "soft": soft,
    "medium_hard": medium_hard,
    "hard": hard,
}
CASE_STUDY_FORMATIONS = ("soft", "medium_hard", "hard")


def string_preset(name: str) -> DrillString:
    try:
        return STRINGS[name]()
    except KeyError:
        raise ParameterError("preset", name, f"one of {sorted(STRINGS)}") from None


def formation_preset(name: str) -> Formation:
    try:
        return FORMATIONS[name]()
    except KeyError:
        raise ParameterError("formation", name, f"one of {sorted(FORMATIONS)}") from None


def default_string_for(formation: str | None) -> str:
    """A formation given without a string uses the case-study string (docs/model.md section 7)."""
    return "wang2023" if formation in (None, "wang2023_base") else "wang2023_case_study"


def base_case(
    *,
    torque_nm: float = BASE_TORQUE_NM,
    wob_n: float = BASE_WOB_N,
    duration_s: float = BASE_DURATION_S,
) -> SimulationCase:
    """The paper's base case: Table 1's string and friction, a constant drive torque of
    9.4 kN m and W = 97.347 kN from rest (Wang et al. 2023, Section 3, Figs. 3-5)."""
    return SimulationCase(
        string=wang2023(),
        formation=wang2023_base(),
        drive=ConstantTorqueDrive(torque_nm),
        wob_n=wob_n,
        duration_s=duration_s,
    )


CASE_STUDY_DURATION_S = 300.0  # the paper reports 105-125 s of transient before a cell settles


@dataclass(frozen=True)
class PaperOptimum:
    """What Wang et al. (2023), Section 4 and Figs. 13-15, report for one formation's case study.

    Attributes:
        current: the unoptimised point (torque N m, WOB N), in stick-slip.
        current_bit_speed_peak_rad_s, current_rop_peak_m_per_h: its peaks, read off the
            paper's figures ("about").
        target_rop_m_per_h: the ROP the chosen cell must reach (the paper's rule), as printed.
        target_decimals: the decimals the paper prints it with: its tables compare printed
            values, so a cell meets 0.57 m/h from 0.565 on (:attr:`target_floor_m_per_h`).
        choice: the optimised point (torque N m, WOB N).
        steady_bit_speed_rad_s, steady_rop_m_per_h: the optimised steady state.
        transient_s: how long stick-slip goes on after the change, in the paper's figures.
        transient_bit_speed_peak_rad_s, transient_rop_peak_m_per_h: how fast the bit and the
            ROP get in that transient.
        rop_gain_pct: the paper's gain, steady optimised ROP over the unoptimised ROP peak.
    """

    current: tuple[float, float]
    current_bit_speed_peak_rad_s: float
    current_rop_peak_m_per_h: float
    target_rop_m_per_h: float
    target_decimals: int
    choice: tuple[float, float]
    steady_bit_speed_rad_s: float
    steady_rop_m_per_h: float
    transient_s: float
    transient_bit_speed_peak_rad_s: float
    transient_rop_peak_m_per_h: float
    rop_gain_pct: float

    @property
    def target_floor_m_per_h(self) -> float:
        """The least ROP that prints as the target: half a unit of its last digit below it."""
        return self.target_rop_m_per_h - 0.5 * 10.0**-self.target_decimals


# Wang et al. 2023, Section 4 (Figs. 13-15 and the text around them), per formation.
PAPER_OPTIMA: dict[str, PaperOptimum] = {
    "soft": PaperOptimum(
        (3000.0, 93e3), 4.8, 1.3, 1.40, 2, (4200.0, 93e3), 5.6, 1.45, 125.0, 8.4, 1.9, 11.5
    ),
    "medium_hard": PaperOptimum(
        (5000.0, 93e3), 4.9, 0.51, 0.57, 2, (6200.0, 93e3), 5.6, 0.57, 110.0, 8.2, 0.74, 13.7
    ),
    "hard": PaperOptimum(
        (6000.0, 93e3), 4.8, 0.14, 0.159, 3, (7200.0, 93e3), 5.6, 0.16, 105.0, 8.3, 0.21, 14.3
    ),
}


@dataclass(frozen=True)
class CaseStudy:
    """One formation of the paper's case study: the template case, its grid and what the
    paper reports for it (``paper``)."""

    name: str
    template: SimulationCase
    grid: Grid
    paper: PaperOptimum


def case_study(string: DrillString | None = None) -> tuple[CaseStudy, ...]:
    """The paper's three formation grids (Wang et al. 2023, Section 4; docs/model.md section 7).

    String ``wang2023_case_study`` (8 1/2-inch bit, inferred), constant-torque drive, from
    rest, 300 s per cell:

    * soft: torque 3.0 to 4.5 kN m step 0.3, WOB 93 down to 58 kN step 7;
    * medium-hard: torque 5.0 to 6.5 kN m step 0.3, WOB 93 down to 73 kN step 4;
    * hard: torque 6.0 to 7.5 kN m step 0.3, WOB 93 down to 73 kN step 4.

    The template's torque and WOB are the grid's first point (each cell replaces them).
    ``string`` replaces the case-study string (``wang2023_case_study_light`` reproduces the
    paper's time histories; docs/validation.md).
    """
    string = string if string is not None else wang2023_case_study()
    grids = (
        (soft(), stepped(3000.0, 4500.0, 300.0), stepped(93e3, 58e3, 7e3)),
        (medium_hard(), stepped(5000.0, 6500.0, 300.0), stepped(93e3, 73e3, 4e3)),
        (hard(), stepped(6000.0, 7500.0, 300.0), stepped(93e3, 73e3, 4e3)),
    )
    return tuple(
        CaseStudy(
            name=f.name,
            template=SimulationCase(
                string, f, ConstantTorqueDrive(t[0]), w[0], CASE_STUDY_DURATION_S
            ),
            grid=Grid(t, w),
            paper=PAPER_OPTIMA[f.name],
        )
        for f, t, w in grids
    )


def case_study_of(formation: str) -> CaseStudy | None:
    """The case study of a formation preset, or None for a formation the paper did not grid."""
    return next((c for c in case_study() if c.name == formation), None)
