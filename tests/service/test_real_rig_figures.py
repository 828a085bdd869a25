"""``stickslip measure`` on a real record: the UFRJ rig (F.F. Real, D.M. Lobo, T.G. Ritto,
F.A.N.C. Pinto, J. Petroleum Sci. Eng. 170 (2018) 755-762), its four windows against the
table of its NOTE.md, measured there independently of this code.

The table gives the regime, the period (a range where the bit-speed peak spacing and the
autocorrelation gave two values) and the stick fraction at a threshold of 2 r/min. The
regimes and periods are checked at the default threshold (derived from the record's noise
floor), the stick fractions at the table's 2 r/min. A period "within 5 %" of a range is
within ``[0.95 lo, 1.05 hi]``.

Read from ``../shared/data/ufrj-rig/`` (never copied here); skipped with the reason when
absent.
"""

from __future__ import annotations

import json
import math
from typing import Any

import pytest

from service.cli import main
from tests.real_data import UFRJ_MAP, ufrj_rig_csv

RPM = 2.0 * math.pi / 60.0

# window [s] -> (regime, period range [s] or None, stick fraction at 2 r/min): NOTE.md's table
TABLE: dict[str, tuple[str, tuple[float, float] | None, float]] = {
    "0.5:7.5": ("stick_slip", (0.342, 0.362), 0.073),
    "8:11": ("smooth", (0.291, 0.293), 0.0),  # "oscillates, never sticks"
    "12:27.8": ("stick_slip", (0.372, 0.372), 0.070),
    "28.2:29.4": ("stuck", None, 1.0),
}


def measure(capsys: pytest.CaptureFixture[str], window: str, *extra: str) -> dict[str, Any]:
    code = main(["measure", str(ufrj_rig_csv()), "--map", UFRJ_MAP, "--window", window,
                 "--json", *extra])  # fmt: skip
    out = capsys.readouterr()
    assert code == 0, out.err
    data: dict[str, Any] = json.loads(out.out)
    return data


@pytest.mark.parametrize("window", list(TABLE))
def test_regime_and_period_at_the_default_threshold(
    capsys: pytest.CaptureFixture[str], window: str
) -> None:
    regime, period, _ = TABLE[window]
    data = measure(capsys, window)
    bit = data["bit"]
    assert isinstance(bit, dict)
    assert bit["regime"] == regime
    # the threshold came from the record, at least the 1 r/min floor, and says so
    assert data["stick_threshold_rule"] in ("noise", "floor")
    assert bit["stick_threshold_rad_s"] == data["stick_threshold_rad_s"] >= RPM - 1e-12
    assert data["noise_floor_rad_s"] is not None
    if period is None:
        assert bit["period_s"] is None and data["oscillation_period_s"] is None
        return
    lo, hi = period
    p = data["oscillation_period_s"]
    assert isinstance(p, float) and 0.95 * lo <= p <= 1.05 * hi
    assert data["period_signal"] == "bit_speed"
    # one period: the stick-slip period is the oscillation's, not a second number
    assert bit["period_s"] == (p if regime == "stick_slip" else None)
    assert bit["oscillation_period_s"] == p
    # every cycle counted, and not every cycle sticks (NOTE.md: the bit often slows to a
    # few r/min without stopping); 8-11 s never sticks
    cycles, stuck = bit["cycles"], bit["cycles_stuck"]
    assert isinstance(cycles, int) and isinstance(stuck, int)
    start, end = data["window_s"]
    assert cycles * p == pytest.approx(end - start, rel=0.2)
    assert (0 < stuck < cycles) if regime == "stick_slip" else stuck == 0


@pytest.mark.parametrize("window", list(TABLE))
def test_stick_fraction_at_the_tables_threshold(
    capsys: pytest.CaptureFixture[str], window: str
) -> None:
    regime, _, fraction = TABLE[window]
    data = measure(capsys, window, "--stick-threshold-rpm", "2")
    bit = data["bit"]
    assert isinstance(bit, dict)
    assert data["stick_threshold_rule"] == "fixed"
    assert bit["stick_threshold_rad_s"] == pytest.approx(2.0 * RPM)
    assert bit["regime"] == regime
    assert bit["stick_fraction"] == pytest.approx(fraction, abs=0.02)


def test_the_default_threshold_is_above_the_readout_of_the_still_bit(
    capsys: pytest.CaptureFixture[str],
) -> None:
    """28.2-29.4 s the bit is stopped; its speed reads -0.3 to 1.5 r/min (NOTE.md: a
    threshold below the sensor's noise makes events that are not there). The default
    threshold's release speed (twice it) is above every reading: no event."""
    data = measure(capsys, "28.2:29.4")
    bit = data["bit"]
    levels = data["levels"]
    assert isinstance(bit, dict) and isinstance(levels, dict)
    top = max(abs(levels["bit_speed_rad_s"]["min"]), levels["bit_speed_rad_s"]["max"])
    assert top > RPM  # above the old fixed 1 r/min: the record's noise is not the floor's
    assert 2.0 * bit["stick_threshold_rad_s"] > top
    assert bit["n_events"] == 0 and bit["stick_fraction"] == 1.0
