"""The exponential step (runtime/exponential.py): exact for a base that does not rotate, the
rotation's share (and forcing in time) by a second-order exponential Runge-Kutta remainder.

Exactness against the closed-form modal solution of M qdd + C qd + K q = f (Rayleigh damping
decouples the modes) for a tip step whose time falls between steps and for a constant base
acceleration; independence of the step (12+12 modes and 8 elements at dt = 1 ms); second order
of the first-order hold for a smoothly moving base, and of the remainder for a rocking base and
for a load that depends on time, against the reference; the Stepper equal to simulate; where the
step does not apply."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.linalg import eigh

import needlegen as ng
from needlegen.runtime.exponential import ExponentialStep
from needlegen.simulation.trajectory import Trajectory


def _modal_step_response(model, p, f, tau):
    """q(tau) [m] (len(tau), nf) of M qdd + C qd + K q = f H(tau), at rest at tau = 0 (closed form)."""
    M, C, K = model.elastic_matrices(p)
    w2, V = eigh(K, M)  # M-orthonormal modes
    c = np.diag(V.T @ C @ V)
    off = V.T @ C @ V - np.diag(c)
    assert np.max(np.abs(off)) < 1e-8 * np.max(np.abs(c))  # Rayleigh damping: the modes decouple
    F = V.T @ f
    disc = np.sqrt((c**2 - 4 * w2).astype(complex))
    lp, lm = (-c + disc) / 2, (-c - disc) / 2  # roots of s^2 + c s + w^2
    tau = np.asarray(tau)[:, None]
    eta = (F / w2) * (1 + (lm * np.exp(lp * tau) - lp * np.exp(lm * tau)) / (lp - lm))
    eta = np.where(tau > 0, eta.real, 0.0)
    return eta @ V.T


def _convergence(model, case, ref, col: str, dts=(2e-3, 1e-3, 5e-4)):
    """The exponential step's errors in ``col`` against ``ref`` (max over t / peak) at ``dts``, and
    the orders observed between them."""
    peak = np.max(np.abs(ref.column(col)))
    errs = np.array(
        [
            np.max(np.abs(model.simulate(case, dt=dt, integrator="exponential").column(col) - ref.column(col))) / peak
            for dt in dts
        ]
    )
    return errs, np.log2(errs[:-1] / errs[1:])


def _force(model, p, t, b=None, u=(0.0, 0.0, 0.0)):
    z = np.zeros(model.nf)
    return -model.residual(t, z, z, z, b, p, u)


def test_a_tip_step_between_steps_is_exact(model4):
    p = model4.parameters(F_B=0.05, t_B=0.10037)  # t_B between the steps of dt = 1 ms
    case = ng.Case(name="step", t_end=0.4, dt=1e-3, output_dt=1e-3)
    res = model4.simulate(case, params={"F_B": 0.05, "t_B": 0.10037}, integrator="exponential")
    fB = _force(model4, p, 1.0) - _force(model4, p, 0.0)
    q = _modal_step_response(model4, p, fB, res.t - 0.10037)
    scale = np.max(np.abs(q))
    assert np.max(np.abs(res.q - q)) < 1e-10 * scale
    # the force at the handle from the exact state: the reaction of the closed form
    assert res.info["method"] == "exponential"


def test_a_constant_base_acceleration_is_exact(model4):
    a = (0.0, 0.3, -2.0)
    traj = Trajectory.constant_acceleration(a)
    case = ng.Case(name="accel", t_end=0.3, dt=1e-3, output_dt=1e-3, params={"F_B": 0.0})
    res = model4.simulate(case, trajectory=traj, integrator="exponential")
    p = model4.parameters({"F_B": 0.0})
    f = _force(model4, p, 0.0, traj.at(0.1))  # constant from t = 0
    q = _modal_step_response(model4, p, f, res.t + 1e-300)
    assert np.max(np.abs(res.q - q)) < 1e-10 * np.max(np.abs(q))


@pytest.mark.parametrize(
    "spec",
    [
        dict(modes=12),
        pytest.param(dict(modes=20), marks=pytest.mark.slow),  # generated here; its 20th mode near 27.9 kHz
        pytest.param(dict(basis="fem", elements=8), marks=pytest.mark.slow),
    ],
)
def test_the_answer_does_not_depend_on_the_step(spec):
    """A-stable and exact at one step per millisecond, whatever the highest mode (12+12: 10 kHz)."""
    m = ng.load(**spec)
    case = ng.cases.paper_fixed(F_B=0.05, t_B=0.2003).with_time(t_end=0.6, output_dt=1e-2)
    coarse = m.simulate(case, dt=1e-3, integrator="exponential")
    fine = m.simulate(case, dt=1e-4, integrator="exponential")
    for col in ("Fz", "tip_z", "My"):
        a, b = coarse.column(col), fine.column(col)
        assert np.max(np.abs(a - b)) < 1e-9 * np.max(np.abs(b)), col
    assert np.all(np.isfinite(coarse.q)) and np.max(np.abs(coarse.q)) < 1.0  # A-stable at 1 ms
    ga = m.simulate(case, dt=1e-3, integrator="generalised-alpha")  # A-stable too (but not exact)
    assert np.all(np.isfinite(ga.q)) and np.max(np.abs(ga.q)) < 2 * np.max(np.abs(fine.q))


@pytest.mark.slow
def test_a_moving_base_converges_at_second_order_and_is_right_at_one_millisecond(model4):
    case = ng.cases.paper_moving(F_B=0.05).with_time(t_end=1.5, output_dt=1e-2)
    ref = model4.simulate_reference(case, output_dt=1e-2, t_end=1.5)
    errs, orders = _convergence(model4, case, ref, "Fz")
    assert np.all(orders > 1.8), (errs, orders)
    assert errs[1] < 1e-3  # within 0.1 % at dt = 1 ms


def test_the_stepper_equals_simulate(model4):
    case = ng.cases.paper_fixed(F_B=0.05, t_B=0.0504).with_time(t_end=0.1, output_dt=1e-3)
    res = model4.simulate(case, dt=1e-3, integrator="exponential")
    st = model4.stepper(model4.parameters(case.params), dt=1e-3, integrator="exponential")
    Fz = [st.step()[2] for _ in range(100)]
    # the same step, to rounding: a Stepper's setup takes every direction (its base may turn), the
    # run's only the forcing's (its base does not)
    np.testing.assert_allclose(Fz, res.column("Fz")[1:], rtol=1e-12, atol=1e-15)


ROCKING = ("0", "0.3*sin(2*pi*t)", "0")  #: ZYX Euler angles [rad]: 0.3 sin(2 pi t) about y_f


@pytest.mark.parametrize("base", [ng.cases.paper_fixed, ng.cases.paper_moving])
def test_a_rotating_base_converges_at_second_order_and_is_right_at_one_millisecond(model4, base):
    """The base rocks by 0.3 sin(2 pi t) rad about y_f (and, for paper-moving, translates): the
    rotation's share of the forcing goes through the exponential Runge-Kutta remainder."""
    case = base(F_B=0.05).with_time(name="rocking", euler_zyx=ROCKING, t_end=1.5, output_dt=1e-2)
    assert case.trajectory().rotates
    ref = model4.simulate_reference(case)
    sel = ref.t >= 1.02
    errs = {}
    for col in ("Fz", "tip_z", "My"):
        peak = np.max(np.abs(ref.column(col)))
        errs[col] = []
        for dt in (2e-3, 1e-3, 5e-4):
            r = model4.simulate(case, dt=dt, integrator="exponential")
            errs[col].append(np.max(np.abs(r.column(col)[sel] - ref.column(col)[sel])) / peak)
        orders = np.log2(np.array(errs[col][:-1]) / np.array(errs[col][1:]))
        assert np.all(orders > 1.8), (col, errs[col], orders)
        assert errs[col][1] < 1e-4, col  # the target is 1 % at dt = 1 ms; measured about 1e-6
    ga = model4.simulate(case, dt=1e-3, integrator="generalised-alpha")
    assert np.max(np.abs(ga.column("Fz")[sel] - ref.column("Fz")[sel])) > 100 * errs["Fz"][1] * np.max(
        np.abs(ref.column("Fz"))
    )  # the check can tell a right step from a second-order one at 1 ms


