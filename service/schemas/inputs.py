"""The JSON a user writes, read through one schema for the CLI and the API.

A string, a formation, a friction curve, a drive and a whole model have one shape wherever
they are written: ``stickslip simulate --string-json``, ``--formation-json``,
``--friction-curve``, ``--model-json``, the calibration template, the bodies of
``POST /v1/...`` and the models stored by calibrations. An object is told apart by its
``kind`` (``{"kind": "lumped", ...}``), so an unknown or misspelled key is refused naming
where it sits and the field it was probably meant to be::

    string.lumped.bit: unknown field; did you mean bit_radius_m?

Models stored before the string had a ``kind`` (``{"string": {"lumped": {...}}}``) are
read in the new shape (:meth:`ModelIn._kind_of_old_string`); nothing writes the old one.
"""

from __future__ import annotations

import difflib
import json
import math
import re
import types
import typing
from collections.abc import Iterable, Sequence
from typing import TYPE_CHECKING, Annotated, Any, Union

from pydantic import (
    AfterValidator,
    BaseModel,
    Field,
    PlainSerializer,
    Tag,
    TypeAdapter,
    ValidationError,
    model_validator,
)

from simcore.errors import ParameterError

from .common import NAME_HELP, NAME_PATTERN, CurveIn, CustomFormation, Strict, StringIn, core
from .drives import DriveIn, WobSchedule


class ModelIn(Strict):
    """A whole model, as a calibration returns it and ``--model-json`` / ``model`` take it."""

    string: StringIn = Field(description="the string (a calibration writes it lumped)")
    formation: CustomFormation
    drive: DriveIn
    wob_n: float = Field(**core("wob_n"), description="weight on bit [N]")
    wob_schedule: WobSchedule | None = None

    @model_validator(mode="before")
    @classmethod
    def _kind_of_old_string(cls, data: Any) -> Any:
        """A model stored as ``{"string": {"lumped": {...}}}`` (before ``kind``) is read as
        ``{"string": {"kind": "lumped", ...}}``: the same values, the one shape."""
        if not isinstance(data, dict):
            return data
        string = data.get("string")
        if isinstance(string, dict) and len(string) == 1 and "kind" not in string:
            ((kind, body),) = string.items()
            if kind == "preset" and isinstance(body, str):
                return {**data, "string": body}
            if kind in ("lumped", "geometry") and isinstance(body, dict):
                return {**data, "string": {"kind": kind, **body}}
        return data

    def plain(self) -> dict[str, Any]:
        """The model as plain JSON (what :func:`simcore.spec.model_plain.case_from_model`
        reads): unset options are absent, not null, so simcore's defaults apply."""
        return dict(self.model_dump(mode="json", exclude_none=True))


def _plain(model: ModelIn) -> dict[str, Any]:
    return model.plain()


# a request's ``model`` field: validated as ModelIn (its errors at their place), kept as
# the plain dict the jobs store and simcore reads
if TYPE_CHECKING:  # what the field holds once validated
    ModelDict = dict[str, Any]
else:
    ModelDict = Annotated[
        ModelIn, AfterValidator(_plain), PlainSerializer(lambda v: v, return_type=dict[str, Any])
    ]

STRING = TypeAdapter(StringIn)
FORMATION = TypeAdapter(CustomFormation)
CURVE = TypeAdapter(CurveIn)
MODEL = TypeAdapter(ModelIn)


class InputError(ParameterError):
    """JSON that the schema refuses; ``lines`` say each problem, where it sits."""

    def __init__(self, lines: Sequence[str], field: str) -> None:
        self.lines = list(lines)
        ValueError.__init__(self, "; ".join(self.lines))
        self.field, self.value, self.bound, self.unit = field, None, "", ""


def read(adapter: TypeAdapter[Any], where: str, data: Any) -> Any:
    """``data`` validated by ``adapter``; :class:`InputError` with every problem named
    under ``where`` (``string``, ``formation``...)."""
    try:
        return adapter.validate_python(data)
    except ValidationError as exc:
        raise InputError(describe(exc.errors(), _root(adapter), where), where) from None


