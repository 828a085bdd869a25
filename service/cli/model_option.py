"""``--model NAME|JSON``: a whole model {string, formation, drive, wob_n}, as the API's
``model`` field takes it in every command: a calibrated model's name (looked up in the
service's database under ``--data-dir``, default the service's own), the API's object as
JSON text, or a ``.json`` file (a calibration's whole output too: its ``model`` is taken).
The JSON goes through the API's model schema, so unknown keys are named as the API names
them. ``--model-json`` is its old spelling (:mod:`service.cli.spellings`)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from simcore.errors import ParameterError

from ..schemas.inputs import MODEL, read

HELP = (
    "a whole model {string, formation, drive, wob_n}: a calibrated model's name (stored by"
    " the service under --data-dir), the API's object as JSON, or a .json file (what"
    " `stickslip calibrate --json` prints)"
)


def _json(text: str) -> Any:
    path = Path(text)
    if not text.lstrip().startswith("{"):
        if not path.is_file():
            raise ParameterError("model", text, "a JSON object or an existing .json file")
        text = path.read_text()
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        raise ParameterError("model", text[:60], f"valid JSON ({exc.msg})") from None
    if isinstance(data, dict) and "model" in data and "string" not in data:
        data = data["model"]  # a calibration's whole output
    return read(MODEL, "model", data).plain()


def _stored(name: str, data_dir: str | None) -> Any:
    from service.config import Settings
    from service.db import Database
    from service.db.models import stored_model

    settings = Settings() if data_dir is None else Settings(data_dir=Path(data_dir))
    if not settings.db_path.is_file():
        raise ParameterError(
            "model",
            name,
            f"a stored model's name, JSON or a .json file: no database {settings.db_path}",
        )
    db = Database(settings.db_path, read_only=True)
    try:
        found = stored_model(db, name)
    finally:
        db.close()
    if found is None:
        raise ParameterError("model", name, "the name of a succeeded calibration")
    return found["model"]


def model_plain(text: str, data_dir: str | None = None) -> dict[str, Any]:
    """The model ``--model`` names, as the plain dict :func:`simcore.spec.model_plain.
    model_from_dict` reads."""
    if text.lstrip().startswith("{") or text.endswith(".json"):
        return dict(_json(text))
    return dict(_stored(text, data_dir))
