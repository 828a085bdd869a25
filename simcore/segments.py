"""Per-interval statistics and samples, gathered from a dense (continuous) solution.

An integrator that has a continuous extension of its solution over an interval of
constant bit mode hands it here. The builder keeps the samples that fall in the
interval and one statistics row per interval (split at the settled-window candidate
``t_split``): the bit's angle change (its exact time integral of speed), its speed
extremes, and the ROP integral by 4-point Gauss-Legendre quadrature on every solver
step, so that time averages are time-weighted, not averages of solver points.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from .case import STICK
from .model import ChainModel, rop_of
from .result import SEGMENT_DTYPE

_GL_X, _GL_W = np.polynomial.legendre.leggauss(4)

Dense = Callable[[np.ndarray | float], np.ndarray]


class SegmentBuilder:
    def __init__(self, m: ChainModel, t_split: float, sample_t: np.ndarray, n_states: int) -> None:
        self._m = m
        self._t_split = t_split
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
        if a < self._t_split < b:
            self._row(dense, a, self._t_split, mode)
            self._row(dense, self._t_split, b, mode)
        else:
            self._row(dense, a, b, mode)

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

    def _row(self, dense: Dense, a: float, b: float, mode: int) -> None:
        n = self._m.n
        if mode == STICK or b <= a:
            self._rows.append((a, b, mode, 0.0, 0.0, 0.0, 0.0))
            return
        # Quadrature per solver step: the dense output is a polynomial on each step.
        knots = np.asarray(getattr(dense, "ts", np.empty(0)), dtype=np.float64)
        inner: np.ndarray = knots[(knots > a) & (knots < b)]
        grid = np.concatenate([[a], np.sort(inner), [b]])
        lo, hi = grid[:-1], grid[1:]
        half = 0.5 * (hi - lo)
        nodes = (0.5 * (hi + lo))[:, None] + half[:, None] * _GL_X[None, :]
        w_nodes = np.asarray(dense(nodes.ravel()))[2 * n - 1].reshape(nodes.shape)
        ends = np.asarray(dense(grid))
        w_ends = ends[2 * n - 1]
        angle_change = float(ends[n - 1, -1] - ends[n - 1, 0])
        w_all = np.concatenate([w_nodes.ravel(), w_ends])
        rop_integral_m = (
            float(np.sum(half[:, None] * _GL_W[None, :] * rop_of(w_nodes, self._m))) / 3600.0
        )
        self._rows.append(
            (a, b, mode, angle_change, float(w_all.max()), float(w_all.min()), rop_integral_m)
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
