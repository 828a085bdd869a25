"""Dormand-Prince 5(4) for the chain, compiled: right-hand side, one step, dense output.

The same method as scipy's ``RK45`` (the reference path): the same tableau, the same
error norm ``rms(err / (atol + rtol max(|y|, |y_new|)))``, the same standard step-size
control (safety 0.9, factors in [0.2, 10], exponent -1/5), the same initial-step
heuristic (Hairer, Norsett and Wanner, *Solving ODEs I*, sec. II.4) and the same quartic
continuous extension (scipy's ``RK45.P``, Shampine 1986). Everything is a plain scalar
loop on flat float64 arrays so that nothing is allocated per step.

The model travels as one flat array ``fp`` (see :func:`simcore.solvers.kernel.solve.pack_model`):
``fp[0:F_HEADER]`` scalars, then the ``N`` inertias, the ``N - 1`` stiffnesses and the ``N - 1``
dampings (then the implicit path's wall damping, then the schedules' tracks, if any).

The right-hand side takes the time ``t``: the scheduled quantities (the drive's set point,
the bit's normal torque and static limit, the ROP coefficient) are linear in time on the
current piece of their schedules, ``fp[slot] + fp[rate slot] (t - fp[F_PIECE_T0])``; the
loop writes each piece into its own copy of ``fp`` when it starts one
(:mod:`simcore.solvers.kernel.schedules`). Without schedules every rate is 0 and the
values are the constants, to the last bit.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from ...spec.codes import STICK
from ...spec.drive import CONSTANT_TORQUE, IMPOSED_SPEED, MOTOR_LINE, SPEED_PI
from ._jit import borrowing
from .friction_curve import friction_curve, lugre_law

# scalar slots of fp
F_DRIVE_DAMPING = 0
F_BIT_DAMPING = 1
F_NORMAL_TORQUE = 2
F_MU_C = 3
F_MU_S = 4
F_CURVE_RATE = 5  # the friction curve's encode(): rate (Stribeck's gamma, or 1 / v_s) ...
F_STATIC_LIMIT = 6
# the LuGre law (simcore.spec.friction_law.Bristles): 1 with a bristle state (the last
# state, after the drive's), 0 for the hybrid law; its sigma0 [1/rad] and sigma1 [s/rad]
F_BRISTLES = 7
F_SIGMA0 = 8
F_SIGMA1 = 9
# a law without a stick mode run without samples: its stick threshold [rad/s], whose
# crossings the loop counts as sticks (simcore.solvers.kernel.threshold); 0: none counted
F_STICK_THRESHOLD = 10
F_ROP_COEFFICIENT = 11
F_ROP_EXPONENT = 12
F_DRIVE_CODE = 13
F_N = 14
F_N_DRIVE_STATES = 15
F_ZERO_CROSSING = 16  # a slip ends at s w_b = -this (simcore.physics.chain.ZERO_CROSSING_RAD_S)
F_CURVE_CODE = 17  # ... the curve's code (simcore.spec.friction_curve.FRICTION_CURVES),
F_CURVE_SHAPE = 18  # its shape exponent
F_CURVE_VISCOUS = 19  # and its viscous term mu_v [s/rad]
F_DRIVE_P0 = 20  # 20..24: the drive's five numbers (simcore.spec.drive encode())
F_SCHEDULES = 25  # where the schedules' tracks start in fp (0: none)
F_PIECE_T0 = 26  # the start of the schedules' current linear piece
F_SET_RATE = 27  # d/dt of the set point fp[F_DRIVE_P0] on the piece
F_NORMAL_RATE = 28  # d/dt of fp[F_NORMAL_TORQUE]
F_STATIC_RATE = 29  # d/dt of fp[F_STATIC_LIMIT]
F_ROP_RATE = 30  # d/dt of fp[F_ROP_COEFFICIENT]
F_HEADER = 32

# scipy.integrate.RK45 tableau (Dormand and Prince 1980)
C2, C3, C4, C5 = 0.2, 0.3, 0.8, 8.0 / 9.0
A21 = 0.2
A31, A32 = 3.0 / 40.0, 9.0 / 40.0
A41, A42, A43 = 44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0
A51, A52, A53, A54 = 19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0
A61, A62, A63, A64, A65 = (
    9017.0 / 3168.0,
    -355.0 / 33.0,
    46732.0 / 5247.0,
    49.0 / 176.0,
    -5103.0 / 18656.0,
)
B1, B3, B4, B5, B6 = 35.0 / 384.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0
E1, E3, E4, E5, E6, E7 = (
    -71.0 / 57600.0,
    71.0 / 16695.0,
    -71.0 / 1920.0,
    17253.0 / 339200.0,
    -22.0 / 525.0,
    1.0 / 40.0,
)
# dense output: scipy RK45.P (rows: stages, columns: powers x, x^2, x^3, x^4)
P = np.array(
    [
        [
            1.0,
            -8048581381.0 / 2820520608.0,
            8663915743.0 / 2820520608.0,
            -12715105075.0 / 11282082432.0,
        ],
        [0.0, 0.0, 0.0, 0.0],
        [
            0.0,
            131558114200.0 / 32700410799.0,
            -68118460800.0 / 10900136933.0,
            87487479700.0 / 32700410799.0,
        ],
        [
            0.0,
            -1754552775.0 / 470086768.0,
            14199869525.0 / 1410260304.0,
            -10690763975.0 / 1880347072.0,
        ],
        [
            0.0,
            127303824393.0 / 49829197408.0,
            -318862633887.0 / 49829197408.0,
            701980252875.0 / 199316789632.0,
        ],
        [0.0, -282668133.0 / 205662961.0, 2019193451.0 / 616988883.0, -1453857185.0 / 822651844.0],
        [0.0, 40617522.0 / 29380423.0, -110615467.0 / 29380423.0, 69997945.0 / 29380423.0],
    ]
)
SAFETY = 0.9
MIN_FACTOR = 0.2
MAX_FACTOR = 10.0
ERROR_EXPONENT = -0.2


@borrowing
def set_point_at(fp, t):
    """The drive's set point (its control value) at ``t`` on the current piece."""
    return fp[F_DRIVE_P0] + fp[F_SET_RATE] * (t - fp[F_PIECE_T0])


