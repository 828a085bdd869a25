"""Reads under load with 10,000 stored runs while jobs run and are stored; overload; capacity.

A real ``stickslip serve`` (uvicorn, one pool worker, so the API keeps a core of the two)
on 127.0.0.1 with a fresh data folder:

1. seeding: a simulation and the paper's soft-formation optimisation (36 cells, archived)
   run through the service; the server stops and their rows are copied in DuckDB under new
   ids (runs, cells, jobs) up to 10,000 runs, then the server starts again on that file;
2. warm-up: the read mix at the target rate for 3 s, not measured (a started server's
   first seconds: connections opened, threads started, each answer computed once); then
   the server CPU per request of each read, one at a time (``bench/request_cost.py``);
3. baseline, in the same run: ``GET /healthz`` at the target rate (the floor of the stack:
   uvicorn, the middleware, the loopback and this client);
4. reads at 200 requests/s (``/v1/runs``, a run, a job, the soft recommendation, in equal
   parts) for 15 s with no job;
5. the same for 30 s while a writer keeps the worker busy with optimisations whose 36
   archived cells are stored during the phase (each store changes the answers: the
   cache prepares the new ones before the change is counted);
6. overload: 1,500 requests/s of the same mix for 4 s: the excess must be a 503 with
   ``Retry-After`` within milliseconds, not a queue;
7. capacity: with ``STICKSLIP_MAX_QUEUED_JOBS`` reached, a submission is a 503 with
   ``Retry-After``;
8. a 400-cell optimisation (``bench/store_while_reading.py``) runs and is stored while the
   reads go on: their p50/p99 over the whole job and in its store window (target: p99 <
   100 ms), and whether the recommendation read right after the job reads succeeded is
   the job's (read your writes).

Printed: per endpoint achieved rate, p50 and p99 (ms, from the time each request was due)
and their ratio to the baseline's, and the server process's CPU time per request (all its
threads: less noisy than latency on a shared machine). Target: 200/s with p99 < 50 ms for
every read.
"""

from __future__ import annotations

import argparse
import asyncio
import itertools
import math
import os
import tempfile
import threading
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import duckdb
import httpx

from .loadgen import Report, run_load
from .request_cost import PER_ROUND, ROUNDS, cpu_ms_per_request, read_paths
from .service_process import ServiceProcess, cpu_ticks, free_port
from .store_while_reading import BIG, GRID, POLL_S, store_large_job

RATE = 200.0
DURATION_S = 30.0
OVERLOAD_RATE = 1500.0
OVERLOAD_S = 4.0
TARGET_RUNS = 10_000
TARGET_P99_MS = 50.0
TARGET_STORE_P99_MS = 100.0
WARM_UP_S = 3.0
BIG_CELLS = GRID * GRID
SOFT = {"formation": "soft", "duration_s": 300, "sample_hz": 10}


def _wait(client: httpx.Client, job_ids: list[str], timeout_s: float = 300) -> None:
    deadline = time.monotonic() + timeout_s
    for jid in job_ids:
        while client.get(f"/v1/jobs/{jid}").json()["status"] not in ("succeeded", "failed"):
            if time.monotonic() > deadline:
                raise TimeoutError(f"job {jid} did not finish")
            time.sleep(0.2)


def seed(data_dir: Path, port: int) -> int:
    """Real jobs through the service, then their rows copied under new ids. Returns runs."""
    server = ServiceProcess(data_dir, port)
    server.migrate()
    server.start()
    try:
        with httpx.Client(base_url=server.url, timeout=30) as client:
            ids = [client.post("/v1/simulations", json={"sample_hz": 10}).json()["id"],
                   client.post("/v1/optimisations", json=SOFT).json()["id"]]  # fmt: skip
            _wait(client, ids)
    finally:
        server.stop()
    db = duckdb.connect(str(data_dir / "stickslip.duckdb"))
    try:
        have = db.execute("SELECT count(*) FROM runs").fetchone()[0]  # type: ignore[index]
        copies = math.ceil(TARGET_RUNS / have)
        key = "|| '/' || i"
        db.execute(
            f"INSERT INTO jobs SELECT j.* REPLACE (md5(id {key}) AS id, NULL AS idempotency_key)"
            f" FROM jobs j, range(1, {copies}) t(i)"
        )
        db.execute(
            f"INSERT INTO runs SELECT r.* REPLACE (md5(id {key}) AS id, md5(job_id {key}) AS job_id,"
            f" created_at + to_microseconds(i) AS created_at) FROM runs r, range(1, {copies}) t(i)"
        )
        db.execute(
            f"INSERT INTO optimisation_cells SELECT c.* REPLACE (md5(job_id {key}) AS job_id,"
            f" md5(run_id {key}) AS run_id) FROM optimisation_cells c, range(1, {copies}) t(i)"
        )
        return int(db.execute("SELECT count(*) FROM runs").fetchone()[0])  # type: ignore[index]
    finally:
        db.close()


