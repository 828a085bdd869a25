"""How the kernel's functions are compiled: one of two decorators, both cached on disk.

* :data:`owning`: a function that allocates arrays or returns one (the loop, the buffers
  that grow); numba counts references to the arrays it holds.
* :data:`borrowing`: every other function. It only reads and writes arrays its caller owns
  and keeps none, so it is compiled without numba's reference counting (``_nrt=False``).
  With it, every array argument costs an atomic increment at entry and a decrement at each
  exit that numba's pruning leaves in place wherever a function has more than one exit:
  on a small chain that was a third of the explicit kernel's time (the right-hand side
  alone runs seven times a step). Results are the same to the last bit: only the counting
  is gone.
"""

from __future__ import annotations

from numba import njit

owning = njit(cache=True, nogil=True)
borrowing = njit(cache=True, nogil=True, _nrt=False)  # type: ignore[call-overload]  # private option

__all__ = ["borrowing", "owning"]
