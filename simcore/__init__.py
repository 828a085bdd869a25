"""simcore: torsional stick-slip of a drill string, hybrid Karnopp/Stribeck bit friction.

The model is that of Wang et al., Processes 2023, 11, 2783 (after Navarro-Lopez and
Cortes, J. Sound Vib. 307, 2007): see ``docs/model.md`` of the shared material.
"""

from .case import InitialState, SimulationCase
from .drillstring import Bit, DrillString
from .drive import ConstantTorqueDrive, SpeedControlledDrive
from .errors import ParameterError
from .formation import Formation, RopParameters
from .geometry import Section, from_geometry
from .options import OutputOptions, SolverOptions
from .result import Event, SimulationResult, Status, Summary
from .simulate import simulate

MODEL_VERSION = "stickslip-model/1"

__all__ = [
    "MODEL_VERSION",
    "Bit",
    "ConstantTorqueDrive",
    "DrillString",
    "Event",
    "Formation",
    "InitialState",
    "OutputOptions",
    "ParameterError",
    "RopParameters",
    "Section",
    "SimulationCase",
    "SimulationResult",
    "SolverOptions",
    "SpeedControlledDrive",
    "Status",
    "Summary",
    "from_geometry",
    "simulate",
]
