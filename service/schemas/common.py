"""Parts shared by the simulation and optimisation requests: string, formation, drive gains.

Every number carries its unit in its name and its bound in the schema, so a bad value is a
422 that names the field before a job exists. The bounds of the physics come from simcore's
one table (:data:`simcore.spec.bounds.BOUNDS`, via :func:`core`); where the service caps a
value tighter (what one job may cost), :func:`core` takes that cap as ``le``.
"""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Discriminator, Field, Tag, model_validator

from simcore.spec.bounds import BOUNDS, MAX_ELEMENTS
from simcore.spec.geometry import STEEL_DENSITY_KG_M3, STEEL_SHEAR_MODULUS_PA

from .names import NAME_HELP, NAME_PATTERN, bad_name


def core(name: str, *, le: float | None = None) -> dict[str, Any]:
    """simcore's bound of ``name`` as pydantic constraints; ``le`` is a tighter service cap."""
    out = BOUNDS[name].pydantic()
    if le is not None:
        out["le"] = min(le, out.get("le", le))
    return out


StringPreset = Literal["wang2023", "wang2023_case_study", "field_5in_8half"]
FormationPreset = Literal["wang2023_base", "soft", "medium_hard", "hard"]
FORMATION_PRESETS: tuple[str, ...] = ("wang2023_base", "soft", "medium_hard", "hard")

Name = Annotated[str, Field(pattern=NAME_PATTERN, description=f"label; {NAME_HELP}")]
Inertia = Annotated[float, Field(**core("string.inertia_kg_m2"), description="inertia [kg m^2]")]
Stiffness = Annotated[
    float, Field(**core("string.stiffness_nm_per_rad"), description="stiffness [N m/rad]")
]
Damping = Annotated[
    float, Field(**core("string.damping_nms_per_rad"), description="damping [N m s/rad]")
]

MAX_INTERIOR = MAX_ELEMENTS - 2


class Strict(BaseModel):
    """Request models: unknown fields refused, and no coercion: ``true`` or ``"5000"`` is not
    a number (an int is still a float); a wrong type is a 422 naming the field."""

    model_config = ConfigDict(extra="forbid", strict=True)


class FieldError(ValueError):
    """A rule across fields, broken; ``field`` (dotted) is the one to blame in the 422."""

    def __init__(self, field: str, message: str) -> None:
        super().__init__(message)
        self.field = field


class LumpedString(Strict):
    """A chain given element by element (drive, pipe elements, collar elements, bit); with
    no pipe and collar elements, two inertias on one link (a laboratory rig)."""

    kind: Literal["lumped"]
    name: Name = "custom"
    drive_inertia_kg_m2: Inertia
    pipe_inertia_kg_m2: list[Inertia] = Field(default_factory=list, max_length=MAX_INTERIOR)
    collar_inertia_kg_m2: list[Inertia] = Field(default_factory=list, max_length=MAX_INTERIOR)
    bit_inertia_kg_m2: Inertia
    stiffness_nm_per_rad: list[Stiffness] = Field(
        min_length=1,
        max_length=MAX_ELEMENTS - 1,
        description="k of each link [N m/rad], N - 1 of them",
    )
    damping_nms_per_rad: list[Damping] = Field(
        min_length=1, max_length=MAX_ELEMENTS - 1, description="c of each link [N m s/rad], N - 1"
    )
    drive_damping_nms_per_rad: Damping = Field(425.0, description="c_r of the drive [N m s/rad]")
    bit_radius_m: float = Field(0.155, **core("bit.radius_m"), description="bit radius R_b [m]")
    bit_damping_nms_per_rad: Damping = Field(
        50.0, description="bit viscous coefficient c_b [N m s/rad]"
    )