@borrowing
def normal_torque_at(fp, t):
    """``N = R_b W`` at ``t`` on the current piece (a WOB schedule moves it)."""
    return fp[F_NORMAL_TORQUE] + fp[F_NORMAL_RATE] * (t - fp[F_PIECE_T0])


@borrowing
def static_limit_at(fp, t):
    """``T_s`` at ``t`` on the current piece."""
    return fp[F_STATIC_LIMIT] + fp[F_STATIC_RATE] * (t - fp[F_PIECE_T0])


@njit(cache=True, nogil=True, inline="always")
def drive_law(code, sp, p1, p2, p3, p4, w0, z):
    """``(T_m, dz/dt)``: the drive's torque and its controller state's rate, selected by
    the drive's code (compiled code cannot call through :data:`simcore.spec.drive.DRIVE_LAWS`).
    The formulas are each class's ``torque`` law (docs/model.md section 3); ``sp, p1..p4``
    are the five numbers of its ``encode()`` (the first, the set point, at ``t`` on its
    schedule's piece), ``w0`` the drive's speed and ``z`` its state if it has one (else 0).
    A kinematic drive has no torque law (:func:`rhs` prescribes its speed).

    Adding a drive, in the kernel: its branch here (the explicit method) and in
    :func:`.sdirk.drive_implicit` (the implicit stage's torque, slope and state). A drive
    with a controller state also needs its row in :func:`.implicit_lookahead.locked_matrix`
    and :func:`.implicit_lookahead.stiff`, which linearise the PI loop's; a kinematic one,
    the ``IMPOSED_SPEED`` cases of :func:`rhs`, :func:`.implicit.rhs_wall` and
    :func:`.sdirk.stage`. The files outside the kernel are listed in :mod:`simcore.spec.drive`.
    An unknown code returns NaN: the run fails, it never runs another law.

    Scalars only, and inlined: an array passed into an inlined helper costs a reference
    count per call, which the right-hand side (seven calls a step) cannot afford."""
    if code == CONSTANT_TORQUE:
        return sp, 0.0
    if code == IMPOSED_SPEED:
        return 0.0, 0.0
    if code == MOTOR_LINE:  # slope (T_stall / w_nl) times the distance to no-load speed
        return p1 * (sp - w0), 0.0
    if code != SPEED_PI:  # a drive without its branch here
        return math.nan, math.nan
    # set speed, kp, ki, upper and lower torque limits; back-calculation anti-windup
    err = sp - w0
    cmd = p1 * err + z
    tm = min(max(cmd, p4), p3)
    dz = p2 * err
    if p2 > 0.0:
        dz = dz + (tm - cmd) * (p2 / p1)
    return tm, dz


@borrowing
def bit_friction_coefficient(fp, nt, x):
    """``(mu, sigma)`` of the formation's friction curve at ``x = s w_b`` under the normal
    torque ``nt`` (:func:`normal_torque_at` under a WOB schedule; see
    :func:`.friction_curve.friction_curve`)."""
    return friction_curve(
        fp[F_CURVE_CODE],
        fp[F_MU_C],
        fp[F_MU_S],
        fp[F_CURVE_RATE],
        fp[F_CURVE_SHAPE],
        fp[F_CURVE_VISCOUS],
        nt,
        x,
    )


