"""What an uploaded measurement may hold, counted in what it decodes to, not in its bytes.

A 784 B Parquet file holds 10^7 rows, a 466 KB ``.mat`` 2x10^7 and a 16 KB MCAP 5x10^6
messages: the request body limit (compressed bytes) bounds none of them. So a file's rows,
columns, values and decoded bytes are read from its own metadata (Parquet footers, ``.mat``
element headers, MCAP statistics, a CSV's lines) and checked before it is decoded
(:mod:`service.measured.inspect`), and the decoding itself runs in a process with its own
memory cap and time limit (:mod:`service.measured.pool`), which this module also names.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from simcore.errors import ParameterError

# the HTTP status of a refusal: too large to take (413), or a bad file (422)
TOO_LARGE = 413


@dataclass(frozen=True)
class UploadLimits:
    """The bounds, each with the setting that changes it (``STICKSLIP_<NAME>``).

    The defaults hold any measurement a 1 MB body carries (the 29.5 s rig record at 1 kHz
    is 29,501 rows of 5 columns) with a margin of 30x; ~200 B of memory per row decoded.
    """

    max_rows: int = 1_000_000  # rows of a table, values of a vector, messages of an MCAP
    max_columns: int = 1_000  # columns of a table or matrix, variables of a .mat
    max_values: int = 10_000_000  # rows x columns
    max_decoded_bytes: int = 256 * 2**20  # bytes after decompression
    memory_mb: int = 1024  # what the parse may add to its process's address space
    timeout_s: float = 20.0  # wall-clock time of one parse

    def settings_name(self, attr: str) -> str:
        return "STICKSLIP_" + _SETTINGS[attr].upper()


# attribute -> Settings field (service/config.py)
_SETTINGS = {
    "max_rows": "max_upload_rows",
    "max_columns": "max_upload_columns",
    "max_values": "max_upload_values",
    "max_decoded_bytes": "max_upload_decoded_bytes",
    "memory_mb": "upload_memory_mb",
    "timeout_s": "upload_timeout_s",
}

_WHAT = {
    "max_rows": "rows",
    "max_columns": "columns",
    "max_values": "values",
    "max_decoded_bytes": "decoded bytes",
}


class UploadTooLarge(ParameterError):
    """An upload over one of the limits: answered 413, naming the limit and its setting.

    A :class:`ParameterError` of the field ``file`` (a job that meets one fails with it as
    with any bad parameter), whose message is given whole."""

    status = TOO_LARGE

    def __init__(self, message: str, *, limit: str = "") -> None:
        ValueError.__init__(self, message)
        self.field, self.value, self.bound, self.unit = "file", None, message, ""
        self.limit = limit  # the UploadLimits attribute

    def __reduce__(self) -> tuple[Any, ...]:  # crosses process boundaries with its limit
        return (type(self), (str(self),), {"limit": self.limit})

    @classmethod
    def over(
        cls, limits: UploadLimits, attr: str, found: int, where: str, *, at_least: bool = False,
        noun: str | None = None,
    ) -> UploadTooLarge:  # fmt: skip
        """``the Parquet file holds 10000000 rows, more than the limit of 1000000 rows
        (STICKSLIP_MAX_UPLOAD_ROWS)``; ``noun`` names what a row is (``messages``)."""
        bound = getattr(limits, attr)
        what = (noun or _WHAT[attr]) if attr == "max_rows" else _WHAT[attr]
        holds = f"at least {found}" if at_least else str(found)
        return cls(
            f"{where} holds {holds} {what}, more than the upload limit of {bound} {what}"
            f" ({limits.settings_name(attr)})",
            limit=attr,
        )

    @classmethod
    def memory(cls, limits: UploadLimits) -> UploadTooLarge:
        return cls(
            f"the file needed more memory to read than the upload limit of {limits.memory_mb} MB"
            f" ({limits.settings_name('memory_mb')})",
            limit="memory_mb",
        )

    @classmethod
    def time(cls, limits: UploadLimits) -> UploadTooLarge:
        return cls(
            f"the file took longer to read than the upload limit of {limits.timeout_s:g} s"
            f" ({limits.settings_name('timeout_s')})",
            limit="timeout_s",
        )


def check(
    limits: UploadLimits, where: str, *, rows: int, columns: int, nbytes: int,
    noun: str | None = None,
) -> None:  # fmt: skip
    """Raise :class:`UploadTooLarge` for the first bound ``rows`` x ``columns`` (of
    ``nbytes`` decoded) passes; ``where`` names the part of the file (``the Parquet file``)."""
    if rows > limits.max_rows:
        raise UploadTooLarge.over(limits, "max_rows", rows, where, noun=noun)
    if columns > limits.max_columns:
        raise UploadTooLarge.over(limits, "max_columns", columns, where)
    if rows * columns > limits.max_values:
        raise UploadTooLarge.over(limits, "max_values", rows * columns, where)
    if nbytes > limits.max_decoded_bytes:
        raise UploadTooLarge.over(limits, "max_decoded_bytes", nbytes, where)
