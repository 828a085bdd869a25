"""GET /v1/models and GET /v1/models/{name}: calibrated models by name."""

from __future__ import annotations

from fastapi import APIRouter, HTTPException, status

from ...db.models import stored_model, stored_models
from ...schemas.errors import NOT_FOUND
from ...schemas.models import ModelList, ModelOut, ModelSummary
from ..deps import DbDep

router = APIRouter(prefix="/v1/models", tags=["models"])


@router.get("", response_model=ModelList)
def list_models(db: DbDep) -> ModelList:
    """Every name a calibration succeeded under, with its newest job."""
    return ModelList(models=[ModelSummary(**m) for m in stored_models(db)])


@router.get("/{name}", response_model=ModelOut, responses=NOT_FOUND)
def get_model(name: str, db: DbDep) -> ModelOut:
    """The newest succeeded calibration's model of this name, its fitted values and fit."""
    found = stored_model(db, name)
    if found is None:
        raise HTTPException(
            status.HTTP_404_NOT_FOUND, f"no calibrated model {name!r}; see GET /v1/models"
        )
    return ModelOut(**found)
