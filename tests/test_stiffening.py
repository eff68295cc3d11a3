"""Geometric stiffening: beam-column frequencies, buckling, rotating clamps, Kane's spin-up, energy.

References computed here, independently of needlegen's derivation: the exact transcendental
equation of the clamped-free beam-column, Euler's and Greenhill's buckling loads, a Rayleigh-Ritz
solution with a polynomial basis and the centrifugal geometric stiffness, and the element shaft
as a second formulation where no closed form exists.
"""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest
from scipy.linalg import eigh
from scipy.optimize import brentq

import needlegen as ng
from needlegen.simulation.cases import parse_case_text
from needlegen.simulation.equilibrium import buckling, equilibrium, tangent_modes

from .conftest import base_vector, section_props
from .test_base_motion import _energy, power_mismatch

SIZE = {"ritz": "modes", "fem": "elements"}
_CACHE: dict = {}


def stiff(basis: str = "ritz", n: int = 4, stiffening: bool = True) -> ng.Model:
    key = (basis, n, stiffening)
    if key not in _CACHE:
        _CACHE[key] = ng.load(basis=basis, stiffening=stiffening, **{SIZE[basis]: n})
    return _CACHE[key]


def _props(m):
    pd = m.params.as_dict(m.parameters())
    rhoA, EI = section_props(pd)
    return pd, rhoA, EI, pd["L"]


def beam_column_hz(P: float, EI: float, rhoA: float, L: float, near: float) -> float:
    """The frequency [Hz] of the clamped-free beam-column EI w'''' + P w'' + rhoA w_tt = 0 (P > 0
    compression, a dead load along the undeformed axis) nearest ``near``: the root of the 4 x 4
    determinant of w = C1 cosh(l1 x) + C2 sinh(l1 x) + C3 cos(l2 x) + C4 sin(l2 x) with
    w(0) = w'(0) = 0, w''(L) = 0, EI w'''(L) + P w'(L) = 0 (Timoshenko and Gere, *Theory of
    Elastic Stability*, 2nd ed., sec. 2.1; Bokaian, J. Sound Vib. 126(1), 1988)."""

    def det(f):
        w = 2 * np.pi * f
        a = P / (2 * EI)
        r = np.sqrt(a * a + rhoA * w * w / EI)
        l1, l2 = np.sqrt(r - a), np.sqrt(r + a)
        ch, sh, c, s = np.cosh(l1 * L), np.sinh(l1 * L), np.cos(l2 * L), np.sin(l2 * L)
        A = np.array(
            [
                [1, 0, 1, 0],
                [0, l1, 0, l2],
                [l1**2 * ch, l1**2 * sh, -(l2**2) * c, -(l2**2) * s],
                [
                    (EI * l1**3 + P * l1) * sh,
                    (EI * l1**3 + P * l1) * ch,
                    (EI * l2**3 - P * l2) * s,
                    (P * l2 - EI * l2**3) * c,
                ],
            ]
        )
        return np.linalg.det(A)

    fs = np.linspace(0.7 * near, 1.3 * near, 400)
    d = np.array([det(f) for f in fs])
    roots = [brentq(det, fs[i], fs[i + 1]) for i in range(fs.size - 1) if np.sign(d[i]) != np.sign(d[i + 1])]
    return min(roots, key=lambda f: abs(f - near))


def _axial_modes(m, P: float, b=None):
    """The z-bending frequencies [Hz] under a dead tip load -P along x_f (the runtime input u)."""
    b = base_vector() if b is None else b
    p = m.parameters(F_B=0.0)
    eq = m.static_deflection(0.0, b, p, np.array([-P, 0.0, 0.0]))
    nf = m.nf
    z = np.zeros(nf)
    K = np.asarray(m.evaluate("residual_jac_q", t=0.0, q=eq, qd=z, qdd=z, b=b, p=p, u=[-P, 0, 0])["dr_dq"])
    M = np.asarray(m.evaluate("residual_jac_qdd", t=0.0, q=eq, qd=z, qdd=z, b=b, p=p, u=[-P, 0, 0])["dr_dqdd"])
    sel = np.array(m.layout["families"]) == "bending-z"
    w2 = eigh(K[np.ix_(sel, sel)], M[np.ix_(sel, sel)], eigvals_only=True)
    return np.sqrt(np.maximum(w2, 0.0)) / (2 * np.pi)