@borrowing
def rhs(fp, mode, s, t, y, out, row):
    """``out[row] = dy/dt`` at time ``t`` in the given bit mode (the same formulas as
    simcore.physics.chain). Every read of ``fp`` is here and the helpers take scalars (see
    :func:`drive_law`)."""
    n = int(fp[F_N])
    oj = F_HEADER
    ok = F_HEADER + n
    oc = F_HEADER + 2 * n - 1
    w0 = y[n]
    p0 = F_DRIVE_P0
    code = fp[F_DRIVE_CODE]
    with_state = fp[F_N_DRIVE_STATES] > 0.0
    z = y[2 * n] if with_state else 0.0
    sp = fp[p0] + fp[F_SET_RATE] * (t - fp[F_PIECE_T0])  # set_point_at
    tm, dz = drive_law(code, sp, fp[p0 + 1], fp[p0 + 2], fp[p0 + 3], fp[p0 + 4], w0, z)
    if with_state:
        out[row, 2 * n] = dz
    tau_prev = fp[ok] * (y[0] - y[1]) + fp[oc] * (y[n] - y[n + 1])
    out[row, 0] = w0
    if code == IMPOSED_SPEED:  # the drive element follows its set speed
        out[row, n] = fp[F_SET_RATE]
    else:
        out[row, n] = (tm - fp[F_DRIVE_DAMPING] * w0 - tau_prev) / fp[oj]
    for i in range(1, n - 1):
        tau = fp[ok + i] * (y[i] - y[i + 1]) + fp[oc + i] * (y[n + i] - y[n + i + 1])
        out[row, i] = y[n + i]
        out[row, n + i] = (tau_prev - tau) / fp[oj + i]
        tau_prev = tau
    if mode == STICK:
        out[row, n - 1] = 0.0
        out[row, 2 * n - 1] = 0.0
    elif fp[F_BRISTLES] != 0.0:  # LuGre: the bristle deflection is the last state
        wb = y[2 * n - 1]
        nt = fp[F_NORMAL_TORQUE] + fp[F_NORMAL_RATE] * (t - fp[F_PIECE_T0])  # normal_torque_at
        iz = 2 * n + int(fp[F_N_DRIVE_STATES])
        tf, zdot = lugre_law(
            fp[F_CURVE_CODE],
            fp[F_MU_C],
            fp[F_MU_S],
            fp[F_CURVE_RATE],
            fp[F_CURVE_SHAPE],
            fp[F_CURVE_VISCOUS],
            fp[F_SIGMA0],
            fp[F_SIGMA1],
            nt,
            fp[F_BIT_DAMPING],
            wb,
            y[iz],
        )
        out[row, iz] = zdot
        out[row, n - 1] = wb
        out[row, 2 * n - 1] = (tau_prev + tf) / fp[oj + n - 1]
    else:
        wb = y[2 * n - 1]
        nt = fp[F_NORMAL_TORQUE] + fp[F_NORMAL_RATE] * (t - fp[F_PIECE_T0])  # normal_torque_at
        mu = friction_curve(
            fp[F_CURVE_CODE],
            fp[F_MU_C],
            fp[F_MU_S],
            fp[F_CURVE_RATE],
            fp[F_CURVE_SHAPE],
            fp[F_CURVE_VISCOUS],
            nt,
            s * wb,
        )[0]
        tf = -s * nt * mu - fp[F_BIT_DAMPING] * wb
        out[row, n - 1] = wb
        out[row, 2 * n - 1] = (tau_prev + tf) / fp[oj + n - 1]


@borrowing
def bit_torque(fp, y):
    """``T_e``, the torque the last link carries to the bit."""
    n = int(fp[F_N])
    return fp[F_HEADER + 2 * n - 2] * (y[n - 2] - y[n - 1]) + fp[F_HEADER + 3 * n - 3] * (
        y[2 * n - 2] - y[2 * n - 1]
    )


@borrowing
def rms_scaled(v, y, rtol, atol, ns):
    acc = 0.0
    for i in range(ns):
        q = v[i] / (atol + abs(y[i]) * rtol)
        acc += q * q
    return math.sqrt(acc / ns)