@pytest.mark.parametrize("roll", ["20*t", "100*t", "10*t**2"])
def test_a_needle_spinning_about_its_axis(model4, roll):
    """Roll about x_f couples the two bending planes (Coriolis). At a constant rate the setup's
    linearisation holds it exactly (20 and 100 rad/s: to round-off at 1 ms); spun up from rest
    (0 -> 20 rad/s in 1 s) the change of the rate is the remainder's, at second order."""
    case = ng.cases.paper_fixed(F_B=0.05, t_B=0.2003).with_time(
        name="roll", t_end=1.0, output_dt=1e-2, euler_zyx=("0", "0", roll)
    )
    ref = model4.simulate_reference(case)
    peak = np.max(np.abs(ref.column("Fz")))
    errs = [
        np.max(np.abs(model4.simulate(case, dt=dt, integrator="exponential").column("Fz") - ref.column("Fz"))) / peak
        for dt in (1e-3, 5e-4, 2.5e-4)
    ]
    if roll.endswith("*t"):
        assert max(errs) < 1e-7, errs
    else:
        orders = np.log2(np.array(errs[:-1]) / np.array(errs[1:]))
        assert np.all(orders > 1.8) and errs[0] < 2e-3, (errs, orders)


def test_a_far_tip_step_and_bad_step_times(model4):
    """t_B far beyond any run (a way to say "no step") gives the run without the step, far before it
    the run with the load on from the start; a t_B that is not a number is refused."""
    case = ng.cases.paper_fixed(F_B=0.05).with_time(t_end=0.05, output_dt=1e-3)
    none = model4.simulate(case, params={"F_B": 0.0}, integrator="exponential")
    for t_B in (1e300, 1e17, -1e300):
        r = model4.simulate(case, params={"t_B": t_B}, integrator="exponential")
        if t_B > 0:
            np.testing.assert_array_equal(r.column("Fz"), none.column("Fz"))
        else:  # the step came long before: the load is on from the start
            assert np.all(np.isfinite(r.column("Fz"))) and abs(r.column("Fz")[-1]) > 0
    p = model4.parameters(case.params)
    p[model4.params.index["t_B"]] = np.nan
    with pytest.raises(ng.ParameterError, match="t_B"):
        ExponentialStep(model4, p, 1e-3, 0.0, np.zeros(model4.nf), np.zeros(model4.nf), ng.identity_base(), np.zeros(3))