# ---------------------------------------------------------------------------------------- spec
def test_stiffening_is_part_of_the_structure():
    lin, st = ng.ModelSpec(modes=4), ng.ModelSpec(modes=4, stiffening=True)
    assert lin.model_id == "ritz-n04" and st.model_id == "ritz-n04-stiff"
    assert "stiffening" not in lin.to_json()  # the model ids of linear specs do not change
    assert ng.ModelSpec.from_json(st.to_json()) == st and st != lin
    assert st.structure_key() != lin.structure_key()
    with pytest.raises(ng.SpecError, match="stiffening must be True or False"):
        ng.ModelSpec(modes=4, stiffening="yes")


def test_case_files_ask_for_stiffening_and_are_checked(tmp_path):
    text = 'name = "c"\n[model]\nstiffening = true\n'
    case = parse_case_text(text)
    assert case.stiffening is True
    assert "stiffening = true" in ng.case_to_toml(case)
    with pytest.raises(ng.CaseError, match="asks for stiffening = true"):
        stiff("ritz", 4, stiffening=False).simulate(case)
    with pytest.raises(ng.CaseError, match="stiffening must be true or false"):
        parse_case_text('name = "c"\n[model]\nstiffening = 1\n')
    assert parse_case_text('name = "c"\n').stiffening is None  # either model


# --------------------------------------------------------------------- beam-column and buckling
@pytest.mark.parametrize("basis, tol", [("ritz", 4e-3), ("fem", 2e-4)])
@pytest.mark.parametrize("frac", [0.5, 0.9, -0.5, -0.9])
def test_beam_column_frequencies_match_the_transcendental_equation(basis, tol, frac):
    """Compressive (frac > 0) and tensile tip loads at 0.5 and 0.9 of pi^2 EI / 4 L^2."""
    m = stiff(basis, 4)
    _, rhoA, EI, L = _props(m)
    P = frac * np.pi**2 * EI / (4 * L**2)
    f = _axial_modes(m, P)
    f0 = _axial_modes(m, 0.0)
    exact = beam_column_hz(P, EI, rhoA, L, f[0])
    assert abs(f[0] / exact - 1) < tol, (f[0], exact)
    if frac == 0.9:  # the drop the issue measured: 67 %
        assert 0.32 < f[0] / f0[0] < 0.34
    # the second mode as well (resolved by both shafts at this size)
    exact2 = beam_column_hz(P, EI, rhoA, L, f[1])
    assert abs(f[1] / exact2 - 1) < 2e-3


@pytest.mark.slow
@pytest.mark.parametrize("basis, sizes", [("ritz", (2, 4, 8)), ("fem", (2, 4, 8))])
def test_beam_column_frequency_converges_with_modes_and_elements(basis, sizes):
    errs = []
    for n in sizes:
        m = stiff(basis, n)
        _, rhoA, EI, L = _props(m)
        P = 0.9 * np.pi**2 * EI / (4 * L**2)
        f = _axial_modes(m, P)[0]
        errs.append(abs(f / beam_column_hz(P, EI, rhoA, L, f) - 1))
    assert errs[0] > errs[1] > errs[2], errs
    if basis == "fem":  # cubic Hermite elements: the frequency error falls as h^4
        assert np.log2(errs[1] / errs[2]) > 3.5, errs


def _euler_case(P_over_Pcr: float) -> ng.Case:
    return ng.Case(
        name="euler",
        t_end=1.0,
        dt=1e-3,
        params={"F_B": 0.0},
        tip_loads=(ng.PointLoad((f"-{P_over_Pcr}*pi**2*E*pi/64*(Do**4 - Di**4)/(4*L**2)", "0", "0"), "f"),),
        stiffening=True,
    )


