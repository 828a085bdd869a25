"""The UFRJ rig's model calibrated on its record's 0.5-7.5 s, by route; for the acceptance
test, the docs' table and any test that needs the calibrated rig (the estimate's).

The record and the rig: ``../shared/data/ufrj-rig/NOTE.md`` (F.F. Real, D.M. Lobo, T.G.
Ritto, F.A.N.C. Pinto, J. Petroleum Sci. Eng. 170 (2018) 755-762; D.M. Lobo, T.G. Ritto,
D.A. Castello, M.L.M. de Souza, Int. J. Mech. Sci. 177 (2020) 105578). The template is the rig
as NOTE.md describes it. The record's torque on bit is read at the contact, below the bit's
inertia (:mod:`simcore.studies.calibrate_sensor`), so the shaft's stiffness and damping and
the bit's inertia come from the shaft's equation of motion (linear, no simulation); the
friction curve from the search. Routes:

* ``hindcast``: every run replays the record's measured top speed and WOB (the drive an
  imposed speed), so the motor leaves the fit;
* ``motor_line``: the DC motor's torque-speed line of NOTE.md drives the top; the search
  fits the top inertia with the friction curve, the record's WOB replayed;
* ``hindcast_shaft_searched``: the hindcast with the torque taken as read above the bit and
  the shaft left to the search (the limit cycle's figures, not the shaft's values).

``calibrated_case(route)`` is the calibrated :class:`~simcore.spec.case.SimulationCase`
(cached per process); skipped with the reason where the record is absent.
"""

from __future__ import annotations

from functools import cache
from typing import NamedTuple

from simcore.results.measured import MeasuredSeries
from simcore.spec.case import SimulationCase
from simcore.spec.model_plain import case_from_model
from simcore.studies.calibrate import Calibration, CalibrationOptions, calibrate
from simcore.units import rpm_to_rad_s
from tests.real_data import UFRJ_MAP, ufrj_rig_csv

THRESHOLD = rpm_to_rad_s(2.0)
FIT_WINDOW = (0.5, 7.5)
TEMPLATE = {
    "string": {"lumped": {"name": "ufrj-rig", "drive_inertia_kg_m2": 0.03,
                          "bit_inertia_kg_m2": 0.003, "stiffness_nm_per_rad": [3.2],
                          "damping_nms_per_rad": [0.046], "drive_damping_nms_per_rad": 0.0,
                          "bit_radius_m": 0.05, "bit_damping_nms_per_rad": 0.0}},
    # break-away 3.0 N m and a slip level falling to 0.8 N m at 552 N (NOTE.md)
    "formation": {"name": "ufrj", "mu_s": 0.109, "mu_c": 0.03,
                  "curve": {"kind": "generalised_stribeck", "stribeck_speed_rad_s": 10.0,
                            "shape_exponent": 2.0}},
    "drive": {"kind": "motor_line", "stall_torque_nm": 3.84, "no_load_speed_rad_s": 18.3},
    "wob_n": 552.0,
}  # fmt: skip
# the hindcast's template: the measured top speed imposed (the motor leaves the fit)
IMPOSED = {**TEMPLATE, "drive": {"kind": "imposed_speed", "speed_rad_s": 8.5}}
SHAFT = ("stiffness", "link_damping", "bit_inertia")  # the shaft equation's
CURVE = ("mu_s", "mu_c", "stribeck_speed", "shape_exponent")  # the search's
CURVE_BOUNDS = {"mu_s": (0.03, 0.15), "mu_c": (0.0, 0.08), "stribeck_speed": (2.0, 60.0),
                "shape_exponent": (1.0, 6.0)}  # fmt: skip
BUDGET = {"popsize": 5, "maxiter": 5, "local_nfev": 6, "warmup_s": 1.0,
          "stick_threshold_rad_s": THRESHOLD, "replay_inputs": True}  # fmt: skip
OPTIONS = CalibrationOptions(**BUDGET, bit_torque_sensor="at_contact", equations=("shaft",))


class Route(NamedTuple):
    model: dict
    fit: tuple[str, ...]
    bounds: dict[str, tuple[float, float]]
    options: CalibrationOptions


ROUTES: dict[str, Route] = {
    "hindcast": Route(IMPOSED, (*SHAFT, *CURVE), CURVE_BOUNDS, OPTIONS),
    "motor_line": Route(TEMPLATE, (*SHAFT, *CURVE, "drive_inertia"),
                        {**CURVE_BOUNDS, "drive_inertia": (1e-5, 0.03)}, OPTIONS),
    # the torque on bit taken as the string's above the bit: the friction curve and the bit
    # inertia from the bit's equation, the shaft from the search (the limit cycle's figures
    # are reproduced, the shaft is not identified: its stiffness ends on its lower bound)
    "hindcast_shaft_searched": Route(IMPOSED, ("mu_s", "mu_c", "stribeck_speed",
                                               "shape_exponent", "bit_inertia", "stiffness",
                                               "link_damping"), {},
                                     CalibrationOptions(**BUDGET, equations=("bit",))),
}  # fmt: skip


@cache
def record() -> MeasuredSeries:
    from service.measured import parse_map, read_measured

    return read_measured(ufrj_rig_csv(), parse_map([UFRJ_MAP]))


def first_guess(route: str = "hindcast") -> SimulationCase:
    return case_from_model(ROUTES[route].model, 1.0)


@cache
def calibration(route: str = "hindcast") -> Calibration:
    """The calibration of ``route`` (see the module docstring) on 0.5-7.5 s."""
    r = ROUTES[route]
    return calibrate(first_guess(route), record().window(*FIT_WINDOW), fit=list(r.fit),
                     bounds=r.bounds, options=r.options)  # fmt: skip


def calibrated_case(route: str = "hindcast") -> SimulationCase:
    """The UFRJ rig's model calibrated on 0.5-7.5 s by ``route`` (its duration the fit's)."""
    return calibration(route).case
