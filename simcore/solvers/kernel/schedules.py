"""Schedules in the compiled loops: the piece of every track from one breakpoint to the next.

The tracks of :mod:`simcore.physics.conditions` travel at the end of the flat model, from
``fp[F_SCHEDULES]``: their count, then per track ``[slot, rate slot, count, before,
times..., values...]``. A loop works on its own copy of ``fp`` and, at ``t = 0`` and at
every breakpoint, writes each track's value and rate on the piece that starts there into
the track's two slots (:func:`enter_piece`); the right-hand side reads them as
``value + rate (t - fp[F_PIECE_T0])`` (:mod:`.dopri`). The loops end an integration interval
at every breakpoint (:func:`next_break`), so a step in a schedule is hit exactly and the
method never steps across a jump or a kink.
"""

from __future__ import annotations

import numpy as np

from ...spec.drive import IMPOSED_SPEED
from ._jit import borrowing
from .dopri import F_DRIVE_CODE, F_DRIVE_P0, F_PIECE_T0, F_SCHEDULES

TRACK_HEAD = 4  # slot, rate slot, count, before


@borrowing
def piece(fp, o, t):
    """``(value, rate)`` of the track at ``fp[o:]`` on the piece that starts at ``t``: the
    rule of :func:`simcore.spec.schedule.pieces` for one time."""
    count = int(fp[o + 2])
    before = fp[o + 3]
    ot = o + TRACK_HEAD
    ov = ot + count
    i = -1
    for k in range(count):  # the last point at or before t (tracks hold a few points)
        if fp[ot + k] <= t:
            i = k
    if i < 0:
        return before, 0.0
    if i == count - 1:
        return fp[ov + i], 0.0
    rate = (fp[ov + i + 1] - fp[ov + i]) / (fp[ot + i + 1] - fp[ot + i])
    return fp[ov + i] + rate * (t - fp[ot + i]), rate


@borrowing
def enter_piece(fw, t, y, n):
    """Start the schedules' piece at ``t`` in the loop's own model copy ``fw``; a kinematic
    drive's element takes the set speed there (a step in it is a step of the speed)."""
    fw[F_PIECE_T0] = t
    o = int(fw[F_SCHEDULES])
    if o > 0:
        p = o + 1
        for _ in range(int(fw[o])):
            value, rate = piece(fw, p, t)
            fw[int(fw[p])] = value
            fw[int(fw[p + 1])] = rate
            p += TRACK_HEAD + 2 * int(fw[p + 2])
    if fw[F_DRIVE_CODE] == IMPOSED_SPEED:
        y[n] = fw[F_DRIVE_P0]


@borrowing
def next_break(fp, t, t_end):
    """The first breakpoint of any track after ``t``, or ``t_end`` if none comes before."""
    best = t_end
    o = int(fp[F_SCHEDULES])
    if o == 0:
        return best
    p = o + 1
    for _ in range(int(fp[o])):
        count = int(fp[p + 2])
        for k in range(count):
            tk = fp[p + TRACK_HEAD + k]
            if t < tk < best:
                best = tk
        p += TRACK_HEAD + 2 * count
    return best


def pack_tracks(tracks: tuple, slots: dict[str, tuple[int, int]]) -> np.ndarray:
    """The tracks' packed form (see the module docstring); empty without tracks."""
    if not tracks:
        return np.empty(0)
    parts = [np.array([float(len(tracks))])]
    for tr in tracks:
        slot, rate_slot = slots[tr.target]
        count = len(tr.times_s)
        head = [float(slot), float(rate_slot), float(count), float(tr.before)]
        parts += [np.array(head), np.asarray(tr.times_s, float), np.asarray(tr.values, float)]
    return np.concatenate(parts)


__all__ = ["enter_piece", "next_break", "pack_tracks", "piece"]