@pytest.mark.parametrize("basis, tol", [("fem", 1e-3), ("ritz", 2e-3)])
def test_buckling_load_of_the_clamped_free_shaft(basis, tol):
    """Euler: P_cr = pi^2 EI / 4 L^2; the load factor of a tip load at 0.5 P_cr is 2 (elements
    within 0.1 %, 4 modes within 0.2 %)."""
    case = _euler_case(0.5)
    m = ng.load_for_case(case, basis=basis, **{SIZE[basis]: 4})
    res = buckling(m, case)
    assert res.mode_family in ("bending-y", "bending-z")
    assert abs(res.load_factor / 2.0 - 1) < tol, res.load_factor
    assert res.load_factor > 2.0  # Rayleigh-Ritz: from above
    assert res.reverse_factor is None  # a tensile load does not buckle it
    if basis == "fem":
        assert abs(res.load_factor / 2.0 - 1) < 1e-4


@pytest.mark.slow
def test_buckling_load_converges_with_modes():
    case = _euler_case(1.0)
    errs = [buckling(ng.load_for_case(case, modes=n), case).load_factor - 1.0 for n in (1, 2, 4, 8)]
    assert all(e > 0 for e in errs) and all(a > b for a, b in zip(errs, errs[1:])), errs
    assert errs[-1] < 2e-4, errs


def test_buckling_under_its_own_weight_matches_greenhill():
    """A column compressed by its weight (gravity along -x): q L^3 / EI = 7.837 at buckling
    (Greenhill 1881; Timoshenko and Gere sec. 2.10) - the distributed load through the
    foreshortening field and its invariants int rho A G dx, int rho A x G dx."""
    m = stiff("fem", 4)
    pd, rhoA, EI, L = _props(m)
    case = ng.Case(name="weight", t_end=1.0, params={"F_B": 0.0, "g_x": -1000.0}, stiffening=True)
    res = buckling(m, case)
    q_cr = res.load_factor * rhoA * 1000.0
    assert abs(q_cr * L**3 / EI / 7.8373 - 1) < 1e-3, q_cr * L**3 / EI


def test_linear_model_has_no_buckling():
    case = ng.Case(name="euler", t_end=1.0, params={"F_B": 0.0}, tip_loads=_euler_case(0.5).tip_loads)
    m = ng.load_for_case(case, modes=4)
    assert buckling(m, case).load_factor is None
    assert (
        abs(_axial_modes(stiff("ritz", 4, False), 1.0)[0] / _axial_modes(stiff("ritz", 4, False), 0.0)[0] - 1) < 1e-14
    )


# ------------------------------------------------------------------------------ rotating clamp
def _polynomial_ritz(rhoA, EI, L, n):
    """An independent Rayleigh-Ritz basis w = sum c_k xi^(k+1) (k = 1..n, NumPy, Gauss-Legendre):
    (M, K, K_g per Omega^2 from the centrifugal tension N = rho A Omega^2 (L^2 - x^2) / 2, and
    b = int rho A x psi_k dx)."""
    xg, wg = np.polynomial.legendre.leggauss(40)
    xi, w = 0.5 * (xg + 1), 0.5 * wg
    k = np.arange(2, n + 2)
    phi = xi[None, :] ** k[:, None]
    d1 = k[:, None] * xi[None, :] ** (k[:, None] - 1)
    d2 = k[:, None] * (k[:, None] - 1) * xi[None, :] ** (k[:, None] - 2)
    M = rhoA * L * (phi * w) @ phi.T
    K = EI / L**3 * (d2 * w) @ d2.T
    Kg = rhoA * L / 2 * (d1 * w * (1 - xi**2)) @ d1.T
    return M, K, Kg, rhoA * L**2 * (phi * w) @ xi


def _rr_rotating(rhoA, EI, L, Omega, n=8):
    """The polynomial Rayleigh-Ritz of a rotating clamp: flapwise K + K_g, chordwise
    K + K_g - Omega^2 M (the in-plane centrifugal softening). First frequencies [rad/s]."""
    M, K, Kg1, _ = _polynomial_ritz(rhoA, EI, L, n)
    Kg = Omega**2 * Kg1
    flap = np.sqrt(eigh(K + Kg, M, eigvals_only=True)[0])
    chord = np.sqrt(eigh(K + Kg - Omega**2 * M, M, eigvals_only=True)[0])
    return flap, chord


