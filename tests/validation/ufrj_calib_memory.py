"""Static friction curves against a friction law with memory (LuGre), on the UFRJ record.

A study, not the product's solver (the compiled kernel has no memory law): the bit of the
UFRJ rig on NOTE.md's shaft (stiffness 3.2 N m/rad, damping 0.046 N m s/rad, bit inertia
0.003 kg m^2, bit radius 0.05 m) driven by the record's measured top speed and WOB (a
hindcast), integrated here with a fixed step, under

* ``static``: the generalised Stribeck curve ``T = R W (mu_c + (mu_s - mu_c)
  exp(-(w / v_s)^delta))``, the bit locked in stick until the shaft's torque passes the
  break-away ``R W mu_s`` (the product's hybrid law);
* ``lugre``: the LuGre law of C. Canudas de Wit, H. Olsson, K.J. Astrom, P. Lischinsky,
  "A new model for control of systems with friction", IEEE Trans. Automatic Control 40(3)
  (1995) 419-425: a bristle deflection ``z`` with ``dz/dt = w - sigma_0 |w| z / g(w)``,
  ``T = sigma_0 z + sigma_1 dz/dt``, ``g`` the same Stribeck curve in torque.

Each law's parameters are fitted on 0.5-7.5 s (Nelder-Mead on the stick fraction, the bit
speed's waveform correlation and the torque on bit's mean and rms misfit; for a static
curve also without the torque), then the other windows predicted. Run: ``python -m tests.validation.ufrj_calib_memory`` (about a minute;
needs numba). The record: F.F. Real, D.M. Lobo, T.G. Ritto, F.A.N.C. Pinto, J. Petroleum
Sci. Eng. 170 (2018) 755-762.
"""

from __future__ import annotations

import numba
import numpy as np
from scipy.optimize import least_squares, minimize

from tests.validation.ufrj_calib import record

R_M, K, C, J = 0.05, 3.2, 0.046, 0.003
THRESHOLD = 2.0 * np.pi / 30.0  # 2 r/min
DT_S, WARMUP_S = 2e-5, 1.0
WINDOWS = ((0.5, 7.5), (8.0, 11.0), (12.0, 27.8))


@numba.njit(cache=True)
def _static(w_top, wob, dt, mu_s, mu_c, v_s, delta):  # noqa: ANN001, ANN202
    n = len(w_top)
    w_out, t_out = np.empty(n), np.empty(n)
    twist, w, stuck = 0.0, w_top[0], False
    for i in range(n):
        shaft = K * twist + C * (w_top[i] - w)
        brk = R_M * wob[i] * mu_s
        if stuck and abs(shaft) > brk:
            stuck = False
        if stuck:
            w, tf = 0.0, shaft
        else:
            if w != 0.0:
                g = mu_c + (mu_s - mu_c) * np.exp(-((abs(w) / v_s) ** delta))
                tf = np.sign(w) * R_M * wob[i] * g
            else:
                tf = np.sign(shaft) * brk
            nxt = w + dt * (shaft - tf) / J
            if w > 0.0 and nxt <= 0.0 and abs(shaft) <= brk:
                nxt, stuck = 0.0, True
            w = nxt
        twist += dt * (w_top[i] - w)
        w_out[i], t_out[i] = w, tf
    return w_out, t_out


@numba.njit(cache=True)
def _lugre(w_top, wob, dt, mu_s, mu_c, v_s, delta, sigma0, sigma1):  # noqa: ANN001, ANN202
    n = len(w_top)
    w_out, t_out = np.empty(n), np.empty(n)
    twist, w = 0.0, w_top[0]
    z = R_M * wob[0] * mu_c / sigma0
    for i in range(n):
        shaft = K * twist + C * (w_top[i] - w)
        g = R_M * wob[i] * (mu_c + (mu_s - mu_c) * np.exp(-((abs(w) / v_s) ** delta)))
        a = sigma0 * abs(w) / g
        z = (z + dt * w) / (1.0 + dt * a)  # implicit in the bristle's relaxation
        tf = sigma0 * z + sigma1 * (w - a * z)
        w += dt * (shaft - tf) / J
        twist += dt * (w_top[i] - w)
        w_out[i], t_out[i] = w, tf
    return w_out, t_out


