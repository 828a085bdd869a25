"""Cost of the MCAP run archive (issues 6 and 9): write time and file size for a 300 s run at
the default sample rate (50 Hz), against baselines measured in the same process.

Baselines: the previous format (``stickslip-archive/2``, a channel per element, written by
its encoder as materialised from git history at ``ARCHIVE_V2_COMMIT``; skipped with a note
when there is no git history, e.g. in a tarball), the simulation of the same run
(default integrator), and a plain ``json.dumps`` of the run's series (every array as a
list, standard library). Issue 9's target: a 300 s, 50 Hz run in 1.5 MB or less. Times are
CPU-time medians of repeats (the machine is shared); ``save`` includes the fsync and the rename. Lines starting
with ``#`` are notes; the others are the results the issue asks for.
"""

from __future__ import annotations

import importlib.util
import io
import json
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
import zlib
from collections.abc import Callable
from pathlib import Path
from types import ModuleType

from service.archive import ArchiveOptions, save_run_archive, write_run_archive
from simcore import ConstantTorqueDrive, SimulationCase, SimulationResult, presets, simulate
from simcore.solvers.dispatch import default_method

EPOCH_NS = 1_767_225_600_000_000_000
REPEATS = 7
TARGET_KB = 1500

# The last commit whose service/archive wrote format 2 (the parent of c8b62cd, "archive format
# 3"). The baseline encoder is read from git at this commit rather than kept as a copy in the
# tree; pinned so the baseline stays the same format 2 whatever service/archive becomes.
ARCHIVE_V2_COMMIT = "0eb5e78fb2d6c0101467462fc48c9a5901fcd31d"
ARCHIVE_V2_PACKAGE = "service/archive"
# Imported as a subpackage of ``service`` so its ``from ..jobs.work.job import ...`` still resolves.
ARCHIVE_V2_MODULE = "service._archive_v2"
REPO_ROOT = Path(__file__).resolve().parent.parent


class BaselineUnavailable(RuntimeError):
    """The format 2 encoder could not be materialised from git history."""


def _git(*args: str) -> bytes:
    try:
        done = subprocess.run(["git", "-C", str(REPO_ROOT), *args], capture_output=True, check=True)
    except FileNotFoundError as exc:
        raise BaselineUnavailable("git is not installed") from exc
    except subprocess.CalledProcessError as exc:
        raise BaselineUnavailable(
            f"git {' '.join(args)} failed: {exc.stderr.decode(errors='replace').strip()}"
        ) from exc
    return done.stdout


def load_archive_v2() -> ModuleType:
    """The format 2 encoder, written from ``git show ARCHIVE_V2_COMMIT:service/archive/*`` into
    a temporary package and imported as ``service._archive_v2``. Raises
    :class:`BaselineUnavailable` when the git history (or the commit) is not there."""
    if ARCHIVE_V2_MODULE in sys.modules:
        return sys.modules[ARCHIVE_V2_MODULE]
    names = _git("ls-tree", "--name-only", ARCHIVE_V2_COMMIT, f"{ARCHIVE_V2_PACKAGE}/")
    files = [n for n in names.decode().split() if n.endswith(".py")]
    if not files:
        raise BaselineUnavailable(f"no {ARCHIVE_V2_PACKAGE}/*.py at {ARCHIVE_V2_COMMIT}")
    tmp = Path(tempfile.mkdtemp(prefix="archive_v2_"))
    try:
        for name in files:
            (tmp / Path(name).name).write_bytes(_git("show", f"{ARCHIVE_V2_COMMIT}:{name}"))
        spec = importlib.util.spec_from_file_location(
            ARCHIVE_V2_MODULE, tmp / "__init__.py", submodule_search_locations=[str(tmp)]
        )
        assert spec is not None and spec.loader is not None
        module = importlib.util.module_from_spec(spec)
        sys.modules[ARCHIVE_V2_MODULE] = module
        try:
            spec.loader.exec_module(module)
        except BaseException:
            for key in [k for k in sys.modules if k.startswith(ARCHIVE_V2_MODULE)]:
                del sys.modules[key]
            raise
    finally:
        shutil.rmtree(tmp, ignore_errors=True)  # every module is loaded by now
    return module


def median_cpu(fn: Callable[[], object], repeats: int = REPEATS) -> float:
    """Median CPU time of ``fn`` [s] (process time: the 2-core machine is shared)."""
    times = []
    for _ in range(repeats):
        t0 = time.process_time()
        fn()
        times.append(time.process_time() - t0)
    return statistics.median(times)


def _json_dump(result: SimulationResult) -> bytes:
    s = result.series
    assert s is not None
    payload = {name: getattr(s, name).tolist() for name in s.__dataclass_fields__}
    payload["result"] = result.to_dict()
    return json.dumps(payload).encode()


