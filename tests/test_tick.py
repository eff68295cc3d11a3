"""The haptic tick: k substeps in one compiled call (needlegen/codegen/c/drivers.c, exponential.c).

Checked against paths that do not go through the tick's loop: the compiled ``step`` called once a
substep from Python with the interpolated inputs computed here (SciPy's Slerp for the orientation),
and, for the exponential step, one step of k dt (the first-order hold is exact for inputs linear
across the tick, so k interpolated substeps are one long step). Faults: a non-finite input leaves
the state of the last good substep; bad substep counts are refused.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation, Slerp

import needlegen as ng


def _base(t: float) -> np.ndarray:
    """b (24,) of a base moving and turning (its kinematics need not be consistent for the check)."""
    b = np.zeros(24)
    b[0:3] = [0.01 * t, 0.002 * np.sin(5 * t), 0.0]
    A = Rotation.from_rotvec([0.1 * t, 0.3 * np.sin(2 * t), 0.05]).as_matrix()
    b[3:12] = A.T.ravel()  # the layout's f -> F rotation, row-major (BASE_LAYOUT)
    b[12:15] = [0.01, 0.01 * np.cos(5 * t), 0.0]
    b[15:18] = [0.1, 0.6 * np.cos(2 * t), 0.0]
    b[18:21] = [0.0, -0.05 * np.sin(5 * t), 0.0]
    b[21:24] = [0.0, -1.2 * np.sin(2 * t), 0.0]
    return b


def _interpolated(b0: np.ndarray, b1: np.ndarray, s: float) -> np.ndarray:
    """The tick's inputs a fraction s of the way: linear, the orientation along the geodesic (Slerp)."""
    b = b0 + s * (b1 - b0)
    rots = Rotation.from_matrix(np.stack([b0[3:12].reshape(3, 3), b1[3:12].reshape(3, 3)]))
    b[3:12] = Slerp([0.0, 1.0], rots)([s]).as_matrix()[0].ravel()
    return b


@pytest.mark.parametrize("interpolate", [True, False])
def test_a_generalised_alpha_tick_is_its_substeps(model4, interpolate):
    p = model4.parameters(F_B=0.05, t_B=0.0123)
    h, k = 2e-4, 7
    b_prev, u_prev = _base(0.0), np.zeros(3)
    st = model4.stepper(p, dt=h, b0=b_prev)
    f = model4.new_cfunction("step")  # the reference: the compiled step, one call a substep
    f.set("x", model4.initial_state(0.0, np.zeros(model4.nf), np.zeros(model4.nf), b_prev, p, u_prev))
    f.set("integ", (h, 0.9))
    f.set("p", p)
    for tick in range(1, 6):
        b1, u1 = _base(tick * k * h), np.array([0.0, 0.01 * tick, -0.02])
        y = st.tick(b1, u1, substeps=k, interpolate=interpolate).copy()
        for j in range(1, k + 1):
            s = j / k
            hold = not interpolate or j == k
            f.set("t1", ((tick - 1) * k + j) * h)
            f.set("b1", b1 if hold else _interpolated(b_prev, b1, s))
            f.set("u1", u1 if hold else u_prev + s * (u1 - u_prev))
            f()
            f.set("x", f.output("x1"))
        b_prev, u_prev = b1, u1
        # to rounding: the library's interpolation may fuse b0 + s (b1 - b0) into one multiply-add
        # (x86-64-v3 builds), 1 ulp from numpy's, which 35 substeps carry to a few 1e-12
        np.testing.assert_allclose(st.x, f.output("x1"), rtol=1e-10, atol=1e-15)
        np.testing.assert_allclose(y, f.output("y1"), rtol=1e-10, atol=1e-15)
    assert st.k == 5 * k
    assert st.t == pytest.approx(5 * k * h, rel=1e-15)


