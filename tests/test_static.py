"""Static tip load and gravity against beam theory; base reactions against statics."""

import numpy as np
import pytest

from needlegen.runtime import identity_base

from .conftest import section_props

F = 0.05  # N, the linear range of the reference needle


def _tip_step_static(m, F_B=F):
    p = m.parameters(F_B=F_B, t_B=0.0)
    q = m.static_deflection(t=1.0, p=p)
    return m, p, q


@pytest.mark.parametrize("n", [4, 5, 8, 12])
def test_tip_deflection_within_0p1_percent_for_n_ge_4(models, n):
    m, p, q = _tip_step_static(models(n))
    pd = m.params.as_dict(p)
    _, EI = section_props(pd)
    delta = F * pd["L"] ** 3 / (3 * EI)
    tip = m.tip(q)
    assert abs(tip[2] / delta - 1) < 1e-3
    assert abs(tip[0]) < 1e-15 and abs(tip[1]) < 1e-15


def test_tip_deflection_converges_monotonically(models):
    errs = []
    for n in (1, 2, 4, 5, 8, 12):
        m, p, q = _tip_step_static(models(n))
        pd = m.params.as_dict(p)
        _, EI = section_props(pd)
        errs.append(abs(m.tip(q)[2] / (F * pd["L"] ** 3 / (3 * EI)) - 1))
    assert all(a > b for a, b in zip(errs, errs[1:]))
    # the n-mode tip deflection is the truncated modal series (F L^3 / EI) sum_k phi_k(1)^2 / beta_k^4
    # with phi_k(1)^2 = 4; its relative error 1 - 12 sum_{k<=n} beta_k^-4 decays like n^-3
    from needlegen.shafts.cantilever import cantilever_roots

    for n, e in zip((1, 2, 4, 5, 8, 12), errs):
        expected = 1 - 12 * np.sum(cantilever_roots(n) ** -4.0)
        assert abs(e - expected) < 1e-9
    assert errs[-1] < 3e-5


@pytest.mark.parametrize("n", [4, 8])
def test_static_base_reaction_is_minus_F_and_moment_F_L(models, n):
    m, p, q = _tip_step_static(models(n))
    L = m.params.as_dict(p)["L"]
    z = np.zeros(m.nf)
    Fr, Mr = m.reaction(1.0, q, z, z, identity_base(), p)
    np.testing.assert_allclose(Fr, [0, 0, -F], atol=1e-15)
    # moment about A of the base on the shaft: -(r_B x F) = -(L e_x + deflection) x F e_z
    np.testing.assert_allclose(Mr, [0, F * L, 0], rtol=1e-12, atol=1e-15)


def test_long_time_dynamic_response_equals_the_static_solution(model4):
    import needlegen as ng

    res = model4.simulate(ng.cases.paper_fixed(F_B=F), t_end=3.0)
    q_static = model4.static_deflection(t=2.0, p=model4.parameters(F_B=F))
    np.testing.assert_allclose(res.q[-1], q_static, rtol=2e-3, atol=1e-6 * np.abs(q_static).max())
    np.testing.assert_allclose(res.F[-1], [0, 0, -F], atol=2e-3 * F)


@pytest.mark.parametrize("n", [4, 8])
def test_gravity_deflection_and_weight(models, n):
    """Uniform load w = rho A g: tip deflection w L^4 / (8 E I); the base carries the weight."""
    m = models(n)
    g = 9.81
    p = m.parameters(F_B=0.0, g_z=-g, m_h=0.003)
    pd = m.params.as_dict(p)
    rhoA, EI = section_props(pd)
    q = m.static_deflection(p=p)
    w = rhoA * g
    delta = w * pd["L"] ** 4 / (8 * EI)
    # modal truncation of a distributed load converges faster than of a tip load
    assert abs(-m.tip(q)[2] / delta - 1) < 5e-4
    z = np.zeros(m.nf)
    Fr, Mr = m.reaction(0.0, q, z, z, identity_base(), p)
    np.testing.assert_allclose(Fr, [0, 0, (rhoA * pd["L"] + pd["m_h"]) * g], rtol=1e-12)
    # moment about A: the weight of the shaft acts at L/2
    np.testing.assert_allclose(Mr[1], -rhoA * pd["L"] * g * pd["L"] / 2, rtol=1e-12)


@pytest.mark.parametrize("basis,n", [("ritz", 8), ("fem", 4), ("rfe", 8)])
def test_centreline_is_the_deflection_curve(models, fem_models, rfe, basis, n):
    """The drawn shaft (Model.centreline) under a static tip load is the cantilever's deflection
    curve w(x) = F x^2 (3 L - x) / (6 E I); it starts at the clamp and ends at the tip."""
    m = {"ritz": models, "fem": fem_models, "rfe": rfe}[basis](n)
    m, p, q = _tip_step_static(m)
    pd = m.params.as_dict(p)
    _, EI = section_props(pd)
    L = pd["L"]
    u = m.centreline(q, p)
    assert u.shape[1] == 3 and u.shape[0] >= n + 2
    np.testing.assert_allclose(u[0], 0.0, atol=1e-15)
    np.testing.assert_allclose(u[-1] - [L, 0.0, 0.0], m.tip(q), rtol=1e-12, atol=1e-15)
    x = u[:, 0]
    w = F * x**2 * (3 * L - x) / (6 * EI)
    # at 8 modes the modal series is within 1e-4 of the curve; the elements' cubics hold the cubic curve
    # exactly; the rigid chain's joints sit on it to its midpoint-rule error
    tol = {"ritz": 2e-4, "fem": 1e-9, "rfe": 2e-2}[basis]
    np.testing.assert_allclose(u[:, 2], w, atol=tol * w[-1])
    assert np.all(np.abs(u[:, 1]) < 1e-15)