def read_json(adapter: TypeAdapter[Any], where: str, option: str, text: str) -> Any:
    """``text`` parsed as JSON (the error naming ``option``) and validated as :func:`read`."""
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        raise InputError(
            [f"{option}: not valid JSON ({exc.msg} at character {exc.pos})"], where
        ) from None
    return read(adapter, where, data)


def _root(adapter: TypeAdapter[Any]) -> Any:
    return getattr(adapter, "_type", None)


# -- messages ----------------------------------------------------------------------------


def dotted(loc: Iterable[Any]) -> str:
    """``string.lumped.stiffness_nm_per_rad[2]``; a union's tag equal to its field's name
    (``model``'s object branch is tagged ``model``) is said once."""
    out, last = "", None
    for p in loc:
        if p == last and isinstance(p, str):
            continue
        last = p
        if isinstance(p, int):
            out += f"[{p}]"
        else:
            out += ("." if out else "") + str(p)
    return out


def describe(errors: Sequence[Any], root: Any, where: str = "") -> list[str]:
    """One line per pydantic error: the dotted place, then what is wrong in words."""
    lines = []
    for e in errors:
        loc = [p for p in tag_loc(e) if p != "body"]
        place = dotted([where, *loc] if where else loc) or "body"
        lines.append(f"{place}: {message(e, root)}")
    return lines


def tag_loc(error: Any) -> list[Any]:
    """The error's place; a ``kind`` that picks no branch is blamed on ``kind`` itself."""
    loc = list(error.get("loc", ()))
    tag = (error.get("ctx") or {}).get("discriminator")
    if error.get("type") in ("union_tag_invalid", "union_tag_not_found") and tag == "'kind'":
        loc.append("kind")
    return loc


def message(error: Any, root: Any) -> str:
    """A pydantic error in words: an unknown key with the field it was probably meant to be,
    a bound with its unit, a non-finite number said as such."""
    kind = error.get("type", "")
    loc = [p for p in error.get("loc", ()) if p != "body"]
    value = error.get("input")
    if kind == "extra_forbidden":
        guess = did_you_mean(root, loc, value)
        return "unknown field" + (f"; did you mean {guess}?" if guess else "")
    if isinstance(value, float) and not math.isfinite(value):
        return f"must be a finite number, not {value}"
    if kind == "string_kind" and isinstance(value, dict) and len(value) == 1:
        (old,) = value
        if old in ("lumped", "geometry"):  # the CLI's shape before the one language
            return (f'{{"{old}": {{...}}}} is the older form; write {{"kind": "{old}", ...}}'
                    " (the fields beside kind)")  # fmt: skip
    ctx = error.get("ctx") or {}
    if kind == "union_tag_invalid":
        return f"{ctx.get('tag')!r} is not a kind here; one of {ctx.get('expected_tags')}"
    if kind == "union_tag_not_found":
        return f"required field kind, missing; one of {ctx.get('expected_tags')}"
    if (
        kind == "string_pattern_mismatch"
        and (error.get("ctx") or {}).get("pattern") == NAME_PATTERN
    ):
        return f"must be a name: {NAME_HELP}"
    text = str(error.get("msg", ""))
    if kind == "missing":
        return "required field, missing"
    unit = unit_of(root, loc)
    if unit and kind in ("less_than_equal", "less_than", "greater_than", "greater_than_equal"):
        text += f" {unit}"
    return text


def did_you_mean(root: Any, loc: Sequence[Any], value: Any) -> str | None:
    """The field an unknown key at ``loc`` was probably meant to be, or None: ``bit`` given
    as ``{"radius_m": ...}`` is ``bit_radius_m``; else the closest name by spelling."""
    if not loc or not isinstance(loc[-1], str):
        return None
    key = loc[-1]
    names = sorted(_fields_at(root, loc[:-1]))
    if not names:
        return None
    if isinstance(value, dict):
        joined = [f"{key}_{sub}" for sub in value if f"{key}_{sub}" in names]
        if joined:
            return ", ".join(joined)
    close = difflib.get_close_matches(key, names, n=1, cutoff=0.6)
    if close:
        return close[0]
    prefixed = [n for n in names if n.startswith(f"{key}_") or key.startswith(f"{n}_")]
    return prefixed[0] if len(prefixed) == 1 else None


