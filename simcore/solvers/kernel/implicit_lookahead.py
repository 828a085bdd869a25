"""Will a bit stuck at the end of a long string's run ever break away? Followed on, in O(N).

:func:`simcore.physics.lookahead.breaks_away_later` answers with a dense eigen-decomposition
(constant torque) or scipy's explicit ``solve_ivp`` (speed control): O(N^3), or crawling on a
stiff refined chain. For chains longer than
:data:`simcore.physics.lookahead.DENSE_MAX_ELEMENTS` it calls this instead: the locked chain
is followed on the implicit path (:func:`simcore.solvers.kernel.hybrid.run_implicit`,
which locates a break-away as an event) in spans of doubling length, until the bit breaks
away (True), the chain is at rest with the torque at the bit settled (False), or the
lookahead's horizon ends (False). The horizon is that of the dense lookahead, 25 slowest
decay times (at most an hour), the decay time from the few eigenvalues of the locked chain
nearest zero (sparse shift-invert Arnoldi, O(N) per iteration): those of its slowest,
lowest modes.
"""

from __future__ import annotations

import math

import numpy as np
import scipy.sparse as sp
from scipy.sparse.linalg import ArpackNoConvergence, eigs

from ...physics.chain import ChainModel, link_torques
from ...physics.lookahead import DECAY_TIMES, DENSE_MAX_ELEMENTS, MAX_HORIZON_S
from ...spec.drive import CONSTANT_TORQUE, DRIVE_CODES
from .hybrid import S_EVENTS, S_STATUS, run_implicit
from .implicit_solve import pack_implicit
from .solve import NEVER_STOP, _read_only

FIRST_SPAN_S = 2.0
REST_RAD_S = 1e-9  # every speed below this...
SETTLED_TORQUE = 1e-9  # ...and the torque at the bit moved less than this fraction of T_s


STIFF_RATE_PER_S = 100.0  # scipy's explicit RK45 would need thousands of steps a second
DENSE_EIGS_MAX = 64  # locked matrices this small: every eigenvalue, dense (and exact)


def fast_lookahead(y: np.ndarray, m: ChainModel) -> bool | None:
    """:func:`breaks_away_later_implicit` for a long, stiff or wall-damped chain, else None."""
    if m.n > DENSE_MAX_ELEMENTS or m.wall_damping is not None or stiff(m):
        return breaks_away_later_implicit(y, m)
    return None


def stiff(m: ChainModel) -> bool:
    """Gershgorin bound of the chain's fastest rate above :data:`STIFF_RATE_PER_S`
    (the same bound as :func:`simcore.solvers.choice.fastest_rate_per_s`)."""
    j, k, c = m.inertia, m.stiffness, m.damping
    k_sum = np.zeros_like(j)
    c_sum = np.zeros_like(j)
    k_sum[:-1] += k
    k_sum[1:] += k
    c_sum[:-1] += c
    c_sum[1:] += c
    rate = max(float(np.max(np.sqrt(2.0 * k_sum / j))), float(np.max(2.0 * c_sum / j)))
    if m.n_drive_states:
        rate = max(rate, float(m.drive_params[1]) / j[0])
    return rate > STIFF_RATE_PER_S


def locked_matrix(m: ChainModel) -> sp.csc_matrix:
    """The linear(ised) chain with the bit locked, states ``phi_0..phi_{N-2}, w_0..w_{N-2}``
    and the drive's PI state (its limiter open), as a sparse matrix."""
    n = m.n - 1  # free elements
    j = m.inertia[:n]
    k, c = m.stiffness, m.damping
    d = np.zeros(n) if m.wall_damping is None else np.array(m.wall_damping[:n])
    d[0] += m.drive_damping
    rows: list[int] = []
    cols: list[int] = []
    vals: list[float] = []

    def put(r: int, col: int, v: float) -> None:
        rows.append(r)
        cols.append(col)
        vals.append(v)

    for i in range(n):
        put(i, n + i, 1.0)
        kk = k[i] + (k[i - 1] if i > 0 else 0.0)
        cc = c[i] + (c[i - 1] if i > 0 else 0.0) + d[i]
        put(n + i, i, -kk / j[i])
        put(n + i, n + i, -cc / j[i])
        for nb, kl, cl in ((i - 1, k[i - 1], c[i - 1]), (i + 1, k[i], c[i])):
            if 0 <= nb < n:
                put(n + i, nb, kl / j[i])
                put(n + i, n + nb, cl / j[i])
    size = 2 * n
    if m.n_drive_states:
        kp, ki = float(m.drive_params[1]), float(m.drive_params[2])
        put(n, n, -kp / j[0])
        put(n, size, 1.0 / j[0])
        put(size, n, -ki)
        size += 1
    return sp.csc_matrix((vals, (rows, cols)), shape=(size, size))


