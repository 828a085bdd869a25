"""Where a record's torque on bit was read, and the simulated channel that matches it.

Two places a rig reads "torque on bit", which differ by the bit's inertia times its
acceleration (tens of percent of the torque in a slip of a light bit):

* ``above_bit``: the string's torque just above the bit (a downhole sub between the last
  collar and the bit): ``T = k (theta_1 - theta_b) + c (w_1 - w_b)``, the simulated
  ``link_torque_nm[:, -1]`` (what :func:`simcore.results.figures.measured_from_result`
  logs);
* ``at_contact``: the friction torque the formation puts on the bit, below the bit's
  inertia (a laboratory rig's brake or torque cell under the bit disc):
  ``T = T_shaft - J_b dw_b/dt``, the simulated ``-bit_friction_torque_nm``.

A calibration compares the simulated channel of the record's sensor with the measured one,
and its linear stage writes the equations of motion for that sensor
(:mod:`simcore.studies.calibrate_equations`). The UFRJ rig's record is ``at_contact``: a
regression of its torque on the shaft's twist, twist rate and the bit's acceleration gives
the acceleration a coefficient of -0.0033 kg m^2, the bit inertia (docs/validation.md).
To add a sensor: a row here and its equations in ``calibrate_equations.equations_for``.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace

import numpy as np

from ..errors import ParameterError
from ..results.figures import measured_from_result
from ..results.measured import MeasuredSeries
from ..results.result import SimulationResult

BIT_TORQUE_SENSORS: dict[str, Callable[[SimulationResult], np.ndarray]] = {
    "above_bit": lambda r: np.asarray(r.series.link_torque_nm[:, -1]),  # type: ignore[union-attr]
    # the series holds the torque acting on the bit (negative against a forward rotation);
    # a torque cell reads the torque the bit puts on the formation, its opposite
    "at_contact": lambda r: -np.asarray(r.series.bit_friction_torque_nm),  # type: ignore[union-attr]
}


def check_sensor(name: str) -> None:
    """Raises ParameterError for a sensor not in :data:`BIT_TORQUE_SENSORS`."""
    if name not in BIT_TORQUE_SENSORS:
        raise ParameterError("bit_torque_sensor", name, f"one of {sorted(BIT_TORQUE_SENSORS)}")


def measured_from_run(result: SimulationResult, sensor: str = "above_bit") -> MeasuredSeries:
    """A simulated run as a record of it, the torque on bit read where ``sensor`` says."""
    series = measured_from_result(result)
    if sensor == "above_bit":
        return series
    return replace(series, bit_torque_nm=BIT_TORQUE_SENSORS[sensor](result))
