"""Calibrated models stored under a name: a succeeded calibration job's result.

A calibration job (``POST /v1/calibrations``) is given a ``name``; its result's ``model``
(string, formation and drive fitted, the formation renamed to that name) is what the name
stands for from then on, the newest succeeded job of a name winning. An optimisation given
``"model": NAME`` has the model copied into its stored spec when it is accepted, so the
job is data on its own (a later calibration of the same name does not change it), and its
cells, stored under the model's formation name, are what
``GET /v1/formations/{name}/recommendation`` recommends from, as for any preset.
"""

from __future__ import annotations

from typing import Any

from pydantic import ValidationError

from simcore import ParameterError

from ..schemas.inputs import ModelIn
from ..schemas.optimisations import OptimisationRequest
from .database import Database, loads

NEWEST = """
SELECT id, result, finished_at FROM jobs
WHERE kind = 'calibration' AND status = 'succeeded'
  AND json_extract_string(spec, '$.name') = $name
ORDER BY finished_at DESC, id DESC LIMIT 1
"""
ALL = """
SELECT json_extract_string(spec, '$.name') AS name, count(*) AS calibrations,
       arg_max(id, finished_at) AS job_id, max(finished_at) AS finished_at
FROM jobs WHERE kind = 'calibration' AND status = 'succeeded'
GROUP BY 1 ORDER BY 1
"""


def stored_model(db: Database, name: str) -> dict[str, Any] | None:
    """``{name, job_id, finished_at, model, fitted, comparison}`` of the newest succeeded
    calibration called ``name``, or None."""
    row = db.row(NEWEST, {"name": name})
    if row is None:
        return None
    result = loads(row["result"])
    out = {"name": name, "job_id": row["id"], "finished_at": str(row["finished_at"]),
           **{k: result.get(k) for k in ("model", "fitted", "comparison")}}  # fmt: skip
    out["model"] = current_shape(out["model"])
    return out


def current_shape(model: Any) -> Any:
    """A stored model in today's shape (a model stored with ``{"string": {"lumped": ...}}``
    is read as ``{"string": {"kind": "lumped", ...}}``); one the schema refuses, as stored."""
    try:
        return ModelIn.model_validate(model).plain()
    except ValidationError:
        return model


def stored_models(db: Database) -> list[dict[str, Any]]:
    return [
        {**r, "finished_at": str(r["finished_at"]), "calibrations": int(r["calibrations"])}
        for r in db.rows(ALL)
    ]


def with_stored_model(db: Database, req: OptimisationRequest) -> OptimisationRequest:
    """The request with a model given by name replaced by the stored model itself.

    Raises:
        ParameterError: no succeeded calibration has that name.
    """
    if not isinstance(req.model, str):
        return req
    found = stored_model(db, req.model)
    if found is None:
        raise ParameterError(
            "model", req.model, "a model object or the name of a succeeded calibration"
        )
    body = req.model_dump(mode="json", exclude_unset=True)
    return OptimisationRequest.model_validate({**body, "model": found["model"]})
