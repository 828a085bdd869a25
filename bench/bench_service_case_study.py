"""The paper's whole case study through the service, archives included.

Starts a real ``stickslip serve`` (uvicorn, local pool of 2 workers) on 127.0.0.1 with a
fresh data folder, submits the three case-study optimisations (3 formations x 36 cells x
300 s, every cell archived as an MCAP run at the default cell rate), and waits until all
three jobs have succeeded. Baseline, measured in the same run: the same three
optimisations in-process on all cores with no service and no archives
(``simcore.optimise.run_case_study``). Issue 9's targets on 2 cores: 5 s end to end at
the default cell rate (10 Hz), 10 s at 50 Hz. The machine is shared: each line gives the
load average, and the medians are of ``REPEATS`` runs; the CPU seconds the server's
processes (API and workers) spent in the same window say what the wall time would be on an
idle machine better than the wall time does (Linux only: read from /proc).
The server is timed from its first POST after ``/readyz``: its workers are warmed up before
it answers (``service/jobs/work/warm.py``), which ``start_s`` reports.
"""

from __future__ import annotations

import os
import statistics
import tempfile
import time
from pathlib import Path

import httpx

from .service_process import ServiceProcess, free_port, tree_cpu_s

REPEATS = 3
TARGET_S = {None: 5.0, 50.0: 10.0}  # by cell rate (None: the service's default, 10 Hz)
FORMATIONS = ("soft", "medium_hard", "hard")


def _through_service(url: str, sample_hz: float | None, pid: int) -> tuple[float, float, int, int]:
    """Seconds from the first POST to the last job's success, CPU seconds of the server's
    processes in that time; runs and archive bytes."""
    cpu0 = tree_cpu_s(pid)
    t0 = time.perf_counter()
    with httpx.Client(base_url=url, timeout=30.0) as client:
        ids = []
        for name in FORMATIONS:
            body: dict[str, object] = {"formation": name}
            if sample_hz is not None:
                body["sample_hz"] = sample_hz
            r = client.post("/v1/optimisations", json=body)
            r.raise_for_status()
            ids.append(r.json()["id"])
        pending = set(ids)
        run_ids: list[str] = []
        while pending:
            for jid in list(pending):
                job = client.get(f"/v1/jobs/{jid}").json()
                if job["status"] in ("failed", "cancelled"):
                    raise RuntimeError(f"job {jid} {job['status']}: {job['error']}")
                if job["status"] == "succeeded":
                    pending.discard(jid)
                    run_ids += job["run_ids"]
            time.sleep(0.05)
        elapsed = time.perf_counter() - t0
        cpu = tree_cpu_s(pid) - cpu0
        size = 0
        for rid in run_ids:
            size += int(client.get(f"/v1/runs/{rid}").json()["archive_bytes"])
    return elapsed, cpu, len(run_ids), size


def _in_process() -> float:
    from simcore.studies.optimise import run_case_study

    t0 = time.perf_counter()
    run_case_study()
    return time.perf_counter() - t0


def _measure(sample_hz: float | None, label: str) -> None:
    service_s, baseline_s, cpu_s, start_s = [], [], [], []
    runs = size = 0
    for _ in range(REPEATS):
        baseline_s.append(_in_process())
        with tempfile.TemporaryDirectory(prefix="stickslip-bench-") as tmp:
            # the workers warm up before it serves
            server = ServiceProcess(
                Path(tmp), free_port(), STICKSLIP_WORKERS=str(os.cpu_count() or 2)
            )
            server.migrate()
            start_s.append(server.start())
            try:
                elapsed, cpu, runs, size = _through_service(server.url, sample_hz, server.pid)
                service_s.append(elapsed)
                cpu_s.append(cpu)
            finally:
                server.stop()
    s, b = statistics.median(service_s), statistics.median(baseline_s)
    cpu, start = statistics.median(cpu_s), statistics.median(start_s)
    target = TARGET_S[sample_hz]
    load = " ".join(f"{x:.1f}" for x in os.getloadavg())
    print(
        f"{label}: end_to_end_s={s:.2f} in_process_no_archive_s={b:.2f} "
        f"ratio={s / b:.1f} service_cpu_s={cpu:.2f} start_s={start:.1f} runs={runs} "
        f"archive_mb={size / 1e6:.1f} "
        f"target_s={target:g} {'met' if s <= target else 'MISSED'} (load average {load})"
    )
    print(f"# medians of {REPEATS}; service runs: {', '.join(f'{x:.2f}' for x in service_s)} s")


def main() -> None:
    _in_process()  # load the compiled kernel's cache once, outside the timings
    _measure(None, "case_study_service_default_cell_rate")
    _measure(50.0, "case_study_service_cells_at_50hz")


if __name__ == "__main__":
    main()
