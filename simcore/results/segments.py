"""Per-interval statistics and samples, gathered from a dense (continuous) solution.

An integrator that has a continuous extension of its solution over an interval of
constant bit mode hands it here. The builder keeps the samples that fall in the
interval and statistics rows (one per interval, split at every time of
:func:`simcore.results.raw.split_times` inside it): the bit's angle change (its exact time
integral of speed), its speed extremes (located on each step's quartic interpolant by
:func:`speed_extremes`), and the ROP integral by 4-point Gauss-Legendre quadrature on every
solver step, so that time averages are time-weighted, not averages of solver points.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from ..physics.chain import ChainModel, rop_of
from ..spec.case import STICK
from .result import SEGMENT_DTYPE

_GL_X, _GL_W = np.polynomial.legendre.leggauss(4)

Dense = Callable[[np.ndarray | float], np.ndarray]

NEWTON_ITERATIONS = 60
# a root located to dx misses the extreme by |w''| (h dx)^2 / 2: nothing at this dx
X_TOL = 1e-12


def speed_extremes(
    y_old: np.ndarray, h: np.ndarray, q: np.ndarray, x_lo: np.ndarray, x_hi: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Max and min of ``w(x) = y_old + h (q0 x + q1 x^2 + q2 x^3 + q3 x^4)`` on ``[x_lo, x_hi]``.

    Vectorised over pieces (``y_old, h, x_lo, x_hi`` shape ``(k,)``, ``q`` shape ``(k, 4)``):
    the ends and the roots of the cubic ``w' / h`` inside, each bracketed on a piece
    where the cubic is monotone (cut at the roots of its derivative, closed form) and
    found by Newton's method safeguarded by bisection. The same algorithm as the kernel's
    :func:`simcore.solvers.kernel.extremes.fold_extremes`.
    """
    q0, q1, q2, q3 = (q[:, j] for j in range(4))

    def w(x: np.ndarray) -> np.ndarray:
        return y_old + h * (x * (q0 + x * (q1 + x * (q2 + x * q3))))

    w_lo, w_hi = w(x_lo), w(x_hi)
    wmax, wmin = np.maximum(w_lo, w_hi), np.minimum(w_lo, w_hi)
    with np.errstate(divide="ignore", invalid="ignore"):
        # turning points of the cubic: roots of 6 q3 x^2 + 3 q2 x + q1 (stable formula)
        a, b = 6.0 * q3, 3.0 * q2
        disc = b * b - 4.0 * a * q1
        real = disc >= 0.0
        qq = -0.5 * (b + np.copysign(np.sqrt(np.where(real, disc, 0.0)), b))
        r1 = np.where(real & (a != 0.0), qq / a, np.inf)
        r2 = np.where(real & (qq != 0.0), q1 / qq, np.inf)
    r1, r2 = np.minimum(r1, r2), np.maximum(r1, r2)
    c1 = np.where((x_lo < r1) & (r1 < x_hi), r1, x_lo)
    c2 = np.where((c1 < r2) & (r2 < x_hi), r2, c1)
    u = np.concatenate([x_lo, c1, c2])
    v = np.concatenate([c1, c2, x_hi])
    idx = np.tile(np.arange(len(x_lo)), 3)
    qs = (np.tile(q0, 3), np.tile(q1, 3), np.tile(q2, 3), np.tile(q3, 3))
    pu = qs[0] + u * (2.0 * qs[1] + u * (3.0 * qs[2] + u * 4.0 * qs[3]))
    pv = qs[0] + v * (2.0 * qs[1] + v * (3.0 * qs[2] + v * 4.0 * qs[3]))
    sel = ((pu > 0.0) & (pv < 0.0)) | ((pu < 0.0) & (pv > 0.0))
    if not np.any(sel):
        return wmax, wmin
    u, v, pu, idx = u[sel], v[sel], pu[sel], idx[sel]
    k0, k1, k2, k3 = (c[sel] for c in qs)
    x = 0.5 * (u + v)
    for _ in range(NEWTON_ITERATIONS):
        p = k0 + x * (2.0 * k1 + x * (3.0 * k2 + x * 4.0 * k3))
        same = (p > 0.0) == (pu > 0.0)
        u = np.where(same, x, u)
        v = np.where(same, v, x)
        dp = 2.0 * k1 + x * (6.0 * k2 + x * 12.0 * k3)
        with np.errstate(divide="ignore", invalid="ignore"):
            xn = x - p / dp
        xn = np.where((u < xn) & (xn < v), xn, 0.5 * (u + v))
        xn = np.where(p == 0.0, x, xn)
        done = bool(np.all(np.abs(xn - x) <= X_TOL))
        x = xn
        if done:
            break
    w_root = y_old[idx] + h[idx] * (x * (k0 + x * (k1 + x * (k2 + x * k3))))
    np.maximum.at(wmax, idx, w_root)
    np.minimum.at(wmin, idx, w_root)
    return wmax, wmin


