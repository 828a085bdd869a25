"""The UFRJ rig's model calibrated on its record's 0.5-7.5 s, by route; for the acceptance
test, the docs' table and any test that needs the calibrated rig (the estimate's).

The record and the rig: ``../shared/data/ufrj-rig/NOTE.md`` (F.F. Real, D.M. Lobo, T.G.
Ritto, F.A.N.C. Pinto, J. Petroleum Sci. Eng. 170 (2018) 755-762; D.M. Lobo, T.G. Ritto,
D.A. Castello, M.L.M. de Souza, Int. J. Mech. Sci. 177 (2020) 105578). The template is the rig
as NOTE.md describes it. Routes:

* ``hindcast``: every run replays the record's measured top speed and WOB (the drive an
  imposed speed), so the motor leaves the fit; the friction curve and the bit inertia
  from the bit's equation of motion (the torque as read above the bit), the shaft's
  stiffness and damping from the search, which compares the bit speed with the record's
  sample by sample;
* ``hindcast_shaft_equation``: the torque as read at the contact, below the bit's inertia
  (:mod:`simcore.studies.calibrate_sensor`): the shaft's stiffness and damping and the bit
  inertia from the shaft's equation (linear, no simulation), the friction curve searched;
* ``motor_line``: the ``hindcast``'s string driven by NOTE.md's DC motor line (3.84 N m
  stall, 18.3 rad/s no-load), the top inertia and the friction curve fitted by the search
  (WOB replayed); ``motor_line_with_motor``: the motor line's stall torque and no-load
  speed fitted too, with the friction levels;
* ``hindcast_lugre``, ``motor_line_lugre``: the same two routes with the LuGre law
  (friction with memory, ``SolverOptions(friction="lugre")``, C. Canudas de Wit, H. Olsson,
  K.J. Astrom, P. Lischinsky, IEEE Trans. Automatic Control 40(3) (1995) 419-425): the
  bristles' stiffness and damping fitted by the search from their first guess; the motor
  line on ``hindcast_lugre``'s string and bristles (``motor_line_lugre_bristles``: the
  bristles refitted under it too); ``hindcast_searched``, ``hindcast_lugre_searched``: the
  curve searched (with the shaft, and the bristles) instead of taken from the bit's
  equation.

``solver(route)`` is the route's :class:`~simcore.spec.options.SolverOptions` (its friction
law): run the route's cases with it.

``calibrated_case(route)`` is the calibrated :class:`~simcore.spec.case.SimulationCase`
(cached per process); skipped with the reason where the record is absent.
"""

from __future__ import annotations

from dataclasses import replace
from functools import cache
from typing import NamedTuple

from simcore.results.measured import MeasuredSeries
from simcore.spec.case import SimulationCase
from simcore.spec.drive import ImposedSpeedDrive, MotorLineDrive
from simcore.spec.model_plain import case_from_model
from simcore.spec.options import SolverOptions
from simcore.studies.calibrate import Calibration, CalibrationOptions, calibrate
from simcore.studies.calibrate_params import with_first_bristles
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
SEARCHED = ("mu_s", "mu_c", "stribeck_speed", "shape_exponent", "bit_inertia", "stiffness",
            "link_damping")  # fmt: skip
BRISTLES = ("bristle_stiffness", "bristle_damping")
LUGRE = SolverOptions(friction="lugre")  # type: ignore[arg-type]


class Route(NamedTuple):
    model: dict
    fit: tuple[str, ...]
    bounds: dict[str, tuple[float, float]]
    options: CalibrationOptions


ROUTES: dict[str, Route] = {
    # the curve and the bit inertia from the bit's equation (the torque as read above the
    # bit), the shaft from the search, held to the measured bit speed sample by sample
    "hindcast": Route(IMPOSED, SEARCHED, {}, CalibrationOptions(**BUDGET, equations=("bit",))),
    # the torque as read at the contact: the shaft from its equation, the curve searched
    "hindcast_shaft_equation": Route(
        IMPOSED, (*SHAFT, *CURVE), CURVE_BOUNDS,
        CalibrationOptions(**BUDGET, bit_torque_sensor="at_contact", equations=("shaft",))),
    # the hindcast with friction with memory: the bristles searched with the shaft
    "hindcast_lugre": Route(
        IMPOSED, (*SEARCHED, *BRISTLES), {},
        CalibrationOptions(**BUDGET, equations=("bit",), solver=LUGRE)),
    # the curve searched too, not taken from the bit's equation: with a static curve, and
    # with the bristles
    "hindcast_searched": Route(
        IMPOSED, SEARCHED, CURVE_BOUNDS, CalibrationOptions(**BUDGET, equations=())),
    "hindcast_lugre_searched": Route(
        IMPOSED, (*SEARCHED, *BRISTLES), CURVE_BOUNDS,
        CalibrationOptions(**BUDGET, equations=(), solver=LUGRE)),
}  # fmt: skip


