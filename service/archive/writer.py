"""Write a run's MCAP archive: zstd chunks, message indexes, summary, CRCs; atomically to disk.

Every message's ``log_time`` and ``publish_time`` is the run's epoch plus its simulated
time, in nanoseconds; messages are written in global time order, so each channel is
monotonic and the channels interleave.
"""

from __future__ import annotations

import contextlib
import io
import os
import re
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import IO

import numpy as np

from simcore import SimulationResult

from . import messages
from .channels import CHANNELS, Encoded, ExtraChannel, RunView
from .container import ChannelRecord, Messages, SchemaRecord, write_mcap
from .messages import ArchiveOptions
from .schemas import schema_bytes

PROFILE = ""  # no ROS profile: plain JSON channels
LIBRARY = "stickslip-archive"
METADATA_NAME = "stickslip.run"
_RUN_ID = re.compile(r"[A-Za-z0-9][A-Za-z0-9_-]{0,127}")
# the share of an archive's writing that encoding its messages takes (the rest: compressing),
# about what bench/bench_archive.py profiles at 50 Hz
ENCODED = 0.7


class ArchiveStopped(Exception):
    """The caller's ``should_stop()`` said stop: the write was abandoned (a job turns it
    into its cancellation, :mod:`service.jobs.work.outcomes`)."""


def archive_filename(run_id: str | int) -> str:
    """The archive's file name for ``run_id``: ``run-<id>.mcap``.

    Raises:
        ValueError: ``run_id`` is not 1-128 ASCII letters, digits, ``_`` or ``-`` starting
            with a letter or digit (so no path can be smuggled through it).
    """
    text = str(run_id)
    if not _RUN_ID.fullmatch(text):
        raise ValueError(f"run_id must match {_RUN_ID.pattern}, got {text!r}")
    return f"run-{text}.mcap"


def write_run_archive(
    result: SimulationResult,
    *,
    run_id: str | int,
    epoch_ns: int,
    stream: IO[bytes] | None = None,
    options: ArchiveOptions | None = None,
    should_stop: Callable[[], bool] | None = None,
    progress: Callable[[float], None] | None = None,
) -> bytes | None:
    """Write the MCAP archive of ``result``.

    Args:
        result: a run with sampled series (``OutputOptions.sample_hz > 0``).
        run_id: the run's id (see :func:`archive_filename`), recorded in the metadata.
        epoch_ns: log time of simulated time 0 [ns since the Unix epoch], fixed per run.
        stream: a binary stream to write to; ``None`` returns the archive as bytes.
        options: resolution, rates, chunk size (defaults: :class:`ArchiveOptions`).
        should_stop: asked between channels and between chunks; once it returns True the
            write is abandoned (a large archive takes seconds: a cancelled job stops soon).
        progress: told the fraction written (0..1) as the messages are encoded and each
            chunk is compressed.

    Returns:
        The archive's bytes if ``stream`` is ``None``, else ``None``.

    Raises:
        ValueError: the result has no sampled series, or a bad ``run_id`` or ``epoch_ns``.
        ArchiveStopped: ``should_stop()`` returned True (``stream`` then holds a partial file).
    """
    archive_filename(run_id)
    if result.series is None or len(result.series) == 0:
        raise ValueError("result.series is empty: archive a run simulated with sample_hz > 0")
    if not 0 <= int(epoch_ns) < 2**62:
        raise ValueError(f"epoch_ns must be in [0, 2**62), got {epoch_ns!r}")
    options = options or ArchiveOptions()
    check = _checkpoint(should_stop)
    told = progress or (lambda fraction: None)
    if stream is None:
        buffer = io.BytesIO()
        _write(result, buffer, str(run_id), int(epoch_ns), options, check, told)
        return buffer.getvalue()
    _write(result, stream, str(run_id), int(epoch_ns), options, check, told)
    return None


def _checkpoint(should_stop: Callable[[], bool] | None) -> Callable[[], None]:
    def check() -> None:
        if should_stop is not None and should_stop():
            raise ArchiveStopped("archive write stopped: the job was cancelled")

    return check


