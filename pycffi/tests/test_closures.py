"""Closures that follow, derived quantities range-checked like inputs (the C library's
rules, seen through the Python layer)."""
import numpy as np
import pytest

import sonine


def test_chi0_follows_user_chi_for_equal_intruders():
    # m0 = m, sigma0 = sigma, alpha0 = alpha: the intruders are grains, so T0 = T and c0 = c
    # whatever chi is.  Before chi0 followed chi this gave T0/T = 1.0115.  Tolerance: two
    # root finders at 1e-15 relative on identical equations.
    s = sonine.state(chi=1.5, mass_ratio=1.0, alpha=np.linspace(0.3, 0.9, 4))
    assert np.all(s["chi0"] == 1.5)
    np.testing.assert_allclose(s["T0_over_T"], 1.0, rtol=0, atol=1e-13)
    np.testing.assert_allclose(s["c0"], s["c"], rtol=0, atol=1e-13)


@pytest.mark.parametrize("tau0, c0", [(1e-4, "898005"), (0.1, "10.39"), (100.0, "-0.688")])
def test_derived_c0_out_of_range_is_refused(tau0, c0):
    with pytest.raises(sonine.ParameterError) as info:
        sonine.state(tau0=tau0)
    msg = str(info.value)
    assert "c0 = " + c0 in msg and "tau0 = %g" % tau0 in msg and "(-0.4, 0.8)" in msg
    with pytest.raises(sonine.ParameterError):
        sonine.converge(tau0=tau0, order=2)
    # errors="nan": the point is NaN with its status, never numbers with a success status
    r = sonine.converge(tau0=[1.0, tau0], order=2, errors="nan")
    assert r["status"][0] == 0 and r["status"][1] != 0
    assert np.all(np.isnan(r["orders"]["D_star"][1]))


def test_user_c0_keeps_its_range():
    s = sonine.state(tau0=1e-4, c0=0.0)  # the user's state: accepted
    assert s["c0"] == 0.0
    with pytest.raises(sonine.ParameterError, match=r"c0 = 1\.5 is outside its valid range \(-1, 1\)"):
        sonine.state(c0=1.5)


def test_message_digits():
    with pytest.raises(sonine.ParameterError, match=r"phi = 0\.5000001 is outside"):
        sonine.state(phi=0.5000001)
