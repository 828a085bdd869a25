"""Live streams against one server on loopback: ``python -m bench streams``.

``--streams`` streams (default 50) at ``--hz`` (100) each, for ``--duration-s`` (20), every
stream posting a batch of ``hz / 10`` samples every 0.1 s (NDJSON) and reading its events by
SSE, against one ``stickslip serve``; first a single stream alone (the baseline, measured in
the same run). Reported:

* every sample accounted for: the samples sent, the server's counts (received, used,
  repeated, late, incomplete, waiting) and the estimates the SSE brought back;
* latency of a sample from its arrival at the server to its estimate leaving it (the event's
  own ``received_at_s`` and ``sent_at_s``, the server's clock), and from the client's POST
  to the client's receipt of its estimate (both clocks the same machine's): p50 and p99;
* CPU of the server process per sample; the load average (the machine is shared).
The samples are the surface signals of the drive-case rig simulated into stick-slip.
"""

from __future__ import annotations

import argparse
import asyncio
import json
import os
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import httpx
import numpy as np

from simcore import OutputOptions, SimulationCase, simulate
from simcore.results.figures import measured_from_result
from simcore.spec.drive import MotorLineDrive
from simcore.spec.model_plain import model_to_dict
from simcore.units import RAD_S_PER_RPM

from .service_process import ServiceProcess, free_port, tree_cpu_s

TARGET_P99_S = 0.5
RETRY_S = 0.05


def _case() -> SimulationCase:
    sys.path.append(str(Path(__file__).resolve().parents[1] / "tests" / "simcore"))
    from drive_cases import STRIBECK, WOB, rig

    return SimulationCase(rig(), STRIBECK, MotorLineDrive(10.0, 3.0), WOB, 10.0)


def _lines(case: SimulationCase, hz: float, duration_s: float) -> tuple[np.ndarray, list[str]]:
    """Per sample its NDJSON line, for ``duration_s`` (the simulated cycle repeated)."""
    m = measured_from_result(simulate(case, output=OutputOptions(sample_hz=hz))).window(5, 10)
    n = int(duration_s * hz)
    i = np.arange(n) % (len(m.t_s) - 1)
    t = np.arange(n) / hz
    w = np.asarray(m.top_speed_rad_s)[i] / RAD_S_PER_RPM
    q = np.asarray(m.surface_torque_nm)[i]
    return t, [json.dumps({"t": float(a), "top_speed": float(b), "surface_torque": float(c)})
               for a, b, c in zip(t, w, q, strict=True)]  # fmt: skip


class One:
    """One stream's client: a poster and an SSE reader."""

    def __init__(self, sid: str) -> None:
        self.sid = sid
        self.posted_at: dict[float, float] = {}  # sample time -> client clock at its POST
        self.server_lat: list[float] = []
        self.steady_lat: list[float] = []  # after the first second (the filter's design)
        self.client_lat: list[float] = []
        self.estimated = 0
        self.sent = 0
        self.refused = 0
        self.ready = asyncio.Event()
        self.done = asyncio.Event()

    async def read(self, c: httpx.AsyncClient) -> None:
        async with c.stream("GET", f"/v1/streams/{self.sid}/events", timeout=None) as r:
            kind = None
            async for line in r.aiter_lines():
                if line.startswith("event: "):
                    kind = line[7:]
                elif line.startswith("data: ") and kind:
                    if kind == "stream":
                        self.ready.set()
                    elif kind == "estimate":
                        now = time.time()
                        d = json.loads(line[6:])
                        self.estimated += len(d["t_s"])
                        lat = d["sent_at_s"] - d["received_at_s"]
                        for t in d["t_s"]:
                            self.server_lat.append(lat)
                            if t >= 1.0:
                                self.steady_lat.append(lat)
                            at = self.posted_at.pop(round(t, 6), None)
                            if at is not None:
                                self.client_lat.append(now - at)
                    elif kind == "closed":
                        self.done.set()
                        return

    async def post(self, c: httpx.AsyncClient, t: np.ndarray, lines: list[str], hz: float,
                   start: float) -> None:  # fmt: skip
        size = max(int(hz / 10), 1)
        for k, a in enumerate(range(0, len(lines), size)):
            await asyncio.sleep(max(0.0, start + k * size / hz - time.monotonic()))
            body = "\n".join(lines[a : a + size])
            while True:
                now = time.time()
                for tt in t[a : a + size]:
                    self.posted_at[round(float(tt), 6)] = now
                r = await c.post(f"/v1/streams/{self.sid}/samples", content=body,
                                 headers={"content-type": "application/x-ndjson"})  # fmt: skip
                if r.status_code == 503:  # refused while busy: nothing was taken, send again
                    self.refused += 1
                    await asyncio.sleep(RETRY_S)
                    continue
                r.raise_for_status()
                break
            self.sent += len(lines[a : a + size])


