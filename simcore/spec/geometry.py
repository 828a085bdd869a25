"""A drill string from its geometry, the way an engineer knows it.

Each section (drill pipe, drill collars) is a uniform hollow shaft of length ``L``,
outer and inner diameters ``D`` and ``d``, shear modulus ``G`` and density ``rho``. Its
polar second moment of area is ``I_p = pi (D^4 - d^4) / 32`` and a piece of length ``l``
has torsional stiffness ``G I_p / l`` and rotary inertia ``rho I_p l`` (the elementary
theory of the twisting of circular shafts; e.g. Timoshenko and Gere, *Mechanics of
Materials*, ch. 3).

Discretisation (finite-volume lumping): a section split into ``e`` equal elements puts
each element's whole inertia at its centre. Neighbouring centres are joined by the two
half-elements between them in series, the drive (at the top, depth 0) is joined to the
first centre by a half-element, and the bit (at the bottom) to the last centre by a
half-element. The drive and the bit carry their own inertias (rotary table or top drive;
bit and bit sub). As ``e`` grows, the chain converges to the continuous shaft (for a
uniform shaft fixed at the top and free at the bottom, to the first natural frequency
``f_1 = sqrt(G / rho) / (4 L)``; tested).

Any number of sections (:func:`from_sections`): between two sections the two half
elements at the joint are in series. A section's ``extra_inertia_kg_m2`` (tool joints,
tools) is shared by its elements.

Damping (:mod:`simcore.spec.damping`): by default stiffness-proportional, ``c_i = beta k_i`` on
every link. The paper's Table 1 (Navarro-Lopez and Cortes 2007) has ``c/k = 0.200, 0.176,
0.200`` on its three links, so ``beta = 0.2 s`` reproduces its damping. A refined field
string is better damped per unit length (``distributed``) or by modal ratios (``modal``).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..errors import ParameterError, check_range
from .bounds import MAX_ELEMENTS, check
from .damping import Damping, StiffnessProportional
from .drillstring import Bit, DrillString

STEEL_SHEAR_MODULUS_PA = 79.3e9
STEEL_DENSITY_KG_M3 = 7850.0
TABLE1_DAMPING_PER_STIFFNESS_S = 0.2


@dataclass(frozen=True)
class Section:
    """A uniform hollow section of the string. SI units throughout.

    ``extra_inertia_kg_m2`` is the rotary inertia the plain tube lacks (tool joints, a
    tool's housing), shared equally by the section's elements; ``wall_damping_nms_per_rad_per_m``
    is this section's own ``d`` for the ``distributed`` damping rule (None: the rule's).
    """

    length_m: float
    outer_diameter_m: float
    inner_diameter_m: float
    n_elements: int
    shear_modulus_pa: float = STEEL_SHEAR_MODULUS_PA
    density_kg_m3: float = STEEL_DENSITY_KG_M3
    label: str = "section"
    extra_inertia_kg_m2: float = 0.0
    wall_damping_nms_per_rad_per_m: float | None = None

    def __post_init__(self) -> None:
        p = self.label
        check("section.length_m", self.length_m, as_field=f"{p}.length_m")
        check("section.outer_diameter_m", self.outer_diameter_m, as_field=f"{p}.outer_diameter_m")
        d = check(
            "section.inner_diameter_m", self.inner_diameter_m, as_field=f"{p}.inner_diameter_m"
        )
        if d >= self.outer_diameter_m:
            raise ParameterError(
                f"{p}.inner_diameter_m", d, f"< outer_diameter_m = {self.outer_diameter_m:g}", "m"
            )
        check("section.shear_modulus_pa", self.shear_modulus_pa, as_field=f"{p}.shear_modulus_pa")
        check("section.density_kg_m3", self.density_kg_m3, as_field=f"{p}.density_kg_m3")
        if int(self.n_elements) != self.n_elements or not 1 <= self.n_elements <= MAX_ELEMENTS:
            raise ParameterError(
                f"{p}.n_elements", self.n_elements, f"an integer in [1, {MAX_ELEMENTS}]"
            )
        check_range(f"{p}.extra_inertia_kg_m2", self.extra_inertia_kg_m2, 0.0, 1e8, "kg m^2")
        # Each bound alone holds, yet pi (D^4 - d^4) / 32 of a hair-thin tube underflows to 0
        # (D = 1e-100 m): a section without stiffness would divide by zero in from_sections
        half = self.stiffness_of(0.5 * self.element_length_m)
        if not (math.isfinite(half) and half > 0.0):
            raise ParameterError(
                f"{p}.outer_diameter_m", self.outer_diameter_m,
                "a tube with a torsional stiffness G I_p / l > 0 (I_p = pi (D^4 - d^4) / 32 is"
                f" {self.polar_moment_m4:g} m^4 here)",
            )  # fmt: skip
        if self.wall_damping_nms_per_rad_per_m is not None:
            check_range(
                f"{p}.wall_damping_nms_per_rad_per_m",
                self.wall_damping_nms_per_rad_per_m,
                0.0,
                1e4,
                "N m s/rad/m",
            )

    @classmethod
    def of_element_length(
        cls, *, length_m: float, element_length_m: float, **fields: Any
    ) -> Section:
        """The section cut into the fewest equal elements no longer than ``element_length_m``."""
        label = str(fields.get("label", "section"))
        check_range(f"{label}.element_length_m", element_length_m, 0.0, 20_000.0, "m", lo_open=True)
        length = check_range(f"{label}.length_m", length_m, 0.0, 20_000.0, "m", lo_open=True)
        ratio = length / element_length_m * (1.0 - 1e-12)
        if not ratio <= MAX_ELEMENTS:  # 5e-324 m overflowed to inf: ceil() raised
            raise ParameterError(
                f"{label}.element_length_m", element_length_m,
                f">= {length / MAX_ELEMENTS:g} m (the section's length in at most"
                f" {MAX_ELEMENTS} elements)",
            )  # fmt: skip
        count = max(1, math.ceil(ratio))
        return cls(length_m=length, n_elements=count, **fields)

    @property
    def polar_moment_m4(self) -> float:
        return math.pi * (self.outer_diameter_m**4 - self.inner_diameter_m**4) / 32.0

    @property
    def element_length_m(self) -> float:
        return self.length_m / self.n_elements

    @property
    def element_inertia_kg_m2(self) -> float:
        return (
            self.density_kg_m3 * self.polar_moment_m4 * self.element_length_m
            + self.extra_inertia_kg_m2 / self.n_elements
        )

    def stiffness_of(self, length_m: float) -> float:
        """Torsional stiffness ``G I_p / l`` of a piece of this section."""
        return self.shear_modulus_pa * self.polar_moment_m4 / length_m


def from_sections(
    *,
    sections: Sequence[Section],
    drive_inertia_kg_m2: float,
    bit_inertia_kg_m2: float,
    bit: Bit,
    drive_damping_nms_per_rad: float,
    damping: Damping | None = None,
    name: str = "geometry",
    section_names: bool = True,
) -> DrillString:
    """Lump any number of sections, top to bottom, into a :class:`DrillString`.

    Args:
        sections: the sections from the drive down to the bit (at least one; a single
            section needs two elements). Labels must differ: elements are named after them
            (``drill_pipe_1`` ...).
        drive_inertia_kg_m2, bit_inertia_kg_m2: inertias of the drive and the bit, > 0.
        bit: bit radius and viscous coefficient.
        drive_damping_nms_per_rad: ``c_r``.
        damping: the rule (:mod:`simcore.spec.damping`); default ``c = 0.2 s * k``.
        section_names: name elements after their sections (else ``pipe_i``/``collar_i``,
            the last section being the collars).

    Returns:
        The chain, with element depths; the last section's elements count as its
        ``n_collar``, the others' as ``n_pipe``.

    Raises:
        ParameterError: a geometric or material value out of its bound, or too many elements.
    """
    rule = damping if damping is not None else StiffnessProportional()
    secs = list(sections)
    if not secs:
        raise ParameterError("string.geometry.sections", secs, "at least one section")
    labels = [s.label for s in secs]
    if section_names and len(set(labels)) != len(labels):
        raise ParameterError("string.geometry.sections.label", labels, "distinct labels")
    interior = sum(s.n_elements for s in secs)
    if interior + 2 > MAX_ELEMENTS:
        raise ParameterError("string.n_elements", interior + 2, f"<= {MAX_ELEMENTS}")
    if interior < 2:
        raise ParameterError(
            f"{secs[0].label}.n_elements", secs[0].n_elements, ">= 2 for a one-section string"
        )
    inertia = [drive_inertia_kg_m2]
    stiffness: list[float] = []
    depth = [0.0]
    length = [0.0]
    own = [math.nan]
    names: list[str] = []
    top = 0.0
    upper_half = math.inf  # compliance of the half element above the next centre: none yet
    for sec in secs:
        le = sec.element_length_m
        half = 1.0 / sec.stiffness_of(le / 2.0)
        for i in range(sec.n_elements):
            # drive to first centre: one half element; between centres: two halves in series
            stiffness.append(1.0 / (half + (0.0 if math.isinf(upper_half) else upper_half)))
            upper_half = half
            inertia.append(sec.element_inertia_kg_m2)
            depth.append(top + (i + 0.5) * le)
            length.append(le)
            wall = sec.wall_damping_nms_per_rad_per_m
            own.append(math.nan if wall is None else wall)
            names.append(f"{sec.label}_{i + 1}")
        top += sec.length_m
    stiffness.append(1.0 / upper_half)
    inertia.append(bit_inertia_kg_m2)
    depth.append(top)
    length.append(0.0)
    own.append(math.nan)
    j, k = np.asarray(inertia, dtype=float), np.asarray(stiffness, dtype=float)
    c, wall_d, described = rule.apply(j, k, np.asarray(length), np.asarray(own))
    n_collar = secs[-1].n_elements if len(secs) > 1 else 1
    return DrillString(
        inertia_kg_m2=tuple(float(v) for v in j),
        stiffness_nm_per_rad=tuple(float(v) for v in k),
        damping_nms_per_rad=tuple(float(v) for v in c),
        drive_damping_nms_per_rad=drive_damping_nms_per_rad,
        bit=bit,
        n_pipe=interior - n_collar,
        n_collar=n_collar,
        name=name,
        depth_m=tuple(depth),
        wall_damping_nms_per_rad=tuple(float(v) for v in wall_d) if np.any(wall_d) else None,
        element_labels=tuple(names) if section_names else None,
        damping=described,
    )


def from_geometry(
    *,
    pipe: Section,
    collar: Section,
    drive_inertia_kg_m2: float,
    bit_inertia_kg_m2: float,
    bit: Bit,
    drive_damping_nms_per_rad: float,
    damping_per_stiffness_s: float = TABLE1_DAMPING_PER_STIFFNESS_S,
    name: str = "geometry",
) -> DrillString:
    """Lump a pipe section and a collar section into a :class:`DrillString`.

    The two-section case of :func:`from_sections` with the damping rule ``c_i = beta k_i``
    and elements named ``pipe_i``, ``collar_i``.

    Args:
        pipe, collar: the two sections, top to bottom; ``n_elements`` of each become the
            chain's ``n_pipe`` and ``n_collar``.
        drive_inertia_kg_m2, bit_inertia_kg_m2: inertias of the drive and the bit, > 0.
        bit: bit radius and viscous coefficient.
        drive_damping_nms_per_rad: ``c_r``.
        damping_per_stiffness_s: ``beta`` of the damping rule ``c_i = beta k_i`` (>= 0).

    Returns:
        The chain, with element depths (drive at 0, element centres, bit at the bottom).

    Raises:
        ParameterError: a geometric or material value out of its bound.
    """
    return from_sections(
        sections=(pipe, collar),
        drive_inertia_kg_m2=drive_inertia_kg_m2,
        bit_inertia_kg_m2=bit_inertia_kg_m2,
        bit=bit,
        drive_damping_nms_per_rad=drive_damping_nms_per_rad,
        damping=StiffnessProportional(damping_per_stiffness_s),
        name=name,
        section_names=False,
    )
