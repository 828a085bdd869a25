"""The service's one settings object; every value can come from a ``STICKSLIP_*`` variable."""

from __future__ import annotations

import os
from functools import cached_property
from pathlib import Path
from typing import Annotated

from pydantic import Field, field_validator
from pydantic_settings import BaseSettings, NoDecode, SettingsConfigDict

from .measured.limits import UploadLimits


def _migrations_dir() -> Path:
    """The SQL migrations: ``migrations/`` at the top of a checkout (an editable install), or
    the copy the build puts inside the package (``setup.py``), so an installed wheel migrates."""
    packaged = Path(__file__).resolve().parent / "migrations"
    return packaged if packaged.is_dir() else Path(__file__).resolve().parents[1] / "migrations"


MIGRATIONS_DIR = _migrations_dir()


class Settings(BaseSettings):
    """Runtime configuration. ``STICKSLIP_DATA_DIR=/data`` sets ``data_dir`` and so on."""

    model_config = SettingsConfigDict(env_prefix="STICKSLIP_", extra="ignore")

    data_dir: Path = Field(Path("data"), description="DuckDB file and archive folder live here")
    host: str = "127.0.0.1"
    port: int = Field(8000, ge=0, le=65535)
    executor: str = Field(
        "local", description="'local' (a process pool) or 'dask://HOST:PORT' (a Dask scheduler)"
    )
    workers: int = Field(
        default_factory=lambda: os.cpu_count() or 2,
        ge=1,
        le=256,
        description="size of the local process pool",
    )
    api_token: str | None = Field(None, description="bearer token required on mutating requests")
    max_body_bytes: int = Field(1_000_000, ge=1024, description="larger request bodies get 413")
    max_in_flight: int = Field(
        0, ge=0, description="jobs handed to the executor at once; 0: workers (Dask: 2 x workers)"
    )
    poll_interval_s: float = Field(
        0.25,
        gt=0,
        le=5,
        description="the runner's round (progress, deadlines) [s]; a submission or a finished"
        " job wakes it at once",
    )
    # -- what one job may cost (checked at submission, service/jobs/coordinate/cost.py) -------------
    max_string_elements: int = Field(
        1000, ge=2, description="lumped elements of a job's string (a 5 km string at 5 m)"
    )
    max_job_cells: int = Field(400, ge=1, description="grid cells of an optimisation")
    max_job_element_steps: float = Field(
        2e10, gt=0, description="estimated integration steps x elements of a job (~10 min CPU)"
    )
    max_job_sampled_values: float = Field(
        5e7, gt=0, description="archived numbers (samples x channels) of a job (~0.4 GB raw)"
    )
    # -- while it runs ---------------------------------------------------------------------
    job_deadline_s: float = Field(
        1800.0, gt=0, description="wall-clock time a job may run before it is stopped [s]"
    )
    worker_memory_mb: int = Field(
        4096, ge=0, description="address-space limit of a worker process [MB]; 0: none"
    )
    # -- capacity --------------------------------------------------------------------------
    max_queued_jobs: int = Field(100, ge=1, description="queued jobs; more are refused (503)")
    archive_budget_bytes: int = Field(
        20 * 2**30, ge=0, description="bytes all stored archives may take; 0: no budget"
    )
    min_free_bytes: int = Field(
        512 * 2**20, ge=0, description="free space the data folder keeps; below it jobs are refused"
    )
    retention_days: float = Field(
        0.0, ge=0, description="runs older than this are deleted with their archives; 0: kept"
    )
    # -- live streams (held by the API process, service/streams) ---------------------------
    max_streams: int = Field(64, ge=0, description="streams open at once; more are refused (503)")
    max_stream_sample_hz: float = Field(
        1000.0, gt=0, description="a stream's declared sample rate; more is refused (413) [Hz]"
    )
    max_stream_batch_samples: int = Field(
        10_000, ge=1, description="samples in one batch of a stream; more is refused (413)"
    )
    stream_archive_chunk_bytes: int = Field(
        256 * 1024,
        ge=1024,
        description="a stream's MCAP chunk: what a crash can lose at most (about 12 s of JSON at 100 Hz)",
    )
    # -- HTTP ------------------------------------------------------------------------------
    max_concurrent_requests: int = Field(
        64, ge=1, description="requests served at once; more are answered 503 + Retry-After"
    )
    max_loop_lag_s: float = Field(
        0.5,
        ge=0,
        description="requests are answered 503 while the event loop runs this late [s]; 0: off",
    )
    max_event_streams: int = Field(
        64, ge=1, description="event streams (SSE) open at once; more are answered 503"
    )
    allowed_origins: Annotated[list[str], NoDecode] = Field(
        default_factory=list,
        description="web origins (scheme://host[:port]) besides the service's own that may"
        " send mutating requests from a browser, comma-separated; '*' allows any",
    )
    # -- uploaded measurements (service/measured/limits.py) ------------------------------
    max_upload_rows: int = Field(
        1_000_000, ge=2, description="rows (values, MCAP messages) an uploaded measurement holds"
    )
    max_upload_columns: int = Field(
        1_000, ge=1, description="columns (matrix columns, .mat variables) of an upload"
    )
    max_upload_values: int = Field(10_000_000, ge=2, description="rows x columns of an upload")
    max_upload_decoded_bytes: int = Field(
        256 * 2**20, ge=1024, description="bytes an upload decompresses to"
    )
    upload_memory_mb: int = Field(
        1024,
        ge=0,
        description="memory reading one upload may take [MB] (its process's cap); 0: none",
    )
    upload_timeout_s: float = Field(
        20.0, gt=0, le=3600, description="wall-clock time reading one upload may take [s]"
    )
    upload_workers: int = Field(2, ge=1, le=64, description="processes reading uploads at once")
    protect_reads: bool = Field(
        False, description="with api_token set, require it on GET requests too"
    )
    migrations_dir: Path = Field(MIGRATIONS_DIR)
    viewer_url: str = Field(
        "/viewer/",
        description="Lichtblick web app runs open in: a path on this service (the build it"
        " ships, /viewer/) or another server's URL (https://lichtblick-suite.github.io/"
        "lichtblick/; it then needs to reach this service's archives, with CORS)",
    )

    @field_validator("executor")
    @classmethod
    def _executor_form(cls, v: str) -> str:
        if v != "local" and not v.startswith("dask://"):
            raise ValueError("executor must be 'local' or 'dask://HOST:PORT'")
        return v

    @field_validator("allowed_origins", mode="before")
    @classmethod
    def _origins(cls, v: object) -> object:
        if isinstance(v, str):
            return [o.strip().rstrip("/") for o in v.split(",") if o.strip()]
        return v

    @field_validator("viewer_url")
    @classmethod
    def _viewer_form(cls, v: str) -> str:
        if not v.startswith(("/", "http://", "https://")):
            raise ValueError(
                "viewer_url must be a path on this service (/viewer/) or an http(s) URL"
            )
        return v

    @field_validator("api_token")
    @classmethod
    def _empty_token_is_none(cls, v: str | None) -> str | None:
        return v or None

    @cached_property
    def db_path(self) -> Path:
        return self.data_dir / "stickslip.duckdb"

    @cached_property
    def archive_dir(self) -> Path:
        return self.data_dir / "archive"

    @property
    def upload_limits(self) -> UploadLimits:
        return UploadLimits(
            max_rows=self.max_upload_rows,
            max_columns=self.max_upload_columns,
            max_values=self.max_upload_values,
            max_decoded_bytes=self.max_upload_decoded_bytes,
            memory_mb=self.upload_memory_mb,
            timeout_s=self.upload_timeout_s,
        )

    @property
    def in_flight_limit(self) -> int:
        # one per local worker: a job handed to the pool then starts at once, so "running"
        # means running; a Dask cluster's size is not known here, so it gets a margin
        return self.max_in_flight or (
            self.workers if self.executor == "local" else 2 * self.workers
        )