@pytest.mark.parametrize("basis", ["ritz", "fem"])
def test_rotating_clamp_frequencies_match_rayleigh_ritz_and_southwell(basis):
    """A base spinning about z_f at the first bending frequency: flapwise (z) and chordwise (y)."""
    m = stiff(basis, 4)
    pd, rhoA, EI, L = _props(m)
    w1 = 3.516015 * np.sqrt(EI / (rhoA * L**4))
    case = ng.Case(name="spin", t_end=1.0, params={"F_B": 0.0}, euler_zyx=(f"{w1}*t", "0", "0"))
    eq = equilibrium(m, case, t=0.5)
    modes = {(md.family, md.index): 2 * np.pi * md.f_hz for md in tangent_modes(m, eq)}
    flap, chord = _rr_rotating(rhoA, EI, L, w1)
    tol = 2e-4 if basis == "ritz" else 3e-4
    assert abs(modes[("bending-z", 1)] / flap - 1) < tol
    assert abs(modes[("bending-y", 1)] / chord - 1) < tol
    # Southwell: w^2 = w0^2 + K_s Omega^2 (flap), + (K_s - 1) Omega^2 (chord), K_s = 1.193 for the
    # first mode (Rayleigh's quotient with the non-rotating shape: an upper bound, within 0.5 %)
    assert 0 < 1.4810 * w1 / modes[("bending-z", 1)] - 1 < 5e-3
    assert 0 < 1.0924 * w1 / modes[("bending-y", 1)] - 1 < 1e-2
    # the linear model misses the stiffening: the flapwise frequency stays at w0
    lin = stiff(basis, 4, False)
    eq0 = equilibrium(lin, case, t=0.5)
    f_lin = {(md.family, md.index): 2 * np.pi * md.f_hz for md in tangent_modes(lin, eq0)}
    assert abs(f_lin[("bending-z", 1)] / w1 - 1) < 2e-4


# ------------------------------------------------------------------------------ Kane's spin-up
KANE = {  # Kane, Ryan and Banerjee (1987): L = 10 m, EI = 1.4e4 N m^2, rho A = 1.2 kg/m, EA = 2.8e7 N
    "L": 10.0,
    "Do": 0.06522766214534316,  # a tube with A = 4e-4 m^2, I = 2e-7 m^4 (A / I = 2000 m^-2)
    "Di": 0.061199281785434115,
    "E": 7e10,
    "rho": 3000.0,
    "nu": 0.3,
    "mu": 0.0,
    "kappa": 0.0,
    "F_B": 0.0,
}
KANE_THETA = "6/15*(min(t, 15)**2/2 + (15/(2*pi))**2*(cos(2*pi*min(t, 15)/15) - 1)) + 6*max(t - 15, 0)"


def _kane(m, t_end=20.0):
    case = ng.Case(name="kane", t_end=t_end, dt=1e-3, output_dt=0.01, params=KANE, euler_zyx=(KANE_THETA, "0", "0"))
    res = m.simulate(case)
    B = case.trajectory().kinematics(res.t)
    A = B[:, 3:12].reshape(-1, 3, 3)
    return res.t, np.einsum("nji,nj->ni", A, res.tip)  # the tip's elastic displacement in f


