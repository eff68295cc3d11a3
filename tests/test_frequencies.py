"""Natural frequencies of the clamped needle from the compiled M and K against Euler-Bernoulli."""

import numpy as np
import pytest

import needlegen as ng

from .conftest import euler_bernoulli_hz


@pytest.mark.parametrize("n", [5, 8, 12])
def test_first_three_bending_frequencies_each_plane_within_1e6(models, n):
    m = models(n)
    p = m.params.defaults()
    f = m.natural_frequencies()
    f_eb = euler_bernoulli_hz(p, 3)
    fy, fz = f[0::2][:3], f[1::2][:3]
    assert np.max(np.abs(fy / f_eb - 1)) < 1e-6
    assert np.max(np.abs(fz / f_eb - 1)) < 1e-6


def test_reference_needle_first_frequency_is_about_26_hz(model4):
    # docs/reference-needle.md quotes about 26.16, 163.9, 459.0 Hz: a sanity check of units
    f = model4.natural_frequencies()[0::2]
    assert 26.0 < f[0] < 26.3 and 163 < f[1] < 165 and 458 < f[2] < 460


def test_frequencies_follow_runtime_parameters(models):
    """One compiled model serves every needle: a 17G nitinol needle of 150 mm."""
    m = models(5)
    vals = {**ng.needle_parameters("17G", "nitinol", 0.15)}
    f = m.natural_frequencies(m.parameters(vals))
    p = {**m.params.defaults(), **vals}
    np.testing.assert_allclose(f[0::2][:3], euler_bernoulli_hz(p, 3), rtol=1e-6)


def test_all_modes_converge_to_euler_bernoulli(models):
    m = models(12)
    f = m.natural_frequencies()[0::2]
    np.testing.assert_allclose(f, euler_bernoulli_hz(m.params.defaults(), 12), rtol=1e-9)
