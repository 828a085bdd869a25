"""One entry point: the bit's speed, torque on bit and twist of a record from its surface.

``estimate(string, series)`` reads the top speed and surface torque of a measured record,
chooses the method for the string (:func:`choose_method`: the wave-equation inversion for a
distributed string, a Kalman smoother on the lumped chain otherwise), and hands back the
estimate with its band, the stick-slip figures of the estimated bit speed (the code of
``measure``, :func:`simcore.results.figures.measured_figures`) and, where the record holds
a downhole signal too, the comparison. docs/model.md, "Seeing downhole from the surface".
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace

import numpy as np

from ..errors import ParameterError
from ..results.figures import measured_figures
from ..results.measured import MeasuredSeries
from ..spec.drillstring import DrillString
from .kalman import Outputs, kalman_estimate
from .options import AUTO, KALMAN, MAX_LUMPED_ELEMENTS, WAVE, EstimateOptions
from .result import Comparison, Estimate
from .signals import SurfaceSignals, surface_signals
from .wave import pieces_of, wave_estimate


def _kalman(
    string: DrillString, signals: SurfaceSignals, options: EstimateOptions
) -> tuple[Outputs, slice, dict[str, float]]:
    out = kalman_estimate(string, signals, options)
    return out, slice(None), {"bit_torque_time_s": out.bit_torque_time_s}


def _wave(
    string: DrillString, signals: SurfaceSignals, options: EstimateOptions
) -> tuple[Outputs, slice, dict[str, float]]:
    tau = pieces_of(string).travel_time_s
    drop = int(np.ceil(tau / signals.dt_s))
    m = len(signals.t_s)
    if m - 2 * drop < 16:
        raise ParameterError(
            "time",
            f"{signals.t_s[-1] - signals.t_s[0]:.4g}",
            "longer than twice the string's travel time plus 16 samples (the wave inversion "
            f"drops the travel time at each end), {2 * tau + 16 * signals.dt_s:.4g}",
            "s",
        )
    out, cutoff = wave_estimate(string, signals, options)
    return out, slice(drop, m - drop), {"cutoff_hz": cutoff, "travel_time_s": tau}


# method name -> the estimator: (outputs, the valid samples, its own numbers)
METHODS: dict[str, Callable[..., tuple[Outputs, slice, dict[str, float]]]] = {
    KALMAN: _kalman,
    WAVE: _wave,
}


def choose_method(string: DrillString) -> tuple[str, str]:
    """``(method, why)`` for ``string``: a geometry's string (or a chain of more than
    :data:`MAX_LUMPED_ELEMENTS` elements) is a distributed shaft, inverted exactly by the
    wave equation; a short lumped chain (a rig's two inertias, the paper's four) is its own
    model, observed by the Kalman smoother."""
    if string.depth_m is not None:
        return WAVE, "a string from its geometry: a distributed shaft (wave-equation inversion)"
    if string.n_elements > MAX_LUMPED_ELEMENTS:
        return WAVE, (
            f"a chain of {string.n_elements} elements (> {MAX_LUMPED_ELEMENTS}): a discretised "
            "shaft (wave-equation inversion)"
        )
    return KALMAN, f"a lumped chain of {string.n_elements} elements (Kalman smoother on it)"


def estimate(
    string: DrillString, series: MeasuredSeries, *, options: EstimateOptions | None = None
) -> Estimate:
    """The downhole estimate of ``series`` (its top speed and surface torque) for ``string``.

    Returns:
        An :class:`Estimate`: bit speed, torque on bit, rock torque and twist with their
        standard deviations, the figures of the estimated bit speed and, for each downhole
        signal ``series`` holds (bit speed, bit torque), the comparison with it.

    Raises:
        ParameterError: the record lacks top speed or surface torque, is too short for the
            method, or an option is out of range.
    """
    options = options or EstimateOptions()
    if options.method == AUTO:
        method, why = choose_method(string)
    else:
        method, why = options.method, "chosen by the caller"
    signals = surface_signals(series, options.speed_noise_rad_s, options.torque_noise_nm)
    out, keep, details = METHODS[method](string, signals, options)
    t = signals.t_s[keep]
    values = {k: np.ascontiguousarray(v[keep]) for k, v in out.values.items()}
    std = {k: np.ascontiguousarray(v[keep]) for k, v in out.std.items()}
    threshold = options.stick_threshold_rad_s
    if method == WAVE:  # the smoother imposes its stops; the inverse's noise would make some
        threshold = max(threshold, options.band_sigma * float(np.median(std["bit_speed"])))
    details["stick_threshold_rad_s"] = threshold
    est_series = MeasuredSeries(
        t_s=t,
        bit_speed_rad_s=values["bit_speed"],
        top_speed_rad_s=signals.speed_rad_s[keep],
        bit_torque_nm=values["bit_torque"],
        surface_torque_nm=signals.torque_nm[keep],
        source=f"estimate of {series.source}" if series.source else "estimate",
    )
    figures = measured_figures(est_series, stick_threshold_rad_s=threshold)
    return Estimate(
        t_s=t,
        values=values,
        std=std,
        method=method,
        method_reason=why,
        band_sigma=options.band_sigma,
        figures=figures,
        comparisons=_comparisons(series, t, values, std, options),
        surface={"top_speed": signals.speed_rad_s[keep], "surface_torque": signals.torque_nm[keep]},
        noise={"speed_rad_s": signals.speed_noise_rad_s, "torque_nm": signals.torque_noise_nm},
        details=details,
        string_name=string.name,
        source=series.source,
    )


# a downhole signal of the record -> the estimated quantity it is compared with
COMPARED = {"bit_speed": "bit_speed", "bit_torque": "bit_torque"}


def _comparisons(
    series: MeasuredSeries,
    t: np.ndarray,
    values: dict[str, np.ndarray],
    std: dict[str, np.ndarray],
    options: EstimateOptions,
) -> tuple[Comparison, ...]:
    out = []
    for signal, quantity in COMPARED.items():
        x = series.signal(signal)
        if x is None:
            continue
        measured = np.interp(t, series.t_s, x)
        est = values[quantity]
        kw = {"bit_speed_rad_s": measured} if signal == "bit_speed" else {"bit_torque_nm": measured}
        figures = measured_figures(
            replace(MeasuredSeries(t_s=t, **kw), source=series.source or "measured"),
            stick_threshold_rad_s=options.stick_threshold_rad_s,
        )
        both = np.std(measured) > 0 and np.std(est) > 0
        out.append(
            Comparison(
                signal=signal,
                measured=figures,
                correlation=float(np.corrcoef(measured, est)[0, 1]) if both else float("nan"),
                rms_error=float(np.sqrt(np.mean((est - measured) ** 2))),
                band_coverage=float(
                    np.mean(np.abs(est - measured) <= options.band_sigma * std[quantity])
                ),
            )
        )
    return tuple(out)
