"""What the rig was doing: a long log cut into activities, from whichever channels it has.

Each sample is given three facts, each True, False or unknown, from the first channel of
its list that the log carries (rules and sources: docs/model.md, "Rig activities"):

* rotating: the top-drive speed (else the bit speed) above ``rotating_rpm``;
* on bottom: the bit within ``on_bottom_m`` of the hole depth (bit depth and hole depth),
  else the weight on bit above ``on_bottom_wob_n``;
* circulating: the flow in (else the flow out) above ``circulating_m3_s``, else the
  standpipe pressure above ``circulating_pa``.

The activity is then read from :data:`ACTIVITY_OF` (a table, not a chain of ifs). A sample
whose rotation is unknown (its speed missing) and every gap of the log are ``no_data``.
Runs shorter than ``min_duration_s`` (a speed flickering about the threshold) join the
activity before them (after them at the start); ``no_data`` is never absorbed, nor absorbs.

With the surface signals alone (top speed and torque), rotating is told from not rotating,
but not on bottom from off bottom, nor circulating from not: the activities are then
``rotating``, ``not_rotating`` and ``no_data``.
"""

from __future__ import annotations

import heapq
import math
from dataclasses import dataclass

import numpy as np

from ..errors import check_nonnegative, check_positive
from ..units import GAL_M3, LBF_N, RAD_S_PER_RPM
from .log import MeasuredLog

DRILLING = "drilling"
ROTATING_OFF_BOTTOM = "rotating_off_bottom"
ROTATING = "rotating"  # on or off bottom: the log cannot tell
CIRCULATING = "circulating"
NOT_ROTATING = "not_rotating"
NO_DATA = "no_data"

KINDS = (DRILLING, ROTATING_OFF_BOTTOM, ROTATING, CIRCULATING, NOT_ROTATING, NO_DATA)
ROTATING_KINDS = (DRILLING, ROTATING_OFF_BOTTOM, ROTATING)

# (rotating, on bottom, circulating) -> activity; None: the log cannot tell
ACTIVITY_OF: dict[tuple[bool, bool | None, bool | None], str] = {
    (True, True, True): DRILLING,
    (True, True, False): DRILLING,  # on bottom and turning; the pumps' state is not needed
    (True, True, None): DRILLING,
    (True, False, True): ROTATING_OFF_BOTTOM,
    (True, False, False): ROTATING_OFF_BOTTOM,
    (True, False, None): ROTATING_OFF_BOTTOM,
    (True, None, True): ROTATING,
    (True, None, False): ROTATING,
    (True, None, None): ROTATING,
    **{(False, b, True): CIRCULATING for b in (True, False, None)},
    **{(False, b, False): NOT_ROTATING for b in (True, False, None)},
    **{(False, b, None): NOT_ROTATING for b in (True, False, None)},
}

# the channels each fact is read from, in order of preference
ROTATION_FROM = ("top_speed", "bit_speed")
CIRCULATION_FROM = ("flow_in", "flow_out", "standpipe_pressure")


@dataclass(frozen=True)
class ActivityRules:
    """Thresholds of the rig-state rules (SI). Defaults: see docs/model.md.

    Attributes:
        rotating_rad_s: the string rotates above this speed (5 r/min).
        on_bottom_m: on bottom when hole depth - bit depth is at most this (0.3 m, 1 ft).
        on_bottom_wob_n: without depths, on bottom when the WOB exceeds this (1 klbf).
        circulating_m3_s: pumping above this flow (50 US gal/min).
        circulating_pa: without a flow, pumping above this standpipe pressure (100 psi).
        min_duration_s: a shorter run joins its neighbour (10 s).
    """

    rotating_rad_s: float = 5.0 * RAD_S_PER_RPM
    on_bottom_m: float = 0.3
    on_bottom_wob_n: float = 1000.0 * LBF_N
    circulating_m3_s: float = 50.0 * GAL_M3 / 60.0
    circulating_pa: float = 100.0 * 6894.757293168361
    min_duration_s: float = 10.0

    def __post_init__(self) -> None:
        check_nonnegative("rules.rotating_rad_s", self.rotating_rad_s, "rad/s")
        check_positive("rules.on_bottom_m", self.on_bottom_m, "m")
        check_nonnegative("rules.on_bottom_wob_n", self.on_bottom_wob_n, "N")
        check_nonnegative("rules.circulating_m3_s", self.circulating_m3_s, "m3/s")
        check_nonnegative("rules.circulating_pa", self.circulating_pa, "Pa")
        check_nonnegative("rules.min_duration_s", self.min_duration_s, "s")


