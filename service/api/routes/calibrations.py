"""POST /v1/calibrations."""

from __future__ import annotations

from fastapi import APIRouter, Response, status

from simcore.spec.model_plain import case_from_model
from simcore.spec.options import SolverOptions
from simcore.studies.calibrate_params import check_fit, resolve_bounds, with_first_bristles

from ...jobs.work.calibration import read_window
from ...schemas.calibrations import CalibrationRequest
from ...schemas.errors import MUTATING
from ...schemas.jobs import JobAccepted
from ..deps import Authorized, StateDep
from ._submit import IdempotencyKey, submit

router = APIRouter(prefix="/v1/calibrations", tags=["calibrations"], dependencies=[Authorized])


@router.post(
    "", status_code=status.HTTP_202_ACCEPTED, response_model=JobAccepted, responses=MUTATING
)
def create_calibration(
    state: StateDep,
    response: Response,
    request: CalibrationRequest,
    idempotency_key: IdempotencyKey = None,
) -> JobAccepted:
    """Queue a calibration: the job's result is the fitted model (``model``, accepted by
    ``POST /v1/simulations``), its values with uncertainties and the comparison; its run is
    the best fit's, archived. Progress and cancel as for any job (``/v1/jobs/{id}``)."""
    template = case_from_model(request.model, 1.0)  # a ParameterError is a 422 here
    law = SolverOptions(friction=request.friction_law).law_for(template.formation)
    template = with_first_bristles(template, law)[0]
    names = check_fit(request.fit, template, law)
    resolve_bounds(names, template, request.bound_pairs)
    # read now, in the upload pool (capped): a file over a limit or unreadable is a 413 or
    # a 422 naming it, not a failed job (the job reads it again, under the same limits)
    read_window(request, state.settings.upload_limits)
    return submit(state, request, idempotency_key, response)
