"""Moving base: reactions of a uniformly accelerating needle, energy and power balance."""

import numpy as np
import pytest

import needlegen as ng

from .conftest import section_props


@pytest.mark.parametrize("axis", [0, 2])
def test_uniformly_accelerating_base_mean_reaction_is_total_mass_times_acceleration(basis_model, axis):
    model4 = basis_model
    a = 3.0  # m/s^2
    pos = ["0", "0", "0"]
    pos[axis] = f"0.5*{a}*t**2"
    case = ng.Case(name="accelerating", position=tuple(pos), t_end=3.0, dt=1e-4, params={"F_B": 0.0, "m_h": 0.002})
    res = model4.simulate(case)
    pd = model4.params.as_dict(model4.parameters(case.params))
    rhoA, _ = section_props(pd)
    mass = rhoA * pd["L"] + pd["m_h"]
    late = res.t >= 2.0
    mean = res.F[late].mean(axis=0)
    expected = np.zeros(3)
    expected[axis] = mass * a
    np.testing.assert_allclose(mean, expected, rtol=1e-3, atol=1e-6 * mass * a)
    if axis == 0 and model4.basis == "ritz":  # no axial flexibility: exactly rigid
        np.testing.assert_allclose(res.F[:, 0], mass * a, rtol=1e-12)


def _energy(model, res, case, p):
    B = case.trajectory().kinematics(res.t)
    return np.array([sum(model.energy(q, qd, b, p)) for q, qd, b in zip(res.q, res.qd, B)]), B


def _deflected(m):
    """A static deflection in both planes (tip force 0.05 N along z_f and 0.03 N along y_F)."""
    return m.static_deflection(p=m.parameters(F_B=0.05, t_B=0.0), t=1.0, u=(0.0, 0.03, 0.0))


def _first_modes(m):
    """The first bending mode in each plane, 1 mm and 0.5 mm at the tip: only resolved frequencies.

    A static deflection of the element model holds some of every mode up to 10^5 Hz, where no
    practical step is in the asymptotic range of the scheme's dissipation."""
    from scipy.linalg import eigh

    M, _, K = m.elastic_matrices()
    _, X = eigh(K, M, subset_by_index=[0, 1])
    q = np.zeros(m.nf)
    for x, target in zip(X.T, (1e-3, 5e-4)):
        tip = m.tip(x)
        k = int(np.argmax(np.abs(tip)))
        q += x * target / tip[k]
    return q


@pytest.mark.parametrize("integrator,dt", [("generalised-alpha", 1e-4), ("exponential", 1e-3)])
def test_undamped_fixed_base_energy_is_conserved(basis_model, integrator, dt):
    """By the trapezoidal member of generalised-alpha (rho_inf = 1), and by the exponential step
    (the exact flow of the linear equations) at one step per millisecond."""
    m = basis_model
    p = m.parameters(mu=0.0, kappa=0.0, F_B=0.0)
    q0 = _deflected(m)
    case = ng.Case(
        name="free", t_end=1.0, dt=dt, output_dt=1e-3, rho_inf=1.0, params={"mu": 0.0, "kappa": 0.0, "F_B": 0.0}
    )
    res = m.simulate(case, q0=q0, integrator=integrator)
    assert res.info["method"] == integrator
    E, _ = _energy(m, res, case, p)
    # the exponential step's only error is the round-off of e^{A h} (about 1e-13 a step for the
    # elements' kHz modes, accumulated over 1000 steps)
    assert np.max(np.abs(E / E[0] - 1)) < (1e-10 if integrator == "generalised-alpha" else 1e-9)


def test_numerical_dissipation_vanishes_at_the_scheme_order(basis_model):
    """rho_inf < 1 dissipates; the energy error over a fixed time falls at least as h^2."""
    m = basis_model
    p = m.parameters(mu=0.0, kappa=0.0, F_B=0.0)
    q0 = _first_modes(m)
    errs = []
    for dt in (1e-4, 5e-5, 2.5e-5):
        case = ng.Case(
            name="free", t_end=0.5, dt=dt, output_dt=1e-3, rho_inf=0.8, params={"mu": 0.0, "kappa": 0.0, "F_B": 0.0}
        )
        res = m.simulate(case, q0=q0, integrator="generalised-alpha")
        E, _ = _energy(m, res, case, p)
        errs.append(abs(E[-1] / E[0] - 1))
    orders = np.log2(np.array(errs[:-1]) / np.array(errs[1:]))
    assert errs[0] > 1e-8  # the scheme does dissipate
    assert np.all(orders > 2.0), orders


def test_power_balance_with_a_moving_rotating_base(basis_model):
    """Undamped, unloaded: the work done by the base reaction equals the change of T + V."""
    mismatch = power_mismatch(basis_model)
    assert mismatch[-1] < 1e-3
    assert mismatch[0] / mismatch[1] > 3.0  # second order in the step


def power_mismatch(m) -> list[float]:
    """max |work of the reaction - change of T + V| / max |change of T + V| at dt = 1e-4 and 5e-5 s:
    undamped, unloaded, a hub with mass, a base moving and turning about all three axes."""
    params = {"mu": 0.0, "kappa": 0.0, "F_B": 0.0, "m_h": 0.001, "Jh_x": 1e-7, "Jh_t": 2e-7}
    p = m.parameters(params)
    mismatch = []
    for dt in (1e-4, 5e-5):
        case = ng.Case(
            name="moving",
            t_end=0.5,
            dt=dt,
            output_dt=dt,
            rho_inf=1.0,
            params=params,
            position=("0.01*sin(3*t)", "0.02*(1 - cos(5*t))", "0.05*sin(2*pi*2*t)"),
            euler_zyx=("0.3*sin(2*pi*t)", "0.2*sin(3*t)", "0.1*t"),
        )
        res = m.simulate(case, integrator="generalised-alpha")
        E, B = _energy(m, res, case, p)
        A = B[:, 3:12].reshape(-1, 3, 3)
        omega_F = np.einsum("nij,nj->ni", A, B[:, 15:18])
        power = np.sum(res.F * B[:, 12:15], axis=1) + np.sum(res.M * omega_F, axis=1)
        work = np.concatenate([[0.0], np.cumsum(0.5 * (power[1:] + power[:-1]) * np.diff(res.t))])
        mismatch.append(np.max(np.abs(work - (E - E[0]))) / np.max(np.abs(E - E[0])))
    return mismatch