@dataclass(frozen=True)
class Activity:
    """One interval of one activity, ``[start_s, end_s)``, samples ``[first, stop)``."""

    kind: str
    start_s: float
    end_s: float
    first: int
    stop: int

    @property
    def duration_s(self) -> float:
        return self.end_s - self.start_s


@dataclass(frozen=True)
class Basis:
    """Which channel each fact was read from (None: the log cannot tell)."""

    rotating: str | None
    on_bottom: str | None
    circulating: str | None


def basis_of(log: MeasuredLog) -> Basis:
    have = set(log.signals)
    rot = next((n for n in ROTATION_FROM if n in have), None)
    bottom = (
        "bit_depth/hole_depth"
        if {"bit_depth", "hole_depth"} <= have
        else ("wob" if "wob" in have else None)
    )
    circ = next((n for n in CIRCULATION_FROM if n in have), None)
    return Basis(rot, bottom, circ)


def _tri(x: np.ndarray | None, above: float) -> np.ndarray:
    """0 False, 1 True, 2 unknown (missing or no channel)."""
    if x is None:
        return np.array(2, dtype=np.int8)
    with np.errstate(invalid="ignore"):
        return np.where(np.isnan(x), 2, np.where(x > above, 1, 0)).astype(np.int8)


def sample_kinds(log: MeasuredLog, rules: ActivityRules) -> np.ndarray:
    """Each sample's activity, as an index into :data:`KINDS`."""
    basis = basis_of(log)
    n = len(log.t_s)
    rot = _tri(log.signal(basis.rotating) if basis.rotating else None, rules.rotating_rad_s)
    if basis.on_bottom == "wob":
        bottom = _tri(log.signal("wob"), rules.on_bottom_wob_n)
    elif basis.on_bottom:
        off = log.values["hole_depth"] - log.values["bit_depth"]
        bottom = 1 - _tri(off, rules.on_bottom_m)  # off <= tolerance: on bottom
        bottom = np.where(np.isnan(off), 2, bottom).astype(np.int8)
    else:
        bottom = np.array(2, dtype=np.int8)
    if basis.circulating is None:
        circ = np.array(2, dtype=np.int8)
    else:
        limit = (
            rules.circulating_pa
            if basis.circulating == "standpipe_pressure"
            else rules.circulating_m3_s
        )
        circ = _tri(log.signal(basis.circulating), limit)
    table = np.full(27, KINDS.index(NO_DATA), dtype=np.int8)
    for (r, b, c), kind in ACTIVITY_OF.items():
        table[_code(r) * 9 + _code(b) * 3 + _code(c)] = KINDS.index(kind)
    code = (
        np.broadcast_to(rot, (n,)) * 9
        + np.broadcast_to(bottom, (n,)) * 3
        + np.broadcast_to(circ, (n,))
    )
    return np.where(np.broadcast_to(rot, (n,)) == 2, KINDS.index(NO_DATA), table[code])


def _code(v: bool | None) -> int:
    return 2 if v is None else int(v)