def bench_case(label: str, case: SimulationCase, archive_v2: ModuleType | None) -> None:
    method = default_method()
    simulate(case, method=method)  # warm-up (a compiled kernel loads its cache)
    sim_s = median_cpu(lambda: simulate(case, method=method))
    result = simulate(case, method=method)
    assert result.series is not None
    n_samples, n_elements = result.series.speed_rad_s.shape

    raw = write_run_archive(result, run_id="bench", epoch_ns=EPOCH_NS)
    assert raw is not None
    write_s = median_cpu(lambda: write_run_archive(result, run_id="bench", epoch_ns=EPOCH_NS))
    with tempfile.TemporaryDirectory() as tmp:
        save_s = median_cpu(
            lambda: save_run_archive(result, tmp, run_id="bench", epoch_ns=EPOCH_NS)
        )
    old: bytes | None = None
    if archive_v2 is not None:
        old = archive_v2.write_run_archive(result, run_id="bench", epoch_ns=EPOCH_NS)
        assert old is not None
        old_s = median_cpu(
            lambda: archive_v2.write_run_archive(result, run_id="bench", epoch_ns=EPOCH_NS)
        )
    dumped = _json_dump(result)
    dump_s = median_cpu(lambda: _json_dump(result))
    full = write_run_archive(
        result,
        run_id="bench",
        epoch_ns=EPOCH_NS,
        options=ArchiveOptions(resolution=None, tf_digits=None, tf_hz=None),
    )
    assert full is not None
    full_s = median_cpu(
        lambda: write_run_archive(
            result,
            run_id="bench",
            epoch_ns=EPOCH_NS,
            options=ArchiveOptions(resolution=None, tf_digits=None, tf_hz=None),
        ),
        3,
    )

    from mcap.reader import make_reader

    summary = make_reader(io.BytesIO(raw)).get_summary()
    assert summary is not None
    n_msgs = summary.statistics.message_count
    index_bytes = sum(c.message_index_length for c in summary.chunk_indexes)
    print(
        f"# {label}: {case.duration_s:g} s at 50 Hz, {n_elements} elements, {n_samples} samples, "
        f"{len(result.events)} events, {n_msgs} messages, method {method}"
    )
    print(f"{label} simulate_ms {sim_s * 1e3:.1f}")
    print(
        f"{label} archive_write_ms {write_s * 1e3:.1f}  ({write_s / sim_s:.2f} x simulate, "
        f"{write_s / dump_s:.2f} x json.dumps of the series)"
    )
    if old is not None:
        print(
            f"{label} archive_v2_write_ms {old_s * 1e3:.1f}  (the previous format; now "
            f"{write_s / old_s:.2f} x that)"
        )
    print(f"{label} archive_save_ms {save_s * 1e3:.1f}  (temp file, fsync, rename)")
    print(
        f"{label} archive_kb {len(raw) / 1e3:.0f}  ({len(raw) / len(dumped):.3f} x the json dump of "
        f"{len(dumped) / 1e3:.0f} kB; {len(zlib.compress(dumped)) / 1e3:.0f} kB zlib'ed; target "
        f"{TARGET_KB} kB {'met' if len(raw) <= TARGET_KB * 1e3 else 'MISSED'})"
    )
    if old is not None:
        old_summary = make_reader(io.BytesIO(old)).get_summary()
        assert old_summary is not None
        old_index = sum(c.message_index_length for c in old_summary.chunk_indexes)
        print(
            f"{label} archive_v2_kb {len(old) / 1e3:.0f}  (the previous format, "
            f"{old_summary.statistics.message_count} messages, message indexes "
            f"{old_index / 1e3:.0f} kB; now {len(raw) / len(old):.3f} x that)"
        )
    print(
        f"# {label}: message indexes {index_bytes / 1e3:.0f} kB of it (16 B per message, uncompressed "
        f"by the format); {len(raw) / n_samples:.0f} B per sample"
    )
    print(f"{label} json_dump_ms {dump_s * 1e3:.1f}")
    print(
        f"{label} archive_full_precision_kb {len(full) / 1e3:.0f}  write_ms {full_s * 1e3:.1f}  "
        f"(every value round-trips, /tf at 50 Hz)"
    )


def main() -> None:
    archive_v2: ModuleType | None
    try:
        archive_v2 = load_archive_v2()
    except BaselineUnavailable as exc:
        archive_v2 = None
        print(
            f"# archive_v2 baseline skipped (format 2's encoder is read from git history "
            f"at {ARCHIVE_V2_COMMIT[:7]}): {exc}",
            flush=True,
        )
    string = presets.wang2023_case_study()
    bench_case(
        "soft_stick_slip",
        SimulationCase(string, presets.soft(), ConstantTorqueDrive(3000.0), 93_000.0, 300.0),
        archive_v2,
    )
    bench_case(
        "soft_smooth",
        SimulationCase(string, presets.soft(), ConstantTorqueDrive(3900.0), 86_000.0, 300.0),
        archive_v2,
    )


if __name__ == "__main__":
    main()
