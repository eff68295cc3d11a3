"""The co-rotational beam of tests/corotational.py is right before it serves as a reference for the shafts."""

from __future__ import annotations

import numpy as np

import needlegen as ng
from tests.corotational import CorotationalBeam
from tests.test_rfe import elastica

S = ng.section(1.27e-3, 0.84e-3)
E, RHO, L = 193e9, 8000.0, 0.2


def _beam(n: int) -> CorotationalBeam:
    return CorotationalBeam(n, L, E * S.A, E * S.I, RHO * S.A, RHO * S.I)


def test_static_tip_converges_to_the_elastica_at_second_order():
    """0.5 N at the tip (a third of the length): tip z against the elastica, 4e-4 at 8 elements, 1e-4 at 16."""
    _, zB = elastica(0.5, E * S.I, L)
    errs = [abs(_beam(n).static(0.5)[-2] / zB - 1) for n in (8, 16)]
    assert errs[1] < 2e-4
    assert 3.5 < errs[0] / errs[1] < 4.5


def test_tangent_is_the_derivative_of_the_internal_force():
    beam = _beam(4)
    u = 0.7 * beam.static(0.5)
    _, _, Kt = beam.internal(u)
    h = 1e-7
    J = np.column_stack([(beam.internal(u + h * e)[0] - beam.internal(u - h * e)[0]) / (2 * h) for e in np.eye(u.size)])
    assert np.abs(J - Kt).max() < 1e-8 * np.abs(Kt).max()


def test_small_vibrations_converge_to_euler_bernoulli():
    """Free vibration after a small tip step (0.005 N, 0.4 s): the first frequency of the clamped beam,
    3.516 sqrt(EI / (rho A L^4)) / (2 pi), from the tip's zero crossings; lumped mass, second order
    (-0.77 % at 8 elements, -0.22 % at 16; trapezoidal generalised-alpha at dt = 1e-4 s)."""
    f_eb = 3.5160152 / (2 * np.pi) * np.sqrt(E * S.I / (RHO * S.A * L**4))
    errs = []
    for n in (8, 16):
        t, _, z, _ = _beam(n).simulate(0.4, 1e-4, lambda t: 0.005 if t > 0 else 0.0025, rho_inf=1.0)
        zz, tt = z[200:] - z[200:].mean(), t[200:]
        i = np.where((zz[:-1] < 0) & (zz[1:] >= 0))[0]
        tc = tt[i] - zz[i] * (tt[i + 1] - tt[i]) / (zz[i + 1] - zz[i])
        errs.append((len(tc) - 1) / (tc[-1] - tc[0]) / f_eb - 1)
    assert abs(errs[1]) < 3e-3
    assert 3.0 < errs[0] / errs[1] < 4.5
