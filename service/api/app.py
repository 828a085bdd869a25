"""The FastAPI application factory."""

from __future__ import annotations

import gc
from collections.abc import AsyncIterator
from contextlib import asynccontextmanager

from fastapi import Depends, FastAPI

from simcore.solvers.dispatch import default_method
from simcore.solvers.kernel import refresh_cache

from ..config import Settings
from ..db import Database
from ..db.migrate import current_version, head_version
from ..jobs.coordinate.executors import Executor, make_executor
from ..jobs.coordinate.fanout import FanOut
from ..jobs.coordinate.ledger import ChunkLedger
from ..jobs.coordinate.runner import JobRunner
from ..measured.upload_pool import UploadPool, install
from ..storage_health import StorageHealth
from ..streams.registry import StreamRegistry
from . import errors
from .cache import ReadCache
from .middleware import ConcurrencyLimit, CorsByRoute, GuardMiddleware
from .query import known_query
from .replay import Replay
from .routes import (
    calibrations,
    dashboard,
    estimates,
    formations,
    health,
    hindcasts,
    jobs,
    maps,
    measurements,
    models,
    optimisations,
    run_views,
    runs,
    series,
    simulations,
    viewer,
)
from .routes import streams as stream_routes
from .state import AppState

DESCRIPTION = """Drill-string stick-slip simulations and parameter optimisations as jobs.

Submit with `POST /v1/simulations` or `POST /v1/optimisations` (202 with a job id), follow
`GET /v1/jobs/{id}` (or its Server-Sent Events), then read the runs, their MCAP archives and
the per-formation recommendations. Units are in every field name (`torque_nm`, `wob_n`).
"""


# Every router, in the order they are matched: the resources, then what people look at.
ROUTERS = tuple(
    module.router
    for module in (simulations, hindcasts, optimisations, calibrations, estimates, models, jobs,
                   runs, run_views, formations, measurements, health, stream_routes,
                   maps, series, dashboard, viewer)
)  # fmt: skip


class SchemaOutOfDate(RuntimeError):
    pass


def build_state(
    settings: Settings, executor: Executor | None = None, uploads: UploadPool | None = None
) -> AppState:
    """Open the database (which must be migrated), the executor and the runner; re-queue
    jobs a previous process left running. An ``uploads`` pool passed in is not closed with
    the state (tests share one)."""
    settings.data_dir.mkdir(parents=True, exist_ok=True)
    refresh_cache()  # before the executor's workers load compiled kernel code
    # the compiled kernel (numba) loaded here, before the server serves: the first
    # submission's cost estimate loaded it, 0.44 s holding the GIL while every read waited
    default_method()
    db = Database(settings.db_path)
    have, head = current_version(db), head_version(settings.migrations_dir)
    if have != head:
        db.close()
        raise SchemaOutOfDate(
            f"database {settings.db_path} is at schema version {have}, head is {head}:"
            f" run `stickslip migrate --data-dir {settings.data_dir}`"
        )
    health = StorageHealth([settings.data_dir, settings.archive_dir])
    owns = executor is None
    base = executor or make_executor(settings.executor, settings.workers, settings.worker_memory_mb)
    # optimisations spread their cells over every worker; other jobs go to base as they are
    fanned = FanOut(base, settings.archive_dir, owns_base=owns, ledger=ChunkLedger(db))
    runner = JobRunner(
        db,
        fanned,
        settings.archive_dir,
        in_flight=settings.in_flight_limit,
        poll_s=settings.poll_interval_s,
        deadline_s=settings.job_deadline_s,
        retention_days=settings.retention_days,
        health=health,
    )
    runner.recover()
    cache = ReadCache(db)
    db.preparers.append(cache.prepare)  # answers recomputed before a change is counted
    # the fan-out closes base only if it made it (owns_base)
    # uploads are read in capped processes of their own (a calibration's coordinator too)
    owns_uploads = uploads is None
    uploads = uploads or UploadPool(settings.upload_limits, settings.upload_workers)
    install(uploads)
    return AppState(settings=settings, db=db, executor=fanned, runner=runner, cache=cache,
                    health=health, uploads=uploads, owns_uploads=owns_uploads)  # fmt: skip


def create_app(
    settings: Settings | None = None,
    *,
    start_runner: bool = True,
    executor: Executor | None = None,
    uploads: UploadPool | None = None,
) -> FastAPI:
    """The app. With ``start_runner=False`` jobs wait until ``app.state.stickslip.runner.drain()``
    (tests); the caller then closes ``app.state.stickslip``. An ``executor`` or ``uploads``
    pool passed in (tests share them) is not closed with the app."""
    settings = settings or Settings()
    state = build_state(settings, executor, uploads)

    @asynccontextmanager
    async def lifespan(app: FastAPI) -> AsyncIterator[None]:
        if start_runner:
            state.runner.start()
            state.uploads.warm()
            # what the serving process holds by now (modules, numba, the app) is kept out of
            # the collector's sight: a full collection scanned it all, 96-137 ms holding the
            # GIL while every read waited (45 ms after, measured on the 400-cell store)
            gc.freeze()
        try:
            yield
        finally:
            streams.close_all()  # their archives finished, recorded as runs
            if start_runner:
                state.close()

    app = FastAPI(title="stickslip", version="1", description=DESCRIPTION, lifespan=lifespan,
                  dependencies=[Depends(known_query)])  # fmt: skip
    app.state.stickslip = state
    # live streams are this process's own (service/streams), counted against their own limit
    streams = StreamRegistry(
        settings.max_streams, settings.archive_dir / "streams", settings.stream_archive_chunk_bytes,
        db=state.db, data_dir=settings.data_dir,
    )  # fmt: skip
    streams.recover()  # archives a killed process left: closed properly, recorded as runs
    app.state.streams = streams
    errors.install(app)
    for router in ROUTERS:
        app.include_router(router)
    # innermost: a kept answer skips routing and serialisation, not the token or the limit
    app.add_middleware(Replay, cache=state.cache)
    app.add_middleware(
        GuardMiddleware,
        max_body_bytes=settings.max_body_bytes,
        token=settings.api_token,
        protect_reads=settings.protect_reads,
        allowed_origins=settings.allowed_origins,
    )
    # outermost (after CORS): past the limit a request costs a 503, not a place in a queue
    app.add_middleware(
        ConcurrencyLimit,
        limit=settings.max_concurrent_requests,
        max_lag_s=settings.max_loop_lag_s,
        stream_limit=settings.max_event_streams,
    )
    # outermost: viewers (Lichtblick, Foxglove) read archives and layouts from their own
    # origin; other pages only from STICKSLIP_ALLOWED_ORIGINS
    app.add_middleware(CorsByRoute, allowed_origins=settings.allowed_origins)
    return app
