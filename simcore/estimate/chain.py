"""The lumped chain's own dynamics as a linear state-space model, for the Kalman smoother.

Between events the chain of :mod:`simcore.physics.chain` is linear in its twists and speeds;
the only nonlinear part is the bit-rock torque, which is what an estimator does not know.
It becomes a state of its own, a random walk (the "unknown input" of a stick-slip observer:
the friction law is not assumed, so a stuck bit, whose torque is whatever holds it, and a
slipping one are the same model). The motor's torque, measured, is a random walk too, so
that both surface signals are measurements with noise rather than one an exact input.

State, in this order::

    theta_0 .. theta_{N-2}   twist of each link, phi_i - phi_{i+1}       [rad]
    w_0 .. w_{N-1}           speed of each element, drive first            [rad/s]
    T_r                      bit-rock torque, resisting (positive)         [N m]
    T_m                      motor torque                                  [N m]
    s_w, s_T                 the sensors' first-order filter outputs (only when tau > 0)

    d theta_i / dt = w_i - w_{i+1}
    J_0 dw_0 / dt  = T_m - (c_r + d_0) w_0 - tau_0
    J_i dw_i / dt  = tau_{i-1} - tau_i - d_i w_i
    J_b dw_b / dt  = tau_{N-2} - (c_b + d_b) w_b - T_r
    tau_i = k_i theta_i + c_i (w_i - w_{i+1})
    tau ds / dt    = x - s          (x = w_0 or T_m)

Measured: ``[w_0, T_m]`` or, with a sensor filter, ``[s_w, s_T]``. See docs/model.md,
"Seeing downhole from the surface".
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..spec.drillstring import DrillString


@dataclass(frozen=True)
class ChainStateSpace:
    """``dx/dt = A x + noise``, ``y = C x + noise``; index helpers for the outputs."""

    a: np.ndarray
    c: np.ndarray
    n_elements: int
    has_filter: bool

    @property
    def n_states(self) -> int:
        return self.a.shape[0]

    def theta(self, i: int) -> int:
        return i

    def speed(self, i: int) -> int:
        return self.n_elements - 1 + i

    @property
    def rock_torque(self) -> int:
        return 2 * self.n_elements - 1

    @property
    def motor_torque(self) -> int:
        return 2 * self.n_elements


def chain_state_space(string: DrillString, sensor_time_constant_s: float) -> ChainStateSpace:
    """The linear model above for ``string``, with the sensors' filter when ``tau > 0``."""
    j, k, c = string.arrays()
    n = string.n_elements
    d = string.wall_damping()
    filt = sensor_time_constant_s > 0.0
    ns = 2 * n + 1 + (2 if filt else 0)
    a = np.zeros((ns, ns))
    th = np.arange(n - 1)
    w = n - 1 + np.arange(n)
    a[th, w[:-1]] = 1.0
    a[th, w[1:]] = -1.0
    # tau_i as a row over the state: k_i on theta_i, c_i on w_i, -c_i on w_{i+1}
    tau = np.zeros((n - 1, ns))
    tau[th, th] = k
    tau[th, w[:-1]] = c
    tau[th, w[1:]] = -c
    rows = np.zeros((n, ns))
    rows[:-1] -= tau  # each element loses the link below it
    rows[1:] += tau  # and gains the link above it
    rows[np.arange(n), w] -= d
    rows[0, w[0]] -= string.drive_damping_nms_per_rad
    rows[-1, w[-1]] -= string.bit.damping_nms_per_rad
    rows[0, 2 * n] += 1.0  # motor torque drives element 0
    rows[-1, 2 * n - 1] -= 1.0  # the rock resists the bit
    a[w] = rows / j[:, None]
    if filt:
        sw, st = 2 * n + 1, 2 * n + 2
        a[sw, w[0]], a[sw, sw] = 1.0 / sensor_time_constant_s, -1.0 / sensor_time_constant_s
        a[st, 2 * n], a[st, st] = 1.0 / sensor_time_constant_s, -1.0 / sensor_time_constant_s
        measured = (sw, st)
    else:
        measured = (w[0], 2 * n)
    cm = np.zeros((2, ns))
    cm[0, measured[0]] = 1.0
    cm[1, measured[1]] = 1.0
    return ChainStateSpace(a=a, c=cm, n_elements=n, has_filter=filt)


def link_torque_row(string: DrillString, ss: ChainStateSpace, i: int) -> np.ndarray:
    """The row ``r`` with ``tau_i = r @ x`` (link ``i``'s torque)."""
    _, k, c = string.arrays()
    r = np.zeros(ss.n_states)
    r[ss.theta(i)] = k[i]
    r[ss.speed(i)] = c[i]
    r[ss.speed(i + 1)] = -c[i]
    return r


def fastest_free_period_s(string: DrillString) -> float:
    """Period of the chain's highest natural mode with the drive free [s]."""
    j, k, _ = string.arrays()
    n = len(j)
    stiff = np.zeros((n, n))
    for i, ki in enumerate(k):
        stiff[i : i + 2, i : i + 2] += ki * np.array([[1.0, -1.0], [-1.0, 1.0]])
    scaled = stiff / np.sqrt(np.outer(j, j))
    omega = float(np.sqrt(max(np.max(np.linalg.eigvalsh(scaled)), 1e-300)))
    return 2.0 * np.pi / omega
