"""One step of an L-stable implicit Runge-Kutta method for the chain, O(N), compiled.

The chain is linear except at its two ends: the drive (a PI loop, piecewise linear with
torque limits; a motor line; or an imposed speed) and the bit's friction (any friction curve
of :data:`simcore.spec.friction_curve.FRICTION_CURVES`, nonlinear; or the bit locked in stick).
So each implicit stage is solved *exactly*, not by a Newton iteration on the whole chain:

* with ``hg = h gamma`` and the stage written as ``Phi = Phi_b + hg W``,
  ``W' = (W - W_b) / hg``, the equations of motion ``M W' = -K Phi - (C + D) W + e_0 T_m
  + e_b T_f`` become the tridiagonal system ``A W = M W_b / hg - K Phi_b + e_0 T_m + e_b T_f``
  with ``A = M / hg + C + D + hg K`` (``K``, ``C``: the links; ``D``: damping to the wall,
  the drive's ``c_r`` included), symmetric positive definite;
* its solution is ``W = p + u_0 T_m(W_0) + u_b T_f(W_b)`` with ``p = A^-1 r``,
  ``u_0 = A^-1 e_0`` and ``u_b = A^-1 e_b``: two scalar unknowns, the drive and bit
  speeds, found by a 2 x 2 Newton iteration to rounding (the drive's PI state is
  eliminated exactly, region by region of its limiter); for an imposed speed the drive
  speed is known and the motor torque ``T_m`` is the unknown instead (the reaction);
* in stick the bit's row is the identity (its speed stays 0, its angle is held).

One factorisation (the Thomas algorithm, no pivoting needed for an SPD matrix) per step
serves all stages since every stage has the same ``gamma``.

The method is Hairer and Wanner's SDIRK4 (*Solving ODEs II*, 2nd ed., sec. IV.6, Table
6.5): 5 stages, order 4, L-stable and stiffly accurate (the step's result is its last
stage), with an embedded order-3 solution for the error estimate. L-stability is what
lets it step over the overdamped high modes of a refined chain (``c = beta k``) and a
stiff speed loop, which hold an explicit method to microseconds. The tableau's order
conditions are checked in the tests.
"""

from __future__ import annotations

import math

import numpy as np

from ...spec.codes import STICK
from ...spec.drive import CONSTANT_TORQUE, IMPOSED_SPEED, MOTOR_LINE, SPEED_PI
from ._jit import borrowing
from .dopri import (
    F_BIT_DAMPING,
    F_BRISTLES,
    F_CURVE_CODE,
    F_CURVE_RATE,
    F_CURVE_SHAPE,
    F_CURVE_VISCOUS,
    F_DRIVE_CODE,
    F_DRIVE_P0,
    F_HEADER,
    F_MU_C,
    F_MU_S,
    F_N,
    F_N_DRIVE_STATES,
    F_SET_RATE,
    F_SIGMA0,
    F_SIGMA1,
    bit_friction_coefficient,
    normal_torque_at,
    set_point_at,
)
from .friction_curve import lugre_stage

GAMMA = 0.25
# A (lower triangle, diagonal GAMMA), c, and the error weights b - b_hat
A_SDIRK = np.array(
    [
        [0.25, 0.0, 0.0, 0.0, 0.0],
        [0.5, 0.25, 0.0, 0.0, 0.0],
        [17.0 / 50.0, -1.0 / 25.0, 0.25, 0.0, 0.0],
        [371.0 / 1360.0, -137.0 / 2720.0, 15.0 / 544.0, 0.25, 0.0],
        [25.0 / 24.0, -49.0 / 48.0, 125.0 / 16.0, -85.0 / 12.0, 0.25],
    ]
)
C_SDIRK = np.array([0.25, 0.75, 11.0 / 20.0, 0.5, 1.0])
B_HAT = np.array([59.0 / 48.0, -17.0 / 96.0, 225.0 / 32.0, -85.0 / 12.0, 0.0])
E_SDIRK = A_SDIRK[4] - B_HAT
N_STAGES = 5
ERROR_EXPONENT = -0.25  # 1 / (order of the embedded solution + 1)
NEWTON_MAX = 40


