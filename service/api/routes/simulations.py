"""POST /v1/simulations."""

from __future__ import annotations

from fastapi import APIRouter, Body, Response, status

from ...advice import case_warnings
from ...convert import case_of
from ...schemas.errors import MUTATING
from ...schemas.jobs import JobAccepted
from ...schemas.simulations import SimulationRequest
from ..deps import Authorized, StateDep
from ._submit import IdempotencyKey, submit

router = APIRouter(prefix="/v1/simulations", tags=["simulations"], dependencies=[Authorized])

EXAMPLE = {"torque_nm": 10000, "wob_n": 97347, "duration_s": 100}


@router.post(
    "", status_code=status.HTTP_202_ACCEPTED, response_model=JobAccepted, responses=MUTATING
)
def create_simulation(
    state: StateDep,
    response: Response,
    idempotency_key: IdempotencyKey = None,
    request: SimulationRequest = Body(  # noqa: B008
        default_factory=lambda: SimulationRequest(), examples=[EXAMPLE]
    ),
) -> JobAccepted:
    """Queue one run; every field defaults to the paper's base case."""
    case = case_of(request)  # a ParameterError here is a 422 before anything is stored
    return submit(state, request, idempotency_key, response, case_warnings(case))
