"""The compiled integration kernel (numba) for the hybrid stick/slip model.

Importing this package registers the integrator ``"kernel"`` in
:data:`simcore.simulate.INTEGRATORS`, which makes it the default of ``simulate``.
Compiled code is cached on disk (``cache=True``): a worker that finds the cache loads
it instead of compiling.
"""

from __future__ import annotations

from ..simulate import register_integrator
from .solve import pack_model, solve_kernel

register_integrator("kernel", solve_kernel)

__all__ = ["pack_model", "solve_kernel"]
