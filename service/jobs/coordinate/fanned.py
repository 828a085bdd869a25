"""The fanned runs of the kinds that spread over the workers: each runs in its
coordinator's thread (:class:`~.fanout.FanOut`) with a :class:`~.chunk_map.ChunkMap`
that puts its batches of simulations on the workers. Named in the table of kinds.
"""

from __future__ import annotations

from simcore import OutputOptions, run_request
from simcore.results.plain import json_safe

from ...convert import optimisation_of
from ...schemas.optimisations import OptimisationRequest
from ..work.calibration import calibrate_job, calibration_outcome
from ..work.job import JobSpec, TaskOutcome, run_id_for
from ..work.optimisation import cell_row
from ..work.phases import ARCHIVED, share
from .chunk_map import ChunkMap


def run_fanned_optimisation(job: JobSpec, cells: ChunkMap) -> TaskOutcome:
    """simcore's optimisation with every phase's cells on the workers."""
    req = OptimisationRequest.model_validate(job.spec)
    request = optimisation_of(req)

    def progress(done: int, total: int) -> None:
        # each cell is simulated and archived on its worker, and its file written as its
        # chunk comes back: all of it is the one phase up to ARCHIVED; the runner's commit
        # is the rest (Phase.storing)
        cells.control.progress = share(done / max(total, 1), 0.0, ARCHIVED)

    result = run_request(
        request,
        output=OutputOptions(sample_hz=req.sample_hz),
        method=req.method,
        progress=progress,
        map_cells=cells,
    )
    runs = sorted(cells.runs, key=lambda r: r.cell_index)
    archived = {r.cell_index for r in runs}
    rows = [
        cell_row(job, i, c, run_id_for(job.job_id, i) if i in archived else None, request)
        for i, c in enumerate(result.cells)
    ]
    body = json_safe(result.to_dict())
    body["run_ids"] = [r.run_id for r in runs]
    body["execution"] = cells.control.execution()
    return TaskOutcome(job.job_id, ok=True, result=body, runs=runs, cells=rows)


def run_fanned_calibration(job: JobSpec, cells: ChunkMap) -> TaskOutcome:
    """The coordinator's calibration: every simulation on the workers."""

    def progress(fraction: float) -> None:
        # each simulation runs on a worker, the best fit's archive is encoded there and
        # written as its chunk comes back: all of it is one phase up to ARCHIVED
        cells.control.progress = share(fraction, 0.0, ARCHIVED)

    # the best fit's archive comes back as bytes with its chunk, as cells' do
    req, series, cal = calibrate_job(job, progress, cells.map, cells.chunk_job)
    return calibration_outcome(
        job, req, series, cal, cells.runs, execution=cells.control.execution()
    )