@pytest.mark.parametrize("angle", [1e-9, 0.4, 2.0, 3.0, 3.1, np.pi - 1e-7])
def test_the_orientation_is_interpolated_along_the_geodesic(model4, angle):
    """Large turns between a tick's ends (up to nearly pi): the substeps' orientation is Slerp's."""
    p = model4.parameters(F_B=0.05, t_B=0.0)
    h, k = 1e-4, 4
    b0 = _base(0.0)
    b1 = b0.copy()
    A0 = b0[3:12].reshape(3, 3)
    axis = np.array([0.3, -0.8, 0.52]) / np.linalg.norm([0.3, -0.8, 0.52])
    b1[3:12] = (A0 @ Rotation.from_rotvec(angle * axis).as_matrix()).ravel()
    st = model4.stepper(p, dt=h, b0=b0)
    f = model4.new_cfunction("step")
    f.set("x", model4.initial_state(0.0, np.zeros(model4.nf), np.zeros(model4.nf), b0, p, np.zeros(3)))
    f.set("integ", (h, 0.9))
    f.set("p", p)
    st.tick(b1, None, substeps=k)
    for j in range(1, k + 1):
        f.set("t1", j * h)
        f.set("b1", _interpolated(b0, b1, j / k))
        f()
        f.set("x", f.output("x1"))
    np.testing.assert_allclose(st.x, f.output("x1"), rtol=1e-9, atol=1e-15)


@pytest.mark.parametrize("t_B", [0.0131, 0.5])  # the tip step within a tick, or after the run
def test_an_exponential_tick_is_one_long_step(model4, t_B):
    """k substeps with inputs linear across the tick are the exact solution, as one step of k h is."""
    p = model4.parameters(F_B=0.05, t_B=t_B)
    h, k = 1e-4, 10
    fine = model4.stepper(p, dt=h, integrator="exponential")
    coarse = model4.stepper(p, dt=k * h, integrator="exponential")
    b = ng.identity_base()
    for tick in range(1, 31):
        b[18:21] = [0.0, 0.3 * tick * k * h, -1.0]  # a base acceleration linear in time [m/s^2]
        b[0] = 0.01 * tick  # and a position, which the forcing does not see
        u = np.array([0.0, 0.002 * tick, 0.0])
        y_fine = fine.tick(b, u, substeps=k).copy()
        y_coarse = coarse.step(b, u)
        scale = np.max(np.abs(y_coarse[:6])) + 1e-3
        assert np.max(np.abs(y_fine[:6] - y_coarse[:6])) < 1e-10 * scale, tick
        np.testing.assert_allclose(fine.x, coarse.x, rtol=1e-9, atol=1e-12 * np.max(np.abs(coarse.x)))
    assert fine.k == 300 and coarse.k == 30


def test_an_exponential_tick_equals_its_single_steps(model4):
    """The held mode's bookkeeping (the first substep's ramp, then the inputs held) against single
    steps of the same loop: a check of the modes, not of the step itself (the tests above)."""
    p = model4.parameters(F_B=0.05, t_B=0.00234)
    a = model4.stepper(p, dt=1e-4, integrator="exponential")
    b = model4.stepper(p, dt=1e-4, integrator="exponential")
    base = ng.identity_base()
    for tick in range(1, 11):
        base[18:21] = [0.0, np.sin(tick), 0.5]
        ya = a.tick(base, None, substeps=4, interpolate=False).copy()
        for _ in range(4):
            yb = b.step(base)
        np.testing.assert_array_equal(ya, yb)
    np.testing.assert_array_equal(a.x, b.x)


@pytest.mark.parametrize("integrator", ["generalised-alpha", "exponential"])
def test_a_tip_that_runs_away_mid_tick_leaves_the_state_of_the_last_good_substep(model4, integrator):
    """A held lateral force of 100 N takes the tip beyond 10 L within a tick of 12 substeps.

    Generalised-alpha tests every substep, so the tick stops where single steps stop; the
    exponential step tests the tip where it has outputs (the tick's last substep), so its tick
    stops there and leaves the state of the substep before it."""
    st = model4.stepper(dt=1e-3, integrator=integrator)
    twin = model4.stepper(dt=1e-3, integrator=integrator)
    u = np.array([0.0, 100.0, 0.0])
    with pytest.raises(ng.DivergenceError, match="t = "):
        st.tick(None, u, substeps=12, interpolate=False)
    done = st.k
    if integrator == "generalised-alpha":
        assert 1 < done < 12
        for _ in range(done):
            twin.step(None, u)
        with pytest.raises(ng.DivergenceError):
            twin.step(None, u)  # the next step is the one that failed
    else:
        assert done == 11
        # the same 11 steps as a run's rows, with no output (so no check) until step 1000
        rows = np.tile(ng.identity_base(), (done, 1))
        twin._exp.run(rows, np.tile(u, (done, 1)), 1000, np.empty((1, twin._exp.ny + 1)))
    np.testing.assert_allclose(st.x, twin.x, rtol=1e-12, atol=0)


