"""How an estimate is made: the method, what is known of the sensors, the band's width.

Physics (the string) and data (the surface signals) are passed separately; this holds only
the estimator's own choices, checked once at construction.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..errors import ParameterError, check_nonnegative, check_positive
from ..results.threshold import STICK_THRESHOLD_RAD_S

AUTO = "auto"
KALMAN = "kalman"
WAVE = "wave"
METHOD_NAMES = (AUTO, KALMAN, WAVE)

# A chain of more elements than this is taken as a discretised distributed shaft (a
# geometry's string always is): its estimate is the wave equation's, not the chain's.
MAX_LUMPED_ELEMENTS = 12


@dataclass(frozen=True)
class EstimateOptions:
    """The estimator's choices.

    Attributes:
        method: ``"auto"`` (the wave-equation inversion for a distributed string, the Kalman
            smoother on the chain otherwise; :func:`simcore.estimate.choose_method`),
            ``"kalman"`` or ``"wave"``.
        sensor_time_constant_s: the surface sensors' first-order filter (0: none); the
            estimators undo it (the Kalman smoother as two states, the wave inversion by
            ``1 + s tau``).
        speed_noise_rad_s, torque_noise_nm: standard deviation of the surface signals'
            white noise per sample; None: estimated from the record (second differences).
        bit_torque_time_s: the unknown torque on bit is a random walk that can move by its
            own size (the mean surface torque) in this time; None: chosen by the likelihood
            of the record's innovations among 0.01 to 100 times a tenth of the chain's
            fastest free period (the break-away of a stuck bit is that fast).
        cutoff_hz: the wave inversion keeps frequencies below this (its inverse grows with
            the string's losses and the sensor filter's correction); None: a quarter of the
            sample rate, lowered to where the inverse's noise gain reaches 10.
        band_sigma: the band is the estimate +- this many standard deviations.
        stick_threshold_rad_s: the estimate's figures count the bit as stuck below this.
        static_torque_nm: the bit's static friction capacity ``mu_s WOB R_bit`` (a
            case's ``static_limit_nm``); the Kalman smoother's stops end where the string's
            torque at the bit passes it (Karnopp's rule, :mod:`simcore.estimate.stick_rule`).
            None: not known, the stops end where the smoothed speed leaves zero.
    """

    method: str = AUTO
    sensor_time_constant_s: float = 0.0
    speed_noise_rad_s: float | None = None
    torque_noise_nm: float | None = None
    bit_torque_time_s: float | None = None
    cutoff_hz: float | None = None
    band_sigma: float = 2.0
    stick_threshold_rad_s: float = STICK_THRESHOLD_RAD_S
    static_torque_nm: float | None = None

    def __post_init__(self) -> None:
        if self.method not in METHOD_NAMES:
            raise ParameterError("estimate.method", self.method, f"one of {list(METHOD_NAMES)}")
        check_nonnegative("estimate.sensor_time_constant_s", self.sensor_time_constant_s, "s")
        for name, unit in (
            ("speed_noise_rad_s", "rad/s"),
            ("torque_noise_nm", "N m"),
            ("bit_torque_time_s", "s"),
            ("cutoff_hz", "Hz"),
            ("static_torque_nm", "N m"),
        ):
            value = getattr(self, name)
            if value is not None:
                object.__setattr__(self, name, check_positive(f"estimate.{name}", value, unit))
        check_positive("estimate.band_sigma", self.band_sigma)
        check_nonnegative("estimate.stick_threshold_rad_s", self.stick_threshold_rad_s, "rad/s")
