"""Fixtures of the service tests: a migrated DuckDB file in a tmp dir, the ASGI app with its
runner stopped (tests drain the queue deterministically), and executors: the local process
pool and a Dask cluster on 127.0.0.1 (a scheduler and two worker processes)."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import anyio
import httpx
import pytest

from service.api.app import create_app
from service.config import Settings
from service.db import Database
from service.db.migrate import migrate
from service.jobs.coordinate.executors import LocalExecutor
from service.measured.upload_pool import UploadPool


def migrated(data_dir: Path) -> Path:
    data_dir.mkdir(parents=True, exist_ok=True)
    s = Settings(data_dir=data_dir)
    db = Database(s.db_path)
    try:
        migrate(db, s.migrations_dir)
    finally:
        db.close()
    return data_dir


@pytest.fixture(scope="session")
def dask_address() -> Iterator[str]:
    distributed = pytest.importorskip("distributed")
    cluster = distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1", dashboard_address=":0"
    )
    try:
        yield "dask://" + cluster.scheduler_address.removeprefix("tcp://")
    finally:
        cluster.close()


@pytest.fixture(scope="session")
def local_pool() -> Iterator[LocalExecutor]:
    """One spawned pool for the session: its start-up (imports, kernel load) is paid once."""
    pool = LocalExecutor(2)
    yield pool
    pool.close()


@pytest.fixture(scope="session")
def upload_pool() -> Iterator[UploadPool]:
    """One pool of upload readers for the session (at the default limits): a test that sets
    its own limits gets a pool of its own."""
    pool = UploadPool(Settings().upload_limits, 1)
    yield pool
    pool.close()


@pytest.fixture(params=["local", pytest.param("dask", marks=pytest.mark.dask)])
def executor_spec(request: pytest.FixtureRequest) -> str:
    if request.param == "local":
        return "local"
    return request.getfixturevalue("dask_address")


class AsgiClient:
    """A synchronous face on ``httpx.AsyncClient(transport=ASGITransport(app))``: requests go
    to the app in process; its lifespan is not run, so the runner thread stays off."""

    def __init__(self, app: object, headers: dict[str, str] | None = None) -> None:
        self.app = app
        self.headers = headers or {}

    async def _send(self, method: str, url: str, **kw: object) -> httpx.Response:
        transport = httpx.ASGITransport(app=self.app)  # type: ignore[arg-type]
        async with httpx.AsyncClient(
            transport=transport, base_url="http://test", headers=self.headers
        ) as c:
            r = await c.request(method, url, **kw)  # type: ignore[arg-type]
            await r.aread()
            return r

    def request(self, method: str, url: str, **kw: object) -> httpx.Response:
        return anyio.run(lambda: self._send(method, url, **kw))

    def get(self, url: str, **kw: object) -> httpx.Response:
        return self.request("GET", url, **kw)

    def post(self, url: str, **kw: object) -> httpx.Response:
        return self.request("POST", url, **kw)

    def delete(self, url: str, **kw: object) -> httpx.Response:
        return self.request("DELETE", url, **kw)

    def close(self) -> None:
        pass


class Service:
    """The app, an httpx client on it (ASGI, in process) and the runner to drain."""

    def __init__(
        self, settings: Settings, executor: LocalExecutor | None, uploads: UploadPool | None = None
    ) -> None:
        self.settings = settings
        self.app = create_app(settings, start_runner=False, executor=executor, uploads=uploads)
        self.state = self.app.state.stickslip
        self.client = AsgiClient(self.app)

    def drain(self, timeout_s: float = 120.0) -> None:
        self.state.runner.drain(timeout_s)

    def close(self) -> None:
        self.client.close()
        self.state.close()


@pytest.fixture
def make_service(tmp_path: Path, local_pool: LocalExecutor, upload_pool: UploadPool) -> Iterator:
    made: list[Service] = []

    def make(executor: str = "local", *, own_pool: bool = False, **overrides: object) -> Service:
        data = migrated(overrides.pop("data_dir", tmp_path / "data"))  # type: ignore[arg-type]
        shared = local_pool if executor == "local" and not own_pool else None
        settings = Settings(data_dir=data, executor=executor, workers=2, **overrides)
        uploads = upload_pool if settings.upload_limits == upload_pool.limits else None
        svc = Service(settings, shared, uploads)
        made.append(svc)
        return svc

    yield make
    for svc in made:
        svc.close()


@pytest.fixture
def service(make_service) -> Service:
    return make_service()