def test_a_failed_substep_leaves_the_state_of_the_last_good_one(model4):
    st = model4.stepper(dt=1e-3)
    st.tick(substeps=3)
    good = st.x.copy()
    b = ng.identity_base()
    b[18] = np.nan
    with pytest.raises(ng.DivergenceError, match=r"t = 0\.004"):
        st.tick(b, substeps=5, interpolate=False)  # the first substep already fails
    np.testing.assert_array_equal(st.x, good)
    assert st.k == 3
    ex = model4.stepper(dt=1e-3, integrator="exponential")
    ex.tick(substeps=2)
    good = ex.x.copy()
    with pytest.raises(
        ng.DivergenceError, match=r"diverged at t = 0\.003 s \(step 3, dt = 0\.001 s\): a value is not finite"
    ):
        ex.tick(None, [0.0, np.inf, 0.0], substeps=4)  # u_y: the forcing sees it
    np.testing.assert_array_equal(ex.x, good)
    assert ex.k == 2


@pytest.mark.parametrize("interpolate", [True, False])
def test_an_exponential_tick_on_a_turning_base_is_its_substeps(model4, interpolate):
    """A base that moves and turns (the remainder at work): the tick against single steps of another
    exponential Stepper, given the interpolated inputs computed here (Slerp)."""
    p = model4.parameters(F_B=0.05, t_B=0.0123)
    h, k = 2e-4, 7
    b_prev, u_prev = _base(0.0), np.zeros(3)
    st = model4.stepper(p, dt=h, b0=b_prev, integrator="exponential")
    one = model4.stepper(p, dt=h, b0=b_prev, integrator="exponential")
    assert st._exp.remainder == 1
    for tick in range(1, 6):
        b1, u1 = _base(tick * k * h), np.array([0.0, 0.01 * tick, -0.02])
        y = st.tick(b1, u1, substeps=k, interpolate=interpolate).copy()
        for j in range(1, k + 1):
            hold = not interpolate or j == k
            y1 = one.step(
                b1 if hold else _interpolated(b_prev, b1, j / k), u1 if hold else u_prev + j / k * (u1 - u_prev)
            )
        b_prev, u_prev = b1, u1
        np.testing.assert_allclose(st.x, one.x, rtol=1e-10, atol=1e-14 * np.max(np.abs(one.x)))
        np.testing.assert_allclose(y, y1, rtol=1e-10, atol=1e-14)
    assert st.k == 5 * k


def test_auto_picks_the_exponential_stepper_where_the_model_has_it(model4):
    st = model4.stepper(dt=1e-3, integrator="auto")
    assert st.integrator == "exponential" and st.x.size == 2 * model4.nf
    for bad in (0.0, -1e-3, float("inf"), float("nan")):
        with pytest.raises(ng.ParameterError, match="time step dt"):
            model4.stepper(dt=bad)
    with pytest.raises(ng.ParameterError, match="t0"):
        model4.stepper(dt=1e-3, t0=float("nan"), integrator="exponential")


@pytest.mark.parametrize("bad", [0, -1, 2.5, 3.0, True, 1 << 31, 1 << 64, "3"])
def test_bad_substep_counts_are_refused(model4, bad):
    for integrator in ("generalised-alpha", "exponential"):
        st = model4.stepper(dt=1e-3, integrator=integrator)
        with pytest.raises(ng.ParameterError, match="substeps must be a whole number"):
            st.tick(substeps=bad)
        assert st.k == 0
