"""A run's summary as row columns: the one mapping every writer of a run row uses."""

from __future__ import annotations

import math

from service.db.runs_table import RUN_COLUMNS
from service.run_columns import SUMMARY_COLUMNS, summary_columns
from simcore.results.result import SUMMARY_FIELDS, Summary


def test_the_settled_window_is_two_columns_and_non_finite_numbers_none() -> None:
    s = Summary(regime="stick_slip", first_slip_s=1.5, stick_slip_ended_s=None,
                bit_speed_mean_rad_s=10.0, bit_speed_max_rad_s=math.inf, ssi=1.2,
                stick_fraction=0.3, period_s=4.0, drive_bit_lag_rad=0.5, rop_mean_m_per_h=None,
                rop_peak_m_per_h=None, settled_window_s=(20.0, math.nan), n_events=7)  # fmt: skip
    cols = summary_columns(s)
    assert tuple(cols) == SUMMARY_COLUMNS
    assert len(SUMMARY_COLUMNS) == len(SUMMARY_FIELDS) + 1
    assert (cols["settled_window_start_s"], cols["settled_window_end_s"]) == (20.0, None)
    assert cols["bit_speed_max_rad_s"] is None
    assert (cols["regime"], cols["n_events"], cols["first_slip_s"]) == ("stick_slip", 7, 1.5)
    assert "settled_window_s" not in cols


def test_the_store_writes_the_same_columns() -> None:
    assert set(SUMMARY_COLUMNS) <= set(RUN_COLUMNS)
