"""Compiled-in load formulas from a case file: a tissue spring at the tip, distributed loads in f and F."""

import numpy as np
import pytest

import needlegen as ng
from needlegen.runtime import identity_base

from .conftest import section_props

CASE = """
name = "tissue"
description = "tip spring and damper (tissue), a triangular load in f and a uniform load in F"
[time]
t_end = 1.0
dt = 1e-4
[params]
F_B = 0.05
t_B = 0.1
[[loads.tip]]
frame = "f"
force = ["0", "-k_t*uy", "-k_t*uz - c_t*duz - k3*uz**3"]
[[loads.distributed]]
frame = "f"
force = ["0", "0", "p_tri*x/L"]
[[loads.distributed]]
frame = "F"
force = ["0", "0", "-q_F"]
[loads.params.k_t]
value = 0.0
unit = "N/m"
doc = "tissue stiffness at the tip"
[loads.params.c_t]
value = 0.0
unit = "N s/m"
doc = "tissue damping at the tip"
[loads.params.k3]
value = 0.0
unit = "N/m^3"
doc = "cubic tissue stiffness"
[loads.params.p_tri]
value = 0.0
unit = "N/m"
doc = "triangular load intensity at the tip"
[loads.params.q_F]
value = 0.0
unit = "N/m"
doc = "uniform load, -z in F"
"""


@pytest.fixture(scope="module")
def tissue(tmp_path_factory):
    path = tmp_path_factory.mktemp("case") / "tissue.toml"
    path.write_text(CASE)
    case = ng.load_case(path)
    root = tmp_path_factory.mktemp("models")
    model = ng.load_for_case(case, modes=4, root=root)
    return case, model


def test_custom_model_has_its_own_id_and_parameters(tissue, model4):
    case, m = tissue
    assert m.model_id.startswith("ritz-n04-") and m.model_id != model4.model_id
    assert m.param_names[: len(model4.param_names)] == model4.param_names
    assert m.param_names[-5:] == ("k_t", "c_t", "k3", "p_tri", "q_F")
    assert m.layout["linear"] is False and m.layout["newton_iterations"] == 4
    with pytest.raises(ng.CaseError, match="needs a model with its own loads"):
        model4.simulate(case)


def test_tip_spring_stiffens_the_needle_as_springs_in_series(tissue):
    case, m = tissue
    F = 0.05
    q_free = m.static_deflection(t=1.0, p=m.parameters(case.params))
    c = m.tip(q_free)[2] / F  # compliance of the n-mode model at the tip
    k = 5.0
    q = m.static_deflection(t=1.0, p=m.parameters(case.params, k_t=k))
    np.testing.assert_allclose(m.tip(q)[2], F * c / (1 + k * c), rtol=1e-10)


def test_triangular_distributed_load_in_f(tissue):
    """w(x) = w0 x / L: tip deflection 11 w0 L^4 / (120 E I), base force -w0 L / 2."""
    case, m = tissue
    p = m.parameters(case.params, F_B=0.0, p_tri=0.2)
    pd = m.params.as_dict(p)
    _, EI = section_props(pd)
    q = m.static_deflection(p=p)
    np.testing.assert_allclose(m.tip(q)[2], 11 * 0.2 * pd["L"] ** 4 / (120 * EI), rtol=1e-3)
    z = np.zeros(m.nf)
    Fr, Mr = m.reaction(0.0, q, z, z, identity_base(), p)
    np.testing.assert_allclose(Fr[2], -0.2 * pd["L"] / 2, rtol=1e-10)
    np.testing.assert_allclose(Mr[1], 0.2 * pd["L"] / 2 * 2 * pd["L"] / 3, rtol=1e-10)


def test_uniform_load_in_F_equals_builtin_gravity_on_a_rotated_base(tissue):
    case, m = tissue
    pd0 = m.params.defaults()
    rhoA, _ = section_props(pd0)
    A = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]) @ np.array(
        [[1.0, 0.0, 0.0], [0.0, np.cos(0.4), -np.sin(0.4)], [0.0, np.sin(0.4), np.cos(0.4)]]
    )
    b = identity_base()
    b[3:12] = A.ravel()
    qa = m.static_deflection(b=b, p=m.parameters(F_B=0.0, q_F=rhoA * 9.81))
    qb = m.static_deflection(b=b, p=m.parameters(F_B=0.0, g_z=-9.81))
    np.testing.assert_allclose(qa, qb, rtol=1e-10, atol=1e-16)


def test_nonlinear_tissue_case_matches_the_reference(tissue):
    case, m = tissue
    params = {"k_t": 2.0, "c_t": 0.01, "k3": 2e4}
    res = m.simulate(case, params=params)
    ref = m.simulate_reference(case, params=params)
    assert res.info["max_residual"] < 1e-8
    err = np.max(np.abs(res.tip[:, 2] - ref.tip[:, 2])) / np.max(np.abs(ref.tip[:, 2]))
    assert err < 1e-3


@pytest.mark.slow
def test_generated_qr_solver_equals_the_symbolic_solve(tissue, tmp_path):
    """Dense Newton matrices may use the generated sparse-QR routine: same steps to round-off."""

    case, m = tissue
    assert m.layout["linear_solver"] == "symbolic"  # n = 4: small enough to expand
    m_qr = ng.load_spec(m.spec.replace(linear_solver="qr"), root=tmp_path)
    assert m_qr.layout["linear_solver"] == "qr"
    params = {"k_t": 2.0, "c_t": 0.01, "k3": 2e4}
    a = m.simulate(case, params=params, t_end=0.3)
    b = m_qr.simulate(case, params=params, t_end=0.3)
    np.testing.assert_allclose(b.F, a.F, rtol=0, atol=1e-12 * np.abs(a.F).max())
    np.testing.assert_allclose(b.q, a.q, rtol=0, atol=1e-12 * np.abs(a.q).max())


def test_values_and_docs_of_load_parameters_do_not_change_the_model(tissue, tmp_path):
    case, m = tissue
    edited = CASE.replace(
        'value = 0.0\nunit = "N/m"\ndoc = "tissue stiffness at the tip"', 'value = 5.0\nunit = "N/m"\ndoc = "stiffer"'
    )
    assert edited != CASE
    path = tmp_path / "tissue.toml"
    path.write_text(edited)
    case2 = ng.load_case(path)
    spec, spec2 = case.model_spec("ritz", modes=4), case2.model_spec("ritz", modes=4)
    assert spec2.model_id == spec.model_id == m.model_id and spec2 == spec
    assert "5.0" not in (m.path / "metadata.json").read_text().split('"k_t"')[1][:80]
    m2 = ng.load_for_case(case2, modes=4, root=m.path.parent)
    assert m2.path == m.path  # reused, not regenerated
    assert m2.parameters()[m2.params.index["k_t"]] == 5.0 and m2.params.params[m2.params.index["k_t"]].doc == "stiffer"
    # the run uses the values its case declares, whichever case generated the model
    short = dict(t_end=0.2, output_dt=1e-3)
    r1, r2 = m.simulate(case, **short), m.simulate(case2, **short)
    r2b = m.simulate(case, params={"k_t": 5.0}, **short)
    assert not np.allclose(r1.column("tip_z"), r2.column("tip_z"))
    np.testing.assert_array_equal(r2.column("tip_z"), r2b.column("tip_z"))
    # a model whose declared parameter has no value asks for one
    bare = ng.Model(m.path)
    with pytest.raises(ng.ParameterError, match="k_t.*no value"):
        bare.parameters()