def ground_offset(n: int) -> int:
    """Where the per-element wall damping starts in the extended flat model."""
    return F_HEADER + 3 * n - 2


@borrowing
def factor(fp, mode, hg, dd, ml):
    """Thomas factorisation of ``A`` for ``hg``: pivots ``dd`` and multipliers ``ml``."""
    n = int(fp[F_N])
    oj = F_HEADER
    ok = F_HEADER + n
    oc = F_HEADER + 2 * n - 1
    og = F_HEADER + 3 * n - 2
    prev_off = 0.0
    for i in range(n):
        diag = fp[oj + i] / hg + fp[og + i]
        if i > 0:
            diag += fp[oc + i - 1] + hg * fp[ok + i - 1]
        if i < n - 1:
            diag += fp[oc + i] + hg * fp[ok + i]
        sub = prev_off
        if i == n - 1 and mode == STICK:
            diag = 1.0
            sub = 0.0
        if i == 0:
            ml[0] = 0.0
            dd[0] = diag
        else:
            m = sub / dd[i - 1]
            ml[i] = m
            dd[i] = diag - m * prev_off
        if i < n - 1:
            prev_off = -(fp[oc + i] + hg * fp[ok + i])


@borrowing
def solve(fp, hg, dd, ml, r, x):
    """``x = A^-1 r`` with the factors of :func:`factor` (``r`` is left untouched)."""
    n = int(fp[F_N])
    ok = F_HEADER + n
    oc = F_HEADER + 2 * n - 1
    x[0] = r[0]
    for i in range(1, n):
        x[i] = r[i] - ml[i] * x[i - 1]
    x[n - 1] = x[n - 1] / dd[n - 1]
    for i in range(n - 2, -1, -1):
        x[i] = (x[i] + (fp[oc + i] + hg * fp[ok + i]) * x[i + 1]) / dd[i]


@borrowing
def drive_implicit(fp, w0, zb, hg, sp):
    """Motor torque, its slope in ``w0`` and the PI state of a stage whose drive speed is
    ``w0`` and set point ``sp``: the branch of each drive law (``dopri.drive_law``) that
    the stage's Newton iteration needs (an imposed speed is handled in :func:`stage`).

    The stage's ``Z = Z_b + hg z'(w0, Z)`` is linear in ``Z`` on each side of the limiter, so
    it is solved in closed form; the result is continuous in ``w0`` (the sides meet).
    """
    code = fp[F_DRIVE_CODE]
    if code == CONSTANT_TORQUE:
        return sp, 0.0, 0.0
    if code == MOTOR_LINE:
        slope = fp[F_DRIVE_P0 + 1]
        return slope * (sp - w0), -slope, 0.0
    if code != SPEED_PI:
        return math.nan, 0.0, 0.0
    kp = fp[F_DRIVE_P0 + 1]
    ki = fp[F_DRIVE_P0 + 2]
    tmax = fp[F_DRIVE_P0 + 3]
    tmin = fp[F_DRIVE_P0 + 4]
    err = sp - w0
    z = zb + hg * ki * err
    cmd = kp * err + z
    if tmin <= cmd <= tmax:
        return cmd, -(kp + hg * ki), z
    sat = tmax if cmd > tmax else tmin
    a = hg * ki / kp
    return sat, 0.0, (zb + a * sat) / (1.0 + a)


@borrowing
def bit_law(fp, s, wb, t):
    """Slip friction ``T_f`` at the bit speed ``wb`` (direction ``s``) at ``t`` and its slope
    ``d T_f / d w_b = sigma - c_b`` for the Newton iteration, for every friction curve."""
    nt = normal_torque_at(fp, t)
    mu, sigma = bit_friction_coefficient(fp, nt, s * wb)
    tf = -s * nt * mu - fp[F_BIT_DAMPING] * wb
    return tf, sigma - fp[F_BIT_DAMPING]


