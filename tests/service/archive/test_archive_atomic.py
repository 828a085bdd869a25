"""save_run_archive: the final name holds a complete archive or nothing, never a partial one."""

from __future__ import annotations

import os
import stat
from pathlib import Path

import pytest

import service.archive.container as container
from service.archive import (
    archive_filename,
    save_archive_bytes,
    save_run_archive,
    write_run_archive,
)
from simcore import SimulationResult

from .conftest import EPOCH_NS, read_archive


class Boom(RuntimeError):
    pass


def _fail_after_chunks(monkeypatch: pytest.MonkeyPatch, directory: Path, n_ok: int) -> list[int]:
    """Make the zstd compressor raise at chunk ``n_ok + 1``; record the temp file's size then."""
    real = container.zstandard.ZstdCompressor
    seen: list[int] = []

    class Failing:
        def __init__(self, *args: object, **kwargs: object) -> None:
            self._inner = real(*args, **kwargs)
            self._calls = 0

        def compress(self, data: bytes) -> bytes:
            self._calls += 1
            if self._calls > n_ok:
                seen.extend(p.stat().st_size for p in directory.iterdir())
                raise Boom("injected failure mid-write")
            return self._inner.compress(data)

    monkeypatch.setattr(container.zstandard, "ZstdCompressor", Failing)
    return seen


def test_save_writes_a_complete_archive_under_the_final_name(
    tmp_path: Path, stick_slip_run: SimulationResult
) -> None:
    path = save_run_archive(stick_slip_run, tmp_path, run_id="run42", epoch_ns=EPOCH_NS)
    assert path == tmp_path / "run-run42.mcap"
    assert sorted(os.listdir(tmp_path)) == ["run-run42.mcap"]
    assert stat.S_IMODE(path.stat().st_mode) == 0o644
    raw = path.read_bytes()
    assert raw == write_run_archive(stick_slip_run, run_id="run42", epoch_ns=EPOCH_NS)
    assert read_archive(raw).summary.statistics.message_count > 0


def test_failure_mid_write_leaves_no_file_and_no_temp(
    tmp_path: Path, stick_slip_run: SimulationResult, monkeypatch: pytest.MonkeyPatch
) -> None:
    from service.archive import ArchiveOptions

    sizes = _fail_after_chunks(monkeypatch, tmp_path, n_ok=2)
    small_chunks = ArchiveOptions(chunk_size_bytes=64 * 1024)
    with pytest.raises(Boom):
        save_run_archive(
            stick_slip_run, tmp_path, run_id="7", epoch_ns=EPOCH_NS, options=small_chunks
        )
    assert sizes and sizes[0] > 64 * 1024 / 20, "the failure did not happen mid-write"
    assert os.listdir(tmp_path) == []


def test_failure_keeps_a_previous_archive_intact(
    tmp_path: Path, stick_slip_run: SimulationResult, monkeypatch: pytest.MonkeyPatch
) -> None:
    from service.archive import ArchiveOptions

    path = save_run_archive(stick_slip_run, tmp_path, run_id="7", epoch_ns=EPOCH_NS)
    before = path.read_bytes()
    _fail_after_chunks(monkeypatch, tmp_path, n_ok=1)
    small_chunks = ArchiveOptions(chunk_size_bytes=64 * 1024)
    with pytest.raises(Boom):
        save_run_archive(stick_slip_run, tmp_path, run_id="7", epoch_ns=EPOCH_NS + 1,
                         options=small_chunks)  # fmt: skip
    assert os.listdir(tmp_path) == ["run-7.mcap"]
    assert path.read_bytes() == before


def test_an_interrupt_also_cleans_up(
    tmp_path: Path, stick_slip_run: SimulationResult, monkeypatch: pytest.MonkeyPatch
) -> None:
    def interrupted(*args: object, **kwargs: object) -> int:
        raise KeyboardInterrupt

    monkeypatch.setattr("service.archive.writer.write_mcap", interrupted)
    with pytest.raises(KeyboardInterrupt):
        save_run_archive(stick_slip_run, tmp_path, run_id="8", epoch_ns=EPOCH_NS)
    assert os.listdir(tmp_path) == []


@pytest.mark.parametrize(
    "bad", ["", "../etc/passwd", "a/b", ".hidden", "-x", "a b", "é", "x" * 129, "a\x00b"]
)
def test_run_ids_that_could_escape_the_directory_are_refused(
    tmp_path: Path, stick_slip_run: SimulationResult, bad: str
) -> None:
    with pytest.raises(ValueError, match="run_id"):
        save_run_archive(stick_slip_run, tmp_path, run_id=bad, epoch_ns=EPOCH_NS)
    assert os.listdir(tmp_path) == []


def test_archive_filename() -> None:
    assert archive_filename(42) == "run-42.mcap"
    assert archive_filename("3f2a-b_c") == "run-3f2a-b_c.mcap"


def test_save_archive_bytes_is_atomic_too(tmp_path: Path, stick_slip_run: SimulationResult) -> None:
    data = write_run_archive(stick_slip_run, run_id="9", epoch_ns=EPOCH_NS)
    assert data is not None
    path = save_archive_bytes(data, tmp_path, run_id="9")
    assert path.read_bytes() == data and os.listdir(tmp_path) == ["run-9.mcap"]

    with pytest.raises(TypeError):
        save_archive_bytes(object(), tmp_path, run_id="10")  # type: ignore[arg-type]
    assert os.listdir(tmp_path) == ["run-9.mcap"]
    with pytest.raises(ValueError, match="run_id"):
        save_archive_bytes(data, tmp_path, run_id="../9")


class StopAfter:
    """``should_stop`` that says yes from its ``n``-th question on, counting the questions."""

    def __init__(self, n: int) -> None:
        self.n = n
        self.asked = 0

    def __call__(self) -> bool:
        self.asked += 1
        return self.asked >= self.n


def test_should_stop_is_asked_between_channels_and_chunks(
    tmp_path: Path, stick_slip_run: SimulationResult
) -> None:
    from service.archive import ArchiveOptions
    from service.archive.writer import ArchiveStopped

    small_chunks = ArchiveOptions(chunk_size_bytes=16 * 1024)
    never = StopAfter(10**9)
    data = write_run_archive(
        stick_slip_run, run_id="10", epoch_ns=EPOCH_NS, options=small_chunks, should_stop=never
    )
    assert data == write_run_archive(
        stick_slip_run, run_id="10", epoch_ns=EPOCH_NS, options=small_chunks
    )
    n_chunks = len(read_archive(data).summary.chunk_indexes)
    # after /string, after /tf, after the messages are ordered, the metadata, each chunk
    assert n_chunks > 3 and never.asked >= 4 + n_chunks
    # stopped at the last question (the last chunk) or at the first: nothing is left behind
    for n in (never.asked, 1):
        stop = StopAfter(n)
        with pytest.raises(ArchiveStopped):
            save_run_archive(stick_slip_run, tmp_path, run_id="10", epoch_ns=EPOCH_NS,
                             options=small_chunks, should_stop=stop)  # fmt: skip
        assert stop.asked == n and os.listdir(tmp_path) == []
