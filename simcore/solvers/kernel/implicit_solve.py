"""Python side of the implicit path: pack a case, run :func:`run_implicit`, unpack a RawRun."""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from ...physics.chain import ChainModel, initial_vector
from ...results.raw import RawRun
from ...spec.case import SimulationCase
from ...spec.options import OutputOptions, SolverOptions
from .hybrid import run_implicit
from .solve import NEVER_STOP, _read_only, pack_model, run_packed


def pack_implicit(m: ChainModel) -> np.ndarray:
    """The explicit kernel's flat model followed by each element's damping to ground
    (the wall's, plus the drive's own ``c_r`` on element 0: one diagonal of the matrix)."""
    ground = np.zeros(m.n) if m.wall_damping is None else np.array(m.wall_damping, dtype=float)
    ground[0] += m.drive_damping
    return pack_model(m, ground)


@lru_cache(maxsize=64)
def packed_implicit_case(
    case: SimulationCase, friction: str = "hybrid"
) -> tuple[int, np.ndarray, np.ndarray]:
    """``(n_states, flat model, initial state)``, read-only (see :func:`.solve.packed_case`)."""
    m = ChainModel.from_case(case, friction)
    return m.n_states, _read_only(pack_implicit(m)), _read_only(initial_vector(case, m))


def solve_implicit(
    case: SimulationCase,
    solver: SolverOptions,
    output: OutputOptions,
    stop: np.ndarray | None = None,
) -> RawRun:
    """Integrate ``case`` with the implicit SDIRK4 path (hybrid friction, no energy audit).

    ``stop``: as :func:`.solve.solve_kernel`'s; the implicit loop reads it after every step.
    """
    flag = NEVER_STOP if stop is None else stop
    return run_packed(run_implicit, *packed_implicit_case(case), case, solver, output, flag)


def solve_implicit_lugre(
    case: SimulationCase,
    solver: SolverOptions,
    output: OutputOptions,
    stop: np.ndarray | None = None,
) -> RawRun:
    """:func:`solve_implicit` under the LuGre law: the bristle one more state, solved in
    each stage in closed form from the bit's speed (:func:`.sdirk.bristle_law`), so the
    stage's Newton iteration stays 2 x 2 and the bristle's stiffness costs no small steps."""
    flag = NEVER_STOP if stop is None else stop
    packed = packed_implicit_case(case, "lugre")
    return run_packed(run_implicit, *packed, case, solver, output, flag)
