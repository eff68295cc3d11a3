"""The fixed-step generalised-alpha path against the tight-tolerance reference; the single-step path."""

import numpy as np
import pytest

import needlegen as ng


def _rms_over_peak(res, ref, t0=1.01):
    sel = res.t >= t0
    e = res.F[sel, 2] - ref.F[sel, 2]
    return np.sqrt(np.mean(e**2)) / np.max(np.abs(ref.F[:, 2]))


@pytest.fixture(scope="module")
def references(model4):
    return {c.name: model4.simulate_reference(c) for c in (ng.cases.paper_fixed(), ng.cases.paper_moving())}


@pytest.mark.parametrize("name", ["paper-fixed", "paper-moving"])
def test_fixed_step_agrees_with_reference_at_the_default_step(model4, references, name):
    case = ng.load_case(name)
    ref = references[name]
    res = model4.simulate(case)
    assert res.info["dt"] == 1e-4
    assert _rms_over_peak(res, ref) < 1e-3
    tip_err = np.max(np.abs(res.tip[:, 2] - ref.tip[:, 2])) / np.max(np.abs(ref.tip[:, 2]))
    assert tip_err < 1e-3


def test_reference_tolerance_is_converged(model4, references):
    loose = model4.simulate_reference(ng.cases.paper_fixed(), rtol=1e-8)
    ref = references["paper-fixed"]
    # rtol 1e-8 is within 2e-5 of rtol 1e-10 (the reference), itself a hundred times tighter
    assert np.max(np.abs(loose.F[:, 2] - ref.F[:, 2])) < 2e-5 * np.max(np.abs(ref.F[:, 2]))


def test_fixed_step_error_is_second_order(model4, references):
    case = ng.cases.paper_moving()
    ref = references["paper-moving"]
    errs = [_rms_over_peak(model4.simulate(case, dt=dt), ref) for dt in (2e-4, 1e-4, 5e-5)]
    orders = np.log2(np.array(errs[:-1]) / np.array(errs[1:]))
    assert np.all((orders > 1.8) & (orders < 2.3)), orders


@pytest.mark.slow
def test_12_plus_12_modes_stable_and_accurate_at_1ms(models):
    """The 12th mode is near 10 kHz: far beyond 1 kHz stepping, the A-stable scheme stays bounded."""
    m = models(12)
    case = ng.cases.paper_fixed(F_B=0.05)
    assert m.natural_frequencies()[-1] > 9e3
    res = m.simulate(case, dt=1e-3)
    assert np.all(np.isfinite(res.F))
    ref = m.simulate_reference(case)
    # at 1 ms the first mode (26 Hz) is resolved: the tip motion is within a few percent
    tip_err = np.max(np.abs(res.tip[:, 2] - ref.tip[:, 2])) / np.max(np.abs(ref.tip[:, 2]))
    assert tip_err < 0.03
    # late in the decay only the first mode's tail (a few 1e-4 N) differs, by its phase error
    np.testing.assert_allclose(res.F[-1], ref.F[-1], atol=5e-3 * 0.05)


def test_single_step_path_reproduces_the_batch_path(model4):
    case = ng.cases.paper_moving()
    res = model4.simulate(case, dt=1e-4, output_dt=1e-4, t_end=1.2, integrator="generalised-alpha")
    p = model4.parameters(case.params)
    B = case.trajectory().kinematics(res.t)
    st = model4.stepper(p=p, dt=1e-4, rho_inf=case.rho_inf, b0=B[0])
    F = [res.F[0]]
    for k in range(1, res.t.size):
        F.append(st.step(B[k]).copy()[:3])
    np.testing.assert_allclose(np.array(F), res.F, rtol=0, atol=1e-13)
    np.testing.assert_allclose(st.x[: model4.nf], res.q[-1], rtol=1e-12, atol=1e-18)


def test_tip_input_force_in_F_equals_the_step_load(model4):
    """A tip force given as the runtime input u (in F) acts like the compiled step load (in f)."""
    case = ng.cases.paper_fixed(F_B=0.0)
    n = int(round(case.t_end / case.dt))
    t = np.arange(n + 1) * case.dt
    U = np.zeros((n + 1, 3))
    U[:, 2] = 0.05 * np.where(t > 1.0, 1.0, np.where(t == 1.0, 0.5, 0.0))
    # generalised-alpha samples both at the step times (the exponential step places the load's jump
    # exactly and holds the input to first order across its step, so there they differ by design)
    a = model4.simulate(case, inputs=U, integrator="generalised-alpha")
    b = model4.simulate(ng.cases.paper_fixed(F_B=0.05), integrator="generalised-alpha")
    np.testing.assert_allclose(a.F, b.F, atol=1e-12)


def test_diverging_step_raises_with_time_and_state(model4):
    st = model4.stepper(dt=1e-3)
    st.b[15] = np.nan  # corrupt base kinematics (omega_x)
    with pytest.raises(ng.DivergenceError, match=r"t = 0\.001"):
        st.step()
    with pytest.raises(ng.DivergenceError, match="diverged at t ="):
        model4.simulate(ng.cases.paper_fixed(), q0=np.full(model4.nf, np.nan))
