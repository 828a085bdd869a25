"""What must hold after a soak, read from the database file and the archive folder (the
server stopped): every accepted job finished exactly once, no orphan file, no row without
its whole file.

The truths are independent of the service's code: DuckDB's own file read with DuckDB,
the archives opened with the official ``mcap`` reader (CRCs checked, every message read),
and the ids the client was given in its 202 answers.
"""

from __future__ import annotations

import json
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import duckdb
from mcap.reader import make_reader

from service.jobs.work.job import run_id_for

TERMINAL = ("succeeded", "failed", "cancelled")
MAX_ATTEMPTS = 3  # runs a job may fail on its own (README, "Jobs")
MAX_INTERRUPTIONS = 5  # re-runs because the service stopped under it, not charged


@dataclass
class StoreFindings:
    jobs_by_status: Counter[str] = field(default_factory=Counter)
    runs: int = 0
    cells: int = 0
    archives: int = 0
    archive_messages: int = 0
    attempts: Counter[int] = field(default_factory=Counter)
    failed_errors: list[str] = field(default_factory=list)
    violations: list[str] = field(default_factory=list)


def expected_outputs(kind: str, spec: dict[str, Any]) -> tuple[int, int] | None:
    """(runs, cells) a succeeded job of this spec stores, when the spec says (a simulation;
    an optimisation with explicit grids); None otherwise."""
    archived = float(spec.get("sample_hz", 0)) > 0
    if kind == "simulation":
        return 1, 0
    if kind == "optimisation":
        control = spec.get("torque_nm") or spec.get("speed_rad_s")
        if control and spec.get("wob_n"):
            n = len(control) * len(spec["wob_n"])
            return (n if archived else 0), n
    return None


def check_store(data_dir: Path, accepted: dict[str, set[str]]) -> StoreFindings:
    """``accepted``: Idempotency-Key -> the job ids its 202 answers carried."""
    found = StoreFindings()
    bad = found.violations
    db = duckdb.connect(str(data_dir / "stickslip.duckdb"), read_only=True)
    try:
        jobs = _rows(
            db,
            "SELECT id, kind, status, spec, idempotency_key, attempts, interruptions, error"
            " FROM jobs",
        )
        runs = _rows(db, "SELECT id, job_id, cell_index, sample_hz, archive_path, archive_bytes"
                         " FROM runs")  # fmt: skip
        cells = _rows(db, "SELECT job_id, cell_index, run_id FROM optimisation_cells")
    finally:
        db.close()
    found.runs, found.cells = len(runs), len(cells)
    by_key = {j["idempotency_key"]: j for j in jobs if j["idempotency_key"] is not None}
    keys = Counter(j["idempotency_key"] for j in jobs if j["idempotency_key"] is not None)
    bad += [f"key {k} has {n} jobs" for k, n in keys.items() if n > 1]
    for key, ids in accepted.items():
        if len(ids) != 1:
            bad.append(f"key {key} was answered with {len(ids)} different job ids")
        job = by_key.get(key)
        if job is None:
            bad.append(f"key {key} was accepted (202) but no job has it")
        elif job["id"] not in ids:
            bad.append(f"key {key}: the database's job {job['id']} is not the one answered")
    runs_of: dict[str, list[dict[str, Any]]] = {}
    for r in runs:
        runs_of.setdefault(r["job_id"], []).append(r)
    cells_of = Counter(c["job_id"] for c in cells)
    for job in jobs:
        jid, status = job["id"], job["status"]
        found.jobs_by_status[status] += 1
        found.attempts[int(job["attempts"])] += 1
        if status not in TERMINAL:
            bad.append(f"job {jid} is still {status}")
        own = int(job["attempts"]) - int(job["interruptions"])
        if own > MAX_ATTEMPTS or int(job["interruptions"]) > MAX_INTERRUPTIONS:
            bad.append(
                f"job {jid} ran {job['attempts']} times, {job['interruptions']} of them"
                f" cut short by a restart (limits {MAX_ATTEMPTS} and {MAX_INTERRUPTIONS})"
            )
        mine = runs_of.get(jid, [])
        for r in mine:
            if r["id"] != run_id_for(jid, int(r["cell_index"])):
                bad.append(f"run {r['id']} of job {jid} has not the id of its cell")
        if len({r["cell_index"] for r in mine}) != len(mine):
            bad.append(f"job {jid} stored a cell's run twice")
        if status != "succeeded":
            if status == "failed":
                found.failed_errors.append(f"{jid}: {job['error']}")
            if mine or cells_of[jid]:
                bad.append(f"job {jid} is {status} but has {len(mine)} runs, {cells_of[jid]} cells")
            continue
        want = expected_outputs(job["kind"], json.loads(job["spec"]))
        if want is not None and (len(mine), cells_of[jid]) != want:
            bad.append(f"job {jid} stored {len(mine)} runs and {cells_of[jid]} cells, not"
                       f" {want[0]} and {want[1]}")  # fmt: skip
    known = {r["id"] for r in runs}
    bad += [f"cell {c['job_id']}/{c['cell_index']} points to a missing run {c['run_id']}"
            for c in cells if c["run_id"] is not None and c["run_id"] not in known]  # fmt: skip
    _check_archives(data_dir, runs, found)
    return found


def _check_archives(data_dir: Path, runs: list[dict[str, Any]], found: StoreFindings) -> None:
    bad = found.violations
    referenced = set()
    for r in runs:
        if not r["archive_path"]:
            if float(r["sample_hz"] or 0) > 0:
                bad.append(f"run {r['id']} was sampled but has no archive")
            continue
        path = data_dir / r["archive_path"]
        referenced.add(path.name)
        if not path.is_file():
            bad.append(f"run {r['id']}: its archive {path.name} is missing")
            continue
        if path.stat().st_size != r["archive_bytes"]:
            bad.append(f"run {r['id']}: {path.name} has {path.stat().st_size} bytes, the row"
                       f" says {r['archive_bytes']}")  # fmt: skip
        problem = read_whole(path)
        if isinstance(problem, str):
            bad.append(f"run {r['id']}: {path.name} does not read: {problem}")
        else:
            found.archives += 1
            found.archive_messages += problem
    folder = data_dir / "archive"
    for path in sorted(folder.iterdir()) if folder.is_dir() else []:
        if path.name in referenced:
            continue
        what = "a leftover temporary file" if path.name.endswith(".tmp") else "an orphan file"
        bad.append(f"{what} in the archive folder: {path.name}")


def read_whole(path: Path) -> int | str:
    """Every message of an MCAP file through the official reader, CRCs checked. Returns the
    message count, or what is wrong."""
    try:
        with open(path, "rb") as f:
            reader = make_reader(f, validate_crcs=True)
            summary = reader.get_summary()
            if summary is None or summary.statistics is None:
                return "no summary section (a truncated file)"
            n = sum(1 for _ in reader.iter_messages())
    except Exception as exc:  # any failure of the reader is the finding
        return f"{type(exc).__name__}: {exc}"
    if n == 0 or n != summary.statistics.message_count:
        return f"{n} messages read, the summary counts {summary.statistics.message_count}"
    return n


def _rows(db: duckdb.DuckDBPyConnection, sql: str) -> list[dict[str, Any]]:
    cur = db.execute(sql)
    names = [d[0] for d in cur.description]
    return [dict(zip(names, row, strict=True)) for row in cur.fetchall()]
