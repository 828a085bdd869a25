"""Geometry: lumping converges to the continuous shaft; lumped values follow the formulas."""

from __future__ import annotations

import math

import numpy as np
import pytest

from simcore.errors import ParameterError
from simcore.physics.modes import natural_modes
from simcore.spec.drillstring import Bit
from simcore.spec.geometry import Section, from_geometry

G, RHO = 79.3e9, 7850.0
OD, ID = 0.127, 0.1086


def uniform_pipe(total_length_m: float, n: int) -> object:
    """A uniform pipe fixed at the drive and free at the bit (the bit's inertia negligible)."""
    pipe = Section(total_length_m * 0.9, OD, ID, n_elements=max(1, round(0.9 * n)), label="pipe")
    collar = Section(
        total_length_m * 0.1, OD, ID, n_elements=max(1, n - round(0.9 * n)), label="collar"
    )
    j_elem = pipe.element_inertia_kg_m2
    return from_geometry(
        pipe=pipe,
        collar=collar,
        drive_inertia_kg_m2=1.0,
        bit_inertia_kg_m2=j_elem * 1e-9,
        bit=Bit(0.1, 0.0),
        drive_damping_nms_per_rad=0.0,
    )


def test_first_frequency_converges_to_the_continuous_shaft() -> None:
    length = 3000.0
    exact = math.sqrt(G / RHO) / (4.0 * length)
    counts = [10, 20, 40, 80, 160]
    errors = [
        abs(natural_modes(uniform_pipe(length, n)).frequencies_hz[0] - exact) / exact
        for n in counts
    ]
    assert errors[-1] < 1e-4
    assert all(a > b for a, b in zip(errors, errors[1:], strict=False))
    slope = np.polyfit(np.log(counts), np.log(errors), 1)[0]
    assert slope == pytest.approx(-2.0, abs=0.2)  # second order in the element length
    # Higher modes of a fixed-free shaft are odd multiples of the first.
    f = natural_modes(uniform_pipe(length, 400)).frequencies_hz
    assert f[1] / f[0] == pytest.approx(3.0, rel=1e-3) and f[2] / f[0] == pytest.approx(
        5.0, rel=1e-3
    )


def test_lumped_values_follow_the_shaft_formulas() -> None:
    pipe = Section(1000.0, OD, ID, n_elements=4, label="pipe")
    collar = Section(150.0, 0.171, 0.0714, n_elements=3, label="collar")
    s = from_geometry(
        pipe=pipe,
        collar=collar,
        drive_inertia_kg_m2=930.0,
        bit_inertia_kg_m2=40.0,
        bit=Bit(0.10795, 50.0),
        drive_damping_nms_per_rad=425.0,
        damping_per_stiffness_s=0.2,
    )
    ip = math.pi * (OD**4 - ID**4) / 32.0
    assert s.n_elements == 9 and s.n_pipe == 4 and s.n_collar == 3
    assert s.inertia_kg_m2[1] == pytest.approx(RHO * ip * 250.0)
    assert s.stiffness_nm_per_rad[1] == pytest.approx(G * ip / 250.0)
    assert s.stiffness_nm_per_rad[0] == pytest.approx(G * ip / 125.0)  # drive to first centre
    assert np.allclose(s.damping_nms_per_rad, 0.2 * np.asarray(s.stiffness_nm_per_rad))
    # Total rotary inertia of the shafts is conserved by the lumping.
    ip_c = math.pi * (0.171**4 - 0.0714**4) / 32.0
    assert sum(s.inertia_kg_m2[1:-1]) == pytest.approx(RHO * (ip * 1000.0 + ip_c * 150.0))
    # Series stiffness of the whole string equals that of the continuous shafts.
    assert 1.0 / sum(1.0 / k for k in s.stiffness_nm_per_rad) == pytest.approx(
        1.0 / (1000.0 / (G * ip) + 150.0 / (G * ip_c))
    )
    assert s.depth_m is not None and s.depth_m[-1] == pytest.approx(1150.0)


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        ({"inner_diameter_m": 0.2}, "pipe.inner_diameter_m"),
        ({"length_m": -5.0}, "pipe.length_m"),
        ({"n_elements": 0}, "pipe.n_elements"),
        ({"density_kg_m3": 0.0}, "pipe.density_kg_m3"),
        # positive, but no solid: a chain of no stiffness the integrator cannot run
        ({"shear_modulus_pa": 1e-300}, r"pipe.shear_modulus_pa = 1e-300 Pa .*\[1e\+09, 1e\+13\]"),
    ],
)
def test_bad_geometry_names_the_field(kwargs: dict, field: str) -> None:
    args = {
        "length_m": 100.0,
        "outer_diameter_m": OD,
        "inner_diameter_m": ID,
        "n_elements": 3,
        "label": "pipe",
    }
    with pytest.raises(ParameterError, match=field):
        Section(**{**args, **kwargs})
