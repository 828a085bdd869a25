"""Live streams against one server on loopback: ``python -m bench streams``.

``--streams`` streams (default 50) at ``--hz`` (100) each, for ``--duration-s`` (20), every
stream sending a batch of ``hz / 10`` samples every 0.1 s (NDJSON), against one ``stickslip
serve``; first a single stream alone (the baseline, measured in the same run), then
``--runs`` (3) load runs and their medians. The load comes from ``--processes`` (2) client
processes, one asyncio loop each. ``--transport ws`` (the default: a rig's client streams
for hours and keeps one connection open) sends each stream's batches over its WebSocket and
reads its estimates back on it; ``--transport http`` POSTs them on a raw keep-alive
connection per stream and reads the events by SSE. Reported:

* every sample accounted for: the samples due and sent, the server's counts (received, used,
  repeated, late, incomplete, waiting) and the estimates that came back (and over the
  WebSocket, every batch's ``accepted``);
* the client's lag (each batch written against when it was due): a run is valid only if
  its p99 is under ``VALID_LAG_S``;
* latency of a sample from its arrival at the server to its estimate leaving it (the event's
  own ``received_at_s`` and ``sent_at_s``, the server's clock: it starts when the route
  runs, after any wait in the loop), and from the client's send to the client's receipt of
  its estimate (both clocks the same machine's; the target is judged on this one): p50 and
  p99, also after each stream's first second (its filter's design);
* CPU of the server process per sample, the client's CPU; the load average (the machine is
  shared).
The samples are the surface signals of the drive-case rig simulated into stick-slip."""

from __future__ import annotations

import argparse
import asyncio
import gc
import json
import multiprocessing as mp
import os
import queue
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

try:  # websockets >= 13: the asyncio implementation; before, the legacy one's the same call
    from websockets.asyncio.client import connect as ws_connect
except ImportError:  # pragma: no cover
    from websockets import connect as ws_connect  # type: ignore[no-redef,unused-ignore]

TARGET_P99_S = 0.5
RETRY_S = 0.05
TRANSPORTS = ("ws", "http")
VALID_LAG_S = 0.1  # a run whose client sent its batches later than this (p99) is not valid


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


def _percentiles(xs: list[float]) -> tuple[float, float, float]:
    """p50, p99 and max in ms (nan when empty)."""
    if not xs:
        return (float("nan"),) * 3
    a = np.asarray(xs)
    return (1e3 * float(np.percentile(a, 50)), 1e3 * float(np.percentile(a, 99)),
            1e3 * float(a.max()))  # fmt: skip


class _Conn:
    """One keep-alive HTTP/1.1 connection, raw: an httpx request costs the client about a
    millisecond of CPU, and 500 POSTs a second from one process then fall behind their
    schedule on a shared two-core machine (the previous client's 10 s took 48-424 s)."""

    def __init__(self, host: str, port: int) -> None:
        self.host, self.port = host, port
        self.r: asyncio.StreamReader | None = None
        self.w: asyncio.StreamWriter | None = None

    async def open(self) -> None:
        self.r, self.w = await asyncio.open_connection(self.host, self.port)

    def write(self, method: str, path: str, body: bytes = b"", ctype: str = "") -> None:
        assert self.w is not None
        head = f"{method} {path} HTTP/1.1\r\nHost: {self.host}\r\n"
        if ctype:
            head += f"Content-Type: {ctype}\r\n"
        if body or method != "GET":
            head += f"Content-Length: {len(body)}\r\n"
        self.w.write(head.encode() + b"\r\n" + body)

    async def head(self) -> tuple[int, dict[str, str]]:
        assert self.r is not None
        lines = (await self.r.readuntil(b"\r\n\r\n")).decode("latin-1").split("\r\n")
        heads = dict((k.strip().lower(), v.strip()) for k, v in
                     (x.split(":", 1) for x in lines[1:] if ":" in x))  # fmt: skip
        return int(lines[0].split()[1]), heads

    async def request(self, method: str, path: str, body: bytes, ctype: str) -> int:
        self.write(method, path, body, ctype)
        status, heads = await self.head()
        assert self.r is not None
        await self.r.readexactly(int(heads.get("content-length", "0")))
        return status

    async def chunks(self) -> Any:
        """The body of a chunked answer, chunk by chunk (one SSE event each: the server
        yields them whole)."""
        assert self.r is not None
        while True:
            size = int((await self.r.readline()).strip() or b"0", 16)
            if size == 0:
                return
            data = await self.r.readexactly(size + 2)
            yield data[:-2]

    def close(self) -> None:
        if self.w is not None:
            self.w.close()


