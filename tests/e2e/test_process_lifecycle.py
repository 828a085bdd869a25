"""The server's processes: its pool workers die with it, even when only the server process
is killed hard (not its process group, as a supervisor or the OOM killer would)."""

from __future__ import annotations

import os
import signal
import time
from pathlib import Path

import httpx
import pytest

from .conftest import Server

pytestmark = [pytest.mark.e2e, pytest.mark.slow]

LONG = {"torque_nm": 10000, "wob_n": 97347, "duration_s": 1800, "sample_hz": 100}
GRID = {"formation": "soft", "torque_nm": [3000, 3600, 4200], "wob_n": [93000, 72000],
        "duration_s": 300, "sample_hz": 0}  # fmt: skip


def children(pid: int) -> set[int]:
    """Live (not zombie) processes whose parent is ``pid``."""
    found = set()
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            stat = (entry / "stat").read_text()
        except OSError:
            continue
        state, ppid = stat.rsplit(")", 1)[1].split()[:2]
        if int(ppid) == pid and state != "Z":
            found.add(int(entry.name))
    return found


def alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"


def running(server: Server, body: dict, path: str = "/v1/simulations") -> str:
    with httpx.Client(base_url=server.url, timeout=30) as c:
        jid = c.post(path, json=body).json()["id"]
        deadline = time.monotonic() + 30
        while c.get(f"/v1/jobs/{jid}").json()["status"] != "running":
            assert time.monotonic() < deadline, "job never started"
            time.sleep(0.05)
    return jid


@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="reads /proc")
def test_workers_exit_when_the_server_is_killed_hard(server: Server) -> None:
    running(server, LONG)
    running(server, GRID, "/v1/optimisations")  # an optimisation: a job with a cancel channel
    assert server.proc is not None
    pid = server.proc.pid
    kids = children(pid)
    assert len(kids) >= 2, kids  # the pool's workers (and the resource tracker)
    os.kill(pid, signal.SIGKILL)  # the server process only, not its process group
    server.proc.wait(timeout=10)
    server.proc = None
    # the kernel kills a started worker at once (PR_SET_PDEATHSIG); a pool process still
    # importing when the server died checks its parent when its initializer runs, seconds
    # later on a loaded machine (two survivors past 5 s in a run at load 10)
    deadline = time.monotonic() + 30
    while any(alive(k) for k in kids) and time.monotonic() < deadline:
        time.sleep(0.05)
    left = [k for k in kids if alive(k)]
    for k in left:  # do not leak them into the rest of the session
        os.kill(k, signal.SIGKILL)
    assert not left, f"processes outlived the server: {left}"


def test_sigterm_exits_promptly_and_the_jobs_finish_after_restart(server: Server) -> None:
    from .conftest import wait_for

    ids = [running(server, {**LONG, "duration_s": 900, "wob_n": 95000 + i}) for i in range(2)]
    assert server.proc is not None
    t0 = time.monotonic()
    os.kill(server.proc.pid, signal.SIGTERM)  # as `docker stop` does: the server only
    server.proc.wait(timeout=30)
    took = time.monotonic() - t0
    server.proc = None
    assert took < 5, f"took {took:.1f} s to exit on SIGTERM"
    server.start()
    with httpx.Client(base_url=server.url, timeout=30) as c:
        jobs = wait_for(c, ids, timeout_s=120)
    assert [jobs[j]["status"] for j in ids] == ["succeeded"] * 2, jobs
    assert all(jobs[j]["attempts"] == 2 for j in ids)
