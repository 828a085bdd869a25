"""The MCAP run archive: one file per run that opens in Foxglove and Lichtblick.

    save_run_archive(result, directory, run_id=..., epoch_ns=...)  -> Path (atomic)
    write_run_archive(result, run_id=..., epoch_ns=...)            -> bytes
    save_archive_bytes(data, directory, run_id=...)                -> Path (atomic)
    suggested_layout(names_or_n)                                   -> dict (viewer layout)

Topics and schemas: :mod:`service.archive.channels`, :mod:`service.archive.schemas`.
"""

from .layout import suggested_layout
from .messages import ARCHIVE_FORMAT, ArchiveOptions
from .writer import (
    METADATA_NAME,
    archive_filename,
    save_archive_bytes,
    save_run_archive,
    write_run_archive,
)

__all__ = [
    "ARCHIVE_FORMAT",
    "METADATA_NAME",
    "ArchiveOptions",
    "archive_filename",
    "save_archive_bytes",
    "save_run_archive",
    "suggested_layout",
    "write_run_archive",
]