class One:
    """One stream's client: a poster on its own keep-alive connection and an SSE reader, or
    a sender and a reader on one WebSocket."""

    def __init__(self, sid: str, size: int, hz: float) -> None:
        self.sid, self.size, self.hz = sid, size, hz
        self.due: dict[int, float] = {}  # batch index -> when it was due (wall clock)
        self.posted: dict[int, float] = {}  # batch index -> when it was written
        self.lag: list[float] = []  # how late each batch was sent against its schedule
        self.server_lat: list[float] = []
        self.steady_lat: list[float] = []  # after the first second (the filter's design)
        self.client_lat: list[float] = []  # batch written -> estimate read
        self.client_steady: list[float] = []  # the same after the first second
        self.due_lat: list[float] = []  # batch due -> estimate read (the client's lag in it)
        self.estimated = 0
        self.sent = 0
        self.refused = 0
        self.accepted = 0  # batches answered over the WebSocket
        self.batches = 0  # batches sent over it
        self.reader_done = False  # the WebSocket's reader has ended (closed, or the socket lost)
        self.ready = asyncio.Event()

    async def read(self, c: _Conn) -> None:
        c.write("GET", f"/v1/streams/{self.sid}/events")
        status, _ = await c.head()
        if status != 200:
            raise RuntimeError(f"events of {self.sid}: {status}")
        buf = b""
        async for chunk in c.chunks():
            buf += chunk
            while b"\n\n" in buf:
                raw, buf = buf.split(b"\n\n", 1)
                if self._event(raw.decode(), time.time()):
                    return

    def _event(self, raw: str, now: float) -> bool:
        kind = data = None
        for line in raw.split("\n"):
            if line.startswith("event: "):
                kind = line[7:]
            elif line.startswith("data: "):
                data = line[6:]
        if kind == "stream":
            self.ready.set()
        elif kind == "estimate" and data is not None:
            self._estimate(json.loads(data), now)
        return kind == "closed"

    def _estimate(self, d: dict[str, Any], now: float) -> None:
        """One estimate event: the latencies of its samples, each against its batch."""
        lat = d["sent_at_s"] - d["received_at_s"]
        for t in d["t_s"]:
            self.estimated += 1
            self.server_lat.append(lat)
            if t >= 1.0:
                self.steady_lat.append(lat)
            k = int(round(t * self.hz)) // self.size
            if k in self.posted:
                self.client_lat.append(now - self.posted[k])
                if t >= 1.0:
                    self.client_steady.append(now - self.posted[k])
                self.due_lat.append(now - self.due[k])

    async def post(self, c: _Conn, lines: list[str], start: float) -> None:
        for k, a in enumerate(range(0, len(lines), self.size)):
            due = start + k * self.size / self.hz
            await asyncio.sleep(max(0.0, due - time.time()))
            body = "\n".join(lines[a : a + self.size]).encode()
            self.due[k] = due
            while True:
                now = time.time()
                self.posted[k] = now
                self.lag.append(now - due)
                status = await c.request("POST", f"/v1/streams/{self.sid}/samples", body,
                                         "application/x-ndjson")  # fmt: skip
                if status == 503:  # refused while busy: nothing was taken, send again
                    self.refused += 1
                    await asyncio.sleep(RETRY_S)
                    continue
                if status != 200:
                    raise RuntimeError(f"samples of {self.sid}: {status}")
                break
            self.sent += len(lines[a : a + self.size])

    async def ws_send(self, ws: Any, lines: list[str], start: float) -> None:
        """The same batches on schedule over the stream's WebSocket, without waiting for
        each one's answer (its ``accepted`` comes back on the same socket, in order): a
        socket's own flow control is the only thing that holds the client back."""
        for k, a in enumerate(range(0, len(lines), self.size)):
            due = start + k * self.size / self.hz
            await asyncio.sleep(max(0.0, due - time.time()))
            body = "\n".join(lines[a : a + self.size])
            self.due[k] = due
            now = time.time()
            self.posted[k] = now
            self.lag.append(now - due)
            await ws.send(body)
            self.sent += len(lines[a : a + self.size])
            self.batches += 1
        # every batch answered before the stream is closed (by another connection): what the
        # server had not read yet would otherwise be cut off, not counted
        while self.accepted < self.batches and not self.reader_done:
            await asyncio.sleep(0.01)
        if self.accepted < self.batches:  # the socket went before every batch was answered
            raise RuntimeError(f"stream {self.sid}: its WebSocket closed with "
                               f"{self.batches - self.accepted} of {self.batches} batches "
                               "unanswered (the server fell that far behind)")  # fmt: skip

    async def ws_read(self, ws: Any) -> None:
        """The socket's events until ``closed``: estimates as the SSE's, batches' counts."""
        try:
            await self._ws_events(ws)
        finally:
            self.reader_done = True

    async def _ws_events(self, ws: Any) -> None:
        async for raw in ws:
            now = time.time()
            e = json.loads(raw)
            kind = e["event"]
            if kind == "estimate":
                self._estimate(e["data"], now)
            elif kind == "accepted":
                self.accepted += 1
            elif kind == "error":
                raise RuntimeError(f"stream {self.sid}: {e['data']}")
            elif kind == "closed":
                return


