"""Issue 27's probes against a real ``stickslip serve``: each hostile file posted once, the
server's memory (RSS of the API process and of its children, sampled at 20 Hz) and CPU
time (``/proc/<pid>/stat`` utime+stime, API and children) measured around the request.

    python -m bench.probe_hostile [--code DIR] [--only NAME ...] [--big]

``--code DIR`` serves another checkout's code (``PYTHONPATH``), e.g. the commit before the
fix. The heaviest probes (3x10^7-row Parquet, 490,000-column CSV) run only with ``--big``:
before the fix they take GBs and minutes of a shared machine.
"""

from __future__ import annotations

import argparse
import base64
import json
import os
import tempfile
import threading
import time
from pathlib import Path

import httpx

from bench import hostile_files as hostile
from bench.service_process import ServiceProcess, _children, free_port

URL = "/v1/measurements/figures"


def _rss_kb(pid: int) -> int:
    try:
        for line in Path(f"/proc/{pid}/status").read_text().splitlines():
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    except OSError:
        pass
    return 0


def _cpu_s(pid: int, *, reaped: bool = False) -> float:
    """utime + stime of ``pid`` (``reaped``: cutime + cstime, its children waited for)."""
    try:
        fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    except OSError:
        return 0.0
    part = fields[13:15] if reaped else fields[11:13]
    return sum(int(x) for x in part) / os.sysconf("SC_CLK_TCK")


class Sampler(threading.Thread):
    def __init__(self, pid: int) -> None:
        super().__init__(daemon=True)
        self.pid = pid
        self.stop = threading.Event()
        self.api_kb = 0
        self.children_kb = 0
        self.children_cpu: dict[int, float] = {}
        self.children_cpu0: dict[int, float] = {k: _cpu_s(k) for k in _children(pid)}

    def run(self) -> None:
        while not self.stop.wait(0.05):
            self.api_kb = max(self.api_kb, _rss_kb(self.pid))
            kids = _children(self.pid)
            self.children_kb = max(self.children_kb, sum(_rss_kb(k) for k in kids))
            for k in kids:
                self.children_cpu[k] = max(self.children_cpu.get(k, 0.0), _cpu_s(k))
                self.children_cpu0.setdefault(k, 0.0)  # started during the probe


def files(folder: Path, big: bool) -> dict[str, tuple[str, bytes]]:
    out = {
        "parquet_1e7_rows": ("parquet", hostile.parquet_rows(folder / "a.parquet", 10**7)),
        "mat_2e7_rows": ("mat", hostile.mat_rows(folder / "a.mat", 2 * 10**7)),
        "mcap_3e5_messages": ("mcap", hostile.mcap_messages(folder / "a.mcap", 3 * 10**5)),
        "csv_60000_columns": ("csv", hostile.wide_csv(folder / "a.csv", 60_000)),
    }
    if big:
        out["parquet_3e7_rows"] = ("parquet", hostile.parquet_rows(folder / "b.parquet", 3 * 10**7))
        out["csv_490000_columns"] = ("csv", hostile.wide_csv(folder / "b.csv", 490_000))
    return {k: (fmt, Path(p).read_bytes()) for k, (fmt, p) in out.items()}


def post(url: str, name: str, fmt: str, data: bytes) -> httpx.Response:
    if name.startswith("calibration"):
        body = {
            "name": "probe", "window": None, "fit": ["mu_s"],
            "measurement": {"format": fmt, "map": ["bit_speed=x:rpm"], "sample_hz": 1000,
                            "data_base64": base64.b64encode(data).decode()},
            "model": {"string": {"lumped": {"drive_inertia_kg_m2": 0.5, "bit_inertia_kg_m2": 0.1,
                      "stiffness_nm_per_rad": [8.0], "damping_nms_per_rad": [0.05],
                      "drive_damping_nms_per_rad": 0.1, "bit_radius_m": 0.02,
                      "bit_damping_nms_per_rad": 0.5}},
                      "formation": {"name": "rig", "mu_c": 0.6, "mu_s": 0.65,
                                    "stribeck_gamma_s_per_rad": 0.9},
                      "drive": {"kind": "speed_pi", "speed_rad_s": 1.5, "kp_nms_per_rad": 0.8,
                                "ki_nm_per_rad": 1.5, "torque_limit_nm": 12.0},
                      "wob_n": 500.0},
        }  # fmt: skip
        return httpx.post(url + "/v1/calibrations", json=body, timeout=300)
    column = "#1" if fmt == "csv" else "x"
    params = {"format": fmt, "map": f"bit_speed={column}:rpm", "sample_hz": 1000}
    if fmt == "mcap":
        params["map"] = "bit_speed=/m.v:rpm"
        del params["sample_hz"]
    return httpx.post(url + URL, params=params, content=data, timeout=300,
                      headers={"content-type": "application/octet-stream"})  # fmt: skip


