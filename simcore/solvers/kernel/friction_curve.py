"""The friction curve ``mu(s w_b)`` of a slipping bit, compiled: value and velocity weakening.

The one place in the kernel that mirrors :data:`simcore.spec.friction_curve.FRICTION_CURVES`
(compiled code cannot call through a table). Both the explicit right-hand side
(:func:`.dopri.rhs`, which uses the value) and the implicit path's Newton iteration
(:func:`.sdirk.bit_law`, value and slope) call it, so every curve runs on both methods.
Adding a curve, in the kernel: its branch here and nothing else (its three numbers travel
in the flat model's curve slots, :func:`.solve.pack_model`); the files outside the kernel
are listed in :mod:`simcore.spec.friction_curve`. Not the contact model (hybrid or Karnopp
band), which is :data:`simcore.spec.friction_law.FRICTION_LAWS`.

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
