"""The finite-element shaft: element matrices, static exactness, frequency convergence, stepped needles."""

import numpy as np
import pytest
import sympy as sp

import needlegen as ng
from needlegen.runtime import identity_base
from needlegen.runtime.modal import classify_modes, closed_form_hz
from needlegen.symbolic.fem import FemBasis

from .conftest import fem_matrices, section_props

F = 0.05  # N, the linear range of the reference needle


def _layout(n):
    return {"n_elastic": 6 * n, "families": ng.BeamElements(elements=n).coordinate_families()}


def test_element_matrices_are_the_textbook_ones():
    """One element: K and M_ff equal Przemieniecki's frame-element matrices (node 2 rows/columns)."""
    spec = ng.ModelSpec(basis="fem", elements=1)
    b = FemBasis(spec.shaft)
    p = {nm: sp.Symbol(nm, positive=True) for nm in spec.parameter_table().names}
    b.bind(p)
    L, E, nu, rho = p["L"], p["E"], p["nu"], p["rho"]
    A = sp.pi / 4 * (p["Do"] ** 2 - p["Di"] ** 2)
    I = sp.pi / 64 * (p["Do"] ** 4 - p["Di"] ** 4)
    G, J = E / (2 * (1 + nu)), 2 * I
    # free node: [u, v, w, phi, v', w']; the clamped node is eliminated
    K_ref = sp.zeros(6, 6)
    K_ref[0, 0] = E * A / L
    K_ref[3, 3] = G * J / L
    for d, s in ((1, 4), (2, 5)):
        K_ref[d, d] = 12 * E * I / L**3
        K_ref[d, s] = K_ref[s, d] = -6 * E * I / L**2
        K_ref[s, s] = 4 * E * I / L
    M_ref = sp.zeros(6, 6)
    M_ref[0, 0] = rho * A * L / 3
    M_ref[3, 3] = rho * J * L / 3
    for d, s in ((1, 4), (2, 5)):
        M_ref[d, d] = 13 * rho * A * L / 35
        M_ref[d, s] = M_ref[s, d] = -11 * rho * A * L**2 / 210
        M_ref[s, s] = rho * A * L**3 / 105
    assert sp.simplify(b.stiffness() - K_ref) == sp.zeros(6, 6)
    assert sp.simplify(b.elastic_mass() - M_ref) == sp.zeros(6, 6)
    # the derivation's elastic mass block (integrated from the expanded FFR products) is the same
    from needlegen.symbolic import derive

    d = derive(spec)
    vals = spec.parameter_table().defaults()
    Md = np.array(d.M[6:, 6:].xreplace({d.s.p[k]: v for k, v in vals.items()}).evalf(), dtype=float)
    Mb = np.array(b.elastic_mass().xreplace({p[k]: v for k, v in vals.items()}).evalf(), dtype=float)
    np.testing.assert_allclose(Md, Mb, rtol=1e-14)


@pytest.mark.parametrize("n", [4, 8, pytest.param(16, marks=pytest.mark.slow)])
def test_compiled_elastic_matrices_equal_the_element_assembly(fem_models, n):
    m = fem_models(n)
    M, _, K = m.elastic_matrices()
    Mb, Kb = fem_matrices(n)
    np.testing.assert_allclose(M, Mb, rtol=1e-12, atol=1e-14 * np.abs(Mb).max())
    np.testing.assert_allclose(K, Kb, rtol=1e-12, atol=1e-14 * np.abs(Kb).max())


