"""What every reader hands back, and the one way a reader reports a bad file."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from simcore.errors import ParameterError


@dataclass(frozen=True)
class Column:
    """The values of one mapped column, and its own times [s] if the file stamps each value
    (MCAP log times); tables and matrices leave ``t_s`` None."""

    values: np.ndarray  # in the file's units; NaN where the file has no value
    t_s: np.ndarray | None = None
    # MCAP: a field no message holds; the keys the messages do hold (for the error)
    missing_from: tuple[str, ...] | None = None
    unit: str | None = None  # the unit the file declares for it (LAS header, a units row)
    nulls: tuple[float, ...] = ()  # the file's own null values (LAS ~W NULL)


def file_error(path: Path, what: str, exc: BaseException) -> ParameterError:
    """``file = 'rig.csv' is invalid: must be a readable CSV file (<the library's reason>)``."""
    reason = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
    return ParameterError("file", str(path), f"{what} ({reason})")
