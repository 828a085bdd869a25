"""Downhole from the surface: the bit's speed, torque on bit and twist estimated from the top
speed and surface torque with a model of the string (docs/model.md, "Seeing downhole from
the surface"). Pure computation: the readers of files live in the service."""

from .estimate import METHODS, choose_method, estimate
from .options import EstimateOptions
from .result import QUANTITIES, Comparison, Estimate

__all__ = [
    "METHODS",
    "QUANTITIES",
    "Comparison",
    "Estimate",
    "EstimateOptions",
    "choose_method",
    "estimate",
]
