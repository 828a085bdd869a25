"""The friction curve ``mu(s w_b)`` of a slipping bit, compiled: value and velocity weakening.

The one place in the kernel that mirrors :data:`simcore.spec.friction_curve.FRICTION_CURVES`
(compiled code cannot call through a table). Both the explicit right-hand side
(:func:`.dopri.rhs`, which uses the value) and the implicit path's Newton iteration
(:func:`.sdirk.bit_law`, value and slope) call it, so every curve runs on both methods.
Adding a curve, in the kernel: its branch here and nothing else (its three numbers travel
in the flat model's curve slots, :func:`.solve.pack_model`); the files outside the kernel
are listed in :mod:`simcore.spec.friction_curve`. Not the contact model (hybrid or Karnopp
band), which is :data:`simcore.spec.friction_law.FRICTION_LAWS`.

The LuGre law's bristle (:func:`lugre_law`, :func:`lugre_stage`) reads the curve here too,
without its viscous term.

The exponential, the default, is the first test made: a case on it pays one comparison for
the table (and one for the viscous term).
"""

from __future__ import annotations

import math

from numba import njit

from ...spec.friction_curve import GENERALISED_STRIBECK, STRIBECK


@njit(cache=True, nogil=True, inline="always")
def friction_curve(code, mu_c, mu_s, rate, shape, viscous, nt, x):
    """``(mu, sigma)`` at ``x = s w_b``: the friction coefficient and the torque's velocity
    weakening ``sigma = -nt d mu / dx`` [N m s/rad] (``nt = R_b W``; positive where the
    curve falls). ``rate``, ``shape``, ``viscous`` are the curve's ``encode()`` numbers.

    The Stribeck branch is the expression of the code before the curve table, operation for
    operation, so its runs are unchanged to the last bit; ``delta = 1`` takes it too.
    """
    dmu = mu_s - mu_c
    if code == STRIBECK or (code == GENERALISED_STRIBECK and shape == 1.0):
        e = math.exp(-rate * x)
        mu = mu_c + dmu * e
        sigma = nt * dmu * rate * e
    elif code == GENERALISED_STRIBECK:
        u = rate * max(x, 0.0)  # flat at mu_s below 0 (delta > 1: C1 there)
        e = math.exp(-(u**shape))  # as the reference path writes it
        mu = mu_c + dmu * e
        sigma = nt * dmu * rate * shape * u ** (shape - 1.0) * e
    else:  # a curve without its branch here: NaN fails the run, never another curve
        return math.nan, math.nan
    if viscous != 0.0:
        mu = mu + viscous * x
        sigma = sigma - nt * viscous
    return mu, sigma


@njit(cache=True, nogil=True, inline="always")
def lugre_law(code, mu_c, mu_s, rate, shape, viscous, sigma0, sigma1, nt, cb, wb, z):
    """``(T_f, dz/dt)`` of the LuGre law at bit speed ``wb`` and bristle deflection ``z``:
    ``dz/dt = w - sigma0 |w| z / g(|w|)``, ``T_f = -nt (sigma0 z + sigma1 dz/dt + mu_v w)
    - c_b w`` with ``g`` the curve without its viscous term ``mu_v`` (which acts on ``w``
    directly, so that steady sliding gives the curve itself). As
    :func:`simcore.physics.chain.lugre_friction`."""
    x = abs(wb)
    g = friction_curve(code, mu_c, mu_s, rate, shape, 0.0, 1.0, x)[0]
    zdot = wb - sigma0 * x * z / g
    return -nt * (sigma0 * z + sigma1 * zdot + viscous * wb) - cb * wb, zdot


@njit(cache=True, nogil=True, inline="always")
def lugre_stage(code, mu_c, mu_s, rate, shape, viscous, sigma0, sigma1, nt, cb, wb, zb, hg):
    """The LuGre law inside an implicit stage ``Z = zb + hg dz/dt(wb, Z)``: linear in ``Z``
    for a given ``wb``, so ``Z = (zb + hg wb) / (1 + hg a)``, ``a = sigma0 |wb| / g``, in
    closed form. Returns ``(T_f, d T_f / d wb, Z)``: the bristle adds no unknown to the
    stage's Newton iteration, only its slope to the bit's row."""
    x = abs(wb)
    g, sig = friction_curve(code, mu_c, mu_s, rate, shape, 0.0, 1.0, x)  # sig = -dg/dx
    a = sigma0 * x / g
    den = 1.0 + hg * a
    zs = (zb + hg * wb) / den
    zdot = wb - a * zs
    sgn = 1.0 if wb >= 0.0 else -1.0
    da = sigma0 * sgn * (g + x * sig) / (g * g)
    dz = hg * (1.0 - zs * da) / den
    tf = -nt * (sigma0 * zs + sigma1 * zdot + viscous * wb) - cb * wb
    dtf = -nt * ((sigma0 + sigma1 / hg) * dz + viscous) - cb
    return tf, dtf, zs
