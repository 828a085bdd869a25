"""A finished stream archive as a run row (kind ``stream``), listed in /v1/runs like others.

The row is built from the finished archive alone (its metadata: the model, the request; its
``/estimate`` and ``/surface`` messages), so a stream closed by request and one a restart
closed (:func:`.archive.recover`) are recorded by the same code. The figures are those of
a measured downhole record, computed from the estimated bit speed by the code ``measure``
uses (:func:`simcore.results.figures.measured_figures`) with the threshold the live filter
applied last: the requested one, raised to ``band_sigma`` times the estimate's standard
deviation under the full design (:func:`simcore.estimate.online.open_filter`; the
provisional filter of the stream's first samples has its own, in the first messages).
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
from mcap.reader import make_reader

import simcore
from simcore.results.figures import measured_figures
from simcore.results.measured import MeasuredSeries
from simcore.results.plain import finite_or_none, json_safe
from simcore.results.result import SUMMARY_FIELDS
from simcore.spec.model_plain import model_from_dict
from simcore.units import RAD_S_PER_RPM

KIND = "stream"


def _read(path: Path) -> tuple[dict[str, str], dict[str, list[dict[str, Any]]]]:
    meta: dict[str, str] = {}
    topics: dict[str, list[dict[str, Any]]] = {"/estimate": [], "/surface": []}
    with open(path, "rb") as f:
        reader = make_reader(f)
        for m in reader.iter_metadata():
            meta = dict(m.metadata)
        for _, channel, message in reader.iter_messages(topics=list(topics)):
            topics[channel.topic].append(json.loads(message.data))
    return meta, topics


def _column(rows: list[dict[str, Any]], key: str) -> np.ndarray:
    return np.array([r[key] for r in rows], dtype=np.float64)


def stream_run_row(path: Path, data_dir: Path) -> dict[str, Any] | None:
    """The run row of the finished archive at ``path`` (under ``data_dir``); None when it
    holds fewer than two estimates (a stream closed before its filter started) or no model
    (an archive of an older version)."""
    meta, topics = _read(path)
    if "model" not in meta or len(topics["/estimate"]) < 2:
        return None
    request = json.loads(meta.get("request", "{}"))
    model = json.loads(meta["model"])
    string, formation, drive, model_wob_n = model_from_dict(model)
    est, surf = topics["/estimate"], topics["/surface"]
    t = _column(est, "t_s")
    order = np.argsort(t, kind="stable")
    t = t[order]
    keep = np.concatenate([[True], np.diff(t) > 0])
    pick = order[keep]
    t = t[keep]
    surface_t = _column(surf, "t_s")
    at = np.clip(np.searchsorted(surface_t, t), 0, max(len(surface_t) - 1, 0))
    series = MeasuredSeries(
        t_s=t,
        bit_speed_rad_s=_column(est, "bit_speed_rad_s")[pick],
        bit_torque_nm=_column(est, "bit_torque_nm")[pick],
        top_speed_rad_s=_column(surf, "top_speed_rad_s")[at] if len(surf) else None,
        surface_torque_nm=_column(surf, "surface_torque_nm")[at] if len(surf) else None,
        source=path.name,
    )
    std = float(est[-1]["bit_speed_std_rad_s"])
    threshold = max(float(request.get("stick_threshold_rpm", 1.0)) * RAD_S_PER_RPM,
                    float(request.get("band_sigma", 2.0)) * std)  # fmt: skip
    figures = measured_figures(series, stick_threshold_rad_s=threshold)
    assert figures.bit is not None  # the series has a bit speed
    summary = figures.bit.to_dict()
    recovered = meta.get("recovered") == "true"
    wob_kn = request.get("wob_kn")
    sid = meta["stream_id"]
    levels = figures.levels
    return {
        "id": sid,
        "job_id": sid,
        "cell_index": 0,
        "kind": KIND,
        "status": "recovered" if recovered else "closed",
        "message": "closed by a restart: its archive up to the last flushed chunk"
        if recovered
        else "closed",
        **{k: json_safe(summary[k]) for k in SUMMARY_FIELDS if k != "settled_window_s"},
        "settled_window_start_s": finite_or_none(float(figures.bit.settled_window_s[0])),
        "settled_window_end_s": finite_or_none(float(figures.bit.settled_window_s[1])),
        "drive_kind": drive.kind,
        # the operating point the stream ran at: its mean surface signals
        "torque_nm": levels["surface_torque"].mean if "surface_torque" in levels else None,
        "speed_rad_s": levels["top_speed"].mean if "top_speed" in levels else None,
        "wob_n": float(wob_kn) * 1e3 if wob_kn is not None else float(model_wob_n),
        "duration_s": float(t[-1] - t[0]),
        "sample_hz": float(meta["sample_hz"]),
        "initial_state": None,
        "formation": request.get("formation") or formation.name,
        "formation_spec": json_safe(formation.to_dict()),
        "string_name": string.name,
        "string_spec": json_safe(string.to_dict()),
        "drive": json_safe(drive.to_dict()),
        "model_version": simcore.MODEL_VERSION,
        "archive_path": str(path.resolve().relative_to(data_dir.resolve())),
        "archive_bytes": path.stat().st_size,
        "result": json_safe(
            {
                "kind": KIND,
                "stream_id": sid,
                "recovered": recovered,
                "model_name": meta.get("model_name") or None,
                "figures": figures.to_dict(),
                "estimates": len(est),
                "request": request,
            }
        ),  # fmt: skip
    }