async def _run(url: str, n: int, hz: float, duration_s: float, case: SimulationCase,
               pid: int) -> dict[str, Any]:  # fmt: skip
    t, lines = _lines(case, hz, duration_s)
    limits = httpx.Limits(max_connections=4 * n + 10, max_keepalive_connections=4 * n + 10)
    async with httpx.AsyncClient(base_url=url, timeout=60.0, limits=limits) as c:
        body = {"model": model_to_dict(case), "sample_hz": hz, "archive": True}
        ones = []
        for _ in range(n):
            r = await c.post("/v1/streams", json=body)
            r.raise_for_status()
            ones.append(One(r.json()["id"]))
        readers = [asyncio.create_task(o.read(c)) for o in ones]
        await asyncio.wait_for(asyncio.gather(*(o.ready.wait() for o in ones)), 60)
        cpu0, wall0 = tree_cpu_s(pid), time.monotonic()
        start = time.monotonic() + 0.2
        # the streams' batches spread over the 0.1 s period, as independent rigs' would be
        await asyncio.gather(*(o.post(c, t, lines, hz, start + 0.1 * i / n)
                               for i, o in enumerate(ones)))  # fmt: skip
        wall, cpu = time.monotonic() - wall0, tree_cpu_s(pid) - cpu0
        counts = []
        for o in ones:
            counts.append((await c.get(f"/v1/streams/{o.sid}")).json()["counts"])
            await c.delete(f"/v1/streams/{o.sid}")
        await asyncio.wait_for(asyncio.gather(*readers), 60)
    sent = sum(o.sent for o in ones)
    received = sum(k["received"] for k in counts)
    used = sum(k["used"] for k in counts)
    accounted = sum(k["used"] + k["repeated"] + k["late"] + k["incomplete"] + k["waiting"]
                    for k in counts)  # fmt: skip
    estimated = sum(o.estimated for o in ones)
    server = np.concatenate([o.server_lat for o in ones])
    client = np.concatenate([o.client_lat for o in ones])
    steady = np.concatenate([o.steady_lat for o in ones])
    return {
        "streams": n,
        "sent": sent,
        "received": received,
        "used": used,
        "accounted": accounted,
        "estimated_by_sse": estimated,
        "all_accounted": sent == received == accounted and estimated == used,
        "refused_503": sum(o.refused for o in ones),
        "server_p50_ms": 1e3 * float(np.percentile(server, 50)),
        "server_p99_ms": 1e3 * float(np.percentile(server, 99)),
        "steady_p99_ms": 1e3 * float(np.percentile(steady, 99)),
        "client_p50_ms": 1e3 * float(np.percentile(client, 50)),
        "client_p99_ms": 1e3 * float(np.percentile(client, 99)),
        "cpu_us_per_sample": 1e6 * cpu / max(used, 1),
        "cpu_share": cpu / wall,
        "wall_s": wall,
    }


def _print(label: str, r: dict[str, Any]) -> None:
    print(f"{label}: {r['streams']} streams, {r['sent']} samples sent, {r['received']} received,"
          f" {r['used']} used, {r['accounted']} accounted, {r['estimated_by_sse']} estimates by"
          f" SSE (all accounted: {r['all_accounted']}); {r['refused_503']} batches refused 503"
          f" and resent")  # fmt: skip
    print(f"  arrival -> estimate out (server): p50 {r['server_p50_ms']:.1f} ms, p99"
          f" {r['server_p99_ms']:.1f} ms (after each stream's first second: p99"
          f" {r['steady_p99_ms']:.1f} ms); POST -> estimate at the client: p50"
          f" {r['client_p50_ms']:.1f} ms, p99 {r['client_p99_ms']:.1f} ms")  # fmt: skip
    print(f"  server CPU {r['cpu_us_per_sample']:.0f} us per sample, {100 * r['cpu_share']:.0f} %"
          f" of a core over {r['wall_s']:.1f} s")  # fmt: skip


RATIOS = (("server_p50_ms", "p50"), ("server_p99_ms", "p99"), ("steady_p99_ms", "steady p99"),
          ("cpu_us_per_sample", "CPU per sample"))  # fmt: skip


def _ratios(full: dict[str, Any], base: dict[str, Any]) -> None:
    """The load's figures over the baseline's, both measured in this run (the machine's
    load the same for both, near enough): what 50 streams cost beyond one."""
    parts = [f"{label} x{full[k] / base[k]:.2f}" for k, label in RATIOS if base[k] > 0]
    print(f"  load / baseline (same run): {', '.join(parts)}")


def main(argv: list[str] | None = None) -> None:
    p = argparse.ArgumentParser(prog="python -m bench streams")
    p.add_argument("--streams", type=int, default=50)
    p.add_argument("--hz", type=float, default=100.0)
    p.add_argument("--duration-s", type=float, default=20.0)
    p.add_argument("--baseline-s", type=float, default=8.0)
    p.add_argument("--server-log", type=Path, default=None, help="keep the server's output here")
    args = p.parse_args(argv or [])
    case = _case()
    with tempfile.TemporaryDirectory() as tmp:
        srv = ServiceProcess(
            Path(tmp) / "data", free_port(), log=args.server_log or Path(tmp) / "server.log"
        )
        srv.migrate()
        srv.start()
        try:
            print(f"load average before: {os.getloadavg()}")
            base = asyncio.run(_run(srv.url, 1, args.hz, args.baseline_s, case, srv.pid))
            _print("baseline", base)
            full = asyncio.run(_run(srv.url, args.streams, args.hz, args.duration_s, case,
                                    srv.pid))  # fmt: skip
            _print("load", full)
            _ratios(full, base)
            print(f"load average after: {os.getloadavg()}")
            ok = full["all_accounted"] and full["server_p99_ms"] < 1e3 * TARGET_P99_S
            print(f"target p99 < {1e3 * TARGET_P99_S:.0f} ms (server) and every sample"
                  f" accounted for: {'met' if ok else 'NOT met'}; client p99"
                  f" {full['client_p99_ms']:.0f} ms")  # fmt: skip
        finally:
            srv.stop()


if __name__ == "__main__":
    main(sys.argv[1:])
