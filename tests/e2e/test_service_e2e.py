"""End to end against a real uvicorn server: submit, poll, fetch, recommend; 20 concurrent
submissions; a hard kill mid-job and a restart that loses and duplicates nothing."""

from __future__ import annotations

import json
import subprocess
import time
from concurrent.futures import ThreadPoolExecutor

import httpx
import pytest

from .conftest import STICKSLIP, Server, wait_for

pytestmark = [pytest.mark.e2e, pytest.mark.slow]

BASE = {"torque_nm": 10000, "wob_n": 97347, "duration_s": 100}
OPT = {"formation": "soft", "torque_nm": [3000, 3600, 4200, 4500], "wob_n": [93000, 72000, 58000],
       "duration_s": 300}  # fmt: skip


def test_submit_poll_fetch_recommend(server: Server) -> None:
    with httpx.Client(base_url=server.url, timeout=30) as c:
        r = c.post("/v1/simulations", json=BASE)
        assert r.status_code == 202 and r.json()["status"] == "queued"
        sim = r.json()["id"]
        with c.stream("GET", f"/v1/jobs/{sim}/events") as events:  # SSE until the job ends
            text = "".join(events.iter_text())
        assert "event: progress" in text and "event: end" in text
        job = wait_for(c, [sim])[sim]
        assert job["status"] == "succeeded" and job["result"]["regime"] == "stick_slip"
        run = c.get(f"/v1/runs/{job['run_ids'][0]}").json()
        assert run["ssi"] == job["result"]["ssi"]
        whole = c.get(run["mcap_url"])
        assert whole.status_code == 200 and whole.content[:8] == b"\x89MCAP0\r\n"
        assert len(whole.content) == run["archive_bytes"]
        n = len(whole.content)
        tail = c.get(
            run["mcap_url"],
            headers={"Range": f"bytes={n - 1000}-", "Origin": "https://app.foxglove.dev"},
        )
        assert tail.status_code == 206 and tail.content == whole.content[-1000:]
        assert tail.headers["content-range"] == f"bytes {n - 1000}-{n - 1}/{n}"
        assert tail.headers["access-control-allow-origin"] == "*"
        assert "content-range" in tail.headers["access-control-expose-headers"].lower()

        assert c.get("/v1/formations/soft/recommendation").status_code == 404
        opt = c.post("/v1/optimisations", json=OPT).json()["id"]
        job = wait_for(c, [opt])[opt]
        assert job["status"] == "succeeded", job["error"]
        assert len(job["result"]["cells"]) == 12
        rec = c.get("/v1/formations/soft/recommendation").json()
        assert rec["regime"] == "smooth" and opt in rec["job_ids"]
        mine = job["result"]["recommendation"]
        assert (rec["torque_nm"], rec["wob_n"]) == (mine["torque_nm"], mine["wob_n"])

    # the client commands talk to the same server
    out = subprocess.run([STICKSLIP, "recommend", "--formation", "soft", "--url", server.url,
                          "--json"], capture_output=True, text=True, check=True)  # fmt: skip
    assert json.loads(out.stdout)["torque_nm"] == rec["torque_nm"]
    out = subprocess.run([STICKSLIP, "submit", "simulate", "--torque-nm", "9400", "--duration", "50",
                          "--sample-hz", "0", "--wait", "--url", server.url, "--json"],
                         capture_output=True, text=True, check=True)  # fmt: skip
    assert json.loads(out.stdout)["status"] == "succeeded"


def test_twenty_concurrent_submissions(server: Server) -> None:
    bodies = [{**BASE, "wob_n": 90000 + 500 * i, "sample_hz": 10} for i in range(20)]

    def post(body: dict) -> tuple[float, httpx.Response]:
        t0 = time.perf_counter()
        r = httpx.post(f"{server.url}/v1/simulations", json=body, timeout=30)
        return time.perf_counter() - t0, r

    t0 = time.perf_counter()
    with ThreadPoolExecutor(20) as pool:
        results = list(pool.map(post, bodies))
    accepted_s = time.perf_counter() - t0
    assert all(r.status_code == 202 for _, r in results)
    ids = [r.json()["id"] for _, r in results]
    assert len(set(ids)) == 20
    latencies = sorted(dt for dt, _ in results)
    with httpx.Client(base_url=server.url, timeout=30) as c:
        jobs = wait_for(c, ids)
        done_s = time.perf_counter() - t0
        assert all(j["status"] == "succeeded" for j in jobs.values())
        runs = c.get("/v1/runs", params={"limit": 1000}).json()["runs"]
    assert sorted(r["job_id"] for r in runs) == sorted(ids)
    print(f"\n20 concurrent submissions: all accepted in {accepted_s:.3f} s, latency median "
          f"{latencies[10]:.3f} s, max {latencies[-1]:.3f} s; all 20 finished in {done_s:.2f} s")  # fmt: skip


def test_kill_hard_mid_job_then_restart(server: Server) -> None:
    # archive-heavy jobs, so that some are surely in flight when the server dies
    sims = [{**BASE, "duration_s": 1800, "sample_hz": 100, "wob_n": 95000 + i} for i in range(6)]
    opt = {**OPT, "sample_hz": 20}
    with httpx.Client(base_url=server.url, timeout=30) as c:
        ids = [c.post("/v1/simulations", json=b).json()["id"] for b in sims]
        ids.append(c.post("/v1/optimisations", json=opt).json()["id"])
        deadline = time.monotonic() + 30
        while time.monotonic() < deadline:
            states = [c.get(f"/v1/jobs/{j}").json()["status"] for j in ids]
            if "running" in states:
                break
            time.sleep(0.02)
    before = states
    server.kill_hard()
    assert "running" in before or all(s == "succeeded" for s in before)

    server.start()  # same data directory: interrupted jobs are queued again
    with httpx.Client(base_url=server.url, timeout=30) as c:
        jobs = wait_for(c, ids, timeout_s=240)
        assert [jobs[j]["status"] for j in ids] == ["succeeded"] * len(ids), [
            jobs[j]["error"] for j in ids
        ]
        runs = c.get("/v1/runs", params={"limit": 1000}).json()["runs"]
    expected = {j: (1 if i < len(sims) else 12) for i, j in enumerate(ids)}
    by_job: dict[str, list[str]] = {}
    for r in runs:
        by_job.setdefault(r["job_id"], []).append(r["id"])
    assert {j: len(v) for j, v in by_job.items()} == expected  # nothing lost, nothing twice
    for j in ids:
        assert jobs[j]["run_ids"] == sorted(by_job[j], key=jobs[j]["run_ids"].index)
    archive = server.data_dir / "archive"
    files = {p.name: p.stat().st_size for p in archive.iterdir() if not p.name.startswith(".")}
    assert files == {f"run-{r['id']}.mcap": r["archive_bytes"] for r in runs}
    # a temp file of an attempt killed mid-write may remain; it never has a final name
    assert all(p.name.endswith(".tmp") for p in archive.iterdir() if p.name.startswith("."))
    print(
        f"\nkilled with states {before}; after restart attempts "
        f"{[jobs[j]['attempts'] for j in ids]}"
    )
