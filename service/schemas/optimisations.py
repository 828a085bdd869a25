"""POST /v1/optimisations: a formation, a grid (or the paper's), a strategy, limits."""

from __future__ import annotations

from dataclasses import MISSING, fields
from typing import TYPE_CHECKING, Annotated, Literal

from pydantic import Discriminator, Field, Tag, model_validator

from simcore.spec.bounds import MAX_DRIVE_SPEED_RAD_S
from simcore.spec.bounds import MAX_DURATION_S as SIMCORE_MAX_DURATION_S
from simcore.spec.drive import CONTROLS, DRIVE_LAWS, DRIVES
from simcore.spec.presets import case_study
from simcore.studies.selection import StrategyName

from .common import FieldError, FormationIn, Name, SpeedGains, Strict, StringIn, core, take_model
from .inputs import ModelDict

MAX_CELLS = 400
# Grid cells are archived like any run, at a coarser rate than a single simulation's 50 Hz:
# a sweep is read for its summaries, and 10 Hz still resolves a 5-10 s stick-slip cycle.
DEFAULT_CELL_SAMPLE_HZ = 10.0
# one duration limit for the CLI and the API (simcore's); what a job may cost is the
# budget of service.jobs.coordinate.cost (element steps, archived samples), named in its 422
MAX_DURATION_S = SIMCORE_MAX_DURATION_S
MAX_ARCHIVED_SAMPLES = 4_000_000  # cells x duration_s x sample_hz
CASE_STUDY = tuple(study.name for study in case_study())  # the paper's grids, from simcore
# what a model says, so not given with one (the gains: the model's drive carries them)
MODEL_PARTS = frozenset({"formation", "string", "kp_nms_per_rad", "ki_nm_per_rad",
                         "torque_limit_nm", "drive_kind", "stall_torque_nm"})  # fmt: skip
# the drives a torque grid or a speed grid may drive, from simcore's table
TORQUE_DRIVES = tuple(d.kind for d in DRIVE_LAWS if d.control == "torque")
SPEED_DRIVES = tuple(d.kind for d in DRIVE_LAWS if d.control != "torque")
# what the request may set of a cell's drive besides its control (the grid gives that)
GAINS = ("kp_nms_per_rad", "ki_nm_per_rad", "torque_limit_nm")
DRIVE_SETTINGS = (*GAINS, "stall_torque_nm")
if TYPE_CHECKING:
    DriveKind = str
else:
    DriveKind = Literal[tuple(DRIVES)]


def _settings(kind: str) -> dict[str, bool]:
    """The settings a ``kind`` drive has, each True where it is required (no default)."""
    own = {f.name: f.default is MISSING for f in fields(DRIVES[kind])}
    return {name: own[name] for name in DRIVE_SETTINGS if name in own}


def _kinds_with(setting: str) -> str:
    return " or ".join(k for k in DRIVES if setting in _settings(k))


# a model object or a stored model's name, told apart so a bad model names its own field
ModelOrName = Annotated[
    Annotated[ModelDict, Tag("model")] | Annotated[Name, Tag("name")],
    Discriminator(lambda v: "name" if isinstance(v, str) else "model"),
]

Torque = Annotated[float, Field(**core("drive.torque_nm"), description="drive torque [N m]")]
Speed = Annotated[float, Field(**core("drive.speed_rad_s"), description="drive set speed [rad/s]")]
Wob = Annotated[float, Field(**core("wob_n"), description="weight on bit [N]; 0: off bottom")]


class LimitsIn(Strict):
    max_torque_nm: float | None = Field(
        None, **core("drive.torque_nm"), description="maximum surface torque [N m]"
    )
    min_wob_n: float | None = Field(None, **core("wob_n"), description="minimum WOB [N]")
    max_wob_n: float | None = Field(None, **core("wob_n"), description="maximum WOB [N]")
    max_bit_speed_rad_s: float | None = Field(
        None, gt=0, le=MAX_DRIVE_SPEED_RAD_S, description="maximum bit speed [rad/s]"
    )