class Writer(threading.Thread):
    """Keeps the worker busy: an optimisation (36 archived cells) whenever none is queued,
    at most ``limit`` in all; each one's results land during the read phase."""

    def __init__(self, url: str, limit: int = 8) -> None:
        super().__init__(daemon=True)
        self.url = url
        self.limit = limit
        self.stop = threading.Event()
        self.submitted: list[str] = []
        self.stored = 0

    def run(self) -> None:
        with httpx.Client(base_url=self.url, timeout=30) as client:
            while not self.stop.is_set() and len(self.submitted) < self.limit:
                r = client.post("/v1/optimisations", json=SOFT)
                if r.status_code == 503:  # busy: as a client should, wait as told
                    self.stop.wait(float(r.headers.get("retry-after", "1")))
                    continue
                jid = r.json()["id"]
                self.submitted.append(jid)
                while not self.stop.wait(0.5):
                    r = client.get(f"/v1/jobs/{jid}")
                    if r.status_code == 200 and r.json()["status"] in ("succeeded", "failed"):
                        self.stored += 1
                        break


def _mix(run_ids: list[str], job_ids: list[str]) -> Any:
    runs, jobs = itertools.cycle(run_ids), itertools.cycle(job_ids)
    choices = (
        lambda: ("runs", "/v1/runs"),
        lambda: ("run", f"/v1/runs/{next(runs)}"),
        lambda: ("job", f"/v1/jobs/{next(jobs)}"),
        lambda: ("recommendation", "/v1/formations/soft/recommendation"),
    )
    return lambda i: choices[i % len(choices)]()


def _print(
    title: str,
    report: Report,
    names: list[str],
    base: dict[str, float],
    target_ms: float = TARGET_P99_MS,
) -> bool:
    print(f"## {title}: {len(report.samples)} requests in {report.wall_s:.1f} s")
    print(f"{'endpoint':<16}{'ok/s':>8}{'503':>6}{'fail':>6}{'p50 ms':>9}{'p99 ms':>9}"
          f"{'p50/base':>10}{'p99/base':>10}")  # fmt: skip
    ok = True
    for name in names:
        s = report.summary(name)
        print(f"{name:<16}{s['rate_ok_per_s']:>8.1f}{s['busy_503']:>6}{s['failed']:>6}"
              f"{s['p50_ms']:>9.2f}{s['p99_ms']:>9.2f}{s['p50_ms'] / base['p50_ms']:>10.2f}"
              f"{s['p99_ms'] / base['p99_ms']:>10.2f}")  # fmt: skip
        ok = ok and s["p99_ms"] < target_ms and s["failed"] == 0 and s["busy_503"] == 0
    odd = sorted({s.status for s in report.samples if s.status not in (200, 503)})
    if odd:
        print(f"other answers: {odd} (0: timed out after 5 s or the connection failed)")
    return ok


