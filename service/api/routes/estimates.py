"""POST /v1/estimates."""

from __future__ import annotations

from fastapi import APIRouter, Response, status

from simcore import ParameterError
from simcore.spec.model_plain import model_from_dict

from ...db.models import stored_model
from ...schemas.errors import MUTATING
from ...schemas.estimates import EstimateRequest
from ...schemas.jobs import JobAccepted
from ..deps import Authorized, StateDep
from ._submit import IdempotencyKey, submit

router = APIRouter(prefix="/v1/estimates", tags=["estimates"], dependencies=[Authorized])


@router.post(
    "", status_code=status.HTTP_202_ACCEPTED, response_model=JobAccepted, responses=MUTATING
)
def create_estimate(
    state: StateDep,
    response: Response,
    request: EstimateRequest,
    idempotency_key: IdempotencyKey = None,
) -> JobAccepted:
    """Queue an estimate of the bit's speed, torque on bit and twist from the measurement's
    surface signals with the model (or the calibrated model named ``model``, copied into
    the job). The job's result is the estimate (``stickslip estimate --json``): its figures
    by ``measure``'s code, the comparison with any downhole signal, the band's width."""
    if isinstance(request.model, str):
        found = stored_model(state.db, request.model)
        if found is None:
            raise ParameterError(
                "model", request.model, "a model object or the name of a succeeded calibration"
            )
        request = request.model_copy(update={"model": found["model"]})
    model_from_dict(request.model)  # type: ignore[arg-type]  # a ParameterError is a 422
    return submit(state, request, idempotency_key, response)