def probe(svc: ServiceProcess, name: str, fmt: str, data: bytes, tmp: Path) -> dict[str, object]:
    before_cpu, before_reaped = _cpu_s(svc.pid), _cpu_s(svc.pid, reaped=True)
    sampler = Sampler(svc.pid)
    sampler.start()
    t0 = time.monotonic()
    try:
        r = post(svc.url, name, fmt, data)
        status, text = r.status_code, r.text[:300]
    except httpx.HTTPError as exc:
        status, text = 0, f"{type(exc).__name__}: {exc}"
    wall = time.monotonic() - t0
    if status == 202:  # a job: its cost is the job's, measured until it ends
        job_id = r.json()["id"]
        while time.monotonic() - t0 < 600:
            j = httpx.get(f"{svc.url}/v1/jobs/{job_id}", timeout=30).json()
            if j["status"] in ("succeeded", "failed", "cancelled"):
                text = f"job {j['status']}: {j.get('error')}"[:300]
                break
            time.sleep(0.5)
    time.sleep(0.3)
    sampler.stop.set()
    sampler.join()
    return {
        "probe": name, "bytes": len(data), "status": status, "wall_s": round(wall, 2),
        "until_end_s": round(time.monotonic() - t0, 2),
        "api_peak_rss_mb": round(sampler.api_kb / 1024), "api_cpu_s": round(_cpu_s(svc.pid) - before_cpu, 2),
        "children_peak_rss_mb": round(sampler.children_kb / 1024),
        # live children's CPU in the probe, and what those that ended (a killed reader) took
        "children_cpu_s": round(sum(c - sampler.children_cpu0[k]
                                    for k, c in sampler.children_cpu.items())
                                + _cpu_s(svc.pid, reaped=True) - before_reaped, 2),
        "left_in_tmp": len([p for p in tmp.iterdir() if p.name.startswith("stickslip-")]),
        "answer": text,
    }  # fmt: skip


def probe_streams(svc: ServiceProcess, n: int = 1000) -> dict[str, object]:
    """``n`` event streams of one long job held open, then ``/readyz`` timed (5 times)."""
    import asyncio

    long = {"formation": "soft", "torque_nm": [3000 + 250 * i for i in range(10)],
            "wob_n": [58000 + 4000 * i for i in range(10)], "duration_s": 1000, "sample_hz": 10}  # fmt: skip
    job_id = httpx.post(f"{svc.url}/v1/optimisations", json=long, timeout=60).json()["id"]

    async def run() -> dict[str, object]:
        limits = httpx.Limits(max_connections=n + 50, max_keepalive_connections=0)
        async with httpx.AsyncClient(base_url=svc.url, timeout=120, limits=limits) as c:
            opened: list[int] = []
            idle = []
            for _ in range(5):
                t0 = time.monotonic()
                await c.get("/readyz")
                idle.append(round(time.monotonic() - t0, 3))

            async def hold() -> None:
                async with c.stream("GET", f"/v1/jobs/{job_id}/events") as r:
                    opened.append(r.status_code)
                    if r.status_code == 200:
                        await asyncio.sleep(3600)

            streams = [asyncio.create_task(hold()) for _ in range(n)]
            while len(opened) < n:
                await asyncio.sleep(0.2)
            await asyncio.sleep(2.0)
            times = []
            for _ in range(5):
                t0 = time.monotonic()
                r = await c.get("/readyz")
                times.append(round(time.monotonic() - t0, 3))
                assert r.status_code == 200
            for t in streams:
                t.cancel()
            await asyncio.gather(*streams, return_exceptions=True)
            return {"probe": f"{n}_event_streams", "streams_200": opened.count(200),
                    "streams_503": opened.count(503), "readyz_s": times,
                    "readyz_without_streams_s": idle}  # fmt: skip

    out = asyncio.run(run())
    httpx.delete(f"{svc.url}/v1/jobs/{job_id}", timeout=60)
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--code", type=Path)
    ap.add_argument("--only", nargs="*")
    ap.add_argument("--big", action="store_true")
    args = ap.parse_args(argv)
    with tempfile.TemporaryDirectory(prefix="probe-") as top:
        top_p = Path(top)
        made = files(top_p, args.big)
        made["calibration_parquet_1e7_rows"] = made["parquet_1e7_rows"]
        tmp = top_p / "server-tmp"
        tmp.mkdir()
        env = {"TMPDIR": str(tmp)}
        if args.code:
            env["PYTHONPATH"] = str(args.code)
        svc = ServiceProcess(top_p / "data", free_port(), **env)
        svc.migrate()
        svc.start()
        try:
            if args.only and "streams" in args.only:
                print(json.dumps(probe_streams(svc)), flush=True)
            for name, (fmt, data) in made.items():
                if args.only and not any(o in name for o in args.only):
                    continue
                print(json.dumps(probe(svc, name, fmt, data, tmp)), flush=True)
        finally:
            svc.stop()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
