"""Cantilever mode shapes: stable evaluation, orthonormality and closed-form integrals."""

import mpmath as mp
import numpy as np

from needlegen.shafts.cantilever import CantileverModes, cantilever_roots

TABLE = [1.875104069, 4.694091133, 7.854757438, 10.99554073, 14.13716839]


def test_roots_match_the_table_and_the_asymptote():
    b = cantilever_roots(20)
    np.testing.assert_allclose(b[:5], TABLE, rtol=2e-9)
    k = np.arange(6, 21)
    np.testing.assert_allclose(b[5:], (2 * k - 1) * np.pi / 2, rtol=1e-6)
    assert np.all(np.abs(np.cos(b) * np.cosh(b) + 1) < 1e-6 * np.cosh(b))


def test_twenty_modes_are_orthonormal_and_stiffness_is_diagonal():
    m = CantileverModes(20)
    inv = m.invariants()
    assert np.max(np.abs(inv["c"] - np.eye(20))) < 1e-10
    k_expected = np.diag(m.b**4)
    assert np.max(np.abs(inv["k"] - k_expected) / np.sqrt(np.outer(m.b**4, m.b**4))) < 1e-10


def test_closed_form_integrals_and_tip_values():
    m = CantileverModes(20)
    inv = m.invariants()
    np.testing.assert_allclose(inv["a"], 2 * m.sigma / m.b, rtol=1e-11, atol=1e-14)
    np.testing.assert_allclose(inv["b"], 2 / m.b**2, rtol=1e-11)
    np.testing.assert_allclose(np.abs(inv["tip"]), 2.0, rtol=1e-11)
    # boundary conditions: phi(0) = phi'(0) = 0, phi''(1) = phi'''(1) = 0
    for d in (0, 1):
        assert np.max(np.abs(m.eval(0.0, d))) < 1e-12
    for d in (2, 3):
        assert np.max(np.abs(m.eval(1.0, d)[:, 0] / m.b**d)) < 1e-9


def test_stable_form_matches_high_precision_where_the_textbook_form_fails():
    m = CantileverModes(20)
    xs = np.linspace(0, 1, 21)
    mp.mp.dps = 80
    for k in (14, 19):  # modes 15 and 20
        b = mp.mpf(m.b[k])
        s = (mp.cosh(b) + mp.cos(b)) / (mp.sinh(b) + mp.sin(b))
        exact = np.array([float(mp.cosh(b * x) - mp.cos(b * x) - s * (mp.sinh(b * x) - mp.sin(b * x))) for x in xs])
        assert np.max(np.abs(m.eval(xs)[k] - exact)) < 1e-11
        # the textbook form loses every digit near the tip (error of order 1 = 100 % of phi(1) / 2)
        assert np.max(np.abs(m.eval_textbook(xs)[k] - exact)) > 0.1
