"""Measured runs in: CSV, Parquet (DuckDB), MATLAB .mat (scipy), MCAP and LAS (lasio) files.

    columns = parse_map(["bit_speed=Bit_Speed:rpm", "surface_torque=TQ:kft lbf", "time=Time:s"])
    log = read_log("rig.csv", columns)        # simcore.results.log.MeasuredLog (nulls, gaps)
    series = read_measured("rig.csv", columns)  # one MeasuredSeries: refused with a gap

The figures are the core's (:func:`simcore.results.figures.measured_figures`).
"""

from .columns import ColumnMap, ColumnRef, parse_map
from .mcap_source import ARCHIVE_MAP
from .read import DEFAULT_NULLS, READERS, default_map, read_log, read_measured

__all__ = [
    "ARCHIVE_MAP",
    "DEFAULT_NULLS",
    "READERS",
    "ColumnMap",
    "ColumnRef",
    "default_map",
    "parse_map",
    "read_log",
    "read_measured",
]