def horizon_s(m: ChainModel) -> float:
    """``DECAY_TIMES`` slowest decay times of the locked chain, at most ``MAX_HORIZON_S``."""
    a = locked_matrix(m)
    if a.shape[0] <= DENSE_EIGS_MAX:
        # ARPACK needs k < size - 1: a two-inertia chain's locked matrix is 2 x 2 (k = 0)
        lam = np.linalg.eigvals(a.toarray())
    else:
        try:
            lam = eigs(a, k=12, sigma=0.0, which="LM", return_eigenvectors=False)
        except (ArpackNoConvergence, RuntimeError):
            return MAX_HORIZON_S
    rate = float(np.min(np.abs(lam.real)))
    return MAX_HORIZON_S if rate * MAX_HORIZON_S <= DECAY_TIMES else DECAY_TIMES / rate


def held_for_good(y: np.ndarray, m: ChainModel, torque_nm: float) -> bool:
    """True if a constant drive torque can never bring the locked bit's torque to ``T_s``.

    With the bit locked and a constant torque ``T``, the energy ``E = sum J w^2 / 2 +
    sum k (dphi - T / k)^2 / 2`` (kinetic, and elastic about the static twist) never grows:
    its rate is minus the damping losses. So ``|T_e - T| <= sqrt(2 k E) + c sqrt(2 E / J)``
    (the last link's spring and damper) at all later times.
    """
    n = m.n
    phi, w = y[:n], y[n : 2 * n]
    k, c = m.stiffness, m.damping
    energy = 0.5 * float(np.sum(m.inertia[:-1] * w[:-1] ** 2))
    energy += 0.5 * float(np.sum(k * (phi[:-1] - phi[1:] - torque_nm / k) ** 2))
    reach = math.sqrt(2.0 * k[-1] * energy) + c[-1] * math.sqrt(2.0 * energy / m.inertia[-2])
    return abs(torque_nm) + reach < m.static_limit


def breaks_away_later_implicit(y: np.ndarray, m: ChainModel, rtol: float = 1e-7) -> bool:
    """True if the locked chain, followed on from ``y`` (bit speed 0), reaches ``|T_e| = T_s``.

    A constant torque above ``T_s``, or a speed loop whose torque limit is, breaks the bit
    away for certain (the locked chain settles where every link carries it); a constant
    torque whose energy bound (:func:`held_for_good`) stays below ``T_s`` never does. Else
    the chain is followed on, the bound checked again after every span.
    """
    if DRIVE_CODES[m.drive_code].held_torque(m.drive_params) > m.static_limit:
        return True  # what the drive ends up holding breaks the bit away (inf: a set speed)
    constant = float(m.drive_params[0]) if m.drive_code == CONSTANT_TORQUE else None
    if constant is not None and constant > m.static_limit:
        return True
    if constant is not None and held_for_good(y, m, constant):
        return False
    fp = _read_only(pack_implicit(m))
    n = m.n
    state = np.array(y, dtype=np.float64)
    none_t = _read_only(np.empty(0))  # read-only like simulate's: one specialisation
    none_y = np.empty((0, state.shape[0]))
    none_mode = np.empty(0, dtype=np.int8)
    none_dir = np.empty(0)
    elapsed, span = 0.0, FIRST_SPAN_S
    torque = float(link_torques(state, m)[-1])
    horizon = horizon_s(m)
    while elapsed < horizon:
        span = min(span, horizon - elapsed)
        _, _, _, state, stats, _ = run_implicit(
            fp,
            _read_only(state),
            span,
            none_t,
            rtol,
            1e-10,
            1.0,
            50_000_000,
            none_t,
            none_y,
            none_mode,
            none_dir,
            NEVER_STOP,  # the run's own specialisation: no second compile
        )
        if int(stats[S_EVENTS]) > 0:
            return True
        if int(stats[S_STATUS]) != 0:
            return False  # the lookahead gives up where the run itself would
        elapsed += span
        if constant is not None and held_for_good(state, m, constant):
            return False
        new_torque = float(link_torques(state, m)[-1])
        at_rest = float(np.max(np.abs(state[n : 2 * n]))) < REST_RAD_S
        if at_rest and abs(new_torque - torque) <= SETTLED_TORQUE * m.static_limit:
            return False
        torque = new_torque
        span *= 2.0
    return False
