"""How a run is integrated, and what of it is kept (separate from what is simulated)."""

from __future__ import annotations

import numbers
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING, Literal

from ..errors import ParameterError, check_range
from .bounds import MAX_SAMPLE_HZ, check
from .friction_law import FRICTION_LAWS

if TYPE_CHECKING:
    from .formation import Formation

FrictionModel = Literal["hybrid", "karnopp_band", "lugre"]
MAX_SAMPLED_VALUES = 200_000_000


@dataclass(frozen=True)
class SolverOptions:
    """Integration settings.

    Attributes:
        rtol, atol: error tolerances of the adaptive Dormand-Prince 5(4) pair.
        friction: None (the default) runs the formation's contact law
            (:meth:`law_for`): ``"lugre"`` for a formation with ``bristles``, ``"hybrid"``
            otherwise. Named, it runs that law whatever the formation: ``"hybrid"`` (bit
            locked in stick, switching at located events, independent of any boundary
            layer) or ``"karnopp_band"`` (the paper's literal Karnopp law with a velocity
            band ``band_dv_rad_s``; for comparison) or ``"lugre"`` (a bristle with memory,
            no events; needs ``formation.bristles``).
        band_dv_rad_s: ``D_v`` of the Karnopp band (ignored by the hybrid solver).
        max_step_s: cap on the step size.
        energy_audit: also integrate drive work and dissipated energy (reference path).
        max_steps: give up (status ``max_steps``) after this many steps.
    """

    rtol: float = 1e-6
    atol: float = 1e-9
    friction: FrictionModel | None = None
    band_dv_rad_s: float = 1e-6
    max_step_s: float = 1.0
    energy_audit: bool = False
    max_steps: int = 50_000_000

    def __post_init__(self) -> None:
        check_range("solver.rtol", self.rtol, 1e-13, 1e-1)
        check_range("solver.atol", self.atol, 1e-15, 1.0)
        if self.friction is not None and self.friction not in FRICTION_LAWS:
            raise ParameterError(
                "solver.friction", self.friction, f"one of {sorted(FRICTION_LAWS)}"
            )
        check_range("solver.band_dv_rad_s", self.band_dv_rad_s, 0.0, 1.0, "rad/s", lo_open=True)
        check_range("solver.max_step_s", self.max_step_s, 0.0, 3600.0, "s", lo_open=True)
        if (
            isinstance(self.max_steps, bool)
            or not isinstance(self.max_steps, numbers.Integral)
            or self.max_steps < 1
        ):
            raise ParameterError("solver.max_steps", self.max_steps, "an integer >= 1")
        if not isinstance(self.energy_audit, bool):
            raise ParameterError("solver.energy_audit", self.energy_audit, "a boolean")

    def law_for(self, formation: Formation | None) -> FrictionModel:
        """The contact law a run on ``formation`` integrates: the one named, else the
        formation's (a calibrated LuGre model carries its bristles, and the service and
        CLI, which set no law, must run it as LuGre); without a formation, hybrid."""
        if self.friction is not None:
            return self.friction
        return "lugre" if formation is not None and formation.bristles is not None else "hybrid"

    def for_formation(self, formation: Formation | None) -> SolverOptions:
        """These options with the law :meth:`law_for` resolves written in (what a result
        records, so a hybrid run's stored options read ``"hybrid"`` as before)."""
        law = self.law_for(formation)
        return self if law == self.friction else replace(self, friction=law)


@dataclass(frozen=True)
class OutputOptions:
    """What is sampled and kept.

    Attributes:
        sample_hz: rate of the kept time series (uniform in time); 0 keeps none.
        settled_fraction: the settled window starts at ``(1 - settled_fraction) * duration``
            at the earliest (and, for a run that settles to smooth rotation, not before
            stick-slip ended). Default: the second half of the run.
        stick_threshold_rad_s: the bit counts as stuck below this speed in the summary's
            stick fraction, as a measured run's (:mod:`simcore.results.threshold`; applied
            on the sampled series, so only when ``sample_hz > 0``, except under the LuGre
            law, whose compiled paths apply it on every step of a run without a series).
            None (default): derived from the sampled speed's noise floor as a
            measurement's, which for a simulated speed is the floor
            :data:`simcore.results.threshold.STICK_THRESHOLD_RAD_S` (1 r/min); a LuGre
            run gets the floor itself (its stuck bit creeps, which is no noise).
    """

    sample_hz: float = 50.0
    settled_fraction: float = 0.5
    stick_threshold_rad_s: float | None = None

    def __post_init__(self) -> None:
        check("sample_hz", self.sample_hz)
        check_range("settled_fraction", self.settled_fraction, 0.0, 1.0, lo_open=True)
        if self.stick_threshold_rad_s is not None:
            check("stick_threshold_rad_s", self.stick_threshold_rad_s)

    def check_budget(self, duration_s: float, n_elements: int) -> None:
        """Refuse a request whose kept series would not fit the memory budget."""
        values = (duration_s * self.sample_hz + 1) * (4 * n_elements + 4)
        if values > MAX_SAMPLED_VALUES:
            limit = MAX_SAMPLED_VALUES / (4 * n_elements + 4) / duration_s
            raise ParameterError(
                "sample_hz", self.sample_hz, f"<= {limit:.3g} for this duration and string", "Hz"
            )


__all__ = ["MAX_SAMPLED_VALUES", "MAX_SAMPLE_HZ", "FrictionModel", "OutputOptions", "SolverOptions"]
