"""How well a calibration recovers known parameters: docs/validation.md, 'Calibration on synthetic data'.

The synthetic lab rig of the tests (``simcore/studies/lab_rig.py``: two inertias, PI drive
at 1.5 rad/s, WOB 500 N; noise 1 % of range, a 40 Hz sensor filter), window 6-10 s, the
tests' search budget (population 6 per parameter, 8 generations, 10 local steps). Per
case: each fitted value's error, its curvature std, and the error in those stds; the
fitted model's period and stick fraction against the measured ones. Then the batch-means
std over 8 windows of a 16 s record for the surface-only case. Not a timing: no ratios.
"""

from __future__ import annotations

from simcore.studies.calibrate import CalibrationOptions, calibrate, figures_dict
from simcore.studies.calibrate_params import apply
from simcore.studies.lab_rig import TRUE, measure, rig_case

WINDOW = (6.0, 10.0)
GUESS = {"mu_s": 0.65, "mu_c": 0.6, "stiffness": 8.0, "drive_inertia": 0.6,
         "bit_inertia": 0.12, "ki": 1.5}  # fmt: skip
QUICK = CalibrationOptions(popsize=6, maxiter=8, local_nfev=10)
CASES = (
    ("all four", ["mu_s", "mu_c", "stiffness", "drive_inertia", "bit_inertia"], False),
    ("all four", ["mu_s", "mu_c", "stiffness", "ki"], False),
    ("surface only", ["mu_s", "mu_c"], True),
    ("surface only", ["mu_s", "mu_c", "ki"], True),
)


def _pct(a: float | None, b: float | None) -> str:
    return "-" if a is None or b is None or not b else f"{100 * (a / b - 1):+.2f} %"


def main() -> None:
    threshold = QUICK.stick_threshold_rad_s
    truth = figures_dict(measure(rig_case(), WINDOW, noise=0.0), threshold)
    for signals, fit, surface in CASES:
        measured = measure(rig_case(), WINDOW, surface_only=surface)
        cal = calibrate(apply(rig_case(), {n: GUESS[n] for n in fit}), measured, fit=fit,
                        options=QUICK)  # fmt: skip
        rows = ", ".join(
            f"{f.name} {_pct(f.value, TRUE[f.name])} ({f.stage}, "
            f"{abs(f.value - TRUE[f.name]) / f.std:.1f} std)"
            for f in cal.fitted
        )
        m, s = cal.comparison["measured"], cal.comparison["simulated"]
        stick = _pct(s["stick_fraction"], m["stick_fraction"] or truth["stick_fraction"])
        print(f"recovery {signals}: {rows}; period {_pct(s['period_s'], m['period_s'])}, "
              f"stick fraction {stick}{' (vs the truth)' if surface else ''}")  # fmt: skip
    fit = ["mu_s", "mu_c", "ki"]
    record = measure(rig_case(duration_s=22.0), (6.0, 22.0), surface_only=True)
    opts = CalibrationOptions(popsize=6, maxiter=8, local_nfev=10, bootstrap_windows=8)
    cal = calibrate(apply(rig_case(), {n: GUESS[n] for n in fit}), record, fit=fit, options=opts)
    assert cal.windows is not None
    for f in cal.fitted:
        half = cal.windows.half_width[f.name]
        print(f"windows surface only 16 s / 8: {f.name} {f.value:.4f} (error "
              f"{_pct(f.value, TRUE[f.name])}), curvature std {f.std:.4f}, window std "
              f"{f.window_std:.4f}, 95 % half-width {half:.4f}, truth inside: "
              f"{abs(f.value - TRUE[f.name]) <= (half or 0)}")  # fmt: skip


if __name__ == "__main__":
    main()
