"""Accepting a job: validate against the physics, then store it queued (idempotently)."""

from __future__ import annotations

import hashlib
import json
from typing import Any

from pydantic import BaseModel

from simcore import presets

from ...config import Settings
from ...convert import formation_name, formation_of
from ...db import Database, store
from ..work.job import new_job_id
from .capacity import check_capacity
from .cost import check_budget
from .kinds import KINDS


def spec_hash(kind: str, spec: dict[str, Any]) -> str:
    text = json.dumps({"kind": kind, "spec": spec}, sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()


def formation_record(formation: Any) -> tuple[str, bool, dict[str, Any]]:
    """(name, custom?, coefficients) for the formations table; a custom one may not take a
    preset's name."""
    name = formation_name(formation)
    custom = not isinstance(formation, str)
    if custom and name in presets.FORMATIONS:
        raise store.FormationConflict(name)
    return name, custom, formation_of(formation).to_dict()


def accept(
    db: Database,
    *,
    kind: str,
    request: BaseModel,
    idempotency_key: str | None,
    settings: Settings | None = None,
) -> tuple[dict[str, Any], bool]:
    """Store a validated request as a queued job. Returns ``(job, created)``.

    With ``settings`` the job's estimated cost must fit its budgets and the server must
    have room for it (the queue, the disk).

    Raises simcore.ParameterError (the physics refuses a value), OverBudget, Refused,
    store.IdempotencyConflict, store.FormationConflict.
    """
    cost = KINDS[kind].costs.get(type(request))
    if cost is None:  # a route's mistake, not the client's
        raise TypeError(f"a {kind} job is not accepted as a {type(request).__name__}")
    if settings is not None:
        estimated = cost(request)
        check_budget(estimated, settings)
        # a job keeping samples writes archives (an estimate's and a calibration's run too)
        check_capacity(db, settings, archives=estimated.sampled_values > 0)
    spec = request.model_dump(mode="json", exclude_none=True)
    return store.insert_job(
        db,
        job_id=new_job_id(),
        kind=kind,
        spec=spec,
        spec_sha256=spec_hash(kind, spec),
        idempotency_key=idempotency_key,
        formation=formation_record(getattr(request, "formation")),  # noqa: B009
    )
