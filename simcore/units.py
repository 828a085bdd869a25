"""Unit conversions, in one place.

simcore is SI throughout (N, N m, rad, rad/s, s, m). The drilling domain speaks kN,
kN m and r/min; the ROP formula of Wang et al. (2023), eq. 6, takes WOB in kN and the
bit speed in r/min. Every such conversion goes through this module.
"""

from __future__ import annotations

import math

RAD_S_PER_RPM = 2.0 * math.pi / 60.0
SECONDS_PER_HOUR = 3600.0


def rpm_to_rad_s(rpm: float) -> float:
    return rpm * RAD_S_PER_RPM


def rad_s_to_rpm(rad_s: float) -> float:
    return rad_s / RAD_S_PER_RPM


def n_to_kn(newton: float) -> float:
    return newton / 1000.0


def kn_to_n(kilonewton: float) -> float:
    return kilonewton * 1000.0


def nm_to_knm(newton_metre: float) -> float:
    return newton_metre / 1000.0


def knm_to_nm(kilonewton_metre: float) -> float:
    return kilonewton_metre * 1000.0