class OptimisationRequest(SpeedGains):
    """A grid of operating points in one formation and the rule that picks one.

    For the case-study formations (soft, medium_hard, hard) the grids default to the paper's
    (Wang et al. 2023, Section 4); for any other formation give ``wob_n`` and one of
    ``torque_nm`` or ``speed_rad_s``. The string defaults to ``wang2023_case_study``.
    """

    model: ModelOrName | None = Field(
        None,
        description="a whole model {string, formation, drive, wob_n} as a calibration returns "
        "it (its `model`), or the name of a stored calibrated model (a calibration job's "
        "`name`), instead of formation, string and the drive gains; the grid is then required",
    )
    formation: FormationIn = Field("soft", description="formation preset or custom")
    string: StringIn | None = Field(None, description="string preset, lumped or geometry")
    torque_nm: list[Torque] | None = Field(
        None, min_length=1, max_length=100, description="torque grid [N m]"
    )
    drive_kind: DriveKind | None = Field(
        None,
        description="the drive of every cell, its control set by the grid: constant_torque"
        " (the torque_nm grid's default); speed_pi (the speed_rad_s grid's default, with"
        " the gains below), imposed_speed, or motor_line (the grid is its no-load speed,"
        " with stall_torque_nm)",
    )
    stall_torque_nm: float | None = Field(
        None, **core("drive.stall_torque_nm"), description="a motor_line drive's stall torque [N m]"
    )
    speed_rad_s: list[Speed] | None = Field(
        None, min_length=1, max_length=100, description="set-speed grid [rad/s]"
    )
    wob_n: list[Wob] | None = Field(None, min_length=1, max_length=100, description="WOB grid [N]")
    duration_s: float = Field(
        300.0, **core("duration_s", le=MAX_DURATION_S), description="simulated time per cell [s]"
    )
    strategy: StrategyName = "min_change"
    target_rop_m_per_h: float | None = Field(None, ge=0, le=1000, description="ROP target [m/h]")
    current_torque_nm: float | None = Field(
        None, **core("drive.torque_nm"), description="current torque [N m]"
    )
    current_speed_rad_s: float | None = Field(
        None, **core("drive.speed_rad_s"), description="current set speed [rad/s]"
    )
    current_wob_n: float | None = Field(None, **core("wob_n"), description="current WOB [N]")
    limits: LimitsIn = Field(default_factory=lambda: LimitsIn())
    safety_margin: float | None = Field(
        None,
        ge=0,
        le=1e6,
        description="margin every strategy keeps above the stick-slip boundary, in the grid's"
        " control unit [N m for torque_nm, rad/s for speed_rad_s]; default one grid step",
    )
    robust_only: bool = Field(True, description="recommend only points robust to a stall and kicks")
    sample_hz: float = Field(
        DEFAULT_CELL_SAMPLE_HZ,
        ge=0,
        le=200,
        description="every grid cell is archived as a run (an MCAP file) sampled at this rate"
        " [Hz]; 0 keeps only the cell summaries",
    )
    method: Literal["kernel", "reference"] | None = None

    def _kind(self) -> str:
        """The cells' drive: the one named, else the grid's default law (simcore's CONTROLS)."""
        return self.drive_kind or CONTROLS["torque" if self.speed_rad_s is None else "speed"].kind

    @model_validator(mode="after")
    def _grid(self) -> OptimisationRequest:
        if self.torque_nm is not None and self.speed_rad_s is not None:
            raise FieldError("speed_rad_s", "give torque_nm or speed_rad_s, not both")
        if isinstance(self.model, dict):
            take_model(self, MODEL_PARTS)
        # the paper's grids only for its formations by name (never for a model)
        name = self.formation if isinstance(self.formation, str) and self.model is None else None
        if (
            self.wob_n is None or (self.torque_nm is None and self.speed_rad_s is None)
        ) and name not in CASE_STUDY:
            raise FieldError(
                "wob_n" if self.wob_n is None else "torque_nm",
                "wob_n and one of torque_nm, speed_rad_s are required for this formation",
            )
        if self.speed_rad_s is None:
            for gain in (*GAINS, "current_speed_rad_s"):
                if getattr(self, gain) is not None:
                    raise FieldError(gain, f"{gain} applies only to a speed grid (speed_rad_s)")
            if self.drive_kind not in (None, *TORQUE_DRIVES):
                raise FieldError(
                    "drive_kind", f"{self.drive_kind} needs a speed grid (speed_rad_s)"
                )
        else:
            if self.current_torque_nm is not None:
                raise FieldError(
                    "current_torque_nm", "current_torque_nm applies only to a torque grid"
                )
            if self.drive_kind in TORQUE_DRIVES:
                raise FieldError(
                    "drive_kind", f"a speed grid drives one of {', '.join(SPEED_DRIVES)}"
                )
            for gain in GAINS:
                if getattr(self, gain) is not None and gain not in _settings(self._kind()):
                    raise FieldError(gain, f"{gain} applies only to a {_kinds_with(gain)} drive")
        stall = _settings(self._kind()).get("stall_torque_nm", False)  # required
        if (self.stall_torque_nm is None) == stall:
            raise FieldError(
                "stall_torque_nm",
                f"stall_torque_nm is required by a {self._kind()} drive"
                if self.stall_torque_nm is None
                else f"stall_torque_nm applies only to a {_kinds_with('stall_torque_nm')} drive"
                " (drive_kind)",
            )
        n_values = len(self.torque_nm or self.speed_rad_s or [0] * 6)
        n_wobs = len(self.wob_n or [0] * 6)
        grid = "speed_rad_s" if self.speed_rad_s is not None else "torque_nm"
        if n_values * n_wobs > MAX_CELLS:
            raise FieldError(
                grid if n_values >= n_wobs else "wob_n",
                f"the grid has {n_values * n_wobs} cells; at most {MAX_CELLS}",
            )
        if n_values * n_wobs * self.duration_s * self.sample_hz > MAX_ARCHIVED_SAMPLES:
            raise FieldError(
                "sample_hz", f"cells x duration_s x sample_hz must be <= {MAX_ARCHIVED_SAMPLES}"
            )
        return self