_UNIT = re.compile(r"\[([^\]]+)\]")


def unit_of(root: Any, loc: Sequence[Any]) -> str | None:
    """The unit in the description of the field at ``loc`` (``[N m]``), or None."""
    path = list(loc)
    while path and isinstance(path[-1], int):  # an entry of a list: the list's field
        path.pop()
    if not path or not isinstance(path[-1], str):
        return None
    for model in _models_at(root, path[:-1]):
        info = model.model_fields.get(path[-1])
        if info is not None:
            found = _UNIT.search(info.description or "")
            if found:
                return f"[{found.group(1)}]"
            for meta in _metadata(info.annotation):
                found = _UNIT.search(getattr(meta, "description", None) or "")
                if found:
                    return f"[{found.group(1)}]"
    return None


def _metadata(tp: Any) -> list[Any]:
    out: list[Any] = []
    for t in _branches(tp):
        out.extend(getattr(t, "__metadata__", ()))
    return out


def _fields_at(root: Any, loc: Sequence[Any]) -> set[str]:
    return {name for m in _models_at(root, loc) for name in m.model_fields}


def _models_at(root: Any, loc: Sequence[Any]) -> list[type[BaseModel]]:
    """The models whose fields sit at ``loc`` below ``root`` (a model or a type), following
    fields, list entries and the tags of tagged unions as pydantic writes them in a loc."""
    current: list[Any] = [root]
    for part in loc:
        nxt: list[Any] = []
        for tp in current:
            for branch, tag in _tagged(tp):
                if isinstance(part, str) and tag == part:
                    nxt.append(branch)
            if isinstance(part, str) and not nxt:  # Field(discriminator="kind"): its literal
                nxt.extend(b for b in _branches(tp) if part in _kinds(b))
            if nxt:
                continue
            for branch in _branches(tp):
                if isinstance(part, int):
                    origin = typing.get_origin(branch)
                    if origin in (list, tuple):
                        nxt.extend(typing.get_args(branch)[:1])
                elif isinstance(branch, type) and issubclass(branch, BaseModel):
                    info = branch.model_fields.get(part)
                    if info is not None:
                        nxt.append(_full(info))
        current = nxt
    return [
        b
        for tp in current
        for b in _branches(tp)
        if isinstance(b, type) and issubclass(b, BaseModel)
    ]


def _kinds(tp: Any) -> tuple[Any, ...]:
    """The values a model's ``kind`` literal takes (its tag in a ``kind`` union)."""
    if not (isinstance(tp, type) and issubclass(tp, BaseModel)):
        return ()
    info = tp.model_fields.get("kind")
    return () if info is None else typing.get_args(info.annotation)


def _full(info: Any) -> Any:
    """A field's annotation with its metadata (pydantic keeps a Discriminator apart)."""
    if info.metadata:
        return Annotated[(info.annotation, *info.metadata)]
    return info.annotation


def _tagged(tp: Any) -> list[tuple[Any, str]]:
    """The ``Annotated[X, Tag(t)]`` branches reachable from ``tp``."""
    out: list[tuple[Any, str]] = []
    for t in (tp,):
        if typing.get_origin(t) is Annotated:
            base, *meta = typing.get_args(t)
            tags = [m.tag for m in meta if isinstance(m, Tag)]
            if tags:
                out.append((base, tags[0]))
                continue
            out.extend(_tagged(base))
        elif _is_union(t):
            for a in typing.get_args(t):
                out.extend(_tagged(a))
    return out


def _is_union(tp: Any) -> bool:
    return typing.get_origin(tp) in (Union, types.UnionType)


def _branches(tp: Any) -> list[Any]:
    """``tp`` without Annotated and unions: the plain types it may be."""
    if typing.get_origin(tp) is Annotated:
        return _branches(typing.get_args(tp)[0])
    if _is_union(tp):
        return [b for a in typing.get_args(tp) for b in _branches(a)]
    return [tp]


__all__ = ["CURVE", "FORMATION", "MODEL", "STRING", "InputError", "ModelDict", "ModelIn",
           "describe", "did_you_mean", "read", "read_json"]  # fmt: skip