class MotorRoute(NamedTuple):
    fit: tuple[str, ...]
    bounds: dict[str, tuple[float, float]]
    base: str = "hindcast"  # the route whose string and friction the motor line drives


# per motor-line route: what the search fits, in which ranges, on which route's string
MOTOR_ROUTES: dict[str, MotorRoute] = {
    "motor_line": MotorRoute(("drive_inertia", *CURVE),
                             {"drive_inertia": (1e-6, 0.03), **CURVE_BOUNDS}),
    # the motor's own line too (a rig's motor is rarely known better than its shaft)
    "motor_line_with_motor": MotorRoute(
        ("drive_inertia", "stall_torque", "no_load_speed", "mu_s", "mu_c"),
        {"drive_inertia": (1e-6, 0.03), "stall_torque": (1.5, 10.0),
         "no_load_speed": (10.0, 30.0), "mu_s": (0.03, 0.15), "mu_c": (0.0, 0.08)}),
    # the LuGre hindcast's string and bristles under the motor line
    "motor_line_lugre": MotorRoute(("drive_inertia", *CURVE),
                                   {"drive_inertia": (1e-6, 0.03), **CURVE_BOUNDS},
                                   base="hindcast_lugre"),
    # on the hindcasts whose curve was searched
    "motor_line_searched": MotorRoute(("drive_inertia", *CURVE),
                                      {"drive_inertia": (1e-6, 0.03), **CURVE_BOUNDS},
                                      base="hindcast_searched"),
    "motor_line_lugre_searched": MotorRoute(("drive_inertia", *CURVE),
                                            {"drive_inertia": (1e-6, 0.03), **CURVE_BOUNDS},
                                            base="hindcast_lugre_searched"),
    # and the bristles refitted under the motor line
    "motor_line_lugre_bristles": MotorRoute(
        ("drive_inertia", *CURVE, *BRISTLES),
        {"drive_inertia": (1e-6, 0.03), **CURVE_BOUNDS}, base="hindcast_lugre"),
}  # fmt: skip


def solver(route: str = "hindcast") -> SolverOptions:
    """The solver options (the friction law) ``route`` calibrated with and runs with."""
    base = MOTOR_ROUTES[route].base if route in MOTOR_ROUTES else route
    return ROUTES[base].options.solver


@cache
def record() -> MeasuredSeries:
    from service.measured import parse_map, read_measured

    return read_measured(ufrj_rig_csv(), parse_map([UFRJ_MAP]))


def first_guess(route: str = "hindcast") -> SimulationCase:
    """The template as NOTE.md describes the rig (a law with bristles: their first guess,
    as the calibration starts from)."""
    model = TEMPLATE if route in MOTOR_ROUTES else ROUTES[route].model
    return with_first_bristles(case_from_model(model, 1.0), solver(route).friction)[0]


@cache
def calibration(route: str = "hindcast") -> Calibration:
    """The calibration of ``route`` (see the module docstring) on 0.5-7.5 s."""
    if route in MOTOR_ROUTES:
        return _motor_line(MOTOR_ROUTES[route])
    r = ROUTES[route]
    return calibrate(first_guess(route), record().window(*FIT_WINDOW), fit=list(r.fit),
                     bounds=r.bounds, options=r.options)  # fmt: skip


def _motor_line(route: MotorRoute) -> Calibration:
    """The base hindcast's string under NOTE.md's motor line, its top inertia and friction
    curve fitted by the search (the motor's own figures: no top speed imposed, WOB
    replayed)."""
    hind = calibration(route.base).case
    template = replace(hind, drive=MotorLineDrive(stall_torque_nm=3.84, no_load_speed_rad_s=18.3),
                       initial=None, wob_schedule=None)  # fmt: skip
    options = replace(ROUTES[route.base].options, equations=())
    return calibrate(template, record().window(*FIT_WINDOW), fit=list(route.fit),
                     bounds=route.bounds, options=options)  # fmt: skip


def calibrated_case(route: str = "hindcast") -> SimulationCase:
    """The UFRJ rig's model calibrated on 0.5-7.5 s by ``route``, without the fit window's
    replayed inputs: the window's mean WOB and, for a hindcast, an imposed speed at its mean
    top speed (set a schedule or another drive for another window)."""
    case = calibration(route).case
    window = record().window(*FIT_WINDOW)
    drive = case.drive
    if isinstance(drive, ImposedSpeedDrive):
        drive = ImposedSpeedDrive(speed_rad_s=float(window.top_speed_rad_s.mean()))
    return replace(case, drive=drive, wob_schedule=None, wob_n=float(window.wob_n.mean()))