@borrowing
def bristle_law(fp, wb, zb, hg, t):
    """The LuGre law in a stage (:func:`.friction_curve.lugre_stage`) at ``t``: ``(T_f,
    d T_f / d w_b, Z)`` from the stage base's bristle deflection ``zb``."""
    return lugre_stage(
        fp[F_CURVE_CODE],
        fp[F_MU_C],
        fp[F_MU_S],
        fp[F_CURVE_RATE],
        fp[F_CURVE_SHAPE],
        fp[F_CURVE_VISCOUS],
        fp[F_SIGMA0],
        fp[F_SIGMA1],
        normal_torque_at(fp, t),
        fp[F_BIT_DAMPING],
        wb,
        zb,
        hg,
    )


@borrowing
def stage(fp, mode, s, tc, hg, dd, ml, u0, ub, base, y_guess, r, w, out):
    """Solve one stage at time ``tc`` from its base ``base = y_n + h sum_j a_ij K_j``;
    ``out`` = stage value.

    Returns False when the end equations have no solution the iteration finds (then the
    step is retried smaller).

    The two unknowns are the drive and bit speeds, except for an imposed speed: its
    drive speed is the base's plus ``hg`` times the set point's rate (exact: the set speed
    is linear on a piece), and the first unknown is the motor torque that holds it.
    """
    n = int(fp[F_N])
    oj = F_HEADER
    ok = F_HEADER + n
    kinematic = fp[F_DRIVE_CODE] == IMPOSED_SPEED
    pi_drive = fp[F_DRIVE_CODE] != CONSTANT_TORQUE  # the drive's torque is an unknown
    sp = set_point_at(fp, tc)
    wk = base[n] + hg * fp[F_SET_RATE]  # an imposed speed's stage value
    slip = mode != STICK
    zb = base[2 * n] if int(fp[F_N_DRIVE_STATES]) > 0 else 0.0
    # LuGre: the bristle's stage value follows from the bit's speed in closed form
    bristle = fp[F_BRISTLES] != 0.0
    iz = 2 * n + int(fp[F_N_DRIVE_STATES])
    zbr = base[iz] if bristle else 0.0
    zs = 0.0
    # r = M W_b / hg - K Phi_b
    for i in range(n):
        v = fp[oj + i] * base[n + i] / hg
        if i > 0:
            v -= fp[ok + i - 1] * (base[i] - base[i - 1])
        if i < n - 1:
            v -= fp[ok + i] * (base[i] - base[i + 1])
        r[i] = v
    if not slip:
        r[n - 1] = 0.0
    if not pi_drive:
        r[0] += sp
    solve(fp, hg, dd, ml, r, w)  # p
    # x0: the drive speed, or for an imposed speed the motor torque (its last stage's, or 0)
    x0 = y_guess[n]
    if kinematic:
        x0 = 0.0
    wb = y_guess[2 * n - 1] if slip else 0.0
    tm, dtm, z = sp, 0.0, 0.0
    tf, dtf = 0.0, 0.0
    ok_newton = False
    d0 = db = math.inf
    for _ in range(NEWTON_MAX):
        if kinematic:
            tm, dtm = x0, 0.0
        elif pi_drive:
            tm, dtm, z = drive_implicit(fp, x0, zb, hg, sp)
        else:
            tm = 0.0  # already in r
        if bristle:
            tf, dtf, zs = bristle_law(fp, wb, zbr, hg, tc)
        elif slip:
            tf, dtf = bit_law(fp, s, wb, tc)
        f1 = x0 - w[0] - u0[0] * tm - ub[0] * tf
        f2 = wb - w[n - 1] - u0[n - 1] * tm - ub[n - 1] * tf
        j11 = 1.0 - u0[0] * dtm
        j12 = -ub[0] * dtf
        j21 = -u0[n - 1] * dtm
        j22 = 1.0 - ub[n - 1] * dtf
        if kinematic:  # unknown T_m: the drive row says w[0] + u0 T_m + ub T_f = wk
            f1 = w[0] + u0[0] * tm + ub[0] * tf - wk
            j11 = u0[0]
            j12 = ub[0] * dtf
            j21 = -u0[n - 1]
        if not slip:
            f2, j12, j21, j22 = 0.0, 0.0, 0.0, 1.0
        if not pi_drive:
            f1, j11, j12, j21 = 0.0, 1.0, 0.0, 0.0
        det = j11 * j22 - j12 * j21
        if not det > 0.0:
            return False  # the stage's end equations fold over: a smaller step resolves it
        d0 = (f1 * j22 - f2 * j12) / det
        db = (j11 * f2 - j21 * f1) / det
        x0 -= d0
        wb -= db
        if abs(d0) <= 1e-14 * (1.0 + abs(x0)) and abs(db) <= 1e-14 * (1.0 + abs(wb)):
            ok_newton = True
            break
    # rounding can keep the last correction a few ulps above the test (or a limiter's kink
    # make it alternate): that close, the stage is solved as well as it can be
    if not ok_newton and not (
        abs(d0) <= 1e-11 * (1.0 + abs(x0)) and abs(db) <= 1e-11 * (1.0 + abs(wb))
    ):
        return False
    if kinematic:
        tm = x0
    elif pi_drive:
        tm, dtm, z = drive_implicit(fp, x0, zb, hg, sp)
    if bristle:
        tf, dtf, zs = bristle_law(fp, wb, zbr, hg, tc)
        out[iz] = zs
    elif slip:
        tf, dtf = bit_law(fp, s, wb, tc)
    for i in range(n):
        wi = w[i] + u0[i] * tm + ub[i] * tf
        out[n + i] = wi
        out[i] = base[i] + hg * wi
    if kinematic:  # exactly the prescribed speed (the solve leaves rounding)
        out[n] = wk
        out[0] = base[0] + hg * wk
    if not slip:
        out[2 * n - 1] = 0.0
        out[n - 1] = base[n - 1]
    if pi_drive and int(fp[F_N_DRIVE_STATES]) > 0:
        out[2 * n] = z
    return True


