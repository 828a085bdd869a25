"""Plain-dict descriptions of strings and formations (as a user writes them in JSON).

A string is ``{"kind": "lumped", ...}`` or ``{"kind": "geometry", ...}`` (the shape of the
CLI's JSON, the API and stored models), which is the same as the older ``{"lumped": {...}}``
and ``{"geometry": {...}}`` read below. It is ``{"preset": NAME}``, or lumped values
``{"lumped": {...}}`` with the keyword
arguments of :meth:`DrillString.from_lumped` (plus ``bit_radius_m`` and
``bit_damping_nms_per_rad``), or ``{"geometry": {...}}`` with ``pipe`` and ``collar``
sections (keyword arguments of :class:`simcore.spec.geometry.Section`) and the arguments of
:func:`simcore.spec.geometry.from_geometry`, or ``{"geometry": {"sections": [...], ...}}``:
any number of sections top to bottom (each with ``n_elements`` or ``element_length_m``),
``bit`` ``{"radius_m", "damping_nms_per_rad"}``, an optional ``damping`` rule
``{"kind": ..., ...}`` (:mod:`simcore.spec.damping`) and the other arguments of
:func:`simcore.spec.geometry.from_sections`. A formation is ``{"preset": NAME}`` or the fields
of :class:`Formation` with an optional ``rop`` object of :class:`RopParameters` fields and
an optional ``curve`` object ``{"kind": ..., ...}`` of
:data:`simcore.spec.friction_curve.FRICTION_CURVES` (without one, ``stribeck_gamma_s_per_rad``
sets the default Stribeck curve's gamma, as before the curve table) and an optional
``bristles`` object ``{"stiffness_per_rad", "damping_s_per_rad"}`` (the LuGre law's).
Unknown keys are refused with the field named.
"""

from __future__ import annotations

import inspect
from collections.abc import Mapping, Sequence
from typing import Any

from ..errors import ParameterError
from .bounds import check
from .damping import damping_from_dict
from .drillstring import Bit, DrillString
from .formation import Formation, RopParameters
from .friction_curve import curve_from_dict
from .friction_law import Bristles
from .geometry import Section, from_geometry, from_sections
from .presets import formation_preset, string_preset


def _call(cls: Any, field: str, data: Any) -> Any:
    """``cls(**data)``, refusing a non-object or unknown / missing keys with the field named."""
    if not isinstance(data, Mapping):
        raise ParameterError(field, data, "an object")
    try:
        inspect.signature(cls).bind(**data)
    except TypeError as exc:
        raise ParameterError(field, sorted(data), f"the fields of {cls.__name__} ({exc})") from None
    return cls(**data)


def _object(field: str, data: Any) -> dict[str, Any]:
    if not isinstance(data, Mapping):
        raise ParameterError(field, data, "an object")
    return dict(data)


def string_from_dict(data: Mapping[str, Any]) -> DrillString:
    if isinstance(data, Mapping) and data.get("kind") in ("lumped", "geometry"):
        # the API's shape, {"kind": "lumped", ...}, the one every face writes
        body = {k: v for k, v in data.items() if k != "kind"}
        return string_from_dict({str(data["kind"]): body})
    if not isinstance(data, Mapping) or len(data) != 1:
        raise ParameterError(
            "string", data, "one of {'preset': ...}, {'lumped': {...}}, {'geometry': {...}}"
        )
    ((kind, body),) = data.items()
    if kind == "preset":
        return string_preset(str(body))
    if kind == "lumped":
        body = _object("string.lumped", body)
        bit = Bit(
            radius_m=body.pop("bit_radius_m", 0.155),
            damping_nms_per_rad=body.pop("bit_damping_nms_per_rad", 50.0),
        )
        return _call(DrillString.from_lumped, "string.lumped", {**body, "bit": bit})
    if kind == "geometry" and isinstance(body, Mapping) and "sections" in body:
        return _sections_string(_object("string.geometry", body))
    if kind == "geometry":
        body = _object("string.geometry", body)
        sections = {
            part: _call(
                Section,
                f"string.geometry.{part}",
                {
                    "label": f"string.{part}",
                    **_object(f"string.geometry.{part}", body.pop(part, {})),
                },
            )
            for part in ("pipe", "collar")
        }
        pipe, collar = sections["pipe"], sections["collar"]
        bit = Bit(
            radius_m=body.pop("bit_radius_m", 0.10795),
            damping_nms_per_rad=body.pop("bit_damping_nms_per_rad", 50.0),
        )
        return _call(
            from_geometry, "string.geometry", {**body, "pipe": pipe, "collar": collar, "bit": bit}
        )
    raise ParameterError("string", kind, "'preset', 'lumped' or 'geometry'")


def _section(index: int, data: Any) -> Section:
    """One entry of ``sections``: ``n_elements`` or ``element_length_m``, not both."""
    field = f"string.geometry.sections[{index}]"
    body = _object(field, data)
    body.setdefault("label", f"section_{index + 1}")
    if ("n_elements" in body) == ("element_length_m" in body):
        raise ParameterError(field, sorted(body), "exactly one of n_elements, element_length_m")
    if "element_length_m" in body:
        return _call(Section.of_element_length, field, body)
    return _call(Section, field, body)


def _sections_string(body: dict[str, Any]) -> DrillString:
    """``{"sections": [...], "bit": {...}, "damping": {"kind": ...}, ...}``, top to bottom."""
    sections = body.pop("sections")
    if isinstance(sections, str | bytes) or not isinstance(sections, Sequence) or not sections:
        raise ParameterError("string.geometry.sections", sections, "a non-empty list of sections")
    secs = [_section(i, s) for i, s in enumerate(sections)]
    bit = _call(
        Bit,
        "string.geometry.bit",
        body.pop("bit", {"radius_m": 0.10795, "damping_nms_per_rad": 50.0}),
    )
    if "damping" in body:
        body["damping"] = damping_from_dict(body["damping"])
    return _call(from_sections, "string.geometry", {**body, "sections": secs, "bit": bit})


def formation_from_dict(data: Mapping[str, Any]) -> Formation:
    body = _object("formation", data)
    if set(body) == {"preset"}:
        return formation_preset(str(body["preset"]))
    rop = body.pop("rop", None)
    body.setdefault("name", "custom")
    rop_obj = _call(RopParameters, "formation.rop", rop) if rop is not None else None
    if body.get("bristles") is not None:
        body["bristles"] = _call(Bristles, "formation.bristles", body["bristles"])
    if "curve" in body:
        if "stribeck_gamma_s_per_rad" in body:
            raise ParameterError(
                "formation.stribeck_gamma_s_per_rad",
                body["stribeck_gamma_s_per_rad"],
                "absent when formation.curve is given (a stribeck curve takes gamma_s_per_rad)",
            )
        body["curve"] = curve_from_dict(body["curve"])
    elif "stribeck_gamma_s_per_rad" in body:  # the shorthand; None would mean "not given"
        check("formation.stribeck_gamma_s_per_rad", body["stribeck_gamma_s_per_rad"])
    return _call(Formation, "formation", {**body, "rop": rop_obj})