@pytest.mark.parametrize("n", [4, 8, pytest.param(16, marks=pytest.mark.slow)])
def test_static_tip_load_is_nodally_exact(fem_models, n):
    """Cubic Hermite elements reproduce the cantilever's cubic: tip deflection F L^3 / (3 E I) exactly."""
    m = fem_models(n)
    p = m.parameters(F_B=F, t_B=0.0)
    q = m.static_deflection(t=1.0, p=p)
    pd = m.params.as_dict(p)
    _, EI = section_props(pd)
    tip = m.tip(q)
    assert abs(tip[2] / (F * pd["L"] ** 3 / (3 * EI)) - 1) < 1e-9
    assert abs(tip[0]) < 1e-15 and abs(tip[1]) < 1e-15
    z = np.zeros(m.nf)
    Fr, Mr = m.reaction(1.0, q, z, z, identity_base(), p)
    np.testing.assert_allclose(Fr, [0, 0, -F], atol=1e-15)
    np.testing.assert_allclose(Mr, [0, F * pd["L"], 0], rtol=1e-12, atol=1e-15)


@pytest.mark.parametrize("n", [1, 2, 3, 5, 7, 12])
def test_static_tip_load_exact_for_any_element_count(n):
    """The same for element counts that are not generated (the element assembly in NumPy)."""
    pd = ng.ModelSpec(basis="fem", elements=n).parameter_table().defaults()
    _, K = fem_matrices(n)
    f = np.zeros(6 * n)
    f[6 * (n - 1) + 2] = F
    q = np.linalg.solve(K, f)
    _, EI = section_props(pd)
    assert abs(q[6 * (n - 1) + 2] / (F * pd["L"] ** 3 / (3 * EI)) - 1) < 1e-9
    # slope at the tip: F L^2 / (2 E I)
    assert abs(q[6 * (n - 1) + 5] / (F * pd["L"] ** 2 / (2 * EI)) - 1) < 1e-9


def _errors(n, family, count):
    M, K = fem_matrices(n)
    pd = ng.ModelSpec(basis="fem", elements=n).parameter_table().defaults()
    modes = [md for md in classify_modes(M, K, _layout(n)) if md.family == family][:count]
    f = np.array([md.f_hz for md in modes])
    return f / closed_form_hz(family, np.arange(1, count + 1), pd) - 1


def test_bending_frequencies_converge_at_the_element_order():
    e8 = _errors(8, "bending-y", 3)
    e16 = _errors(16, "bending-y", 3)
    e32 = _errors(32, "bending-y", 3)
    assert np.all(np.abs(e8) < 1e-3) and np.all(np.abs(e32) < 1e-5), (e8, e32)
    assert np.all(e8 > 0)  # consistent mass: Rayleigh-Ritz upper bounds
    rate = np.log2(np.abs(e16) / np.abs(e32))
    assert np.all(rate > 3.8) and np.all(rate < 4.3), rate  # cubic Hermite, consistent mass: O(h^4)
    np.testing.assert_array_equal(_errors(16, "bending-z", 3), e16)


@pytest.mark.slow
@pytest.mark.parametrize("family", ["axial", "torsion"])
def test_axial_and_torsion_frequencies_converge_at_second_order(fem_models, family):
    m = fem_models(16)
    pd = m.params.defaults()
    first = [md for md in m.natural_modes() if md.family == family][0]
    assert abs(first.f_hz / closed_form_hz(family, 1, pd)[0] - 1) < 1e-3
    e16, e32 = _errors(16, family, 3), _errors(32, family, 3)
    rate = np.log2(e16 / e32)
    assert np.all(e16 > 0) and np.all(rate > 1.9) and np.all(rate < 2.1), rate  # linear elements: O(h^2)
    assert 3e-3 < e16[1] < 5e-3  # the second axial/torsion mode is about 0.4 % high at N = 16


