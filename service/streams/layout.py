"""The viewer's layout for a stream's run: its archive's own topics (:mod:`.archive`), not a
simulated run's string: top speed beside the estimated bit speed, surface torque beside the
estimated torque on bit, and the severity over the stream's window."""

from __future__ import annotations

from typing import Any

from ..archive.layout import _PALETTE, _path, _plot, _split, layout_document


def stream_layout() -> dict[str, Any]:
    """A Lichtblick/Foxglove layout of a stream archive's ``/surface``, ``/estimate`` and
    ``/events`` channels (SI, as archived)."""
    config_by_id = {
        "Plot!speed": _plot("Top speed and the bit's, estimated", [
            _path("/surface.top_speed_rad_s", _PALETTE[0], "top speed"),
            _path("/estimate.bit_speed_rad_s", _PALETTE[1], "bit speed (estimate)"),
        ], "rad/s"),
        "Plot!torque": _plot("Surface torque and torque on bit, estimated", [
            _path("/surface.surface_torque_nm", _PALETTE[2], "surface torque"),
            _path("/estimate.bit_torque_nm", _PALETTE[3], "torque on bit (estimate)"),
        ], "N m"),
        "Plot!severity": _plot("Severity over the stream's window", [
            _path("/events.ssi", _PALETTE[1], "SSI"),
            _path("/events.stick_fraction", _PALETTE[0], "stick fraction"),
        ], "1"),
    }  # fmt: skip
    return layout_document(
        config_by_id,
        _split(_split("Plot!speed", "Plot!torque", "column", 50), "Plot!severity", "column", 70),
    )