async def _client(port: int, sids: list[str], offsets: list[float], lines: list[str],
                  hz: float, ready: Any, go: Any, posted: Any,
                  transport: str = "http") -> dict[str, Any]:  # fmt: skip
    """One client process's streams: SSE readers connected, then (told the start time) the
    posts on schedule, then the readers until each stream's ``closed``."""
    size = max(int(hz / 10), 1)
    ones = [One(sid, size, hz) for sid in sids]
    readers: list[asyncio.Task[None]] = []
    senders: list[Any] = []  # per stream its POST connection or its WebSocket
    for o in ones:
        if transport == "ws":
            # no keep-alive pings from the client: a server behind by more than their
            # timeout would have the socket closed under the bench, which then measures
            # nothing; a lost socket ends the run with an error (``ws_send``)
            ws = await ws_connect(f"ws://127.0.0.1:{port}/v1/streams/{o.sid}/ws",
                                  compression=None, ping_interval=None)  # fmt: skip
            readers.append(asyncio.create_task(o.ws_read(ws)))
            senders.append(ws)
            o.ready.set()  # open: its events come on it from now
            continue
        rc, pc = _Conn("127.0.0.1", port), _Conn("127.0.0.1", port)
        await rc.open()
        await pc.open()
        readers.append(asyncio.create_task(o.read(rc)))
        senders.append(pc)
    await asyncio.wait_for(asyncio.gather(*(o.ready.wait() for o in ones)), 120)
    # what the client process holds by now (numpy, simcore, the lines) kept out of the
    # collector's sight, as the server does: a full collection of its 85,000 objects stalled
    # this loop 120-180 ms on the loaded machine, read as the server's latency
    gc.collect()
    gc.freeze()
    ready.put(len(ones))
    start = await asyncio.get_running_loop().run_in_executor(None, go.get)
    cpu0 = time.process_time()
    send = One.ws_send if transport == "ws" else One.post
    await asyncio.gather(*(send(o, c, lines, start + off)
                           for o, c, off in zip(ones, senders, offsets, strict=True)))  # fmt: skip
    cpu = time.process_time() - cpu0
    posted.put(1)
    await asyncio.wait_for(asyncio.gather(*readers), 120)
    for c in senders:
        if transport == "ws":
            await c.close()
        else:
            c.close()
    out: dict[str, Any] = {"cpu_s": cpu}
    for key in ("lag", "server_lat", "steady_lat", "client_lat", "client_steady", "due_lat"):
        out[key] = [x for o in ones for x in getattr(o, key)]
    for key in ("sent", "estimated", "refused", "accepted"):
        out[key] = sum(getattr(o, key) for o in ones)
    return out


def _client_process(port: int, sids: list[str], offsets: list[float], lines: list[str],
                    hz: float, ready: Any, go: Any, posted: Any, results: Any,
                    transport: str) -> None:  # fmt: skip
    results.put(asyncio.run(_client(port, sids, offsets, lines, hz, ready, go, posted,
                                    transport)))  # fmt: skip


def _get(q: Any, procs: list[Any], timeout_s: float) -> Any:
    """The next item of ``q``, waiting at most ``timeout_s``; a client process that died
    (a lost socket, a refused stream) ends the wait at once, naming its exit code."""
    end = time.time() + timeout_s
    while True:
        try:
            return q.get(timeout=min(1.0, max(end - time.time(), 0.01)))
        except queue.Empty:
            dead = [p.exitcode for p in procs if p.exitcode not in (None, 0)]
            if dead:
                raise RuntimeError(f"a client process ended with exit code {dead[0]}") from None
            if time.time() >= end:
                raise


