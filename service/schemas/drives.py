"""The drive as JSON (``"drive": {"kind": ..., ...}``) and schedules, for POST /v1/simulations.

One model per drive of :data:`simcore.spec.drive.DRIVE_LAWS`, built from its row
(:mod:`service.schemas.table_models`) and told apart by ``kind``; every bound comes from
simcore's table (:data:`simcore.spec.bounds.BOUNDS`), so the schema and the core agree,
and a new drive law is a new request model with nothing written here. A schedule is
``{"times_s": [...], "values": [...]}`` in the scheduled field's SI unit; its values carry that field's bound here, and the rules across points
(times non-decreasing, at most two at one time) are simcore's, a 422 naming the point.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Annotated, Any, Union

from pydantic import BaseModel, Field, create_model

from simcore.spec.bounds import MAX_DURATION_S
from simcore.spec.drive import DRIVE_LAWS

from .common import Strict, core
from .table_models import camel, row_model

MAX_SCHEDULE_POINTS = 1000

Time = Annotated[float, Field(ge=0.0, le=MAX_DURATION_S, description="time [s]")]


def schedule_model(name: str, field: str, unit: str) -> Any:
    """A schedule of ``field`` whose values obey its bound (a class for pydantic)."""
    value = Annotated[float, Field(**core(field), description=f"value [{unit}]")]
    return create_model(
        name,
        __base__=Strict,
        __doc__=f"Steps and ramps of {field} in time [{unit}]: two points at one time are a step.",
        times_s=(list[Time], Field(min_length=1, max_length=MAX_SCHEDULE_POINTS)),
        values=(list[value], Field(min_length=1, max_length=MAX_SCHEDULE_POINTS)),
    )


WobSchedule = schedule_model("WobSchedule", "wob_n", "N")


# the service's wording of each drive field (a field without one: its unit)
DESCRIPTIONS = {
    "torque_nm": "motor torque T_m [N m]",
    "speed_rad_s": "set speed [rad/s]",
    "kp_nms_per_rad": "proportional gain k_p [N m s/rad]",
    "ki_nm_per_rad": "integral gain k_i [N m/rad]",
    "torque_limit_nm": "largest motor torque [N m]",
    "torque_lower_limit_nm": "smallest motor torque [N m] (default 0; negative: the drive brakes)",
}
# a gain simcore leaves unbounded above is capped here: beyond it a step costs too much
MAX_GAIN = 1e8


def _schedule_of(law: Any) -> Any:
    """The schedule of the law's control (one model per control: the speed loop and the
    imposed speed share ``SpeedSchedule``)."""
    name = f"{camel(law.control)}Schedule"
    if name not in _SCHEDULES:
        _SCHEDULES[name] = schedule_model(name, f"drive.{law.control_field}", law.control_unit)
    return _SCHEDULES[name]


_SCHEDULES: dict[str, Any] = {}

# one request model per drive law of simcore's table, in its order
DRIVE_MODELS: dict[str, type[BaseModel]] = {
    law.kind: row_model(
        law,
        prefix="drive",
        descriptions=DESCRIPTIONS,
        cap=MAX_GAIN,
        extra={"schedule": (_schedule_of(law) | None, None)},
    )
    for law in DRIVE_LAWS
}

if TYPE_CHECKING:
    DriveIn = BaseModel
else:
    DriveIn = Annotated[Union[tuple(DRIVE_MODELS.values())], Field(discriminator="kind")]  # noqa: UP007


def drive_plain(drive: Any) -> dict[str, Any]:
    """The drive as simcore's plain form (unset gains left to simcore's defaults)."""
    return dict(drive.model_dump(exclude_none=True))


__all__ = ["DRIVE_MODELS", "DriveIn", "WobSchedule", "drive_plain", "schedule_model"]
