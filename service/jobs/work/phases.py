"""What a job is doing, beside how far it got: ``GET /v1/jobs/{id}`` shows both.

A sampled run is simulated, then its archive is encoded (in the worker), then the API
process stores it (the file, then one transaction for the rows). Encoding and storing take
longer than the simulation at 50 Hz, so each has its own phase and its own share of the
progress, which moves through it (it used to sit at 0.999 from the end of the simulations
to the commit). A fanned-out optimisation simulates and archives each cell on its worker in
one go, so its cells count in ``simulating``; the runner's commit is its ``storing``.
"""

from __future__ import annotations

import enum


class Phase(enum.StrEnum):
    queued = "queued"
    simulating = "simulating"
    archiving = "archiving"
    storing = "storing"
    finished = "finished"


# one byte per job in the local pool's shared memory
CODES: dict[Phase, int] = {p: i for i, p in enumerate(Phase)}
PHASES: dict[int, Phase] = {i: p for p, i in CODES.items()}

# Where each phase of a task ends on the 0..1 progress scale. A simulation job reports no
# progress inside simcore.simulate, so its simulation is one step; its archive is encoded
# block by block; storing is what is left.
SIMULATED = 0.5
ARCHIVED = 0.9
STORED = 1.0
# the most a job still being stored shows: 1 only once it has finished
STORING_MAX = STORED - 1e-3


def share(fraction: float, start: float, end: float) -> float:
    """``fraction`` (0..1) of a phase that runs from ``start`` to ``end`` on the job's scale."""
    return start + (end - start) * min(max(float(fraction), 0.0), 1.0)