def _run(url: str, n: int, hz: float, duration_s: float, case: SimulationCase, pid: int,
         processes: int, transport: str = "ws") -> dict[str, Any]:  # fmt: skip
    """``n`` streams over ``processes`` client processes (each one asyncio loop)."""
    _, lines = _lines(case, hz, duration_s)
    port = int(url.rsplit(":", 1)[1])
    body = {"model": model_to_dict(case), "sample_hz": hz, "archive": True}
    with httpx.Client(base_url=url, timeout=60.0) as c:
        sids = []
        for _ in range(n):
            r = c.post("/v1/streams", json=body)
            r.raise_for_status()
            sids.append(r.json()["id"])
        ctx = mp.get_context("spawn")
        ready, go, posted, results = ctx.Queue(), ctx.Queue(), ctx.Queue(), ctx.Queue()
        k = max(1, min(processes, n))
        # the streams' batches spread over the 0.1 s period, as independent rigs' would be
        offsets = [0.1 * i / n for i in range(n)]
        procs = [ctx.Process(target=_client_process, daemon=True,
                             args=(port, sids[j::k], offsets[j::k], lines, hz, ready, go,
                                   posted, results, transport))
                 for j in range(k)]  # fmt: skip
        for p in procs:
            p.start()
        for _ in procs:
            _get(ready, procs, 180)
        start = time.time() + 0.5
        for _ in procs:
            go.put(start)
        cpu0, wall0 = tree_cpu_s(pid), time.time()
        for _ in procs:
            _get(posted, procs, duration_s * 20 + 120)
        wall, cpu = time.time() - wall0, tree_cpu_s(pid) - cpu0
        counts = []
        for sid in sids:
            counts.append(c.get(f"/v1/streams/{sid}").json()["counts"])
            c.delete(f"/v1/streams/{sid}")
        parts = [_get(results, procs, 120) for _ in procs]
        for p in procs:
            p.join(10)
    got = {key: [x for part in parts for x in part[key]] for key in
           ("lag", "server_lat", "steady_lat", "client_lat", "client_steady", "due_lat")}  # fmt: skip
    sent = sum(p["sent"] for p in parts)
    received = sum(k["received"] for k in counts)
    used = sum(k["used"] for k in counts)
    accounted = sum(k["used"] + k["repeated"] + k["late"] + k["incomplete"] + k["waiting"]
                    for k in counts)  # fmt: skip
    estimated = sum(p["estimated"] for p in parts)
    out: dict[str, Any] = {
        "streams": n,
        "processes": k,
        "sent": sent,
        "expected": n * len(lines),
        "received": received,
        "used": used,
        "accounted": accounted,
        "estimated_by_sse": estimated,
        "all_accounted": n * len(lines) == sent == received == accounted
        and estimated == used
        and (
            transport != "ws"
            or sum(p["accepted"] for p in parts) == sum(k["batches"] for k in counts)
        ),
        "transport": transport,
        "refused_503": sum(p["refused"] for p in parts),
        "cpu_us_per_sample": 1e6 * cpu / max(used, 1),
        "cpu_share": cpu / wall,
        "client_cpu_share": sum(p["cpu_s"] for p in parts) / wall,
        "wall_s": wall,
        "schedule_s": duration_s,
    }
    names = {"lag": "lag", "server_lat": "server", "steady_lat": "steady", "client_lat": "client",
             "client_steady": "client_steady", "due_lat": "due"}  # fmt: skip
    for key, name in names.items():
        out[f"{name}_p50_ms"], out[f"{name}_p99_ms"], out[f"{name}_max_ms"] = _percentiles(got[key])
    # valid: every batch sent within 100 ms of its due time at p99 (one batch period)
    out["client_kept_time"] = out["lag_p99_ms"] < 1e3 * VALID_LAG_S
    return out


def _median(runs: list[dict[str, Any]]) -> dict[str, Any]:
    """Each figure's median over the runs (counts: the first run's, the 503s summed over the
    runs; the flags all checked)."""
    out = dict(runs[0])
    for key, v in runs[0].items():
        if isinstance(v, float):
            out[key] = float(np.median([r[key] for r in runs]))
    out["all_accounted"] = all(r["all_accounted"] for r in runs)
    out["refused_503"] = sum(r["refused_503"] for r in runs)
    out["client_kept_time"] = all(r["client_kept_time"] for r in runs)
    return out


