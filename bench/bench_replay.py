"""The application's CPU time per cached read with and without the replay of kept answers
(``service/api/replay.py``), in process: the ASGI app called directly, no server, no
socket, so what is measured is the framework and the route, not the loopback.

The data folder of ``python -m bench load`` (10,000 runs: two real jobs, their rows
copied); each read is asked once (computed and kept), then ``N`` times, in rounds, with the
baseline (the same app without the ``Replay`` middleware) in the same run. Printed:
the median per request of ``ROUNDS`` rounds and the ratio.
"""

from __future__ import annotations

import asyncio
import statistics
import tempfile
import time
from pathlib import Path
from typing import Any

from fastapi import FastAPI

from service.api.app import create_app
from service.config import Settings
from service.jobs.coordinate.executors import LocalExecutor

from .bench_load import seed

N = 1000
ROUNDS = 5


async def _get(app: Any, path: str) -> tuple[int, bytes]:
    scope = {"type": "http", "asgi": {"version": "3.0", "spec_version": "2.3"},
             "http_version": "1.1", "method": "GET", "scheme": "http", "path": path,
             "raw_path": path.encode(), "query_string": b"", "root_path": "",
             "headers": [(b"host", b"bench")], "client": ("127.0.0.1", 1),
             "server": ("127.0.0.1", 80), "state": {}}  # fmt: skip
    sent: list[dict[str, Any]] = []

    async def receive() -> dict[str, Any]:
        return {"type": "http.request", "body": b"", "more_body": False}

    async def send(message: dict[str, Any]) -> None:
        sent.append(message)

    await app(scope, receive, send)
    return sent[0]["status"], b"".join(m.get("body", b"") for m in sent[1:])


def _app(data: Path, pool: LocalExecutor, *, replay: bool) -> FastAPI:
    app = create_app(Settings(data_dir=data, workers=1), start_runner=False, executor=pool)
    if not replay:  # the baseline: the same app, the layer left out
        app.user_middleware = [m for m in app.user_middleware if m.cls.__name__ != "Replay"]
    return app


async def _per_request_ms(app: Any, path: str) -> float:
    rounds = []
    for _ in range(ROUNDS):
        t0 = time.process_time()
        for _ in range(N):
            await _get(app, path)
        rounds.append(1e3 * (time.process_time() - t0) / N)
    return statistics.median(rounds)


def main() -> None:
    with tempfile.TemporaryDirectory(prefix="stickslip-replay-") as tmp:
        data = Path(tmp) / "data"
        print(f"{seed(data)} runs stored", flush=True)
        pool = LocalExecutor(1)
        apps = {flag: _app(data, pool, replay=flag) for flag in (False, True)}
        try:
            db = apps[True].state.stickslip.db
            run = db.rows("SELECT id FROM runs ORDER BY created_at LIMIT 1")[0]["id"]
            job = db.rows("SELECT job_id FROM runs WHERE sample_hz > 0 LIMIT 1")[0]["job_id"]
            paths = {"runs": "/v1/runs", "run": f"/v1/runs/{run}", "job": f"/v1/jobs/{job}",
                     "recommendation": "/v1/formations/soft/recommendation"}  # fmt: skip
            print(f"{'read':<16}{'routed ms':>11}{'replayed ms':>13}{'ratio':>8}")
            for name, path in paths.items():
                got = {}
                for flag, app in apps.items():
                    status, body = asyncio.run(_get(app, path))
                    if status != 200:
                        raise RuntimeError(f"{path}: {status} {body[:200]!r}")
                    got[flag] = asyncio.run(_per_request_ms(app, path))
                print(f"{name:<16}{got[False]:>11.3f}{got[True]:>13.3f}"
                      f"{got[False] / got[True]:>8.1f}", flush=True)  # fmt: skip
        finally:
            for app in apps.values():
                app.state.stickslip.close()
            pool.close()


if __name__ == "__main__":
    main()
