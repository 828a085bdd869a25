"""The wave equation run backwards: the bit's speed and torque from the surface's.

A uniform piece of shaft (inertia ``M``, compliance ``C`` = 1/k, wall damping ``D``, material
damping ``c = beta k``) carries speed and torque from its top to its bottom by the transfer
matrix of the damped wave equation (the telegraph equation; in the time domain, lossless,
d'Alembert's solution ``w_L(t) = [w_0(t - tau) + w_0(t + tau)]/2 + [T_0(t - tau) - T_0(t +
tau)]/(2 Z)`` with ``tau = sqrt(M C)`` and the impedance ``Z = sqrt(M / C)``)::

    [W_L]   [ cosh g            -y sinh(g)/g ] [W_0]      z = s M + D
    [T_L] = [ -z sinh(g)/g       cosh g      ] [T_0],     y = s C / (1 + s beta),  g = sqrt(z y)

exact for the distributed shaft at every frequency (it holds the travel time and the
reflections at every change of section). A chain made from a geometry
(:mod:`simcore.spec.geometry`) is such a shaft cut into links: each link is taken as the
piece of shaft it stands for (its stiffness, the half inertias of the elements at its two
ends, their wall damping), the drive and the bit as the lumped masses they are. The record
goes through in the frequency domain (even extension, so the FFT sees no jump at its ends);
the top's torque into the string is the motor's less the drive's inertia and losses; the
sensors' first-order filter is undone by ``1 + s tau``. The inverse needs the surface's
future by the travel time (a stored log has it; the first and last ``tau`` are not valid).
Sources: Auriol, Aarsnes and Shor, ACC 2020; Aarsnes and Shor, J. Petroleum Sci. Eng. 163
(2018). See
docs/model.md, "Seeing downhole from the surface".
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..spec.drillstring import DrillString
from .kalman import Outputs
from .options import EstimateOptions
from .signals import SurfaceSignals

TAPER_FRACTION = 0.2  # the pass band's top fifth falls off as a raised cosine


@dataclass(frozen=True)
class Pieces:
    """The chain as pieces of shaft: per link inertia [kg m^2], compliance [rad/(N m)],
    wall damping [N m s/rad] and material damping ratio [s]."""

    inertia: np.ndarray
    compliance: np.ndarray
    wall: np.ndarray
    beta: np.ndarray

    @property
    def travel_time_s(self) -> float:
        return float(np.sum(np.sqrt(self.inertia * self.compliance)))


def pieces_of(string: DrillString) -> Pieces:
    j, k, c = string.arrays()
    d = string.wall_damping()
    n = len(j)
    inner_j = np.zeros(n)
    inner_j[1:-1] = j[1:-1]
    inner_d = np.zeros(n)
    inner_d[1:-1] = d[1:-1]
    return Pieces(
        inertia=0.5 * (inner_j[:-1] + inner_j[1:]),
        compliance=1.0 / k,
        wall=0.5 * (inner_d[:-1] + inner_d[1:]),
        beta=c / k,
    )


def _shsg(u: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``cosh(sqrt u)`` and ``sinh(sqrt u)/sqrt u``: entire in ``u``, so either root does."""
    g = np.sqrt(u.astype(np.complex128))
    small = np.abs(g) < 1e-6
    safe = np.where(small, 1.0, g)
    return np.cosh(g), np.where(small, 1.0 + u / 6.0, np.sinh(safe) / safe)


def transfer(string: DrillString, s: np.ndarray, sensor_tau: float) -> dict[str, np.ndarray]:
    """Per frequency, the maps from measured ``(W_meas, T_meas)`` to the bit's speed, the
    torque on the bit (above it), the rock's torque and the twist: ``{name: (H_w, H_T)}``."""
    p = pieces_of(string)
    j = np.asarray(string.inertia_kg_m2)
    d = string.wall_damping()
    unfilter = 1.0 + s * sensor_tau
    # state (W, T) at the top of the string, as linear maps of (W_meas, T_meas)
    w = np.stack([unfilter, np.zeros_like(s)])
    drive = s * j[0] + string.drive_damping_nms_per_rad + d[0]
    t = np.stack([-drive * unfilter, unfilter])
    w_top = w.copy()
    for m, comp, wall, beta in zip(p.inertia, p.compliance, p.wall, p.beta, strict=True):
        z = s * m + wall
        y = s * comp / (1.0 + s * beta)
        ch, sh = _shsg(z * y)
        w, t = ch * w - y * sh * t, -z * sh * w + ch * t
    bit = s * j[-1] + string.bit.damping_nms_per_rad + d[-1]
    rock = t - bit * w
    with np.errstate(divide="ignore", invalid="ignore"):
        twist = np.where(s != 0, (w_top - w) / np.where(s != 0, s, 1.0), 0.0)
    return {"bit_speed": w, "bit_torque": t, "rock_torque": rock, "twist": twist}


