"""The estimator's discretisation against its definitions: ``A_d = exp(A dt)`` and
``Q_d = int_0^dt exp(A s) Q_c exp(A s)^T ds`` by quadrature, for a mild chain (Van Loan's
block as it is) and a stiff one, where the block alone overflows."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import quad_vec
from scipy.linalg import expm

from simcore.estimate.kalman import discretise


def reference(a: np.ndarray, qc: np.ndarray, dt: float) -> np.ndarray:
    q, _ = quad_vec(lambda s: expm(a * s) @ qc @ expm(a * s).T, 0.0, dt, epsabs=1e-14)
    return q


@pytest.mark.parametrize(
    ("stiffness", "damping", "dt"),
    [(4.0, 0.5, 0.005), (400.0, 3.0, 0.05), (1.0e8, 1.0e6, 0.005)],  # the last: exp(-A dt) ~ e^5000
)
def test_discretisation_matches_its_integral(stiffness: float, damping: float, dt: float) -> None:
    a = np.array([[0.0, 1.0], [-stiffness, -damping]])
    qc = np.diag([0.1, 2.0])
    with np.errstate(over="raise", invalid="raise"):
        ad, qd = discretise(a, qc, dt)
    assert np.allclose(ad, expm(a * dt), rtol=1e-9, atol=1e-12)
    q = reference(a, qc, dt)
    assert np.abs(qd - q).max() <= 1e-7 * np.abs(q).max()
