"""A steady-state Kalman filter and Rauch-Tung-Striebel smoother on the chain's own model.

The model (:mod:`.chain`) is linear with constant coefficients, so the filter's gain and the
smoother's gain converge to constants: they are computed once (a discrete algebraic Riccati
equation and a Stein equation) and the record is run through two fixed linear recursions.
A stored log is smoothed (each sample uses the whole record, so the bit's estimate has no
lag); the band is the smoother's stationary standard deviation.

Kalman (1960); Rauch, Tung and Striebel, AIAA J. 3 (1965) 1445; the discrete noise by Van
Loan, IEEE TAC 23 (1978) 395. See docs/model.md, "Seeing downhole from the surface".
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.linalg import expm, solve_discrete_are, solve_discrete_lyapunov

from ..spec.drillstring import DrillString
from .chain import ChainStateSpace, chain_state_space, fastest_free_period_s, link_torque_row
from .constrained import smooth_with_stuck
from .options import EstimateOptions
from .signals import SurfaceSignals
from .stick_rule import held, rounded_stops

# the speeds' own process noise, relative to the unknown torque's: the chain's model error
SPEED_NOISE_RELATIVE = 1e-2
# reruns with the stuck intervals imposed (simcore.estimate.constrained): the first where the
# free estimate is below the threshold, the second where the first rerun is; more creep (each
# imposed stop pulls its neighbours below the threshold), measured in docs/validation.md
STUCK_PASSES = 2
# a rounded stop's tangents are taken this many filter memories either side of its bottom
REACH_MEMORIES = 1.0
# the reruns start from a wide prior: the record may open with the bit stuck, not rotating
DIFFUSE = 1e4
# the random walk's time is chosen among these multiples of its default by likelihood
TIME_FACTORS = (0.01, 0.1, 1.0, 10.0, 100.0)


@dataclass(frozen=True)
class Outputs:
    """Each estimated quantity's series and its standard deviation (constant: stationary)."""

    values: dict[str, np.ndarray]
    std: dict[str, np.ndarray]
    stuck_passes: int = 0
    bit_torque_time_s: float = float("nan")


