"""The compiled runs of the hybrid stick/slip model: the one loop of :mod:`.loop` on each
method, and a batch of explicit runs in one call.

* :func:`run_hybrid`: the explicit kernel, Dormand-Prince (:mod:`.explicit`);
* :func:`run_implicit`: the implicit path, SDIRK4 (:mod:`.implicit`), for stiff, long and
  wall-damped chains;
* :func:`run_cells`: many explicit runs without samples (a sweep's or a map's cells).

Adding a method means a module like :mod:`.explicit` and a line here; the loop, its events,
samples and statistics are not written again.
"""

from __future__ import annotations

import numpy as np

from . import explicit, implicit
from ._jit import owning
from .interval import N_ROW
from .loop import (
    CHATTER,
    MAX_STEPS,
    N_STATS,
    OK,
    S_EVENTS,
    S_MODE,
    S_NFEV,
    S_REJECTED,
    S_REVERSALS,
    S_ROWS,
    S_SAMPLES,
    S_STATUS,
    S_STEPS,
    STEP_FAILED,
    STOPPED,
    make_run,
)

STOP_EVERY = explicit.STOP_EVERY

run_hybrid = make_run(explicit)
run_implicit = make_run(implicit)


@owning
def run_cells(
    fp_all,
    fp_off,
    y0_all,
    y0_off,
    t_end,
    split_all,
    split_off,
    rtol,
    atol,
    max_step,
    max_steps,
    stop=None,
):
    """Run many cells (no samples) in one call; outputs concatenated with offsets.

    Cell ``c`` closes statistics rows at ``split_all[split_off[c]:split_off[c + 1]]``.

    Returns ``(event_t, event_kind, event_off, rows, row_off, final_y, stats, floats)``:
    cell ``c``'s events are ``event_t[event_off[c]:event_off[c + 1]]``, its rows
    ``rows[row_off[c]:row_off[c + 1]]``, its final state ``final_y[y0_off[c]:y0_off[c + 1]]``,
    its statistics ``stats[c]`` and ``floats[c]``.
    """
    nc = t_end.shape[0]
    flag = np.zeros(1, dtype=np.int8) if stop is None else stop
    no_t = np.empty(0)
    no_y = np.empty((0, 1))
    no_mode = np.empty(0, dtype=np.int8)
    no_dir = np.empty(0)
    all_t = np.empty(64)
    all_k = np.empty(64, dtype=np.int8)
    all_rows = np.empty((64, N_ROW))
    ev_off = np.zeros(nc + 1, dtype=np.int64)
    row_off = np.zeros(nc + 1, dtype=np.int64)
    final_y = np.empty(y0_all.shape[0])
    stats = np.empty((nc, N_STATS), dtype=np.int64)
    floats = np.empty((nc, 2))
    for c in range(nc):
        ev_t, ev_k, rows, y, st, fl = run_hybrid(
            fp_all[fp_off[c] : fp_off[c + 1]],
            y0_all[y0_off[c] : y0_off[c + 1]],
            t_end[c],
            split_all[split_off[c] : split_off[c + 1]],
            rtol,
            atol,
            max_step,
            max_steps,
            no_t,
            no_y,
            no_mode,
            no_dir,
            flag,
        )
        ne = st[S_EVENTS]
        nr = st[S_ROWS]
        e0 = ev_off[c]
        r0 = row_off[c]
        while e0 + ne > all_t.shape[0]:
            t2 = np.empty(2 * all_t.shape[0])
            k2 = np.empty(2 * all_t.shape[0], dtype=np.int8)
            t2[:e0] = all_t[:e0]
            k2[:e0] = all_k[:e0]
            all_t, all_k = t2, k2
        while r0 + nr > all_rows.shape[0]:
            r2 = np.empty((2 * all_rows.shape[0], N_ROW))
            r2[:r0] = all_rows[:r0]
            all_rows = r2
        all_t[e0 : e0 + ne] = ev_t[:ne]
        all_k[e0 : e0 + ne] = ev_k[:ne]
        all_rows[r0 : r0 + nr] = rows[:nr]
        ev_off[c + 1] = e0 + ne
        row_off[c + 1] = r0 + nr
        final_y[y0_off[c] : y0_off[c + 1]] = y
        stats[c] = st
        floats[c] = fl
    return all_t, all_k, ev_off, all_rows, row_off, final_y, stats, floats


__all__ = [
    "CHATTER",
    "MAX_STEPS",
    "N_STATS",
    "OK",
    "STEP_FAILED",
    "STOPPED",
    "STOP_EVERY",
    "S_EVENTS",
    "S_MODE",
    "S_NFEV",
    "S_REJECTED",
    "S_REVERSALS",
    "S_ROWS",
    "S_SAMPLES",
    "S_STATUS",
    "S_STEPS",
    "run_cells",
    "run_hybrid",
    "run_implicit",
]
