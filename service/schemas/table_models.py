"""Request models built from a simcore table of interchangeable parts (the drive laws):
one model per row, told apart by its ``kind``, each field the row's dataclass field with
simcore's bound, so a new row is a new request model without a line here."""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import MISSING, fields
from typing import Any, Literal

from pydantic import BaseModel, Field, create_model

from simcore.spec.bounds import BOUNDS

from .common import Strict, core


def camel(kind: str) -> str:
    """``speed_pi`` -> ``SpeedPi`` (the model's name in the OpenAPI document)."""
    return "".join(part.capitalize() for part in kind.split("_"))


def summary(cls: type) -> str:
    """The first paragraph of ``cls``'s docstring, on one line."""
    return " ".join((cls.__doc__ or "").strip().split("\n\n")[0].split())


def row_model(
    cls: Any,
    *,
    prefix: str,
    descriptions: Mapping[str, str],
    cap: float,
    extra: Mapping[str, Any],
) -> type[BaseModel]:
    """``<Kind>In``: ``kind`` and every float field of the frozen dataclass ``cls`` bounded
    as simcore's table ``prefix.<field>`` is (capped at ``cap`` where simcore has no upper
    bound), required where ``cls`` has no default and else ``None`` (simcore's default).
    ``extra``: fields of the service's own (a schedule), as ``create_model`` takes them."""
    spec: dict[str, Any] = {"kind": (Literal[cls.kind], ...)}
    for f in fields(cls):
        if f.name in extra:
            continue
        key = f"{prefix}.{f.name}"
        bound = BOUNDS[key]
        limits = core(key, le=cap if math.isinf(bound.hi) else None)
        text = descriptions.get(f.name, f"[{bound.unit}]")
        if f.default is MISSING:
            spec[f.name] = (float, Field(**limits, description=text))
        else:
            spec[f.name] = (float | None, Field(None, **limits, description=text))
    spec.update(extra)
    return create_model(f"{camel(cls.kind)}In", __base__=Strict, __doc__=summary(cls), **spec)
