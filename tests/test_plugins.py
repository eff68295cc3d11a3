"""The plugin architecture: a third shaft defined in the test suite goes through the whole pipeline."""

from __future__ import annotations

import contextlib
import io

import numpy as np
import pytest

import needlegen as ng
from needlegen.cli import build_parser, main
from needlegen.shafts import SHAFTS

from .conftest import euler_bernoulli_hz, section_props
from .polynomial_shaft import Polynomial


@pytest.fixture(scope="module")
def poly(tmp_path_factory):
    """The polynomial shaft registered (one line), its 2+2 model generated and compiled."""
    ng.register_shaft(Polynomial)
    root = tmp_path_factory.mktemp("poly-models")
    try:
        yield root, ng.load(basis="poly", terms=2, root=root)
    finally:
        SHAFTS.pop("poly", None)


def test_third_basis_generates_compiles_and_matches_beam_theory(poly):
    _, model = poly
    assert model.model_id == "poly-t02" and model.nf == 4
    assert model.layout["q"][0] == "y (x/L)^2 [m]"
    p = model.params.defaults()
    rhoA, EI = section_props(p)
    F = 0.05
    q = model.static_deflection(u=(0.0, 0.0, F))
    tip = model.tip(q)
    # xi^2 and xi^3 span the exact cubic: the tip deflection is exact
    assert tip[2] == pytest.approx(F * p["L"] ** 3 / (3 * EI), rel=1e-10)
    assert abs(tip[1]) < 1e-15
    # Rayleigh-Ritz: the first frequency is an upper bound, 2 terms within 0.5 %
    f = model.natural_frequencies()
    f_eb = euler_bernoulli_hz(p, 1)[0]
    assert f[0] > f_eb and f[0] / f_eb - 1 < 5e-3
    assert [m.family for m in model.natural_modes()[:2]] == ["bending-y", "bending-z"]


def test_third_basis_simulates_the_paper_case(poly):
    _, model = poly
    res = model.simulate(ng.cases.paper_fixed(F_B=0.05))
    # 2 s after the step, damped (mu = 5 /s): the base holds the load
    assert res.F[-1, 2] == pytest.approx(-0.05, rel=2e-2)
    assert res.M[-1, 1] == pytest.approx(0.05 * 0.2, rel=2e-2)


def test_third_basis_is_in_the_cli_without_editing_it(poly, tmp_path):
    root, _ = poly
    helps = build_parser()._subparsers._group_actions[0].choices["simulate"].format_help()  # type: ignore[union-attr]
    assert "poly" in helps and "--terms" in helps
    out = tmp_path / "out"
    with contextlib.redirect_stdout(io.StringIO()):
        code = main(
            ["simulate", "paper-fixed", "--basis", "poly", "--terms", "2", "--root", str(root)]
            + ["--set", "F_B=0.05", "--t-end", "1.5", "--out", str(out), "--no-plot"]
        )
    assert code == 0
    data = np.loadtxt(out / "paper-fixed.csv", delimiter=",", skiprows=1)
    assert data.shape[1] == 10 + 4
    with contextlib.redirect_stdout(io.StringIO()) as buf:
        assert main(["modes", "--basis", "poly", "--root", str(root), "--json"]) == 0
    assert '"bending-y"' in buf.getvalue()


def test_options_of_another_basis_are_refused(poly):
    with pytest.raises(ng.SpecError, match="not an option of basis 'poly'.*belongs to basis 'fem'"):
        ng.ModelSpec(basis="poly", elements=4)
    with pytest.raises(ng.SpecError, match="terms = 9 is out of range"):
        ng.ModelSpec(basis="poly", terms=9)
    with contextlib.redirect_stderr(io.StringIO()) as err:
        assert main(["generate", "--basis", "poly", "--modes", "2", "--no-compile"]) == 2
    assert "--modes is an option of --basis ritz" in err.getvalue()


@pytest.mark.slow
def test_third_basis_in_the_benchmark_without_editing_it(poly):
    from needlegen.bench import run_shaft_benchmark

    rows, text = run_shaft_benchmark(shafts=[Polynomial(terms=2)], steps=200)
    assert rows[0]["model"] == "poly-t02" and "poly-t02" in text
    assert 0 < rows[0]["f1_bending_rel_err"] < 5e-3


def test_spec_replace_copy_and_pickle():
    import copy
    import pickle

    a, b = ng.PointLoad(("0", "0", "1")), ng.PointLoad(("0", "1", "0"))
    spec = ng.ModelSpec(basis="fem", elements=6, segments=(2, 4), tip_loads=(a,))
    assert spec.replace(tip_loads=(b,)).tip_loads == (b,)  # replaces, does not add
    assert spec.replace(tip_loads=()).model_id == ng.ModelSpec(basis="fem", elements=6, segments=(2, 4)).model_id
    assert spec.replace(elements=4, segments=()).shaft == ng.BeamElements(elements=4)
    assert pickle.loads(pickle.dumps(spec)) == spec and copy.deepcopy(spec) == spec
    assert pickle.loads(pickle.dumps(spec.shaft)) == spec.shaft


def test_matrix_inputs_of_the_wrong_orientation_are_refused(models_root):
    m = ng.load(modes=1)
    f = m.new_cfunction("batch")
    n = f.shapes_in[f.in_names.index("b1")][1]
    with pytest.raises(ValueError, match="24 x"):
        f.set_matrix("b1", np.tile(ng.identity_base(), (n, 1)))  # (n, 24) where (24, n) is expected
    f.set("b1", np.tile(ng.identity_base(), (n, 1)))  # one row per step: the per-step form