def _located_extremes(
    dense: Dense, lo: np.ndarray, hi: np.ndarray, c: int
) -> tuple[np.ndarray, np.ndarray] | None:
    """Extremes of component ``c`` on each piece ``[lo_i, hi_i]`` (each inside one step).

    Reads scipy's ``OdeSolution.interpolants`` (``RkDenseOutput``: ``t_old, h, y_old, Q``).
    A piece whose interpolant has no quartic ``Q`` gets ``(-inf, inf)`` (the caller keeps
    node sampling there); None if ``dense`` has no interpolants at all.
    """
    interps = getattr(dense, "interpolants", None)
    knots = getattr(dense, "ts", None)
    if interps is None or knots is None or len(interps) == 0:
        return None
    step = np.searchsorted(np.asarray(knots), 0.5 * (lo + hi), side="right") - 1
    step = np.clip(step, 0, len(interps) - 1)
    wmax = np.full(len(lo), -np.inf)
    wmin = np.full(len(lo), np.inf)
    pieces = [
        (i, interps[j])
        for i, j in enumerate(step)
        if getattr(interps[j], "Q", None) is not None and interps[j].Q.shape[1] == 4
    ]
    if not pieces:
        return wmax, wmin
    keep = np.array([i for i, _ in pieces])
    t_old = np.array([d.t_old for _, d in pieces])
    h = np.array([d.h for _, d in pieces])
    y_old = np.array([d.y_old[c] for _, d in pieces])
    q = np.array([d.Q[c] for _, d in pieces])
    wmax[keep], wmin[keep] = speed_extremes(
        y_old, h, q, (lo[keep] - t_old) / h, (hi[keep] - t_old) / h
    )
    return wmax, wmin


