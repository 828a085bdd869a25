"""The live filter's recursion over a run of consecutive grid samples, compiled.

Per sample three matrix-vector products on a few states: in numpy each is a call of a
microsecond or more, ten samples a batch, fifty streams in one event loop, so the
recursion was most of a filter step's time. Compiled, the same products in the same order
(numba's ``@`` is the same BLAS ``gemv`` numpy's is) cost a fraction of that.
"""

from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True, nogil=True)
def filter_run(ad: np.ndarray, cm: np.ndarray, gain: np.ndarray, x: np.ndarray, y: np.ndarray,
               out: np.ndarray) -> np.ndarray:  # fmt: skip
    """From the predicted state ``x`` at the first of ``len(y)`` consecutive samples, each
    sample's filtered state into ``out[i]`` (``x + K (y_i - C x)``); returns the prediction
    for the sample after the last (``A x``)."""
    for i in range(y.shape[0]):
        x = x + gain @ (y[i] - cm @ x)
        out[i] = x
        x = ad @ x
    return x
