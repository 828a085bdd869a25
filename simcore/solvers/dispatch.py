"""``simulate``: the one entry point for a single run, with a registry of integrators."""

from __future__ import annotations

import time
from collections.abc import Callable

import numpy as np

from ..errors import ParameterError
from ..results.assemble import assemble
from ..results.raw import RawRun
from ..results.result import SimulationResult
from ..spec.case import SimulationCase
from ..spec.friction_law import FRICTION_LAWS
from ..spec.options import OutputOptions, SolverOptions
from .band import solve_karnopp_band
from .lugre_reference import solve_lugre_reference
from .reference import solve_reference

Integrator = Callable[[SimulationCase, SolverOptions, OutputOptions], RawRun]


# (integrator, friction law) -> the function that solves it; the kernel adds its row on
# first use (numba is imported only then). INTEGRATORS maps each integrator to its
# hybrid-law solver (what the tests and benchmarks call directly).
SOLVERS: dict[tuple[str, str], Integrator] = {
    ("reference", "hybrid"): solve_reference,
    ("reference", "karnopp_band"): solve_karnopp_band,
    ("reference", "lugre"): solve_lugre_reference,
}
INTEGRATORS: dict[str, Integrator] = {"reference": solve_reference}
# integrators that read simulate's ``stop`` flag, passed to them as a fourth argument
STOPPABLE: set[str] = set()


def register_integrator(name: str, integrator: Integrator, friction: str = "hybrid") -> None:
    SOLVERS[(name, friction)] = integrator
    if friction == "hybrid":
        INTEGRATORS[name] = integrator


def _load_kernel() -> None:
    """Register the compiled kernel on first use (numba is imported only then, and the
    kernel package does not import this module back)."""
    if "kernel" in INTEGRATORS:
        return
    try:
        from .kernel.implicit_lookahead import fast_lookahead
        from .kernel.implicit_solve import solve_implicit, solve_implicit_lugre
        from .kernel.solve import solve_kernel, solve_kernel_lugre
    except ModuleNotFoundError as exc:  # no numba: the reference path stays the default
        if exc.name != "numba":
            raise
        return
    from ..physics.lookahead import register_fast_lookahead

    register_integrator("kernel", solve_kernel)
    STOPPABLE.add("kernel")
    register_integrator("implicit", solve_implicit)
    STOPPABLE.add("implicit")
    register_integrator("kernel", solve_kernel_lugre, "lugre")
    register_integrator("implicit", solve_implicit_lugre, "lugre")
    register_fast_lookahead(fast_lookahead)


def default_method() -> str:
    _load_kernel()
    return "kernel" if "kernel" in INTEGRATORS else "reference"


AUTO = "auto"


def resolve_method(
    method: str | None, solver: SolverOptions, case: SimulationCase | None = None
) -> str:
    """The integrator that will run a case.

    ``None`` or ``"auto"`` chooses by cost (:func:`simcore.solvers.choice.choose`; without a case,
    the compiled kernel). A compiled path leaves what it lacks to the reference path (the
    Karnopp band, the energy audit) and the explicit kernel leaves damping to the wall,
    which it does not model, to the implicit path.

    Raises:
        ParameterError: an unknown method.
    """
    from .choice import choose

    _load_kernel()
    law = FRICTION_LAWS[solver.law_for(case.formation if case is not None else None)]
    if method in (None, AUTO) and case is not None:
        available = {n for n in law.integrators if (n, law.name) in SOLVERS}
        if solver.energy_audit:
            return "reference"
        if not law.chosen_by_cost:  # the row's order: its first integrator available
            return next(n for n in law.integrators if n in available)
        return choose(case, solver, available)
    name = default_method() if method in (None, AUTO) else str(method)
    if name not in INTEGRATORS:
        raise ParameterError("method", name, f"one of {sorted([*INTEGRATORS, AUTO])}")
    if name not in law.integrators or (name, law.name) not in SOLVERS or solver.energy_audit:
        name = "reference"  # the energy audit is integrated on the reference path only
    if name == "kernel" and case is not None and case.string.wall_damping_nms_per_rad is not None:
        name = "implicit" if "implicit" in INTEGRATORS else "reference"
    return name


def simulate(
    case: SimulationCase,
    *,
    solver: SolverOptions | None = None,
    output: OutputOptions | None = None,
    method: str | None = None,
    stop: np.ndarray | None = None,
) -> SimulationResult:
    """Simulate one run of the stick-slip model.

    Args:
        case: string, formation, drive, WOB, duration and initial state.
        solver: tolerances and friction model (default: rtol 1e-6, atol 1e-9, the
            formation's law: LuGre for a formation with bristles, hybrid otherwise).
        output: sample rate and settled window (default: 50 Hz, second half).
        method: ``"auto"`` (the default: the cheaper compiled path for this case, see
            :mod:`simcore.solvers.choice`), ``"kernel"`` (compiled, explicit), ``"implicit"``
            (compiled SDIRK4, for long or stiff chains) or ``"reference"`` (scipy's RK45
            with located events, for verification). The Karnopp band and the energy audit
            always run on the reference path. The one that ran is ``result.solver.method``.
        stop: a one-element ``int8`` array that another thread or process may set to 1 to
            end the run early (status ``stopped``); the explicit kernel reads it every
            1024 steps, the implicit path after every step, the reference path not at all.

    Returns:
        An immutable :class:`SimulationResult`; a numerical failure is its ``status``.

    Raises:
        ParameterError: an unknown method, or a sample budget the run cannot keep.
    """
    solver = (solver or SolverOptions()).for_formation(case.formation)
    output = output or OutputOptions()
    name = resolve_method(method, solver, case)
    output.check_budget(case.duration_s, case.string.n_elements)
    wall0, cpu0 = time.perf_counter(), time.process_time()
    solve = SOLVERS[(name, solver.law_for(case.formation))]
    if stop is not None and name in STOPPABLE:
        raw = solve(case, solver, output, stop)  # type: ignore[call-arg]
    else:
        raw = solve(case, solver, output)
    wall, cpu = time.perf_counter() - wall0, time.process_time() - cpu0
    return assemble(raw, case, solver, output, method=name, wall_time_s=wall, cpu_time_s=cpu)