@borrowing
def sdirk_step(fp, mode, s, t, y, h, K, Y, work, rtol, atol, ns):
    """One SDIRK4 step of size ``h`` from ``y`` at ``t``.

    Fills ``K[0:5]`` (stage derivatives; ``K[4]`` is ``f(y_new)``) and ``Y`` (``y_new``).
    ``work`` is ``(8, ns)`` scratch. Returns the error norm (``inf`` if a stage failed).
    """
    n = int(fp[F_N])
    hg = h * GAMMA
    dd = work[0]
    ml = work[1]
    u0 = work[2]
    ub = work[3]
    r = work[4]
    w = work[5]
    base = work[6]
    e = work[7]
    factor(fp, mode, hg, dd, ml)
    for i in range(n):
        e[i] = 0.0
    e[0] = 1.0
    solve(fp, hg, dd, ml, e, u0)
    e[0] = 0.0
    e[n - 1] = 1.0 if mode != STICK else 0.0
    solve(fp, hg, dd, ml, e, ub)
    for i in range(N_STAGES):
        for c in range(ns):
            acc = 0.0
            for j in range(i):
                acc += A_SDIRK[i, j] * K[j, c]
            base[c] = y[c] + h * acc
        # the previous stage (or y) is the starting guess of the end speeds
        tc = t + C_SDIRK[i] * h
        if not stage(fp, mode, s, tc, hg, dd, ml, u0, ub, base, Y if i > 0 else y, r, w, Y):
            return math.inf
        inv = 1.0 / hg
        for c in range(ns):
            K[i, c] = (Y[c] - base[c]) * inv
    acc2 = 0.0
    for c in range(ns):
        err = 0.0
        for j in range(N_STAGES):
            err += E_SDIRK[j] * K[j, c]
        q = h * err / (atol + max(abs(y[c]), abs(Y[c])) * rtol)
        acc2 += q * q
    return math.sqrt(acc2 / ns)