class SectionIn(Strict):
    """A uniform hollow section (drill pipe or collars)."""

    length_m: float = Field(**core("section.length_m"), description="length [m]")
    outer_diameter_m: float = Field(
        **core("section.outer_diameter_m"), description="outer diameter [m]"
    )
    inner_diameter_m: float = Field(
        **core("section.inner_diameter_m"), description="inner diameter [m], < outer"
    )
    n_elements: int = Field(ge=1, le=MAX_INTERIOR, description="lumped elements of this section")
    shear_modulus_pa: float = Field(
        STEEL_SHEAR_MODULUS_PA,
        **core("section.shear_modulus_pa"),
        description="shear modulus G [Pa]",
    )
    density_kg_m3: float = Field(
        STEEL_DENSITY_KG_M3, **core("section.density_kg_m3"), description="density [kg/m^3]"
    )


class GeometryString(Strict):
    """A chain lumped from the geometry of a pipe section and a collar section."""

    kind: Literal["geometry"]
    name: Name = "geometry"
    pipe: SectionIn
    collar: SectionIn
    drive_inertia_kg_m2: Inertia = 930.0
    bit_inertia_kg_m2: Inertia = 471.97
    bit_radius_m: float = Field(0.155, **core("bit.radius_m"), description="bit radius R_b [m]")
    bit_damping_nms_per_rad: Damping = 50.0
    drive_damping_nms_per_rad: Damping = 425.0
    damping_per_stiffness_s: float = Field(
        0.2, **core("string.damping_per_stiffness_s"), description="beta of c_i = beta k_i [s]"
    )


class SectionSpecIn(Strict):
    """One section of a many-section string: ``n_elements`` or ``element_length_m``."""

    label: Name
    length_m: float = Field(gt=0, le=20_000, description="length [m]")
    outer_diameter_m: float = Field(gt=0, le=2, description="outer diameter [m]")
    inner_diameter_m: float = Field(ge=0, le=2, description="inner diameter [m], < outer")
    n_elements: int | None = Field(
        None, ge=1, le=MAX_INTERIOR, description="lumped elements of this section"
    )
    element_length_m: float | None = Field(
        None, gt=0, le=20_000, description="longest element [m] (instead of n_elements)"
    )
    shear_modulus_pa: float = Field(
        79.3e9, **core("section.shear_modulus_pa"), description="shear modulus G [Pa]"
    )
    density_kg_m3: float = Field(7850.0, gt=0, le=1e5, description="density [kg/m^3]")
    extra_inertia_kg_m2: float = Field(
        0.0, ge=0, le=1e8, description="tool joints' or tools' inertia on top of the tube's"
    )
    wall_damping_nms_per_rad_per_m: float | None = Field(
        None, ge=0, le=1e4, description="this section's own d for distributed damping"
    )


class StiffnessProportionalIn(Strict):
    kind: Literal["stiffness_proportional"]
    per_stiffness_s: float = Field(0.2, ge=0, le=100, description="beta of c = beta k [s]")


class DistributedIn(Strict):
    kind: Literal["distributed"]
    wall_nms_per_rad_per_m: float = Field(
        ge=0, le=1e4, description="viscous torque per metre per unit speed [N m s/rad/m]"
    )
    per_stiffness_s: float = Field(0.0, ge=0, le=100, description="material beta [s]")


class ModalIn(Strict):
    kind: Literal["modal"]
    ratio_1: float = Field(ge=0, le=1, description="damping ratio of mode 1 (drive clamped)")
    ratio_2: float = Field(ge=0, le=1, description="damping ratio of mode 2")


DampingIn = Annotated[
    StiffnessProportionalIn | DistributedIn | ModalIn, Field(discriminator="kind")
]


class BitIn(Strict):
    radius_m: float = Field(0.10795, gt=0, le=1, description="bit radius R_b [m]")
    damping_nms_per_rad: Damping = 50.0


class SectionsString(Strict):
    """A chain lumped from any number of sections, top to bottom."""

    kind: Literal["geometry"]
    name: Name = "geometry"
    sections: list[SectionSpecIn] = Field(min_length=1, max_length=64)
    drive_inertia_kg_m2: Inertia = 930.0
    bit_inertia_kg_m2: Inertia = 471.97
    bit: BitIn = BitIn()
    drive_damping_nms_per_rad: Damping = 425.0
    damping: DampingIn | None = None

    def plain(self) -> dict[str, object]:
        """The :mod:`simcore.spec.plain` form (absent options left to simcore's defaults)."""
        body = self.model_dump(exclude={"kind"}, exclude_none=True)
        return body