def dc_twist(string: DrillString, w0: float, t0: float) -> float:
    """Total twist of the string in steady rotation at top speed ``w0`` and motor torque
    ``t0`` (the torque falls along it by the wall's damping)."""
    p = pieces_of(string)
    d = string.wall_damping()
    top = t0 - (string.drive_damping_nms_per_rad + d[0]) * w0
    drop = np.cumsum(p.wall) * w0
    inside = top - drop + 0.5 * p.wall * w0  # each piece's mean torque
    return float(np.sum(p.compliance * inside))


def wave_estimate(
    string: DrillString, signals: SurfaceSignals, options: EstimateOptions
) -> tuple[Outputs, float]:
    """Bit speed, torque on bit, rock torque and twist over the record, with the band of
    the surface noise carried through the inverse, and the cutoff used [Hz]; the caller
    drops the travel time at each end (:attr:`Pieces.travel_time_s`)."""
    m = len(signals.t_s)
    dt = signals.dt_s
    ext_w = np.concatenate([signals.speed_rad_s, signals.speed_rad_s[::-1]])
    ext_t = np.concatenate([signals.torque_nm, signals.torque_nm[::-1]])
    nfft = len(ext_w)
    f = np.fft.rfftfreq(nfft, dt)
    s = 2j * np.pi * f
    maps = transfer(string, s, options.sensor_time_constant_s)
    fw, ft = np.fft.rfft(ext_w), np.fft.rfft(ext_t)
    hw, ht = maps["bit_speed"]
    signal = np.abs(hw * fw + ht * ft) ** 2
    noise = nfft * (
        np.abs(hw) ** 2 * signals.speed_noise_rad_s**2
        + np.abs(ht) ** 2 * signals.torque_noise_nm**2
    )
    cutoff = options.cutoff_hz or default_cutoff(f, signal, noise, 0.25 / dt)
    window = _taper(f, cutoff)
    values: dict[str, np.ndarray] = {}
    std: dict[str, np.ndarray] = {}
    for name, (hw, ht) in maps.items():
        spec = window * (hw * fw + ht * ft)
        values[name] = np.fft.irfft(spec, nfft)[:m]
        var = _noise_variance(window * hw, nfft) * signals.speed_noise_rad_s**2
        var += _noise_variance(window * ht, nfft) * signals.torque_noise_nm**2
        std[name] = np.full(m, np.sqrt(var))
    values["twist"] = values["twist"] + dc_twist(
        string, float(np.mean(signals.speed_rad_s)), float(np.mean(signals.torque_nm))
    )
    return Outputs(values=values, std=std), cutoff


def default_cutoff(
    f: np.ndarray, signal: np.ndarray, noise: np.ndarray, ceiling_hz: float
) -> float:
    """The lowest frequency above which the estimate's spectrum is the surface noise's, not
    the string's: where the noise carried through the inverse first exceeds the estimate's
    own power (both smoothed over a band of ~1 % of the bins), at most ``ceiling_hz``."""
    width = max(len(f) // 100, 3)
    kernel = np.ones(width) / width
    snr = np.convolve(signal, kernel, "same") / np.maximum(
        np.convolve(noise, kernel, "same"), 1e-300
    )
    low = f > 3.0 * f[1] * width  # above the first band, where the smoothing is whole
    over = low & (snr < 1.0)
    first = float(f[np.argmax(over)]) if over.any() else np.inf
    return float(min(ceiling_hz, first))


def _taper(f: np.ndarray, cutoff: float) -> np.ndarray:
    lo = (1.0 - TAPER_FRACTION) * cutoff
    x = np.clip((f - lo) / (cutoff - lo), 0.0, 1.0)
    return 0.5 * (1.0 + np.cos(np.pi * x))


def _noise_variance(h: np.ndarray, nfft: int) -> float:
    """Variance per sample of white unit noise through the one-sided response ``h`` (Parseval
    over the full spectrum: the interior bins count twice)."""
    p = np.abs(h) ** 2
    total = p[0] + 2.0 * np.sum(p[1:]) - (p[-1] if nfft % 2 == 0 else 0.0)
    return float(total / nfft)
