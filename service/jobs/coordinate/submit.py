"""Accepting a job: validate against the physics, then store it queued (idempotently)."""

from __future__ import annotations

import hashlib
import json
from typing import Any

from pydantic import BaseModel

from simcore import presets

from ...config import Settings
from ...convert import formation_name, formation_of
from ...db import Database, formations_table, jobs_table
from ..work.job import new_job_id
from .capacity import check_capacity
from .cost import check_budget
from .kinds import kind_of


def spec_hash(kind: str, spec: dict[str, Any]) -> str:
    text = json.dumps({"kind": kind, "spec": spec}, sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()


def formation_record(formation: Any) -> tuple[str, bool, dict[str, Any]]:
    """(name, custom?, coefficients) for the formations table; a custom one may not take a
    preset's name."""
    name = formation_name(formation)
    custom = not isinstance(formation, str)
    if custom and name in presets.FORMATIONS:
        raise formations_table.FormationConflict(name)
    return name, custom, formation_of(formation).to_dict()


def accept(
    db: Database,
    *,
    request: BaseModel,
    idempotency_key: str | None,
    settings: Settings | None = None,
) -> tuple[dict[str, Any], bool]:
    """Store a validated request as a queued job of the kind its schema is accepted as
    (:func:`.kinds.kind_of`). Returns ``(job, created)``.

    With ``settings`` the job's estimated cost must fit its budgets and the server must
    have room for it (the queue, the disk).

    Raises simcore.ParameterError (the physics refuses a value), OverBudget, Refused,
    jobs_table.IdempotencyConflict, formations_table.FormationConflict; TypeError, no kind is accepted as
    the request's schema.
    """
    entry = kind_of(request)
    kind = entry.name.value
    cost = entry.costs[type(request)]
    if settings is not None:
        estimated = cost(request)
        check_budget(estimated, settings)
        # a job keeping samples writes archives (an estimate's and a calibration's run too)
        check_capacity(db, settings, archives=estimated.sampled_values > 0)
    spec = request.model_dump(mode="json", exclude_none=True)
    return jobs_table.insert_job(
        db,
        job_id=new_job_id(),
        kind=kind,
        spec=spec,
        spec_sha256=spec_hash(kind, spec),
        idempotency_key=idempotency_key,
        formation=formation_record(getattr(request, "formation")),  # noqa: B009
    )