def discretise(a: np.ndarray, qc: np.ndarray, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """``(A_d, Q_d)`` of ``dx = A x dt + dW``, ``E[dW dW^T] = Q_c dt`` (Van Loan's block)."""
    n = a.shape[0]
    block = np.zeros((2 * n, 2 * n))
    block[:n, :n] = -a
    block[:n, n:] = qc
    block[n:, n:] = a.T
    e = expm(block * dt)
    ad = e[n:, n:].T
    qd = ad @ e[:n, n:]
    return ad, 0.5 * (qd + qd.T)


def _scales(string: DrillString, ss: ChainStateSpace, speed: float, torque: float) -> np.ndarray:
    _, k, _ = string.arrays()
    s = np.ones(ss.n_states)
    n = ss.n_elements
    s[: n - 1] = torque / k
    s[n - 1 : 2 * n - 1] = speed
    s[2 * n - 1 :] = torque
    if ss.has_filter:
        s[-2] = speed
    return s


def initial_state(string: DrillString, ss: ChainStateSpace, w0: float, tm: float) -> np.ndarray:
    """Steady rotation at the first sample's speed and torque: every element at ``w0``, each
    link carrying the motor's torque less the losses above it."""
    _, k, _ = string.arrays()
    n = ss.n_elements
    d = string.wall_damping()
    loss = np.concatenate([[string.drive_damping_nms_per_rad + d[0]], d[1:]]) * w0
    loss[-1] += string.bit.damping_nms_per_rad * w0
    carried = tm - np.cumsum(loss)  # carried[i]: the torque below element i
    x = np.zeros(ss.n_states)
    x[: n - 1] = carried[:-1] / k
    x[ss.speed(0) : ss.speed(n - 1) + 1] = w0
    x[ss.rock_torque] = carried[-1]
    x[ss.motor_torque] = tm
    if ss.has_filter:
        x[-2], x[-1] = w0, tm
    return x


@dataclass(frozen=True)
class Design:
    """The discrete model and the steady gains for one random-walk time ``t_bt``."""

    t_bt: float
    scale: np.ndarray
    ad: np.ndarray
    qd: np.ndarray
    cm: np.ndarray
    r: np.ndarray
    p_pred: np.ndarray
    gain: np.ndarray

    def log_likelihood(self, y: np.ndarray, x0: np.ndarray) -> float:
        """Gaussian log-likelihood of the record's innovations under this design (the
        noise's maximum-likelihood choice; e.g. Shumway and Stoffer, *Time Series Analysis
        and Its Applications*, sec. 6.3), the first tenth left out as the start-up."""
        _, xp = _filter(self.ad, self.cm, self.gain, y, x0)
        nu = y - xp @ self.cm.T
        s = self.cm @ self.p_pred @ self.cm.T + self.r
        nu = nu[len(nu) // 10 :]
        quad = np.einsum("mi,ij,mj->m", nu, np.linalg.inv(s), nu)
        return float(-0.5 * (np.sum(quad) + len(nu) * np.log(np.linalg.det(s))))


def unit_process_noise(string: DrillString, ss: ChainStateSpace) -> np.ndarray:
    """The continuous process noise's diagonal for a torque scale of 1 N m and a random-walk
    time of 1 s: the noise of a design is this times ``torque_scale**2 / t_bt``."""
    n = ss.n_elements
    j = np.asarray(string.inertia_kg_m2)
    q = np.zeros(ss.n_states)
    q[ss.rock_torque] = q[ss.motor_torque] = 1.0
    q[ss.speed(0) : ss.speed(n - 1) + 1] = (SPEED_NOISE_RELATIVE / j) ** 2
    return q


def signal_scales(signals: SurfaceSignals) -> tuple[float, float]:
    """``(torque, speed)``: the record's mean magnitudes, the scales of its state."""
    t_scale = max(float(np.mean(np.abs(signals.torque_nm))), 1e-9)
    w_scale = max(float(np.mean(np.abs(signals.speed_rad_s))), 1e-9)
    return t_scale, w_scale


def design(
    string: DrillString, ss: ChainStateSpace, signals: SurfaceSignals, t_bt: float
) -> Design:
    t_scale, w_scale = signal_scales(signals)
    q = unit_process_noise(string, ss) * t_scale**2 / t_bt
    s = _scales(string, ss, w_scale, t_scale)
    a = ss.a * s[None, :] / s[:, None]  # x = S x~
    cm = ss.c * s[None, :]
    ad, qd = discretise(a, np.diag(q / s**2), signals.dt_s)
    return steady_gain(t_bt, s, ad, qd, cm, signals)


def steady_gain(
    t_bt: float,
    s: np.ndarray,
    ad: np.ndarray,
    qd: np.ndarray,
    cm: np.ndarray,
    signals: SurfaceSignals,
) -> Design:
    """The design of the scaled discrete model ``(ad, qd, cm)``: the measurement noise of
    ``signals`` and the steady Riccati solution and gain."""
    r = np.diag([signals.speed_noise_rad_s**2, signals.torque_noise_nm**2])
    qd = qd + 1e-12 * np.eye(len(s))  # stabilisable in every direction, for the Riccati solver
    p_pred = solve_discrete_are(ad.T, cm.T, qd, r)
    p_pred = 0.5 * (p_pred + p_pred.T)
    gain = p_pred @ cm.T @ np.linalg.inv(cm @ p_pred @ cm.T + r)
    return Design(t_bt, s, ad, qd, cm, r, p_pred, gain)


def kalman_estimate(
    string: DrillString, signals: SurfaceSignals, options: EstimateOptions
) -> Outputs:
    """Bit speed, torque on bit (the link above the bit), bit-rock torque and total twist,
    smoothed over the record, with their standard deviations.

    Without ``options.bit_torque_time_s`` the random walk's time is the one of
    :data:`TIME_FACTORS` times a tenth of the chain's fastest free period that makes the
    record's innovations most likely."""
    ss = chain_state_space(string, options.sensor_time_constant_s)
    y = np.column_stack([signals.speed_rad_s, signals.torque_nm])
    x0_si = initial_state(string, ss, float(y[0, 0]), float(y[0, 1]))
    if options.bit_torque_time_s is not None:
        d = design(string, ss, signals, options.bit_torque_time_s)
    else:
        base = 0.1 * fastest_free_period_s(string)
        trials = [design(string, ss, signals, f * base) for f in TIME_FACTORS]
        d = max(trials, key=lambda t: t.log_likelihood(y, x0_si / t.scale))
    ad, qd, cm, r, p_pred, gain = d.ad, d.qd, d.cm, d.r, d.p_pred, d.gain
    s = d.scale
    p_filt = (np.eye(ss.n_states) - gain @ cm) @ p_pred
    smooth = p_filt @ ad.T @ np.linalg.inv(p_pred)
    p_smooth = solve_discrete_lyapunov(smooth, p_filt - smooth @ p_pred @ smooth.T)
    x0 = x0_si / s
    xf, xp = _filter(ad, cm, gain, y, x0)
    xs = _smooth(smooth, xf, xp)
    rows = _output_rows(string, ss) * s[None, :]
    m = len(y)
    var = np.tile(np.diag(rows @ p_smooth @ rows.T), (m, 1))
    stuck = np.zeros(m, dtype=bool)
    threshold = options.stick_threshold_rad_s
    # stops the free smoother rounded off (simcore.estimate.stick_rule), kept in every pass
    reach = int(np.ceil(REACH_MEMORIES * memory_s(ad, cm, gain)))  # samples
    bottoms = rounded_stops(xs @ rows[0], threshold, reach)
    bottoms = held(bottoms, xs @ rows[1], options.static_torque_nm)
    for _ in range(STUCK_PASSES):
        now = (xs @ rows[0] < threshold) | bottoms
        if not now.any() or np.array_equal(now, stuck):
            break
        stuck = now
        xs, ps = smooth_with_stuck(ad, qd, cm, r, y, x0, DIFFUSE * p_pred, rows[0], stuck)
        var = np.einsum("oi,mij,oj->mo", rows, ps, rows)
    est = xs @ rows.T
    names = ("bit_speed", "bit_torque", "rock_torque", "twist")
    return Outputs(
        values={nm: est[:, i] for i, nm in enumerate(names)},
        std={nm: np.sqrt(np.maximum(var[:, i], 0.0)) for i, nm in enumerate(names)},
        stuck_passes=int(stuck.any()),
        bit_torque_time_s=d.t_bt,
    )


def memory_s(ad: np.ndarray, cm: np.ndarray, gain: np.ndarray, dt_s: float = 1.0) -> float:
    """The steady filter's memory: the time constant of its slowest closed-loop mode
    (``(I - K C) A_d``), over which it rounds a corner of the bit's speed, in units of
    ``dt_s`` (samples by default)."""
    lam = np.abs(np.linalg.eigvals((np.eye(len(ad)) - gain @ cm) @ ad))
    slowest = float(np.clip(np.max(lam), 1e-300, 1.0 - 1e-12))
    return -dt_s / np.log(slowest)


def _output_rows(string: DrillString, ss: ChainStateSpace) -> np.ndarray:
    n = ss.n_elements
    rows = np.zeros((4, ss.n_states))
    rows[0, ss.speed(n - 1)] = 1.0
    rows[1] = link_torque_row(string, ss, n - 2)
    rows[2, ss.rock_torque] = 1.0
    rows[3, : n - 1] = 1.0
    return rows


def _filter(
    ad: np.ndarray, cm: np.ndarray, gain: np.ndarray, y: np.ndarray, x0: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Filtered states and one-step predictions (the prediction of sample k is ``xp[k]``)."""
    m = len(y)
    xf = np.empty((m, len(x0)))
    xp = np.empty((m, len(x0)))
    x = x0
    for i in range(m):
        xp[i] = x
        x = x + gain @ (y[i] - cm @ x)
        xf[i] = x
        x = ad @ x
    return xf, xp


def _smooth(smooth: np.ndarray, xf: np.ndarray, xp: np.ndarray) -> np.ndarray:
    xs = np.empty_like(xf)
    xs[-1] = xf[-1]
    for i in range(len(xf) - 2, -1, -1):
        xs[i] = xf[i] + smooth @ (xs[i + 1] - xp[i + 1])
    return xs