class SegmentBuilder:
    def __init__(
        self, m: ChainModel, splits: np.ndarray, sample_t: np.ndarray, n_states: int
    ) -> None:
        """``splits``: the times of :func:`simcore.results.raw.split_times` (ascending)."""
        self._m = m
        self._splits = np.asarray(splits, dtype=np.float64)
        self._ts = sample_t
        self._ns = n_states
        self._next = 0  # index of the next sample to take
        self._rows: list[tuple[float, float, int, float, float, float, float]] = []
        self._y: list[np.ndarray] = []
        self._mode: list[np.ndarray] = []
        self._dir: list[np.ndarray] = []

    def add(
        self, dense: Dense, a: float, b: float, mode: int, direction: float, *, last: bool = False
    ) -> None:
        """Record the interval ``[a, b]`` of constant ``mode`` described by ``dense``."""
        self._take_samples(dense, a, b, mode, direction, last)
        sp = self._splits
        inside = sp[np.searchsorted(sp, a, side="right") : np.searchsorted(sp, b, side="left")]
        bounds = np.concatenate([[a], inside, [b]])
        if mode == STICK or b <= a:
            for lo, hi in zip(bounds[:-1], bounds[1:], strict=True):
                self._rows.append((float(lo), float(hi), mode, 0.0, 0.0, 0.0, 0.0))
        else:
            self._slip_rows(dense, bounds, mode)

    def _take_samples(
        self, dense: Dense, a: float, b: float, mode: int, direction: float, last: bool
    ) -> None:
        ts = self._ts
        i0 = self._next
        i1 = int(np.searchsorted(ts, b, side="right" if last else "left"))
        if i1 <= i0:
            return
        y = np.asarray(dense(ts[i0:i1]))[: self._ns].T.copy()
        if mode == STICK:
            y[:, 2 * self._m.n - 1] = 0.0
        self._y.append(y)
        self._mode.append(np.full(i1 - i0, mode, dtype=np.int8))
        self._dir.append(np.full(i1 - i0, direction))
        self._next = i1

    def _slip_rows(self, dense: Dense, bounds: np.ndarray, mode: int) -> None:
        """One row per ``[bounds[i], bounds[i + 1]]``, all pieces of the interval at once."""
        n = self._m.n
        ib = 2 * n - 1
        # Quadrature per solver step: the dense output is a polynomial on each step.
        knots = np.asarray(getattr(dense, "ts", np.empty(0)), dtype=np.float64)
        inner = knots[(knots > bounds[0]) & (knots < bounds[-1])]
        grid = np.unique(np.concatenate([bounds, inner]))
        lo, hi = grid[:-1], grid[1:]
        first = np.searchsorted(lo, bounds[:-1])  # each row's first piece
        half = 0.5 * (hi - lo)
        nodes = (0.5 * (hi + lo))[:, None] + half[:, None] * _GL_X[None, :]
        w_nodes = np.asarray(dense(nodes.ravel()))[ib].reshape(nodes.shape)
        ends = np.asarray(dense(grid))
        phi = ends[n - 1][np.searchsorted(grid, bounds)]
        w_max = np.maximum(w_nodes.max(axis=1), np.maximum(ends[ib, :-1], ends[ib, 1:]))
        w_min = np.minimum(w_nodes.min(axis=1), np.minimum(ends[ib, :-1], ends[ib, 1:]))
        located = _located_extremes(dense, lo, hi, ib)
        if located is not None:
            w_max, w_min = np.maximum(w_max, located[0]), np.minimum(w_min, located[1])
        # under a WOB schedule the ROP coefficient follows W at the quadrature nodes
        at = self._m.conditions(nodes) if self._m.tracks else None
        rop = np.sum(half[:, None] * _GL_W[None, :] * rop_of(w_nodes, self._m, at), axis=1)
        row_max = np.maximum.reduceat(w_max, first)
        row_min = np.minimum.reduceat(w_min, first)
        row_rop = np.add.reduceat(rop, first) / 3600.0
        for i in range(len(bounds) - 1):
            self._rows.append(
                (
                    float(bounds[i]),
                    float(bounds[i + 1]),
                    mode,
                    float(phi[i + 1] - phi[i]),
                    float(row_max[i]),
                    float(row_min[i]),
                    float(row_rop[i]),
                )
            )

    # -- results -------------------------------------------------------------------------
    def segments(self) -> np.ndarray:
        return np.array(self._rows, dtype=SEGMENT_DTYPE)

    def sample_t(self) -> np.ndarray:
        return self._ts[: self._next].copy()

    def sample_y(self) -> np.ndarray:
        return np.concatenate(self._y, axis=0) if self._y else np.empty((0, self._ns))

    def sample_mode(self) -> np.ndarray:
        return np.concatenate(self._mode) if self._mode else np.empty(0, dtype=np.int8)

    def sample_direction(self) -> np.ndarray:
        return np.concatenate(self._dir) if self._dir else np.empty(0)