def _kane_reference(t_out: np.ndarray, n: int = 4) -> np.ndarray:
    """Kane's spin-up by an independent Rayleigh-Ritz in the rotating frame: the chordwise deflection
    v = sum c_k xi^(k+1) of the inextensible beam, rho A (v_tt - Omega^2 v) - (N v_x)_x + EI v_xxxx
    = -rho A alpha x with the centrifugal tension N = rho A Omega^2 (L^2 - x^2) / 2 (the consistent
    first-order equation; Kane, Ryan and Banerjee 1987), integrated by DOP853 at rtol 1e-9.
    Returns the tip deflection v(L, t) [m]."""
    from scipy.integrate import solve_ivp

    rhoA, EI = section_props(KANE)
    L, Ws, T = KANE["L"], 6.0, 15.0
    M, K, Kg, b = _polynomial_ritz(rhoA, EI, L, n)  # Kg per Omega^2
    Minv = np.linalg.inv(M)

    def rates(t):
        if t >= T:
            return Ws, 0.0
        return Ws / T * (t - T / (2 * np.pi) * np.sin(2 * np.pi * t / T)), Ws / T * (1 - np.cos(2 * np.pi * t / T))

    def rhs(t, y):
        Om, al = rates(t)
        c, cd = y[:n], y[n:]
        return np.concatenate([cd, Minv @ (-(K + Om**2 * (Kg - M)) @ c - al * b)])

    # four polynomials: the first modes converged to 1e-4 (five differ by 8.7e-5 of the peak)
    sol = solve_ivp(rhs, (0.0, t_out[-1]), np.zeros(2 * n), method="DOP853", rtol=1e-9, atol=1e-12, t_eval=t_out)
    return sol.y[:n].sum(axis=0)


def test_kane_spin_up_matches_an_independent_reference_and_the_linear_model_diverges():
    s = section_props(KANE)
    assert abs(s[0] - 1.2) < 1e-9 and abs(s[1] - 1.4e4) < 1e-6  # rho A, EI of Kane's beam
    t, tip = _kane(stiff("ritz", 4))
    ref = _kane_reference(t)
    peak = np.max(np.abs(ref))
    assert 0.5 < peak < 0.65  # 0.574 m at 6.8 s
    assert np.max(np.abs(tip[:, 1] - ref)) < 2e-3 * peak  # measured 2.9e-4
    late = t > 16.0  # after the spin-up, at 6 rad/s: a small steady deflection about the spin
    assert np.max(np.abs(tip[late, 1])) < 0.05
    with pytest.raises(ng.DivergenceError):
        _kane(stiff("ritz", 4, False))


@pytest.mark.slow
def test_kane_spin_up_converges_with_modes_and_agrees_with_elements():
    t, y2 = _kane(stiff("ritz", 2))
    _, y4 = _kane(stiff("ritz", 4))
    _, y6 = _kane(stiff("ritz", 6))
    _, ye = _kane(stiff("fem", 8))
    peak = np.max(np.abs(y6[:, 1]))
    e2, e4 = np.max(np.abs(y2[:, 1] - y6[:, 1])) / peak, np.max(np.abs(y4[:, 1] - y6[:, 1])) / peak
    assert e4 < e2 and e4 < 2e-3, (e2, e4)  # measured 5.3e-3 and 2.5e-4
    assert np.max(np.abs(ye[:, 1] - y6[:, 1])) / peak < 2e-3  # measured 1.4e-4


# ----------------------------------------------------------------------- energy and power
@pytest.mark.parametrize("basis", ["ritz", "fem"])
def test_energy_is_conserved_under_a_compressive_weight(basis):
    """Fixed base, undamped, gravity along -x_f at 0.6 of the buckling weight: T + V (with the
    weight's potential through the foreshortening) is conserved by the exact exponential step."""
    m = stiff(basis, 4)
    params = {"mu": 0.0, "kappa": 0.0, "F_B": 0.0, "g_x": -2000.0}
    p = m.parameters(params)
    q0 = m.static_deflection(p=m.parameters(F_B=0.05, t_B=0.0), t=1.0, u=(0.0, 0.03, 0.0))
    case = ng.Case(name="free", t_end=1.0, dt=1e-3, params=params)
    res = m.simulate(case, q0=q0, integrator="exponential")
    E, _ = _energy(m, res, case, p)
    assert np.max(np.abs(E / E[0] - 1)) < 1e-9
    # and the weight does soften: the first frequency is below the unloaded one
    eq = equilibrium(m, case, t=0.5)
    assert tangent_modes(m, eq)[0].f_hz < 0.7 * m.natural_modes(p)[0].f_hz


