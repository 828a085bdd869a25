"""Where the tests find real measured records: ``../shared/data/`` beside the checkout.

The records are read from there, never copied into the project (they carry no licence of
their own). A test that needs one and does not find it is skipped with the reason, so a
fresh clone with nothing beside it still passes. ``STICKSLIP_SHARED_DATA`` points elsewhere.

The UFRJ rig record: F.F. Real, D.M. Lobo, T.G. Ritto, F.A.N.C. Pinto, "Experimental analysis
of stick-slip in drilling dynamics in a laboratory test-rig", J. Petroleum Sci. Eng. 170 (2018)
755-762; D.M. Lobo, T.G. Ritto, D.A. Castello, M.L.M. de Souza, Int. J. Mech. Sci. 177 (2020)
105578. Its NOTE.md lists the columns (time s, speeds r/min, torque on bit N m, WOB N).
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
SHARED_DATA = Path(os.environ.get("STICKSLIP_SHARED_DATA", REPO.parent / "shared" / "data"))

UFRJ_RIG_CSV = SHARED_DATA / "ufrj-rig" / "record_0-29.5s.csv"

# The record's columns, as its builders named them, and the map the CLI and API take for it.
UFRJ_TIME = "Time_Sample_175_complete"
UFRJ_TOP_SPEED = "Top_Speed_Sample_175_complete"
UFRJ_BIT_SPEED = "Bit_Speed_Sample_175_complete"
UFRJ_BIT_TORQUE = "Bit_Torque_Sample_175_complete"
UFRJ_WOB = "WOB_Sample_175_complete"
UFRJ_MAP = (
    f"time={UFRJ_TIME}:s,top_speed={UFRJ_TOP_SPEED}:rpm,bit_speed={UFRJ_BIT_SPEED}:rpm,"
    f"bit_torque={UFRJ_BIT_TORQUE}:N m,wob={UFRJ_WOB}:N"
)


def require(path: Path) -> Path:
    """The real record at ``path``, or skip the calling test saying which file is missing."""
    if not path.is_file():
        pytest.skip(f"real record not found: {path} (set STICKSLIP_SHARED_DATA)")
    return path


def ufrj_rig_csv() -> Path:
    """The first half of the UFRJ rig record (1 kHz, 0-29.5 s), or a visible skip."""
    return require(UFRJ_RIG_CSV)