def _print(label: str, r: dict[str, Any]) -> None:
    print(f"{label}: {r['streams']} streams over {r['processes']} client processes,"
          f" {r['expected']} samples due, {r['sent']} sent, {r['received']} received,"
          f" {r['used']} used, {r['accounted']} accounted, {r['estimated_by_sse']} estimates by"
          f" {'WebSocket' if r['transport'] == 'ws' else 'SSE'} (all accounted: {r['all_accounted']}); {r['refused_503']} batches refused 503"
          f" and resent")  # fmt: skip
    print(f"  client lag (batch sent - due): p50 {r['lag_p50_ms']:.1f} ms, p99"
          f" {r['lag_p99_ms']:.1f} ms, max {r['lag_max_ms']:.0f} ms; {r['wall_s']:.1f} s to send"
          f" {r['schedule_s']:.1f} s of samples; kept time: {r['client_kept_time']}"
          f" (client CPU {100 * r['client_cpu_share']:.0f} % of a core)")  # fmt: skip
    print(f"  arrival -> estimate out (server): p50 {r['server_p50_ms']:.1f} ms, p99"
          f" {r['server_p99_ms']:.1f} ms (after each stream's first second: p99"
          f" {r['steady_p99_ms']:.1f} ms); sent -> estimate at the client: p50"
          f" {r['client_p50_ms']:.1f} ms, p99 {r['client_p99_ms']:.1f} ms (after the first second"
        f" {r['client_steady_p99_ms']:.1f} ms); due -> estimate:"
          f" p99 {r['due_p99_ms']:.1f} ms")  # fmt: skip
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
    p.add_argument("--runs", type=int, default=3, help="load runs on the same server (medians)")
    p.add_argument("--processes", type=int, default=2, help="client processes (asyncio each)")
    p.add_argument(
        "--transport",
        choices=TRANSPORTS,
        default="ws",
        help="batches over one WebSocket per stream (estimates back on it; a rig's"
        " client keeps one open) or POSTs on a keep-alive connection, events by SSE",
    )
    p.add_argument("--server-log", type=Path, default=None, help="keep the server's output here")
    p.add_argument("--url", default=None, help="a server already running (e.g. under cProfile)")
    p.add_argument("--server-pid", type=int, default=0, help="with --url: its process, for CPU")
    args = p.parse_args(argv or [])
    case = _case()
    if args.url:
        _load(args, case, args.url, args.server_pid)
        return
    with tempfile.TemporaryDirectory() as tmp:
        srv = ServiceProcess(
            Path(tmp) / "data", free_port(), log=args.server_log or Path(tmp) / "server.log"
        )
        srv.migrate()
        srv.start()
        try:
            _load(args, case, srv.url, srv.pid)
        finally:
            srv.stop()


def _load(args: argparse.Namespace, case: SimulationCase, url: str, pid: int) -> None:
    print(f"load average before: {os.getloadavg()}")
    print(f"transport: {args.transport}")
    base = _run(url, 1, args.hz, args.baseline_s, case, pid, 1, args.transport)
    _print("baseline", base)
    runs = []
    for i in range(args.runs):
        full = _run(url, args.streams, args.hz, args.duration_s, case, pid,
                    args.processes, args.transport)  # fmt: skip
        _print(f"load, run {i + 1} (load average {os.getloadavg()[0]:.1f})", full)
        runs.append(full)
    full = _median(runs)
    _print(f"load, median of {len(runs)} runs", full)
    _ratios(full, base)
    print(f"load average after: {os.getloadavg()}")
    # the server's own clock starts when the route runs, after the request waited in its
    # loop: the sent -> estimate time at the client is the one that sees that wait
    ok = all(r["all_accounted"] for r in runs) and full["client_p99_ms"] < 1e3 * TARGET_P99_S
    valid = all(r["client_kept_time"] for r in runs)
    print(
        f"target p99 < {1e3 * TARGET_P99_S:.0f} ms (sent -> estimate, median run) and every"
        f" sample accounted for: {'met' if ok and valid else 'NOT met'}; server-side p99"
        f" {full['server_p99_ms']:.0f} ms; "
        + (
            "valid: the client kept time"
            if valid
            else "NOT valid: batches sent late (each"
            " stream waits for its answer: a server behind makes the client late)"
        )
    )


if __name__ == "__main__":
    main(sys.argv[1:])
