"""A stuck bit's speed is exactly zero: the smoother run again with that as a measurement.

The linear smoother cannot know that the bit stops dead: it rounds the kink where the bit
sticks and lets the estimate swing a little below zero. Where its estimate says the bit is
stuck, the rerun adds the pseudo-measurement ``w_b = 0`` (a state constraint imposed as a
perfect measurement; D. Simon, "Kalman filtering with state constraints: a survey of linear
and nonlinear algorithms", IET Control Theory Appl. 4 (2010) 1303, section 2.2) and
smooths again with the time-varying gains this makes (Rauch, Tung and Striebel 1965).
Repeated a few times, the stuck intervals settle where the surface signals put them.
"""

from __future__ import annotations

import numpy as np

# variance of the pseudo-measurement, relative to the speed sensor's (a near-perfect one)
STUCK_VARIANCE_RELATIVE = 1e-4


def smooth_with_stuck(
    ad: np.ndarray,
    qd: np.ndarray,
    cm: np.ndarray,
    r: np.ndarray,
    y: np.ndarray,
    x0: np.ndarray,
    p0: np.ndarray,
    bit_row: np.ndarray,
    stuck: np.ndarray,
) -> tuple[np.ndarray, np.ndarray]:
    """Smoothed states and covariances of the record ``y`` with ``w_b = 0`` measured (row
    ``bit_row``) at the samples where ``stuck``; ``x0``, ``p0``: the prior at the first sample.

    Returns:
        ``(xs, ps)``: the smoothed states ``(m, n)`` and their covariances ``(m, n, n)``.
    """
    m, n = len(y), len(x0)
    r_stuck = STUCK_VARIANCE_RELATIVE * float(r[0, 0])
    c_stuck = np.vstack([cm, bit_row])
    r_full = np.zeros((3, 3))
    r_full[:2, :2] = r
    r_full[2, 2] = r_stuck
    xf = np.empty((m, n))
    xp = np.empty((m, n))
    pf = np.empty((m, n, n))
    pp = np.empty((m, n, n))
    x, p = x0, p0
    eye = np.eye(n)
    for i in range(m):
        xp[i], pp[i] = x, p
        if stuck[i]:
            c, rr, yy = c_stuck, r_full, np.array([y[i, 0], y[i, 1], 0.0])
        else:
            c, rr, yy = cm, r, y[i]
        s = c @ p @ c.T + rr
        k = np.linalg.solve(s, c @ p).T
        x = x + k @ (yy - c @ x)
        ikc = eye - k @ c
        p = ikc @ p @ ikc.T + k @ rr @ k.T  # Joseph form: stays symmetric positive
        xf[i], pf[i] = x, p
        x = ad @ x
        p = ad @ p @ ad.T + qd
    xs = np.empty_like(xf)
    ps = np.empty_like(pf)
    xs[-1], ps[-1] = xf[-1], pf[-1]
    for i in range(m - 2, -1, -1):
        g = np.linalg.solve(pp[i + 1], ad @ pf[i]).T
        xs[i] = xf[i] + g @ (xs[i + 1] - xp[i + 1])
        ps[i] = pf[i] + g @ (ps[i + 1] - pp[i + 1]) @ g.T
    return xs, ps