@pytest.mark.parametrize("basis", ["ritz", "fem"])
def test_power_balance_with_a_moving_rotating_base_and_stiffening(basis):
    """Undamped, unloaded: the work of the base reaction equals the change of T + V, T with the
    foreshortening's kinetic energy; second order in the step."""
    mismatch = power_mismatch(stiff(basis, 4))
    assert mismatch[-1] < 1e-3
    assert mismatch[0] / mismatch[1] > 3.0


# ------------------------------------------------------------------ the paper's cases
@pytest.mark.parametrize("name", ["paper-fixed", "paper-moving"])
def test_paper_cases_at_a_small_load_stay_within_one_percent_of_the_linear_model(name):
    """At F_B = 0.05 N the first-order outputs (transverse force, moment, lateral tip) agree within
    1 %; the axial reaction and the tip's axial motion are the second-order foreshortening, which
    the linear model lacks (zero there), of the order (tip / L)^2."""
    case = ng.load_case(name).with_params(F_B=0.05)
    a = stiff("ritz", 4, False).simulate(case)
    b = stiff("ritz", 4).simulate(case)
    for x, y in ((a.F[:, 1:], b.F[:, 1:]), (a.M, b.M), (a.tip[:, 1:], b.tip[:, 1:])):
        assert np.max(np.abs(x - y)) < 1e-2 * np.max(np.abs(x))
    L = 0.2
    w = np.max(np.abs(a.tip[:, 2]))
    assert 0 < np.max(np.abs(b.tip[:, 0])) < (w / L) ** 2 * L
    assert np.max(np.abs(a.tip[:, 0])) == 0.0


def test_foreshortening_changes_the_axial_reaction_of_a_rocking_base():
    """A base yawing by 0.3 sin(2 pi t) rad under the paper's 0.5 N step (a tip deflection of 40 %
    of L): the axial reaction in f with stiffening agrees between the modal and element shafts (two
    discretisations) and is far from the linear model's, which has only the centrifugal part."""
    case = ng.Case(name="rock", t_end=2.0, dt=1e-4, params={"F_B": 0.5}, euler_zyx=("0.3*sin(2*pi*t)", "0", "0"))
    B = case.trajectory().kinematics(np.arange(2001) * 1e-3)
    A = B[:, 3:12].reshape(-1, 3, 3)

    def axial(m):
        return np.einsum("nji,nj->ni", A, m.simulate(case).F)[:, 0]

    lin, r4, fe = axial(stiff("ritz", 4, False)), axial(stiff("ritz", 4)), axial(stiff("fem", 4))
    peak = np.max(np.abs(r4))
    assert np.max(np.abs(r4 - fe)) < 5e-2 * peak
    assert np.max(np.abs(lin)) < 1e-2 * peak


# --------------------------------------------------------------------------- command line
def _cli(*args, check=True):
    r = subprocess.run([sys.executable, "-m", "needlegen.cli", *args], capture_output=True, text=True, timeout=300)
    if check:
        assert r.returncode == 0, r.stderr
    return r


def test_static_buckling_and_loaded_modes_commands(tmp_path):
    f = tmp_path / "euler.toml"
    f.write_text(ng.case_to_toml(_euler_case(0.5)))
    st = json.loads(_cli("static", str(f), "--json").stdout)
    m = stiff("ritz", 4)
    _, _, EI, L = _props(m)
    P = 0.5 * np.pi**2 * EI / (4 * L**2)
    assert abs(st["F_N"][0] - P) < 1e-9 * P and st["stiffening"] is True  # the base holds the load
    bk = json.loads(_cli("buckling", str(f), "--json").stdout)
    assert abs(bk["load_factor"] / 2 - 1) < 2e-3
    md = json.loads(_cli("modes", "--case", str(f), "--json").stdout)
    first = [r for r in md["modes"] if r["k"] == 1 and r["family"] == "bending-z"][0]
    _, rhoA, _, _ = _props(m)
    assert abs(first["f_hz"] / beam_column_hz(P, EI, rhoA, L, first["f_hz"]) - 1) < 4e-3
    assert first["f_hz"] < 0.8 * first["f_unloaded_hz"]
    # the flag contradicts the case's [model] table: one line, no traceback
    r = _cli("buckling", str(f), "--no-stiffening", check=False)
    assert r.returncode == 2 and "asks for stiffening = true" in r.stderr and "Traceback" not in r.stderr
    lin = _cli("buckling", "paper-fixed")
    assert "no geometric stiffening" in lin.stdout


