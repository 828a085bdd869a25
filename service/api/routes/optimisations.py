"""POST /v1/optimisations."""

from __future__ import annotations

from fastapi import APIRouter, Body, Response, status

from ...convert import optimisation_of
from ...db.models import with_stored_model
from ...schemas.errors import MUTATING
from ...schemas.jobs import JobAccepted
from ...schemas.optimisations import OptimisationRequest
from ..deps import Authorized, StateDep
from ._submit import IdempotencyKey, submit

router = APIRouter(prefix="/v1/optimisations", tags=["optimisations"], dependencies=[Authorized])

EXAMPLE = {
    "formation": "soft",
    "torque_nm": [3000, 3600, 4200, 4500],
    "wob_n": [93000, 72000, 58000],
    "duration_s": 300,
}


@router.post(
    "", status_code=status.HTTP_202_ACCEPTED, response_model=JobAccepted, responses=MUTATING
)
def create_optimisation(
    state: StateDep,
    response: Response,
    request: OptimisationRequest = Body(examples=[EXAMPLE]),  # noqa: B008
    idempotency_key: IdempotencyKey = None,
) -> JobAccepted:
    """Queue a grid sweep, robustness checks, boundary search and a recommendation; with
    ``"model": NAME`` the stored calibrated model is copied into the job."""
    request = with_stored_model(state.db, request)  # a ParameterError is a 422
    optimisation_of(request)  # a ParameterError here is a 422 before anything is stored
    return submit(state, request, idempotency_key, response)