def _string_tag(value: object) -> str:
    """The branch a string was meant for, so its error names that branch's field (a preset
    name, or the object's ``kind``; a geometry with ``sections`` is the many-section form)."""
    if isinstance(value, str):
        return "preset"
    kind = value.get("kind") if isinstance(value, dict) else getattr(value, "kind", None)
    has_sections = (
        "sections" in value if isinstance(value, dict) else isinstance(value, SectionsString)
    )
    return "sections" if kind == "geometry" and has_sections else str(kind)


# one tagged union: a preset name or an object told apart by its kind, so a bad field is
# named under the branch it was meant for (``string.lumped.bit``), not the presets' literal
StringIn = Annotated[
    Annotated[StringPreset, Tag("preset")]
    | Annotated[LumpedString, Tag("lumped")]
    | Annotated[GeometryString, Tag("geometry")]
    | Annotated[SectionsString, Tag("sections")],
    Discriminator(
        _string_tag,
        custom_error_type="string_kind",
        custom_error_message="a string preset name, or an object whose kind is lumped or geometry",
    ),
]


class RopIn(Strict):
    """Coefficients of the paper's eq. 6 (W and M in kN, n in r/min, v in m/h)."""

    drillability_k_r: float = Field(
        **core("formation.rop.drillability_k_r", le=1e3), description="drillability coefficient K_R"
    )
    threshold_wob_kn: float = Field(
        **core("formation.rop.threshold_wob_kn", le=2000), description="threshold weight M [kN]"
    )
    rotary_exponent: float = Field(
        **core("formation.rop.rotary_exponent"), description="rotary-speed exponent lambda"
    )
    tooth_wear_coefficient: float = Field(
        **core("formation.rop.tooth_wear_coefficient", le=1e3),
        description="tooth-wear coefficient C_2",
    )
    tooth_wear: float = Field(**core("formation.rop.tooth_wear"), description="tooth wear h")
    pressure_coefficient: float = Field(
        1.0, **core("formation.rop.pressure_coefficient", le=1e3), description="C_p"
    )
    hydraulics_coefficient: float = Field(
        1.0, **core("formation.rop.hydraulics_coefficient", le=1e3), description="C_h"
    )


class Viscous(Strict):
    viscous_s_per_rad: float = Field(
        0.0,
        **core("formation.curve.viscous_s_per_rad"),
        description="viscous term mu_v [s/rad]: mu gains mu_v w",
    )


class StribeckCurveIn(Viscous):
    """mu = mu_c + (mu_s - mu_c) exp(-gamma w) + mu_v w (Wang et al. 2023, section 2)."""

    kind: Literal["stribeck"]
    gamma_s_per_rad: float = Field(
        0.9, **core("formation.curve.gamma_s_per_rad"), description="decay gamma [s/rad]"
    )


class GeneralisedStribeckCurveIn(Viscous):
    """mu = mu_c + (mu_s - mu_c) exp(-(w / v_s)^delta) + mu_v w (Armstrong-Helouvry et al.
    1994); delta 2 is flat at rest and falls after."""

    kind: Literal["generalised_stribeck"]
    stribeck_speed_rad_s: float = Field(
        **core("formation.curve.stribeck_speed_rad_s"), description="Stribeck speed v_s [rad/s]"
    )
    shape_exponent: float = Field(
        2.0, **core("formation.curve.shape_exponent"), description="shape exponent delta"
    )


CurveIn = Annotated[StribeckCurveIn | GeneralisedStribeckCurveIn, Field(discriminator="kind")]


