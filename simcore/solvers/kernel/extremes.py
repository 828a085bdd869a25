"""Located extremes of one component of a step's quartic interpolant, compiled.

On a step the component is ``w(x) = y + h (Q0 x + Q1 x^2 + Q2 x^3 + Q3 x^4)``,
``x = (t - t_old) / h`` in ``[0, 1]``. Its extremes on ``[x_lo, x_hi]`` are at the ends
and at the roots of the cubic ``p(x) = Q0 + 2 Q1 x + 3 Q2 x^2 + 4 Q3 x^3`` inside. The
roots of ``p'`` (a quadratic, closed form) cut ``[x_lo, x_hi]`` into at most three pieces
on which ``p`` is monotone, so each piece holds at most one root, bracketed by a sign
change and found by Newton's method safeguarded by bisection. The same algorithm, in
numpy over many steps, is :func:`simcore.results.segments.speed_extremes` (without the kernel's
shortcut for a slope that cannot change sign on the step, which changes no result).
"""

from __future__ import annotations

import math

from ._jit import borrowing

NEWTON_ITERATIONS = 60
# a root located to dx misses the extreme by |w''| (h dx)^2 / 2: nothing at this dx
X_TOL = 1e-12


@borrowing
def _slope(q0, q1, q2, q3, x):
    return q0 + x * (2.0 * q1 + x * (3.0 * q2 + x * 4.0 * q3))


@borrowing
def _root(q0, q1, q2, q3, u, v, pu):
    """The root of the cubic in ``[u, v]``, where it changes sign (``pu = p(u)``)."""
    x = 0.5 * (u + v)
    for _ in range(NEWTON_ITERATIONS):
        p = _slope(q0, q1, q2, q3, x)
        if p == 0.0:
            return x
        if (p > 0.0) == (pu > 0.0):
            u = x
        else:
            v = x
        dp = 2.0 * q1 + x * (6.0 * q2 + x * 12.0 * q3)
        xn = x - p / dp if dp != 0.0 else 0.5 * (u + v)
        if not (u < xn < v):
            xn = 0.5 * (u + v)
        if abs(xn - x) <= X_TOL:
            return xn
        x = xn
    return x


@borrowing
def _piece(Q, y_old, h, c, u, v, wmax, wmin):
    """Fold the extreme of the piece ``[u, v]`` (``p`` monotone there) into ``wmax, wmin``."""
    q0, q1, q2, q3 = Q[0, c], Q[1, c], Q[2, c], Q[3, c]
    pu = _slope(q0, q1, q2, q3, u)
    pv = _slope(q0, q1, q2, q3, v)
    if (pu > 0.0 and pv < 0.0) or (pu < 0.0 and pv > 0.0):
        x = _root(q0, q1, q2, q3, u, v, pu)
        w = y_old[c] + h * (x * (q0 + x * (q1 + x * (q2 + x * q3))))
        wmax = max(wmax, w)
        wmin = min(wmin, w)
    return wmax, wmin


@borrowing
def _turning(Q, y_old, h, c, x_lo, x_hi, wmax, wmin):
    """The interior extremes: cut at the turning points of ``p``, one root per piece."""
    # the turning points of p: roots of 12 q3 x^2 + 6 q2 x + 2 q1 (stable quadratic formula)
    a = 6.0 * Q[3, c]
    b = 3.0 * Q[2, c]
    k = Q[1, c]
    r1 = math.inf
    r2 = math.inf
    disc = b * b - 4.0 * a * k
    if disc >= 0.0:
        q = -0.5 * (b + math.copysign(math.sqrt(disc), b))
        if a != 0.0:
            r1 = q / a
        if q != 0.0:
            r2 = k / q
    c1 = min(r1, r2)
    if not (x_lo < c1 < x_hi):
        c1 = x_lo
    c2 = max(r1, r2)
    if not (c1 < c2 < x_hi):
        c2 = c1
    # one call site: the three pieces [x_lo, c1], [c1, c2], [c2, x_hi] (some may be empty)
    u = x_lo
    for k in range(3):
        v = c1 if k == 0 else (c2 if k == 1 else x_hi)
        wmax, wmin = _piece(Q, y_old, h, c, u, v, wmax, wmin)
        u = v
    return wmax, wmin


@borrowing
def fold_extremes(Q, y_old, h, c, x_lo, x_hi, wmax, wmin):
    """``(max(wmax, max w), min(wmin, min w))`` of component ``c`` over ``[x_lo, x_hi]``."""
    q0, q1, q2, q3 = Q[0, c], Q[1, c], Q[2, c], Q[3, c]
    w_lo = y_old[c] + h * (x_lo * (q0 + x_lo * (q1 + x_lo * (q2 + x_lo * q3))))
    w_hi = y_old[c] + h * (x_hi * (q0 + x_hi * (q1 + x_hi * (q2 + x_hi * q3))))
    wmax = max(wmax, w_lo, w_hi)
    wmin = min(wmin, w_lo, w_hi)
    # most steps have no root: p on [0, 1] lies in the hull of its Bernstein coefficients
    b1 = q0 + q1 * (2.0 / 3.0)
    b2 = q0 + q1 * (4.0 / 3.0) + q2
    b3 = q0 + 2.0 * q1 + 3.0 * q2 + 4.0 * q3
    if min(q0, b1, b2, b3) > 0.0 or max(q0, b1, b2, b3) < 0.0:
        return wmax, wmin
    return _turning(Q, y_old, h, c, x_lo, x_hi, wmax, wmin)