# ---------------------------------------------------------------------------- sensitivities
def _loaded_case() -> ng.Case:
    """The paper's step (off the step grid) on a rocking base, with a compressive tip load at
    half the buckling load: stiffening in the equations, the foreshortening in the outputs."""
    case = ng.cases.paper_fixed(F_B=0.05, t_B=0.0504).with_time(name="loaded", t_end=0.12, dt=1e-3, output_dt=1e-3)
    return case.with_time(euler_zyx=("0", "0.3*sin(2*pi*t)", "0"), tip_loads=_euler_case(0.5).tip_loads)


@pytest.mark.parametrize("integrator", ["exponential", pytest.param("generalised-alpha", marks=pytest.mark.slow)])
def test_sensitivities_of_a_stiffened_model_equal_central_differences(integrator):
    case = _loaded_case()
    m = ng.load_for_case(case, modes=4, stiffening=True)
    wrt = ["E", "L", "F_B", "t_B", "q0[0]"] if integrator == "exponential" else ["E", "L", "F_B", "q0[0]"]
    res = m.simulate(case, sensitivities=wrt, integrator=integrator)
    for name in wrt:
        if "[" in name:
            h = 1e-6
            x = np.zeros(m.nf)
            x[0] = h
            up = m.simulate(case, integrator=integrator, q0=x)
            down = m.simulate(case, integrator=integrator, q0=-x)
        else:
            v = float(m.parameters(case.params)[m.params.index[name]])
            h = 1e-6 * abs(v)
            up = m.simulate(case, params={name: v + h}, integrator=integrator)
            down = m.simulate(case, params={name: v - h}, integrator=integrator)
        for c in ("Fz", "My", "Fx", "tip_x"):
            fd = (up.column(c) - down.column(c)) / (2 * h)
            scale = np.max(np.abs(fd))
            if scale < 1e-9 * np.max(np.abs(up.column(c))):  # no first-order effect (a y mode on Fz)
                assert np.max(np.abs(res.sens[c][name])) <= 1e-6 * np.max(np.abs(up.column(c))), (name, c)
                continue
            err = np.max(np.abs(res.sens[c][name] - fd)) / scale
            assert err < 1e-5, (name, c, err)


# ------------------------------------------------- the exponential step with stiffening inputs
def test_exponential_step_keeps_the_stiffening_of_a_tip_input():
    """A held axial tip input u (0.5 P_cr) with a small lateral one: the exponential Stepper settles
    at the stiffened static deflection (its linear part is taken at u0), as generalised-alpha does."""
    m = stiff("ritz", 4)
    _, _, EI, L = _props(m)
    u = np.array([-0.5 * np.pi**2 * EI / (4 * L**2), 0.0, 0.01])
    p = m.parameters(F_B=0.0)
    q_static = m.static_deflection(0.0, base_vector(), p, u)
    for integrator in ("exponential", "generalised-alpha"):
        st = m.stepper(p=p, dt=1e-3, u0=u, integrator=integrator)
        for _ in range(8000):  # 8 s: the transient decays as exp(-mu t / 2) = 2e-9
            st.step(u1=u)
        q = st.x[: m.nf]  # both schemes' states begin with q
        assert np.max(np.abs(q - q_static)) < 1e-6 * np.max(np.abs(q_static)), integrator
    assert np.max(np.abs(q_static)) > 1.9 * np.max(np.abs(m.static_deflection(0.0, base_vector(), p, [0, 0, 0.01])))


