"""Formation resources and the per-formation recommendation."""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, Field

from simcore.studies.selection import StrategyName

from .optimisations import DriveKind


class FormationOut(BaseModel):
    name: str
    custom: bool = Field(description="false for the presets of Wang et al. 2023")
    mu_c: float
    mu_s: float
    stribeck_gamma_s_per_rad: float | None = Field(
        None, description="Stribeck decay [s/rad] (a plain Stribeck curve; else see curve)"
    )
    curve: dict[str, Any] | None = Field(
        None, description="the friction curve {kind, ...} when not a plain Stribeck one"
    )
    rop: dict[str, Any] | None = Field(description="eq. 6 coefficients, or null (no ROP model)")
    n_runs: int = Field(description="stored runs in this formation")
    n_cells: int = Field(description="stored optimisation cells in this formation")


class FormationList(BaseModel):
    formations: list[FormationOut]


class RecommendationOut(BaseModel):
    formation: str
    string_name: str = Field(description="the string the recommendation is for")
    string_key: str = Field(description="hash of the string's parameters (its content)")
    strategy: StrategyName
    drive_kind: DriveKind  # any of simcore's drive laws: a map may be on any of them
    torque_nm: float | None = Field(description="constant drive torque [N m] (torque drive)")
    speed_rad_s: float | None = Field(description="drive set speed [rad/s] (speed drive)")
    wob_n: float = Field(description="weight on bit [N]")
    rop_mean_m_per_h: float | None = Field(description="settled mean ROP [m/h]")
    regime: Literal["smooth"]
    change_grid_steps: float | None = Field(
        description="min_change: distance from the current point in grid steps"
    )
    job_ids: list[str] = Field(description="jobs whose results support it")
    run_ids: list[str] = Field(description="archived runs at this point")
    n_results: int = Field(description="stored results at this point (cells and runs)")
    n_cells: int = Field(description="of which optimisation cells (checked for robustness)")
    n_simulation_runs: int = Field(
        description="of which standalone simulation runs (from rest: robustness unknown)"
    )
    robust: bool | None = Field(
        description="true: an optimisation found the point robust (smooth from rest and after"
        " a stall and kicks) and none found it not robust; null: not checked"
    )
    robust_only: bool = Field(description="whether only robust points were considered")
    basis: str = Field(description="which stored results the recommendation rests on, in words")
    model_version: str
    recommendation: dict[str, Any] = Field(
        description="simcore's recommendation (the shape of an optimisation job's result)"
    )


class StrategyAnswer(BaseModel):
    strategy: StrategyName
    recommendation: RecommendationOut | None
    reason: str | None = Field(description="why there is no recommendation, and what to run")


class RecommendationsOut(BaseModel):
    formation: str
    strategies: list[StrategyAnswer]