def test_bending_rotary_inertia_lowers_the_frequencies_as_rayleigh_beam_theory_predicts():
    """With the slopes' rotary inertia (Rayleigh beam) each bending frequency drops; to first order
    in r^2 = I / A the Rayleigh quotient gives -d(omega)/omega = (r^2 / 2) int phi'^2 dx / int phi^2 dx
    for the Euler-Bernoulli mode phi (evaluated here with the stable cantilever modes)."""
    from needlegen.shafts.cantilever import CantileverModes, gauss_legendre

    n = 32
    M0, K = fem_matrices(n)
    M1, _ = fem_matrices(n, rotary_inertia=True)
    pd = ng.ModelSpec(basis="fem", elements=n).parameter_table().defaults()
    f0 = [md.f_hz for md in classify_modes(M0, K, _layout(n)) if md.family == "bending-y"][:3]
    f1 = [md.f_hz for md in classify_modes(M1, K, _layout(n)) if md.family == "bending-y"][:3]
    s = ng.section(pd["Do"], pd["Di"])
    xi, w = gauss_legendre(200, 1)
    modes = CantileverModes(3)
    phi, dphi = modes.eval(xi), modes.eval(xi, 1) / pd["L"]
    expected = 0.5 * s.I / s.A * (dphi**2 @ w) / (phi**2 @ w)
    drop = 1 - np.array(f1) / np.array(f0)
    np.testing.assert_allclose(drop, expected, rtol=1e-3)


def _stepped_tip(len1, sec1, sec2, L, E):
    """F L^3-type closed form of a stepped cantilever (unit-load method): the tip deflection under F,
    delta = F/(3 E I_1) (L^3 - b^3) + F b^3 / (3 E I_2), b = L - len1."""
    b = L - len1
    return F / (3 * E * sec1.I) * (L**3 - b**3) + F * b**3 / (3 * E * sec2.I)


@pytest.fixture(scope="module")
def stepped(tmp_path_factory):
    spec = ng.ModelSpec(basis="fem", elements=6, segments=(2, 4))
    return ng.load_spec(spec, root=tmp_path_factory.mktemp("stepped"))


@pytest.mark.slow
def test_stepped_needle_static_deflection_and_weight(stepped):
    m = stepped
    assert "len_1" in m.param_names and "Do_2" in m.param_names and "Do" not in m.param_names
    vals = {"len_1": 0.05, "Do_1": 1.8e-3, "Di_1": 0.4e-3, "Do_2": 1.27e-3, "Di_2": 0.84e-3, "rho_1": 7800.0}
    p = m.parameters(vals, F_B=F, t_B=0.0)
    pd = m.params.as_dict(p)
    q = m.static_deflection(t=1.0, p=p)
    s1, s2 = ng.section(pd["Do_1"], pd["Di_1"]), ng.section(pd["Do_2"], pd["Di_2"])
    expected = _stepped_tip(pd["len_1"], s1, s2, pd["L"], pd["E_1"])
    assert abs(m.tip(q)[2] / expected - 1) < 1e-9
    # gravity: the base carries the weight of both segments
    pg = m.parameters(vals, F_B=0.0, g_z=-9.81)
    qg = m.static_deflection(p=pg)
    z = np.zeros(m.nf)
    Fr, _ = m.reaction(0.0, qg, z, z, identity_base(), pg)
    weight = 9.81 * (pd["rho_1"] * s1.A * pd["len_1"] + pd["rho_2"] * s2.A * (pd["L"] - pd["len_1"]))
    np.testing.assert_allclose(Fr, [0, 0, weight], rtol=1e-12)


