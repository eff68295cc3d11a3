"""The examples run, and the tissue example obeys springs in series in its quasi-static regime."""

import importlib.util
from pathlib import Path

import numpy as np

import needlegen as ng

from .conftest import section_props

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


def test_haptic_loop_example_runs():
    spec = importlib.util.spec_from_file_location("haptic_loop", EXAMPLES / "haptic_loop.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    felt = mod.main(duration=0.2)
    assert felt.shape == (200, 3) and np.all(np.isfinite(felt))


def test_tissue_example_is_springs_in_series(tmp_path):
    """Tissue k_t holds the tip while the hand moves R_y: F_y -> k_b k_t / (k_b + k_t) R_y, quasi-statically.

    The example wobbles at 3 Hz, where the shaft's own inertia (m R_y'' is 7 % of the spring force)
    and the tissue damping matter; at 0.5 Hz both are below 0.5 %.
    """
    from dataclasses import replace

    example = ng.load_case(EXAMPLES / "tissue.toml")
    model = ng.load_for_case(example, modes=4, root=tmp_path)
    assert np.all(np.isfinite(model.simulate(example).F))
    case = replace(example, position=("0.02*t", "0.002*sin(2*pi*0.5*t)", "0"), t_end=4.0)
    res = model.simulate(case)
    pd = model.params.as_dict(model.parameters(case.params))
    _, EI = section_props(pd)
    k_b = 3 * EI / pd["L"] ** 3
    k_t = pd["k_t"]
    late = res.t >= 1.0
    R_y = 0.002 * np.sin(2 * np.pi * 0.5 * res.t[late])
    # base on shaft: the tissue pulls the tip back, the base pushes the shaft towards +R_y
    expected = k_b * k_t / (k_b + k_t) * R_y
    amp = np.abs(expected).max()
    assert np.max(np.abs(res.F[late, 1] - expected)) < 0.01 * amp
    assert np.max(np.abs(res.F[:, 2])) < 1e-15


def test_axial_load_example_is_the_beam_column_deflection(tmp_path):
    """A cantilever under a compressive tip load P and a transverse tip load Q deflects by
    delta = Q (tan(kL) - kL) / (P k), k = sqrt(P / EI) (Timoshenko and Gere, *Theory of Elastic
    Stability*, 2nd ed., sec. 1.11): the stiffened example's static solution and its damped run
    at t_end; about five times the linear deflection Q L^3 / 3 EI at P = 0.81 P_cr."""
    from needlegen.simulation.equilibrium import buckling, equilibrium

    case = ng.load_case(EXAMPLES / "axial_load.toml")
    assert case.stiffening is True
    model = ng.load_for_case(case, modes=4, root=tmp_path)
    pd = model.params.as_dict(model.parameters(case.params))
    _, EI = section_props(pd)
    L, P, Q = pd["L"], pd["P"], 0.02
    k = np.sqrt(P / EI)
    delta = Q * (np.tan(k * L) - k * L) / (P * k)
    eq = equilibrium(model, case)
    # near buckling the 4-mode basis's 0.09 % too high P_cr is amplified by P / (P_cr - P) = 4.4
    assert abs(eq.tip[2] / delta - 1) < 6e-3, (eq.tip[2], delta)
    assert eq.tip[2] > 4.5 * Q * L**3 / (3 * EI)
    res = model.simulate(case)
    assert abs(res.tip[-1, 2] / delta - 1) < 6e-3
    assert abs(buckling(model, case).load_factor * P / (np.pi**2 * EI / (4 * L**2)) - 1) < 2e-3