def activities(log: MeasuredLog, rules: ActivityRules | None = None) -> tuple[Activity, ...]:
    """The log cut into activities, in time order, covering ``[t_0, t_end]`` without overlap.

    A sample owns the time to the next sample; across a gap, it owns one nominal step and
    the rest of the gap is ``no_data``.
    """
    rules = rules or ActivityRules()
    t = log.t_s
    n = len(t)
    kinds = sample_kinds(log, rules)
    h = log.step_s
    ends = np.concatenate([t[1:], [t[-1]]])
    ends = np.where(log.gap_after, t + h, ends)
    # runs of one kind, then the gaps between them
    change = np.flatnonzero(np.diff(kinds) != 0) + 1
    cut = np.unique(np.concatenate([[0], change, np.flatnonzero(log.gap_after) + 1, [n]]))
    runs: list[_Run] = []
    for a, b in zip(cut[:-1], cut[1:], strict=True):
        a, b = int(a), int(b)
        runs.append(_Run(KINDS[kinds[a]], float(t[a]), float(ends[b - 1]), a, b))
        if log.gap_after[b - 1]:
            runs.append(_Run(NO_DATA, float(t[b - 1] + h), float(t[b]), b, b))
    runs = _debounced(_merged(runs), rules.min_duration_s)
    return tuple(Activity(r.kind, r.start_s, r.end_s, r.first, r.stop) for r in runs)


@dataclass
class _Run:
    kind: str
    start_s: float
    end_s: float
    first: int
    stop: int


def _merged(runs: list[_Run]) -> list[_Run]:
    out: list[_Run] = []
    for r in runs:
        if out and out[-1].kind == r.kind and math.isclose(out[-1].end_s, r.start_s, abs_tol=1e-9):
            out[-1].end_s, out[-1].stop = r.end_s, r.stop
        else:
            out.append(_Run(r.kind, r.start_s, r.end_s, r.first, r.stop))
    return out


def _debounced(runs: list[_Run], min_s: float) -> list[_Run]:
    # the shortest run first, into its longer neighbour: taken in the order of time, a
    # log of many short runs (a top speed flickering about the threshold, a log shorter
    # than min_s) relabelled its first run, and the relabels cascaded from there, so
    # that 9.5 s of the UFRJ rig turning with a 1 s stop at its end read 100 % not rotating.
    # A heap of the short runs and a list linked by index: n log n on a day's flickering log
    if len(runs) < 2:
        return runs
    runs = [_Run(r.kind, r.start_s, r.end_s, r.first, r.stop) for r in runs]
    prev = list(range(-1, len(runs) - 1))
    nxt = [*range(1, len(runs)), -1]
    alive = [True] * len(runs)

    def length(i: int) -> float:
        return runs[i].end_s - runs[i].start_s

    def short(i: int) -> bool:
        return alive[i] and runs[i].kind != NO_DATA and length(i) < min_s

    heap = [(length(i), i) for i in range(len(runs)) if short(i)]
    heapq.heapify(heap)

    def absorb(i: int, j: int) -> None:  # j, contiguous and of i's kind, joins i
        lo, hi = (i, j) if runs[i].start_s <= runs[j].start_s else (j, i)
        runs[i].start_s, runs[i].first = runs[lo].start_s, runs[lo].first
        runs[i].end_s, runs[i].stop = runs[hi].end_s, runs[hi].stop
        alive[j] = False
        p, n = prev[j], nxt[j]
        if p >= 0:
            nxt[p] = n
        if n >= 0:
            prev[n] = p

    def contiguous(a: int, b: int) -> bool:
        x, y = (a, b) if runs[a].start_s <= runs[b].start_s else (b, a)
        return math.isclose(runs[x].end_s, runs[y].start_s, abs_tol=1e-9)

    while heap:
        was, i = heapq.heappop(heap)
        if not short(i) or was != length(i):
            continue
        around = [j for j in (prev[i], nxt[i]) if j >= 0]
        joins = [j for j in around if runs[j].kind not in (NO_DATA, runs[i].kind)]
        if not joins:
            continue
        runs[i].kind = runs[max(joins, key=length)].kind
        for j in (prev[i], nxt[i]):
            if j >= 0 and runs[j].kind == runs[i].kind and contiguous(i, j):
                absorb(i, j)
        if short(i):
            heapq.heappush(heap, (length(i), i))
        for j in (prev[i], nxt[i]):  # a relabel may have made a neighbour joinable
            if j >= 0 and short(j):
                heapq.heappush(heap, (length(j), j))
    return [r for r, keep in zip(runs, alive, strict=True) if keep]