def hindcast(law: str, p: np.ndarray, window: tuple[float, float]) -> dict[str, float]:
    s = record().window(*window)
    t = s.t_s
    grid = np.arange(t[0] - WARMUP_S, t[-1], DT_S)
    w_top = np.interp(grid, t, s.top_speed_rad_s)
    wob = np.interp(grid, t, s.wob_n)
    w, tf = (_static if law == "static" else _lugre)(w_top, wob, DT_S, *p)
    w, tf = np.interp(t, grid, w), np.interp(t, grid, tf)
    wm, tm = s.bit_speed_rad_s, s.bit_torque_nm
    ok = bool(np.all(np.isfinite(w)))
    return {
        "stick": float(np.mean(np.abs(w) < THRESHOLD)) if ok else np.nan,
        "stick_measured": float(np.mean(np.abs(wm) < THRESHOLD)),
        "rho": float(np.corrcoef(wm, w)[0, 1]) if ok else np.nan,
        "torque_mean": float(np.mean(tf)),
        "torque_mean_measured": float(np.mean(tm)),
        "torque_rms_misfit": float(np.sqrt(np.mean((tf - tm) ** 2))),
    }


def _loss(law: str, p: np.ndarray, torque: bool) -> float:
    f = hindcast(law, p, WINDOWS[0])
    if not np.isfinite(f["stick"]):
        return 1e6
    loss = ((f["stick"] - f["stick_measured"]) / 0.01) ** 2 + ((1 - f["rho"]) / 0.05) ** 2
    if torque:
        loss += ((f["torque_mean"] - f["torque_mean_measured"]) / 0.05) ** 2
        loss += (f["torque_rms_misfit"] / 0.3) ** 2
    return loss


def torque_curve() -> np.ndarray:
    """The static curve least squares puts through the measured torque on bit against bit
    speed in slip, on 0.5-7.5 s (what the torque data alone say)."""
    s = record().window(*WINDOWS[0])
    slip = s.bit_speed_rad_s > 2 * THRESHOLD
    w, wob, tm = s.bit_speed_rad_s[slip], s.wob_n[slip], s.bit_torque_nm[slip]

    def r(p: np.ndarray) -> np.ndarray:
        return R_M * wob * (p[1] + (p[0] - p[1]) * np.exp(-((w / p[2]) ** p[3]))) - tm

    return least_squares(r, [0.109, 0.03, 10.0, 2.0], bounds=([0, 0, 0.5, 0.5], [1, 1, 50, 10])).x


def fitted(law: str, start: np.ndarray, torque: bool = True) -> np.ndarray:
    """``law``'s parameters fitted on 0.5-7.5 s; ``torque`` False: on the stick fraction
    and the waveform only (what a static curve needs to stick as measured)."""
    lo = {"static": [0.0, 0.0, 1.0, 0.5], "lugre": [0.0, 0.0, 1.0, 0.5, 10.0, 1e-3]}[law]
    hi = {"static": [0.3, 0.3, 80.0, 8.0], "lugre": [0.3, 0.3, 80.0, 8.0, 1e4, 3.0]}[law]

    def loss(x: np.ndarray) -> float:
        p = np.asarray(x)
        if np.any(p < lo) or np.any(p > hi) or p[1] >= p[0]:
            return 1e6
        return _loss(law, p, torque)

    return minimize(loss, start, method="Nelder-Mead", options={"maxfev": 300}).x


if __name__ == "__main__":
    curve = torque_curve()
    rows = [
        ("static, the torque's curve", "static", curve),
        ("static, fitted", "static", fitted("static", curve)),
        # started from a lower, flatter curve (a grid's best): from the torque's curve the
        # simplex stays in that curve's basin
        (
            "static, fitted without the torque",
            "static",
            fitted("static", np.array([0.08, 0.05, 25.0, 2.0]), torque=False),
        ),
        ("lugre, fitted", "lugre", fitted("lugre", np.array([*curve, 300.0, 0.3]))),
    ]
    for label, law, p in rows:
        print(f"{label}: {np.array2string(p, precision=4)}")
        for w in WINDOWS:
            f = hindcast(law, p, w)
            print(f"  {w}: stick {f['stick']:.3f} (measured {f['stick_measured']:.3f}), "
                  f"rho {f['rho']:.2f}, torque mean {f['torque_mean']:.2f} "
                  f"(measured {f['torque_mean_measured']:.2f}), "
                  f"rms misfit {f['torque_rms_misfit']:.2f} N m")  # fmt: skip