def test_exponential_step_follows_a_changing_axial_base_acceleration():
    """An axial base vibration at twice the first frequency (parametric excitation through -m_0 q
    a_fx): the exponential step at 1 ms agrees with generalised-alpha at 0.1 ms (the remainder
    carries the changing stiffness; before, it was skipped for a base that does not rotate)."""
    m = stiff("ritz", 4)
    f1 = m.natural_modes()[0].f_hz
    case = ng.Case(
        name="parametric",
        t_end=1.0,
        dt=1e-4,
        output_dt=1e-3,
        params={"F_B": 0.0, "mu": 0.0, "kappa": 0.0},
        position=(f"0.002*sin(2*pi*{2 * f1}*t)", "0", "0"),
    )
    q0 = np.zeros(m.nf)
    q0[m.nf // 2] = 1e-3  # the first z mode
    ga = m.simulate(case, q0=q0, integrator="generalised-alpha")
    ex = m.simulate(case.with_time(dt=1e-3), q0=q0, integrator="exponential")
    peak = np.max(np.abs(ga.tip[:, 2]))
    assert peak > 4 * np.max(np.abs(ga.tip[:3, 2]))  # the parametric resonance grows
    assert np.max(np.abs(ex.tip[:, 2] - ga.tip[:, 2])) < 2e-2 * peak


# ------------------------------------------------------------- static analysis: the edges
def test_static_reaction_moment_has_the_foreshortened_arm():
    """A transverse tip force F along z_f: M_y = F (L + tip_x) with tip_x = -1/2 q^T G(L) q the
    foreshortening (the second-order reaction; the linear model's arm is L)."""
    for basis in ("ritz", "fem"):
        m = stiff(basis, 4)
        eq = equilibrium(m, ng.load_case("paper-fixed"))
        F, L = 0.5, 0.2
        assert eq.tip[0] < -0.01  # 13 mm of foreshortening at 0.5 N
        assert abs(eq.M[1] / (F * (L + eq.tip[0])) - 1) < 1e-9


def test_static_beyond_buckling_is_refused_and_buckling_reports_it():
    case = _euler_case(1.5)
    m = ng.load_for_case(case, basis="fem", elements=4)
    with pytest.raises(ng.EquilibriumError, match="unstable"):
        equilibrium(m, case)
    assert abs(buckling(m, case).load_factor * 1.5 - 1) < 1e-4
    r = _cli("static", "paper-fixed", "--stiffening", "--time", "-1", check=False)
    assert r.returncode == 2 and "span [0, 3] s" in r.stderr and "Traceback" not in r.stderr


def test_element_shaft_statics_converge_at_the_rounding_floor():
    """The element tangent's condition number is 1e9 and more: Newton stops where its updates stop
    shrinking, with the cantilever's F L^3 / 3 EI."""
    m = stiff("fem", 8, False)
    pd, _, EI, L = _props(m)
    eq = equilibrium(m, ng.load_case("paper-fixed"))
    assert eq.iterations <= 4
    assert abs(eq.tip[2] / (0.5 * L**3 / (3 * EI)) - 1) < 1e-9


def test_loaded_modes_of_a_rolling_base_are_whirl_pairs():
    """A base rolling about x_f: the bending planes couple (gyroscopic); the tangent modes are
    "bending" pairs at f0 -+ Omega / 2 pi (the whirl of a round shaft seen from the rolling frame)."""
    m = stiff("ritz", 4)
    Om = 50.0
    case = ng.Case(name="roll", t_end=1.0, params={"F_B": 0.0}, euler_zyx=("0", "0", f"{Om}*t"))
    modes = tangent_modes(m, equilibrium(m, case, t=0.5, stable=False))
    assert {md.family for md in modes} == {"bending"} and len(modes) == m.nf
    f0 = m.natural_modes()[0].f_hz
    fs = sorted(md.f_hz for md in modes)[:2]
    np.testing.assert_allclose(fs, [f0 - Om / (2 * np.pi), f0 + Om / (2 * np.pi)], rtol=1e-6)
    out = json.loads(_cli("modes", "--case", _write_case(case), "--stiffening", "--json").stdout)
    assert all(np.isfinite(r["f_unloaded_hz"]) for r in out["modes"])


def _write_case(case) -> str:
    import tempfile

    f = tempfile.NamedTemporaryFile("w", suffix=".toml", delete=False)
    f.write(ng.case_to_toml(case))
    f.close()
    return f.name
