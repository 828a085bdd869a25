"""An uploaded measurement read where its cost is capped: plain in, plain out.

:func:`read_upload` is the task an upload worker runs (:mod:`service.measured.upload_pool`)
and what a job's own worker runs in-process: the file's headers are checked against the
limits first (:func:`service.measured.inspect.inspect_file`), then it is read, windowed and,
if asked, reduced to its figures. Every failure comes back as an :class:`UploadOutcome`
(exceptions with their own constructors do not cross a process boundary intact), its
message without the temporary folder's path.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from simcore.errors import ParameterError
from simcore.results.activities import ActivityRules
from simcore.results.severity import DEFAULT_WINDOW_S

from .columns import parse_map
from .inspect import inspect_file
from .limits import UploadLimits, UploadTooLarge
from .measure import measure_log, measurement_dict
from .read import DEFAULT_NULLS, default_map, read_measured


@dataclass(frozen=True)
class UploadRead:
    """What to read from ``folder/filename`` and what to hand back."""

    folder: str
    filename: str
    map: tuple[str, ...]
    limits: UploadLimits
    sample_hz: float | None = None
    header: bool | None = None
    window: tuple[float | None, float | None] = (None, None)
    drop_empty: bool = False
    nulls: tuple[float, ...] = DEFAULT_NULLS
    # the log's report and figures (measure_log) instead of the series
    measure: MeasureOptions | None = None


@dataclass(frozen=True)
class MeasureOptions:
    """What :func:`service.measured.measure.measure_log` takes besides the file."""

    rules: ActivityRules | None = None
    # None: the record's own (3 x its noise floor, at least the 1 r/min floor)
    stick_threshold_rad_s: float | None = None
    severity_window_s: float = DEFAULT_WINDOW_S


@dataclass(frozen=True)
class UploadOutcome:
    """The series or figures, or the refusal: a limit passed, or a bad field."""

    value: Any = None
    too_large: str | None = None  # the UploadLimits attribute passed
    error_field: str | None = None
    error: str | None = None
    details: dict[str, Any] = field(default_factory=dict)

    def unwrap(self) -> Any:
        """The value, or the refusal raised: UploadTooLarge (413) or ParameterError (422)."""
        if self.too_large is not None:
            raise UploadTooLarge(self.error or "", limit=self.too_large)
        if self.error is not None:
            raise PlainParameterError(self.error_field or "file", self.error)
        return self.value


class PlainParameterError(ParameterError):
    """A ParameterError whose message is given whole (rebuilt after a process boundary)."""

    def __init__(self, field: str, message: str) -> None:
        ValueError.__init__(self, message)
        self.field, self.value, self.bound, self.unit = field, None, message, ""


def read_upload(job: UploadRead) -> UploadOutcome:
    """Inspect, read and reduce the file; never raises (but for an interrupt). A library's
    unexpected exception is a bad file named by the exception's type (its text may hold the
    path, or bytes of the file)."""
    folder = job.folder.rstrip("/") + "/"
    try:
        path = Path(job.folder) / job.filename
        inspect_file(path, job.limits)
        entries = job.map or tuple(default_map(path) or ())  # none: parse_map names the gap
        columns = parse_map(entries, sample_hz=job.sample_hz)
        m = job.measure
        if m is None:
            series = read_measured(path, columns, header=job.header, drop_empty=job.drop_empty,
                                   nulls=job.nulls)  # fmt: skip
            return UploadOutcome(value=series.window(*job.window))
        report, figures = measure_log(
            path, columns, header=job.header, window=job.window, nulls=job.nulls,
            drop_empty=job.drop_empty, rules=m.rules,
            stick_threshold_rad_s=m.stick_threshold_rad_s, severity_window_s=m.severity_window_s,
        )  # fmt: skip
        return UploadOutcome(value=measurement_dict(report, figures))
    except UploadTooLarge as exc:
        return UploadOutcome(too_large=exc.limit, error=str(exc))
    except MemoryError:
        return _memory(job.limits)
    except ParameterError as exc:
        if _out_of_memory(exc):
            return _memory(job.limits)
        return UploadOutcome(error_field=exc.field, error=str(exc).replace(folder, ""))
    except Exception as exc:  # a library's own failure on foreign bytes (DuckDB, scipy, mcap)
        kind = Path(job.filename).suffix.lstrip(".") or "measurement"
        bound = f"a readable {kind} file (its reader failed: {type(exc).__name__})"
        return UploadOutcome(
            error_field="file", error=str(ParameterError("file", job.filename, bound))
        )


def _memory(limits: UploadLimits) -> UploadOutcome:
    exc = UploadTooLarge.memory(limits)
    return UploadOutcome(too_large=exc.limit, error=str(exc))


def _out_of_memory(exc: BaseException) -> bool:
    """A reader's error caused by running out of memory (DuckDB's own, or numpy's)."""
    cause = exc.__cause__
    name = type(cause).__name__ if cause is not None else ""
    return isinstance(cause, MemoryError) or name == "OutOfMemoryException"
