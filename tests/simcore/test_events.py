"""Event times: convergence with the tolerance, and independence from the Karnopp band D_v."""

from __future__ import annotations

import numpy as np
import pytest

from simcore import OutputOptions, SolverOptions, simulate
from tests.helpers import base_case

NO_SAMPLES = OutputOptions(sample_hz=0.0)


def event_times(rtol: float, method: str, **kw: float) -> tuple[np.ndarray, list[str]]:
    r = simulate(
        base_case(10_000.0),
        solver=SolverOptions(rtol=rtol, atol=rtol * 1e-3, **kw),
        output=NO_SAMPLES,
        method=method,
    )
    return np.array([e.t_s for e in r.events]), [e.kind for e in r.events]


def test_event_times_converge_as_the_tolerance_tightens(method: str) -> None:
    ref_t, ref_k = event_times(1e-12, method)
    assert ref_k[0] == "slip" and len(ref_k) >= 20
    assert all(a != b for a, b in zip(ref_k, ref_k[1:], strict=False))  # slip and stick alternate
    errors = []
    for rtol in (1e-5, 1e-7, 1e-9):
        t, k = event_times(rtol, method)
        assert k == ref_k
        errors.append(float(np.max(np.abs(t - ref_t))))
    assert errors[0] > errors[1] > errors[2], errors
    assert errors[2] < 1e-5


def test_hybrid_result_does_not_depend_on_the_band(method: str) -> None:
    a = simulate(
        base_case(10_000.0),
        solver=SolverOptions(band_dv_rad_s=1e-6),
        output=NO_SAMPLES,
        method=method,
    )
    b = simulate(
        base_case(10_000.0),
        solver=SolverOptions(band_dv_rad_s=1e-9),
        output=NO_SAMPLES,
        method=method,
    )
    assert [e.t_s for e in a.events] == [e.t_s for e in b.events]
    assert a.summary == b.summary


@pytest.mark.slow
def test_karnopp_band_approaches_the_hybrid_solution() -> None:
    """The paper's band law converges to the hybrid limit as the band narrows."""
    hybrid_t, hybrid_k = event_times(1e-10, "reference")
    first = 6
    gaps = []
    for dv in (1e-2, 1e-3):
        t, k = event_times(1e-8, "reference", friction="karnopp_band", band_dv_rad_s=dv)
        assert k[:first] == hybrid_k[:first]
        gaps.append(float(np.max(np.abs(t[:first] - hybrid_t[:first]))))
    assert gaps[1] < gaps[0] and gaps[1] < 0.01, gaps
