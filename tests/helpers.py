"""What the simcore and validation tests share: the paper's cases and closed forms, the
calibration's starting guess. Test modules import from here, never from each other."""

from __future__ import annotations

import os
import shutil

import numpy as np
import pytest

from simcore import ConstantTorqueDrive, SimulationCase, presets
from simcore.results.measured import MeasuredSeries
from simcore.spec.drillstring import Bit, DrillString
from simcore.spec.drive import ImposedSpeedDrive
from simcore.spec.formation import Formation
from simcore.spec.friction_curve import GeneralisedStribeckCurve
from simcore.spec.friction_law import Bristles
from simcore.studies.calibrate_params import apply
from simcore.studies.lab_rig import rig_case

# formation: (K_R, M kN, C_2, h, mu_c, mu_s), Table 2 of Wang et al. (2023), written out here
# rather than read from simcore; lambda = 0.68, C_p = C_h = 1
TABLE2 = {
    "soft": (0.0038, 10.0, 3.26, 0.70, 0.15, 0.4),
    "medium_hard": (0.0020, 20.0, 3.82, 0.75, 0.35, 0.6),
    "hard": (0.0008, 30.0, 4.68, 0.80, 0.45, 0.7),
}
LAMBDA = 0.68
# a start away from the lab rig's true values (simcore.studies.lab_rig.TRUE)
GUESS = {"mu_s": 0.65, "mu_c": 0.6, "stiffness": 8.0, "drive_inertia": 0.6, "bit_inertia": 0.12,
         "ki": 1.5}  # fmt: skip


def base_case(
    torque_nm: float = 9400.0, wob_n: float = 97_347.0, duration_s: float = 100.0, drive=None
) -> SimulationCase:
    """The paper's base case (Table 1, from rest) at a given torque and WOB."""
    return SimulationCase(
        string=presets.wang2023(),
        formation=presets.wang2023_base(),
        drive=drive or ConstantTorqueDrive(torque_nm),
        wob_n=wob_n,
        duration_s=duration_s,
    )


def eq6(name: str, wob_kn: float, n_rpm: np.ndarray | float) -> np.ndarray:
    """The paper's ROP (eq. 6) [m/h] by hand, W in kN and n in r/min (tests/validation/test_rop_eq6.py)."""
    k_r, m_kn, c2, h, _, _ = TABLE2[name]
    return k_r * max(wob_kn - m_kn, 0.0) * np.maximum(n_rpm, 0.0) ** LAMBDA / (1.0 + c2 * h)


def start_from_guess(fit: list[str]) -> SimulationCase:
    """The lab rig with the parameters ``fit`` moved to :data:`GUESS`."""
    return apply(rig_case(), {n: GUESS[n] for n in fit})


def chromium() -> str:
    """The chromium the browser tests drive (``$CHROMIUM`` or on the path); fails without."""
    path = (
        os.environ.get("CHROMIUM") or shutil.which("chromium") or shutil.which("chromium-browser")
    )
    if not path:
        pytest.fail(
            "no chromium: install Debian's package (apt-get install chromium) or set CHROMIUM"
        )
    return path


def sensed(truth: MeasuredSeries, tau_s: float, speed_noise: float, torque_noise: float,
           seed: int = 0) -> MeasuredSeries:  # fmt: skip
    """What surface sensors report: a first-order filter (exact for a piecewise-linear
    input's samples, ZOH) and white noise; nothing downhole."""
    rng = np.random.default_rng(seed)
    t = truth.t_s
    dt = float(t[1] - t[0])
    a = np.exp(-dt / tau_s)

    def lag(x: np.ndarray) -> np.ndarray:
        y = np.empty_like(x)
        y[0] = x[0]
        for i in range(1, len(x)):
            y[i] = a * y[i - 1] + (1 - a) * x[i - 1]
        return y

    return MeasuredSeries(
        t_s=t,
        top_speed_rad_s=lag(np.asarray(truth.top_speed_rad_s)) + rng.normal(0, speed_noise, len(t)),
        surface_torque_nm=lag(np.asarray(truth.surface_torque_nm))
        + rng.normal(0, torque_noise, len(t)),
        source="sensed",
    )


def sliding_case(speed: float) -> SimulationCase:
    """A two-inertia string whose top turns at ``speed``; a viscous, Gaussian curve (rising
    with speed past v_s) so that steady sliding there is stable."""
    string = DrillString.from_lumped(
        drive_inertia_kg_m2=0.5,
        bit_inertia_kg_m2=0.1,
        stiffness_nm_per_rad=[10.0],
        damping_nms_per_rad=[2.0],
        drive_damping_nms_per_rad=0.0,
        bit=Bit(radius_m=0.02, damping_nms_per_rad=0.3),
    )
    curve = GeneralisedStribeckCurve(
        stribeck_speed_rad_s=0.5, shape_exponent=2.0, viscous_s_per_rad=0.05
    )
    f = Formation("sliding", mu_c=0.4, mu_s=0.6, curve=curve, bristles=Bristles(2e3, 0.5))
    return SimulationCase(string, f, ImposedSpeedDrive(speed), 500.0, 30.0)