@pytest.mark.slow
def test_stepped_needle_first_frequency_against_the_piecewise_beam_equation(stepped):
    """Independent check: the first bending frequency of the two-segment Euler-Bernoulli cantilever
    from the exact piecewise solution (8x8 determinant of clamp, continuity and free-end conditions)."""
    from scipy.optimize import brentq

    m = stepped
    vals = {"len_1": 0.05, "Do_1": 1.8e-3, "Di_1": 0.4e-3}
    pd = m.params.as_dict(m.parameters(vals))
    s1, s2 = ng.section(pd["Do_1"], pd["Di_1"]), ng.section(pd["Do_2"], pd["Di_2"])
    a, L = pd["len_1"], pd["L"]
    EI1, EI2 = pd["E_1"] * s1.I, pd["E_2"] * s2.I
    m1, m2 = pd["rho_1"] * s1.A, pd["rho_2"] * s2.A

    def basis(beta, x):  # w, w', w'', w''' of [cos, sin, cosh, sinh](beta x)
        c, s_, ch, sh = np.cos(beta * x), np.sin(beta * x), np.cosh(beta * x), np.sinh(beta * x)
        return np.array(
            [
                [c, s_, ch, sh],
                [-beta * s_, beta * c, beta * sh, beta * ch],
                [-(beta**2) * c, -(beta**2) * s_, beta**2 * ch, beta**2 * sh],
                [beta**3 * s_, -(beta**3) * c, beta**3 * sh, beta**3 * ch],
            ]
        )

    def det(f):
        w = 2 * np.pi * f
        b1, b2 = (w**2 * m1 / EI1) ** 0.25, (w**2 * m2 / EI2) ** 0.25
        D = np.zeros((8, 8))
        D[0:2, 0:4] = basis(b1, 0.0)[0:2]
        B1, B2 = basis(b1, a), basis(b2, a - a)  # segment 2 in its own coordinate from the step
        D[2:4, 0:4], D[2:4, 4:8] = B1[0:2], -B2[0:2]
        D[4:6, 0:4], D[4:6, 4:8] = EI1 * B1[2:4], -EI2 * B2[2:4]
        D[6:8, 4:8] = basis(b2, L - a)[2:4]
        return np.linalg.det(D / np.abs(D).max(axis=1, keepdims=True))

    fm = [md.f_hz for md in m.natural_modes(m.parameters(vals)) if md.family == "bending-y"][0]
    grid = np.linspace(0.3 * fm, 1.7 * fm, 400)
    vals_ = [det(f) for f in grid]
    k = next(i for i in range(len(grid) - 1) if np.sign(vals_[i]) != np.sign(vals_[i + 1]))
    f_exact = brentq(det, grid[k], grid[k + 1], xtol=1e-12)
    assert abs(fm / f_exact - 1) < 1e-4, (fm, f_exact)


@pytest.mark.slow
@pytest.mark.parametrize("case", ["paper-fixed", "paper-moving"])
def test_ritz_and_fem_agree_on_the_paper_cases(models, fem_models, case):
    """ritz n = 8 and fem N = 16, F_B = 0.05 N: Fz within 0.5 % of the peak |Fz| (RMS over [1.01, 3] s)."""
    c = ng.cases.builtin(case).with_params(F_B=F)
    r = models(8).simulate(c)
    f = fem_models(16).simulate(c)
    np.testing.assert_allclose(r.t, f.t)
    sel = r.t >= 1.01
    rms = np.sqrt(np.mean((r.F[sel, 2] - f.F[sel, 2]) ** 2))
    assert rms < 5e-3 * np.max(np.abs(r.F[:, 2])), rms / np.max(np.abs(r.F[:, 2]))


def test_fem_spec_errors():
    with pytest.raises(ng.SpecError, match="out of range"):
        ng.ModelSpec(basis="fem", elements=0)
    with pytest.raises(ng.SpecError, match="add up"):
        ng.ModelSpec(basis="fem", elements=4, segments=(1, 2))
    with pytest.raises(ng.SpecError, match="basis 'fem'"):
        ng.ModelSpec(basis="ritz", modes=4, elements=8)
    with pytest.raises(ng.SpecError, match="already taken"):
        ng.ModelSpec(basis="fem", elements=2, extra_params=(ng.Parameter("Do_1", "m", 1.0, ""),))


@pytest.mark.slow
def test_segment_parameters_are_checked(stepped):
    with pytest.raises(ng.ParameterError, match="segment 1"):
        stepped.parameters(Do_1=0.3e-3, Di_1=0.4e-3)
    with pytest.raises(ng.ParameterError, match="leaves no last segment"):
        stepped.parameters(len_1=0.25)