def _cpu_ms_per_request(pid: int, phase: Callable[[], Report]) -> tuple[Report, float]:
    """``phase()`` and the server process's CPU time (all its threads: requests, the runner
    storing results, the cache refreshing) per request it sent, in ms."""
    before = cpu_ticks(pid)
    report = phase()
    used_s = (cpu_ticks(pid) - before) / os.sysconf("SC_CLK_TCK")
    return report, 1e3 * used_s / max(1, len(report.samples))


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(prog="python -m bench load")
    ap.add_argument("--port", type=int, default=None, help="the server's (default: a free one)")
    ap.add_argument("--server-log", type=Path, default=None,
                    help="keep the server's output (warnings and errors) in this file")  # fmt: skip
    args = ap.parse_args(argv or [])
    port = args.port or free_port()
    with tempfile.TemporaryDirectory(prefix="stickslip-load-") as tmp:
        data = Path(tmp) / "data"
        t0 = time.monotonic()
        n_runs = seed(data, port)
        print(f"seeded {n_runs} runs in {time.monotonic() - t0:.1f} s; load average"
              f" {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")  # fmt: skip
        server = ServiceProcess(data, port, log=args.server_log, STICKSLIP_MAX_QUEUED_JOBS="4")
        server.start()
        url = server.url
        try:
            with httpx.Client(base_url=url, timeout=30) as client:
                run_ids = [r["id"] for r in client.get("/v1/runs?limit=200").json()["runs"]]
                job_ids = sorted(
                    {r["job_id"] for r in client.get("/v1/runs?limit=1000").json()["runs"]}
                )
            mix = _mix(run_ids, job_ids)
            names = ["runs", "run", "job", "recommendation"]

            def load(pick: Any, rate: float, duration_s: float, **kw: Any) -> Callable[[], Report]:
                return lambda: asyncio.run(run_load("127.0.0.1", port, pick, rate=rate,
                                                    duration_s=duration_s, **kw))  # fmt: skip

            # not measured: a started server's first seconds (connections opened, threads
            # started, each answer computed once), as a server in service is past them
            load(mix, RATE, WARM_UP_S)()
            costs = cpu_ms_per_request(server.pid, url, read_paths(run_ids, job_ids))
            print(f"server CPU per request, one at a time (median of {ROUNDS} rounds of"
                  f" {PER_ROUND}): " + ", ".join(f"{k} {v:.2f} ms" for k, v in costs.items()))  # fmt: skip
            base_report, base_cpu = _cpu_ms_per_request(
                server.pid, load(lambda i: ("healthz", "/healthz"), RATE, DURATION_S / 2)
            )
            base = base_report.summary("healthz")
            _print("baseline: GET /healthz, no jobs", base_report, ["healthz"], base)
            print(f"server CPU {base_cpu:.2f} ms per request")
            quiet, quiet_cpu = _cpu_ms_per_request(server.pid, load(mix, RATE, DURATION_S / 2))
            _print(f"reads at {RATE:.0f}/s, {n_runs} runs, no jobs", quiet, names, base)
            print(f"server CPU {quiet_cpu:.2f} ms per request")
            writer = Writer(url)
            writer.start()
            time.sleep(2.0)  # the first optimisation is running
            mixed, mixed_cpu = _cpu_ms_per_request(server.pid, load(mix, RATE, DURATION_S))
            passed = _print(f"mixed reads at {RATE:.0f}/s, {n_runs} runs, jobs running", mixed,
                            names, base)  # fmt: skip
            print(f"server CPU {mixed_cpu:.2f} ms per request (with the runner's storing);"
                  f" jobs stored during the phase: {writer.stored} of {len(writer.submitted)}"
                  " submitted (36 archived runs each)")  # fmt: skip
            over = load(mix, OVERLOAD_RATE, OVERLOAD_S, max_connections=256)()
            _print(f"overload at {OVERLOAD_RATE:.0f}/s", over, names, base)
            busy = [s for s in over.samples if s.status == 503]
            quick = sorted(s.latency_s for s in busy)
            print(f"503 answers: {len(busy)}, all with Retry-After:"
                  f" {all(s.retry_after for s in busy)}; their median"
                  f" {1e3 * quick[len(quick) // 2] if quick else float('nan'):.1f} ms;"
                  f" served: {over.summary()['ok']}, timed out or failed: {over.summary()['failed']}")  # fmt: skip
            writer.stop.set()
            writer.join(timeout=30)
            with httpx.Client(base_url=url, timeout=30) as client:
                for jid in writer.submitted:
                    client.delete(f"/v1/jobs/{jid}")
                # the runner claims up to its in-flight limit at once (2: one worker), the
                # next 4 fill the queue, the rest are refused. Each runs long enough (an hour
                # simulated) to be still there when the last is submitted.
                answers = [client.post("/v1/simulations", json={"duration_s": 3600, "sample_hz": 0})
                           for _ in range(10)]  # fmt: skip
                codes = [a.status_code for a in answers]
                full = next((a for a in answers if a.status_code == 503), None)
                print(f"capacity (queue limit 4): submissions answered {codes};"
                      f" {full.headers.get('retry-after') if full else None} s Retry-After:"
                      f" {full.json()['detail'] if full else ''}")  # fmt: skip
                for a in answers:
                    if a.status_code == 202:
                        client.delete(f"/v1/jobs/{a.json()['id']}")
            big_passed = _large_job(server.pid, url, port, mix, names, base)
            print(f"target 200/s with p99 < {TARGET_P99_MS:.0f} ms on every read:"
                  f" {'met' if passed else 'NOT met'}; p99 < {TARGET_STORE_P99_MS:.0f} ms"
                  f" while a 400-cell job is stored: {'met' if big_passed else 'NOT met'}")  # fmt: skip
        finally:
            server.stop()


def _large_job(
    pid: int, url: str, port: int, mix: Any, names: list[str], base: dict[str, float]
) -> bool:
    before = cpu_ticks(pid)
    report, follow, window = store_large_job(url, port, mix, RATE)
    cpu_s = (cpu_ticks(pid) - before) / os.sysconf("SC_CLK_TCK")
    print(f"## a {BIG_CELLS}-cell optimisation ({BIG['duration_s']:g} s at"
          f" {BIG['sample_hz']:g} Hz per cell) runs and is stored while reads run at {RATE:.0f}/s:"
          f" {follow.status}; the recommendation read right after names it: {follow.recommended}")  # fmt: skip
    whole = Report(report.samples, report.wall_s)
    _print("reads while it runs and is stored", whole, names, base)
    if not window or follow.finished is None:
        print("the job did not finish: no store window")
        return False
    span = follow.finished - ((follow.storing or follow.last_unfinished) - POLL_S)
    during = Report(window, span + POLL_S)
    ok = _print(f"reads due in its store window ({span:.2f} s)", during, names, base,
                target_ms=TARGET_STORE_P99_MS)  # fmt: skip
    worst = max(s.latency_s for s in window)
    print(f"{len(window)} reads in the window, the slowest {1e3 * worst:.0f} ms; server CPU"
          f" {1e3 * cpu_s / max(1, len(report.samples)):.2f} ms per read over the phase")  # fmt: skip
    return ok


if __name__ == "__main__":
    main()
