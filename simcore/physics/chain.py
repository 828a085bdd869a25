"""The pure right-hand side of the chain (Wang et al. 2023, eq. 5) in each bit mode.

State vector ``y = [phi_0 .. phi_{N-1}, w_0 .. w_{N-1}, z...]`` with ``z`` the drive
controller's states (none for a constant torque). In *stick* the bit is locked: its speed
is exactly zero and its acceleration is zero, so the chain loses one degree of freedom
(the hybrid limit ``D_v -> 0`` of the Karnopp law). In *slip* with direction ``s = +-1``
the bit-rock torque is

    T_f = -s R_b W mu(s w_b) - c_b w_b,

``mu`` the formation's friction curve (:mod:`simcore.spec.friction_curve`; by default the
Stribeck exponential ``mu_c + (mu_s - mu_c) exp(-gamma x)``), which equals the paper's
``sgn(w_b)`` form while ``s w_b >= 0`` and continues a little past zero so that the zero
crossing can be located as an event.

Everything here is a pure function of ``(y, model)``; the arrays work for one state
``(n,)`` or many states ``(m, n)`` at once (rows, the samples' own layout: the elements
stay contiguous, so a long chain's series are computed in one pass over memory).

Under the LuGre law (``SolverOptions(friction="lugre")``, :attr:`ChainModel.bristles`) the
bit has no stick mode: the state ends with the bristle deflection ``z`` [rad] and the
bit-rock torque is

    T_f = -R_b W (sigma0 z + sigma1 dz/dt + mu_v w_b) - c_b w_b,
    dz/dt = w_b - sigma0 |w_b| z / g(|w_b|),

``g`` the friction curve without its viscous term ``mu_v`` (:func:`lugre_friction`).

See docs/model.md sections 1 and 2 and its LuGre section.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from ..errors import ParameterError
from ..spec.case import SLIP, STICK, SimulationCase
from ..spec.drive import IMPOSED_SPEED, drive_torque
from ..spec.friction_curve import curve_coefficient
from ..spec.friction_law import LAWS_WITH_BRISTLES
from .conditions import (
    NORMAL_TORQUE,
    ROP_COEFFICIENT,
    SET_POINT,
    STATIC_LIMIT,
    Conditions,
    Piece,
    Track,
)
from .rop import rop_at, rop_coefficient, rop_coefficient_linear

# A slipping bit is found to have stopped when ``s w_b`` falls to ``-ZERO_CROSSING_RAD_S``
# rather than to exactly 0: a bit that starts slipping from rest (or is grazing, with no
# net torque) sits at w_b = 0 +- rounding, and an exact-zero test would fire at once and
# forever. The crossing is then located about 1e-10 s late (at |dw_b/dt| ~ 1 rad/s^2),
# far below any tolerance; it is not the Karnopp band D_v, which the hybrid model lacks.
ZERO_CROSSING_RAD_S = 1e-10


@dataclass(frozen=True)
class ChainModel:
    """The numbers the integrators need, derived once from a :class:`SimulationCase`."""

    n: int
    inertia: np.ndarray
    stiffness: np.ndarray
    damping: np.ndarray
    drive_damping: float
    bit_damping: float
    normal_torque: float  # R_b W [N m]: friction torque per unit friction coefficient
    mu_c: float
    mu_s: float
    curve_code: int  # the friction curve's encode() (simcore.spec.friction_curve)
    curve_params: np.ndarray
    drive_code: int
    drive_params: np.ndarray
    n_drive_states: int
    rop_coefficient: float  # m/h per (r/min)^lambda, 0 when the formation has no ROP model
    rop_exponent: float
    # d_i of each element against the wall (zeros: none); not read by the explicit kernel,
    # which leaves such strings to the implicit path (simcore.solvers.dispatch.resolve_method)
    wall_damping: np.ndarray | None = None
    # the set point's and the WOB's schedules as the quantities they move (.conditions)
    tracks: tuple[Track, ...] = ()
    # the LuGre law's (sigma0 [1/rad], sigma1 [s/rad]), per unit normal torque; None: the
    # hybrid law's bit (locked in stick), no bristle state
    bristles: tuple[float, float] | None = None

    @classmethod
    def from_case(cls, case: SimulationCase, friction: str = "hybrid") -> ChainModel:
        """The model of ``case`` under the friction law ``friction`` (a
        :data:`simcore.spec.friction_law.FRICTION_LAWS` name; only ``lugre`` changes it).

        Raises:
            ParameterError: ``lugre`` on a formation without bristles.
        """
        m = cls._constant(case)
        if friction in LAWS_WITH_BRISTLES:
            b = case.formation.bristles
            if b is None:
                raise ParameterError(
                    "formation.bristles", None, f"given for solver.friction = {friction!r}"
                )
            m = replace(m, bristles=(float(b.stiffness_per_rad), float(b.damping_s_per_rad)))
        tracks: list[Track] = []
        sched = case.drive.schedule
        if sched is not None:
            tracks.append(
                Track(SET_POINT, np.array(sched.times_s), np.array(sched.values), m.set_point)
            )
        wob = case.wob_schedule
        if wob is not None:
            t, w = np.array(wob.times_s), np.array(wob.values)
            normal = case.string.bit.radius_m * w
            rop = case.formation.rop
            lin = [rop_coefficient_linear(rop, float(v)) for v in w] if rop else [0.0] * len(w)
            tracks += [
                Track(NORMAL_TORQUE, t, normal, m.normal_torque),
                Track(STATIC_LIMIT, t, m.static_limit_at(normal), m.static_limit),
                Track(ROP_COEFFICIENT, t, np.array(lin), m.rop_coefficient),
            ]
        return replace(m, tracks=tuple(tracks)) if tracks else m

    @classmethod
    def _constant(cls, case: SimulationCase) -> ChainModel:
        j, k, c = case.string.arrays()
        code, params = case.drive.encode()
        f = case.formation
        rop = f.rop
        curve_code, curve_params = f.curve.encode()
        return cls(
            n=case.string.n_elements,
            inertia=j,
            stiffness=k,
            damping=c,
            drive_damping=case.string.drive_damping_nms_per_rad,
            bit_damping=case.string.bit.damping_nms_per_rad,
            normal_torque=case.string.bit.radius_m * case.wob_n,
            mu_c=f.mu_c,
            mu_s=f.mu_s,
            curve_code=curve_code,
            curve_params=curve_params,
            drive_code=code,
            drive_params=params,
            n_drive_states=case.drive.n_states,
            rop_coefficient=rop_coefficient(rop, case.wob_n) if rop else 0.0,
            rop_exponent=rop.rotary_exponent if rop else 1.0,
            wall_damping=case.string.wall_damping()
            if case.string.wall_damping_nms_per_rad is not None
            else None,
        )

    @property
    def n_states(self) -> int:
        return 2 * self.n + self.n_drive_states + (1 if self.bristles else 0)

    @property
    def bristle_index(self) -> int:
        """Where the bristle deflection ``z`` sits in the state (after the drive's states)."""
        return 2 * self.n + self.n_drive_states

    @property
    def static_limit(self) -> float:
        """``T_s``; written as the slip law at zero speed so the two agree to the last bit."""
        return self.static_limit_at(self.normal_torque)

    def static_limit_at(self, normal_torque: Any) -> Any:
        """``T_s`` at the normal torque(s) ``normal_torque`` (a WOB schedule's points)."""
        return normal_torque * (self.mu_c + (self.mu_s - self.mu_c))

    @property
    def set_point(self) -> float:
        """The drive's control value (its encoded first number)."""
        return float(self.drive_params[0])

    def constant_conditions(self) -> Conditions:
        return Conditions(
            self.set_point, 0.0, self.normal_torque, self.static_limit, self.rop_coefficient
        )

    def conditions(self, t: np.ndarray | float) -> Conditions:
        """The scheduled quantities at the time(s) ``t`` (right-continuous at a step)."""
        base = self.constant_conditions()
        if not self.tracks:
            return base
        tt = np.asarray(t, dtype=np.float64)
        out = {name: np.full(tt.shape, value) for name, value in vars(base).items()}
        for tr in self.tracks:
            value, rate = tr.piece(tt)
            out[tr.target] = value
            if tr.target == SET_POINT:
                out["set_rate"] = rate
        return Conditions(**out)

    def piece(self, t0: float) -> Piece:
        """The linear piece of every scheduled quantity that starts at ``t0``."""
        value = self.conditions(t0)
        rates = dict.fromkeys(vars(value), 0.0)
        for tr in self.tracks:
            rates[tr.target] = float(tr.piece(t0)[1])
        scalar = Conditions(**{k: float(v) for k, v in vars(value).items()})
        return Piece(t0, scalar, Conditions(**rates))

    def frozen_at(self, t: float) -> ChainModel:
        """The model with every scheduled quantity held at its value at ``t`` (what the
        chain is left with after a run that ends at ``t``: a schedule's last value holds)."""
        if not self.tracks:
            return self
        at = self.conditions(t)
        params = np.array(self.drive_params, dtype=np.float64)
        params[0] = float(at.set_point)
        return replace(
            self,
            normal_torque=float(at.normal_torque),
            drive_params=params,
            rop_coefficient=max(float(at.rop_coefficient), 0.0),
            tracks=(),
        )


def link_torques(y: np.ndarray, m: ChainModel) -> np.ndarray:
    """``tau_i = k_i (phi_i - phi_{i+1}) + c_i (w_i - w_{i+1})`` for the N - 1 links."""
    n = m.n
    phi, w = y[..., :n], y[..., n : 2 * n]
    tau = np.subtract(phi[..., :-1], phi[..., 1:])
    tau *= m.stiffness
    dw = np.subtract(w[..., :-1], w[..., 1:])
    dw *= m.damping
    tau += dw
    return tau


def slip_friction(
    w_bit: np.ndarray | float,
    direction: np.ndarray | float,
    m: ChainModel,
    at: Conditions | None = None,
) -> np.ndarray:
    """Bit-rock torque in slip with direction ``s`` (the friction curve, continued past 0);
    ``at``: the scheduled normal torque (the model's own without)."""
    normal = m.normal_torque if at is None else at.normal_torque
    x = direction * np.asarray(w_bit)
    mu = curve_coefficient(m.curve_code, m.curve_params, m.mu_c, m.mu_s, x)
    return -direction * normal * mu - m.bit_damping * np.asarray(w_bit)


def lugre_friction(
    w_bit: np.ndarray | float,
    z: np.ndarray | float,
    m: ChainModel,
    at: Conditions | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """``(T_f, dz/dt)`` of the LuGre law (module docstring) at bit speed(s) ``w_bit`` and
    bristle deflection(s) ``z``. ``g`` is the curve without its viscous term, which acts
    on ``w_b`` directly: in steady sliding ``T_f = -R_b W mu(|w_b|) sgn(w_b)``, the curve."""
    assert m.bristles is not None  # the callers select this law by m.bristles
    sigma0, sigma1 = m.bristles
    normal = m.normal_torque if at is None else at.normal_torque
    w = np.asarray(w_bit, dtype=np.float64)
    x = np.abs(w)
    p = np.array(m.curve_params, dtype=np.float64)
    viscous = float(p[2])
    p[2] = 0.0
    g = curve_coefficient(m.curve_code, p, m.mu_c, m.mu_s, x)
    dz = w - sigma0 * x * np.asarray(z) / g
    tf = -normal * (sigma0 * np.asarray(z) + sigma1 * dz + viscous * w) - m.bit_damping * w
    return np.asarray(tf), np.asarray(dz)


def accelerations(
    y: np.ndarray,
    m: ChainModel,
    mode: np.ndarray | int,
    direction: np.ndarray | float,
    tau: np.ndarray | None = None,
    at: Conditions | None = None,
) -> tuple[np.ndarray, np.ndarray | float]:
    """``(dw/dt, dz/dt)``: every element's acceleration in bit ``mode`` (one, or one per
    sample; zero at a stuck bit) and the drive controller's rate, from one evaluation of
    the drive law. ``tau``: the link torques of ``y`` when the caller has them already.
    ``at``: the scheduled conditions at this time or these samples (:meth:`ChainModel.piece`,
    :meth:`ChainModel.conditions`); without, the model's constants. A kinematic drive's
    element accelerates at the set point's rate."""
    n = m.n
    w = y[..., n : 2 * n]
    if tau is None:
        tau = link_torques(y, m)
    z = y[..., 2 * n] if m.n_drive_states else 0.0
    sp = None if at is None else at.set_point
    torque, dz = drive_torque(m.drive_code, m.drive_params, w[..., 0], z, sp)
    acc = np.empty_like(w)
    acc[..., 0] = (torque - m.drive_damping * w[..., 0] - tau[..., 0]) / m.inertia[0]
    inner = acc[..., 1:-1]
    np.subtract(tau[..., :-1], tau[..., 1:], out=inner)
    inner /= m.inertia[1:-1]
    if m.wall_damping is not None:
        acc -= (m.wall_damping / m.inertia) * w
    if m.drive_code == IMPOSED_SPEED:  # the drive element follows its set speed
        acc[..., 0] = (0.0 if at is None else at.set_rate) + 0.0 * w[..., 0]
    if m.bristles is not None:  # LuGre: no stick mode, the bristle carries the bit
        tf = lugre_friction(w[..., -1], y[..., m.bristle_index], m, at)[0]
        acc[..., -1] = (tau[..., -1] + tf) / m.inertia[-1]
    elif np.ndim(mode) == 0:  # one mode: the slip law only where it acts
        acc[..., -1] = 0.0 if mode == STICK else _bit_slip_acc(tau, w, direction, m, at)
    else:
        acc[..., -1] = np.where(
            np.asarray(mode) == SLIP, _bit_slip_acc(tau, w, direction, m, at), 0.0
        )
    return acc, dz


def _bit_slip_acc(
    tau: np.ndarray,
    w: np.ndarray,
    direction: np.ndarray | float,
    m: ChainModel,
    at: Conditions | None = None,
) -> np.ndarray:
    return (tau[..., -1] + slip_friction(w[..., -1], direction, m, at)) / m.inertia[-1]


def derivatives(
    y: np.ndarray, m: ChainModel, mode: int, direction: float, at: Conditions | None = None
) -> np.ndarray:
    """``dy/dt`` in the given bit mode. In stick the bit's speed and acceleration are zero."""
    n = m.n
    acc, dz = accelerations(y, m, mode, direction, at=at)
    dphi = y[..., n : 2 * n].copy()
    if mode == STICK:
        dphi[..., -1] = 0.0
    parts = [dphi, acc]
    if m.n_drive_states:
        parts.append(np.asarray(dz)[..., None])
    if m.bristles is not None:
        zdot = lugre_friction(y[..., 2 * n - 1], y[..., m.bristle_index], m, at)[1]
        parts.append(np.asarray(zdot)[..., None])
    return np.concatenate(parts, axis=-1)


def bit_friction(
    y: np.ndarray,
    m: ChainModel,
    mode: np.ndarray | int,
    direction: np.ndarray | float,
    tau: np.ndarray | None = None,
    at: Conditions | None = None,
) -> np.ndarray:
    """The bit-rock torque actually acting: ``-T_e`` in stick, the slip law in slip."""
    if m.bristles is not None:
        return lugre_friction(y[..., 2 * m.n - 1], y[..., m.bristle_index], m, at)[0]
    te = (link_torques(y, m) if tau is None else tau)[..., -1]
    slip = slip_friction(y[..., 2 * m.n - 1], direction, m, at)
    return np.where(np.asarray(mode) == SLIP, slip, -te)


def drive_torque_of(
    y: np.ndarray, m: ChainModel, at: Conditions | None = None, tau: np.ndarray | None = None
) -> np.ndarray:
    """The motor's torque; for a kinematic drive the reaction ``J_0 a + c_r w_0 + tau_0``
    (plus the wall's damping of element 0) that holds the drive element to its set speed."""
    n = m.n
    if m.drive_code == IMPOSED_SPEED:
        rate = 0.0 if at is None else at.set_rate
        damping = m.drive_damping + (0.0 if m.wall_damping is None else m.wall_damping[0])
        first = (link_torques(y, m) if tau is None else tau)[..., 0]
        return np.asarray(m.inertia[0] * rate + damping * y[..., n] + first)
    z = y[..., 2 * n] if m.n_drive_states else 0.0
    sp = None if at is None else at.set_point
    return np.asarray(drive_torque(m.drive_code, m.drive_params, y[..., n], z, sp)[0])


def rop_of(w_bit: np.ndarray, m: ChainModel, at: Conditions | None = None) -> np.ndarray:
    """Instantaneous ROP [m/h] (eq. 6) at bit speeds in rad/s; see :mod:`simcore.physics.rop`.
    Under a WOB schedule the coefficient follows W (``at``; 0 below the threshold)."""
    if at is None:
        return rop_at(m.rop_coefficient, m.rop_exponent, w_bit)
    return rop_at(np.maximum(at.rop_coefficient, 0.0), m.rop_exponent, w_bit)


def energies(y: np.ndarray, m: ChainModel) -> tuple[float, float]:
    """Kinetic and elastic energy of the chain [J]."""
    n = m.n
    phi, w = y[:n], y[n : 2 * n]
    return 0.5 * float(np.sum(m.inertia * w**2)), 0.5 * float(
        np.sum(m.stiffness * (phi[:-1] - phi[1:]) ** 2)
    )


def power_terms(
    y: np.ndarray, m: ChainModel, mode: int, direction: float, at: Conditions | None = None
) -> np.ndarray:
    """``[drive power, damper loss rate, friction loss rate]`` [W] for the energy audit."""
    n = m.n
    w = y[..., n : 2 * n]
    p_drive = drive_torque_of(y, m, at) * w[..., 0]
    dw = w[..., :-1] - w[..., 1:]
    p_damp = m.drive_damping * w[..., 0] ** 2 + np.sum(m.damping * dw**2, axis=-1)
    if m.wall_damping is not None:
        p_damp = p_damp + np.sum(m.wall_damping * w**2, axis=-1)
    last = w[..., -1]
    if m.bristles is not None:  # what the bristles take in: dissipated, or stored in z
        p_fric = -lugre_friction(last, y[..., m.bristle_index], m, at)[0] * last
    else:
        p_fric = 0.0 * last if mode == STICK else -slip_friction(last, direction, m, at) * last
    return np.stack([p_drive, p_damp, p_fric])


def initial_vector(case: SimulationCase, m: ChainModel) -> np.ndarray:
    """The state at t = 0: angles, speeds, then the drive's own states."""
    init = case.initial_state
    y = np.concatenate(
        [np.asarray(init.angle_rad), np.asarray(init.speed_rad_s), np.asarray(init.drive_state)]
    ).astype(np.float64)
    if m.drive_code == IMPOSED_SPEED:  # a kinematic drive starts at its set speed
        y[m.n] = float(m.conditions(0.0).set_point)
    if m.bristles is not None:
        y = np.append(y, initial_bristle(y, m))
    return y


def initial_bristle(y: np.ndarray, m: ChainModel) -> float:
    """The bristle deflection at t = 0: a turning bit's steady sliding one
    ``g(|w_b|) sgn(w_b) / sigma0``; a bit at rest the presliding spring that holds the
    torque reaching it, ``T_e / (R_b W sigma0)``, no more than the static ``mu_s / sigma0``
    (0 off bottom, where the bristle carries nothing)."""
    assert m.bristles is not None
    sigma0 = m.bristles[0]
    n = m.n
    w_bit = float(y[2 * n - 1])
    if w_bit != 0.0:
        p = np.array(m.curve_params, dtype=np.float64)
        p[2] = 0.0
        g = float(curve_coefficient(m.curve_code, p, m.mu_c, m.mu_s, abs(w_bit)))
        return float(np.copysign(g / sigma0, w_bit))
    normal = float(m.conditions(0.0).normal_torque)
    if normal <= 0.0:
        return 0.0
    te = float(link_torques(y[: 2 * n], m)[-1]) if n > 1 else 0.0
    z = te / (normal * sigma0)
    return float(np.clip(z, -m.mu_s / sigma0, m.mu_s / sigma0))