def save_run_archive(
    result: SimulationResult,
    directory: str | os.PathLike[str],
    *,
    run_id: str | int,
    epoch_ns: int,
    options: ArchiveOptions | None = None,
    should_stop: Callable[[], bool] | None = None,
) -> Path:
    """Write the archive to ``directory/run-<id>.mcap``, atomically.

    It is written to a temporary file in the same directory, fsync'ed and renamed over the
    final name (then the directory is fsync'ed), so a crash or an error never leaves a
    partial file under the final name; on error (or once ``should_stop()`` says so) the
    temporary file is removed.

    Returns:
        The final path.

    Raises:
        ValueError: as :func:`write_run_archive`. OSError: the file system failed.
        ArchiveStopped: ``should_stop()`` returned True; no file is left behind.
    """

    def write(f: IO[bytes]) -> None:
        write_run_archive(result, run_id=run_id, epoch_ns=epoch_ns, stream=f, options=options,
                          should_stop=should_stop)  # fmt: skip

    return _atomic_write(Path(directory) / archive_filename(run_id), write)


def save_archive_bytes(
    data: bytes, directory: str | os.PathLike[str], *, run_id: str | int
) -> Path:
    """Store an archive built elsewhere (e.g. by a worker) as :func:`save_run_archive` does."""
    return _atomic_write(Path(directory) / archive_filename(run_id), lambda f: f.write(data))


def _atomic_write(final: Path, write: Callable[[IO[bytes]], object]) -> Path:
    fd, tmp_name = tempfile.mkstemp(dir=final.parent, prefix=f".{final.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as f:
            os.fchmod(f.fileno(), 0o644)  # mkstemp makes it 0600; the archive is not secret
            write(f)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp_name, final)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp_name)
        raise
    _fsync_directory(final.parent)
    return final


def _fsync_directory(directory: Path) -> None:
    # Makes the rename durable; not supported on every platform (e.g. Windows).
    try:
        fd = os.open(directory, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


def _write(
    result: SimulationResult,
    stream: IO[bytes],
    run_id: str,
    epoch_ns: int,
    options: ArchiveOptions,
    check: Callable[[], None],
    progress: Callable[[float], None],
) -> None:
    series = result.series
    assert series is not None
    times = messages.to_ns(epoch_ns, series.t_s)
    if np.any(np.diff(times) <= 0):
        raise ValueError("result.series.t_s is not strictly increasing at ns resolution")
    run = RunView(result, epoch_ns, times, options, messages.keyed_fields(result), check)
    extra: tuple[ExtraChannel, ...] = tuple(getattr(result, "extra_channels", ()))
    table = [*CHANNELS, *(e.channel() for e in extra)]
    schemas = [
        SchemaRecord(i, c.schema_name, "jsonschema", schema_bytes(c.schema(run)))
        for i, c in enumerate(table, start=1)
    ]
    channels = [
        ChannelRecord(i, i, c.topic, "json", c.metadata(run)) for i, c in enumerate(table, start=1)
    ]
    encoded: list[tuple[int, int, Encoded]] = []  # (tie rank, channel id, messages)
    for i, c in enumerate(table, start=1):
        encoded.append((c.tie_rank, i, c.encode(run)))
        check()
        if i == 1:
            progress(ENCODED * 0.8)  # /string is most of the encoding
    encoded.sort(key=lambda e: e[0])  # stable: a rank's channels keep the table's order
    log = np.concatenate([np.asarray(e.log_ns, dtype=np.int64) for _, _, e in encoded])
    channel = np.concatenate([np.full(len(e.data), i) for _, i, e in encoded])
    sequence = np.concatenate([np.arange(len(e.data)) for _, _, e in encoded])
    data = [d for _, _, e in encoded for d in e.data]
    order = np.argsort(log, kind="stable")  # ties in rank order
    ordered = Messages(
        channel_id=channel[order],
        sequence=sequence[order],
        log_time=log[order],
        publish_time=log[order],
        data=[data[i] for i in order.tolist()],
    )
    metadata = messages.run_metadata(result, run_id=run_id, epoch_ns=epoch_ns, options=options)
    check()
    progress(ENCODED)
    # the rest is compressing chunks: about chunk_size_bytes of records each
    chunks = max(1, -(-sum(len(d) for d in data) // options.chunk_size_bytes))
    done = 0

    def between_chunks() -> None:
        nonlocal done
        check()
        progress(ENCODED + (1 - ENCODED) * min(done / chunks, 1.0))
        done += 1

    write_mcap(
        stream,
        schemas=schemas,
        channels=channels,
        metadata=[(METADATA_NAME, metadata)],
        messages=ordered,
        library=LIBRARY,
        profile=PROFILE,
        chunk_size=options.chunk_size_bytes,
        zstd_level=options.zstd_level,
        between_chunks=between_chunks,
    )
    progress(1.0)