@borrowing
def initial_step(fp, mode, s, t0, y0, K, ytmp, t_bound, max_step, rtol, atol, ns):
    """scipy's ``select_initial_step`` (order 4); ``K[0]`` holds ``f(t0, y0)``; uses ``K[1]``."""
    interval = abs(t_bound - t0)
    if interval == 0.0:
        return 0.0
    d0 = 0.0
    d1 = 0.0
    for i in range(ns):
        sc = atol + abs(y0[i]) * rtol
        d0 += (y0[i] / sc) ** 2
        d1 += (K[0, i] / sc) ** 2
    d0 = math.sqrt(d0 / ns)
    d1 = math.sqrt(d1 / ns)
    h0 = 1e-6 if (d0 < 1e-5 or d1 < 1e-5) else 0.01 * d0 / d1
    h0 = min(h0, interval)
    for i in range(ns):
        ytmp[i] = y0[i] + h0 * K[0, i]
    rhs(fp, mode, s, t0 + h0, ytmp, K, 1)
    d2 = 0.0
    for i in range(ns):
        sc = atol + abs(y0[i]) * rtol
        d2 += ((K[1, i] - K[0, i]) / sc) ** 2
    d2 = math.sqrt(d2 / ns) / h0
    tiny = d1 <= 1e-15 and d2 <= 1e-15
    h1 = max(1e-6, h0 * 1e-3) if tiny else (0.01 / max(d1, d2)) ** 0.2
    return min(100.0 * h0, h1, interval, max_step)


@borrowing
def dopri_step(fp, mode, s, t, y, h, K, ynew, ytmp, rtol, atol, ns):
    """One trial step from ``y`` at ``t`` (``K[0] = f(t, y)``): fills ``K[1:7]``, ``ynew``;
    error norm."""
    for i in range(ns):
        ytmp[i] = y[i] + h * (A21 * K[0, i])
    rhs(fp, mode, s, t + C2 * h, ytmp, K, 1)
    for i in range(ns):
        ytmp[i] = y[i] + h * (A31 * K[0, i] + A32 * K[1, i])
    rhs(fp, mode, s, t + C3 * h, ytmp, K, 2)
    for i in range(ns):
        ytmp[i] = y[i] + h * (A41 * K[0, i] + A42 * K[1, i] + A43 * K[2, i])
    rhs(fp, mode, s, t + C4 * h, ytmp, K, 3)
    for i in range(ns):
        ytmp[i] = y[i] + h * (A51 * K[0, i] + A52 * K[1, i] + A53 * K[2, i] + A54 * K[3, i])
    rhs(fp, mode, s, t + C5 * h, ytmp, K, 4)
    for i in range(ns):
        ytmp[i] = y[i] + h * (
            A61 * K[0, i] + A62 * K[1, i] + A63 * K[2, i] + A64 * K[3, i] + A65 * K[4, i]
        )
    rhs(fp, mode, s, t + h, ytmp, K, 5)
    for i in range(ns):
        ynew[i] = y[i] + h * (
            B1 * K[0, i] + B3 * K[2, i] + B4 * K[3, i] + B5 * K[4, i] + B6 * K[5, i]
        )
    rhs(fp, mode, s, t + h, ynew, K, 6)
    acc = 0.0
    for i in range(ns):
        e = h * (
            E1 * K[0, i] + E3 * K[2, i] + E4 * K[3, i] + E5 * K[4, i] + E6 * K[5, i] + E7 * K[6, i]
        )
        q = e / (atol + max(abs(y[i]), abs(ynew[i])) * rtol)
        acc += q * q
    return math.sqrt(acc / ns)


@borrowing
def dense_coefficients(K, Q, ns):
    """``Q = (K^T P)^T``, shape ``(4, ns)``: the quartic interpolant of the last step."""
    for j in range(4):
        for i in range(ns):
            Q[j, i] = (
                K[0, i] * P[0, j]
                + K[2, i] * P[2, j]
                + K[3, i] * P[3, j]
                + K[4, i] * P[4, j]
                + K[5, i] * P[5, j]
                + K[6, i] * P[6, j]
            )


@borrowing
def dense_at(Q, y_old, t_old, h, t, c):
    """Component ``c`` of the interpolant at time ``t``."""
    x = (t - t_old) / h
    return y_old[c] + h * (x * (Q[0, c] + x * (Q[1, c] + x * (Q[2, c] + x * Q[3, c]))))


@borrowing
def dense_x(Q, y_old, h, x, c):
    """Component ``c`` of the interpolant at the step fraction ``x = (t - t_old) / h``."""
    return y_old[c] + h * (x * (Q[0, c] + x * (Q[1, c] + x * (Q[2, c] + x * Q[3, c]))))


@borrowing
def dense_bit_torque(fp, Q, y_old, t_old, h, t):
    """``T_e`` of the interpolant at ``t`` (only the four components it needs)."""
    n = int(fp[F_N])
    phi_c = dense_at(Q, y_old, t_old, h, t, n - 2)
    phi_b = dense_at(Q, y_old, t_old, h, t, n - 1)
    w_c = dense_at(Q, y_old, t_old, h, t, 2 * n - 2)
    w_b = dense_at(Q, y_old, t_old, h, t, 2 * n - 1)
    return fp[F_HEADER + 2 * n - 2] * (phi_c - phi_b) + fp[F_HEADER + 3 * n - 3] * (w_c - w_b)