def test_the_stepper_equals_simulate_on_a_rotating_base(model4):
    case = ng.cases.paper_moving(F_B=0.05, t_B=0.0504).with_time(t_end=0.1, output_dt=1e-3, euler_zyx=ROCKING)
    res = model4.simulate(case, dt=1e-3, integrator="exponential")
    traj = case.trajectory()
    B = traj.kinematics(res.t)
    st = model4.stepper(model4.parameters(case.params), dt=1e-3, b0=B[0], integrator="exponential")
    Fz = [st.step(b)[2] for b in B[1:]]
    np.testing.assert_array_equal(Fz, res.column("Fz")[1:])


def test_a_load_that_depends_on_time_is_integrated_as_the_remainder(tmp_path):
    """A tip load 0.01 sin(40 t) N along y_f (a formula of t, not the tip step): the generator marks
    the forcing as depending on time, and the remainder takes it at every step (second order)."""
    load = ng.PointLoad(("0", "0.01*sin(40*t)", "0"))
    case = ng.Case(name="shaken", t_end=0.5, output_dt=1e-2, params={"F_B": 0.05, "t_B": 0.2}, tip_loads=(load,))
    model = ng.load_for_case(case, modes=2, root=tmp_path)
    assert model.layout["exp_remainder_every_step"] and not ng.load(modes=2).layout["exp_remainder_every_step"]
    ref = model.simulate_reference(case)
    errs, orders = _convergence(model, case, ref, "Fy")
    assert np.all(orders > 1.8), (errs, orders)
    assert errs[1] < 1e-3


def test_where_the_exponential_step_does_not_apply(model4, tmp_path):
    rot = ng.Case(name="rot", t_end=0.1, euler_zyx=ROCKING)
    assert model4.simulate(rot, integrator="auto").info["method"] == "exponential"
    assert (
        model4.simulate(ng.cases.paper_fixed().with_time(t_end=0.1), integrator="auto").info["method"] == "exponential"
    )
    # a setup without the remainder (a run whose base does not rotate) refuses a rotating base
    b0, p, z = ng.identity_base(), model4.parameters(), np.zeros(model4.nf)
    fixed = ExponentialStep(model4, p, 1e-3, 0.0, z, z, b0, np.zeros(3), rotation=False)
    assert fixed.remainder == 0
    fixed.tick(substeps=2)
    b = b0.copy()
    b[16] = 1.0  # omega_y (b: R, A, Rd, omega, Rdd, alpha)
    fixed.b = b
    with pytest.raises(ng.CaseError, match="base rotates"):
        fixed.tick()
    assert fixed.k == 2
    with pytest.raises(ng.CaseError, match="base rotates"):
        ExponentialStep(model4, p, 1e-3, 0.0, z, z, b, np.zeros(3), rotation=False)
    # a nonlinear load: no exponential step; auto falls back to generalised-alpha
    cubic = ng.PointLoad(("0", "0", "-k3*uz**3"))
    spring = ng.Case(
        name="cubic", t_end=0.01, tip_loads=(cubic,), extra_params=(ng.Parameter("k3", "N/m^3", 1e3, "cubic spring"),)
    )
    nl = ng.load_for_case(spring, modes=1, root=tmp_path)
    assert nl.simulate(spring, integrator="auto").info["method"] == "generalised-alpha"
    with pytest.raises(ng.CaseError, match="no exponential step|linear models whose loads have no states"):
        nl.simulate(spring, integrator="exponential")
    with pytest.raises(ng.CaseError, match="integrator must be"):
        model4.simulate(ng.cases.paper_fixed(), integrator="rk4")