class BristlesIn(Strict):
    """The LuGre law's bristles per unit normal torque R_b W (simcore.spec.friction_law.Bristles;
    read only by a run with solver friction "lugre")."""

    stiffness_per_rad: float = Field(
        **core("formation.bristles.stiffness_per_rad"), description="sigma0 [1/rad]"
    )
    damping_s_per_rad: float = Field(
        **core("formation.bristles.damping_s_per_rad"), description="sigma1 [s/rad]"
    )


class CustomFormation(Strict):
    """A formation of your own: friction (levels and curve) and, optionally, ROP coefficients."""

    name: Name
    mu_c: float = Field(
        **core("formation.mu_c"), description="Coulomb (dynamic) friction coefficient"
    )
    mu_s: float = Field(
        **core("formation.mu_s"), description="static friction coefficient, >= mu_c"
    )
    stribeck_gamma_s_per_rad: float | None = Field(
        None,
        **core("formation.stribeck_gamma_s_per_rad"),
        description="Stribeck decay [s/rad] of the default curve (0.9 when neither this nor"
        " curve is given); not with curve",
    )
    curve: CurveIn | None = Field(
        None, description="the friction curve mu(w) (simcore.spec.friction_curve)"
    )
    rop: RopIn | None = None
    bristles: BristlesIn | None = Field(
        None, description="the LuGre law's bristles (Canudas de Wit et al. 1995)"
    )

    @model_validator(mode="after")
    def _one_curve(self) -> CustomFormation:
        if self.curve is not None and self.stribeck_gamma_s_per_rad is not None:
            raise FieldError(
                "stribeck_gamma_s_per_rad",
                "give curve or stribeck_gamma_s_per_rad, not both (a stribeck curve takes"
                " gamma_s_per_rad)",
            )
        return self


def _formation_tag(value: object) -> str:
    return "preset" if isinstance(value, str) else "custom"


# tagged, so a custom formation's bad field is named (not the presets' literal first)
FormationIn = Annotated[
    Annotated[FormationPreset, Tag("preset")] | Annotated[CustomFormation, Tag("custom")],
    Discriminator(_formation_tag),
]


class SpeedGains(Strict):
    """Gains of the speed-controlled drive (used only with a speed set point)."""

    kp_nms_per_rad: float | None = Field(
        None, **core("drive.kp_nms_per_rad", le=1e8), description="PI proportional gain [N m s/rad]"
    )
    ki_nm_per_rad: float | None = Field(
        None, **core("drive.ki_nm_per_rad", le=1e8), description="PI integral gain [N m/rad]"
    )
    torque_limit_nm: float | None = Field(
        None, **core("drive.torque_limit_nm"), description="drive torque limit [N m]"
    )


def check_model_names(model: dict[str, Any]) -> None:
    """Every name and label in a plain model follows :data:`NAME_PATTERN` (the schemas check
    the others; a model is plain data read by simcore)."""
    found = bad_name(model, "model")
    if found is not None:
        raise FieldError(found[0], f"{found[0]} = {found[1]!r} is invalid: must be {NAME_HELP}")


def take_model(request: BaseModel, parts: frozenset[str]) -> None:
    """A request given a whole ``model`` (a calibration's): the model alone says what is
    simulated, so the request's own fields of ``parts`` must not be given too; its
    formation and WOB become the request's (what a job records). A stored job's spec
    carries those two back, equal to the model's, so they are accepted again."""
    model = getattr(request, "model")  # noqa: B009
    model = model if isinstance(model, dict) else {}
    check_model_names(model)
    formation = model.get("formation")
    if not isinstance(formation, dict):
        raise FieldError("model.formation", "model.formation must be an object")
    wob = model.get("wob_n")
    if isinstance(wob, bool) or not isinstance(wob, int | float):
        raise FieldError("model.wob_n", "model.wob_n must be a number [N]")
    own: dict[str, Any] = {"formation": CustomFormation.model_validate(formation)}
    if "wob_n" in parts:
        own["wob_n"] = float(wob)
    for name in sorted(parts & request.model_fields_set):
        if name not in own or getattr(request, name) != own[name]:
            raise FieldError(name, f"{name} cannot be given with model")
    request.__dict__.update(own)
