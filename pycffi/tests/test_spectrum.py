"""sonine.spectrum: shapes and broadcasting, one answer with converge at omega = 0, the exact
limits that hold at every frequency, the defaults shared with converge, bad input."""
import inspect
import os
import signal
import threading
import time

import numpy as np
import pytest

import sonine

W = np.array([0.0, 0.1, 1.0, 3.0, 10.0, 30.0])


def test_shapes_frequency_and_order_last():
    r = sonine.spectrum(W, order=3, alpha=[[0.3], [0.5], [0.7]], mass_ratio=[0.5, 2.0])
    assert r["D_star"].shape == (3, 2, W.size, 3)
    assert r["D_star"].dtype == complex and r["lambda_star"].dtype == complex
    assert r["eps0"].shape == r["eps"].shape == (3, 2, W.size, 3)
    assert r["state"]["T0_over_T"].shape == (3, 2)
    assert list(r["N"]) == [1, 2, 3] and np.array_equal(r["omega"], W)
    # each element is the scalar call at that point (same C code on the same doubles)
    s = sonine.spectrum(W[4], order=3, alpha=0.7, mass_ratio=2.0)
    assert s["D_star"].shape == (1, 3)
    assert np.array_equal(r["D_star"][2, 1, 4], s["D_star"][0])


@pytest.mark.parametrize("opts", [dict(), dict(ref_order=8, grain_model="maxwellian"),
                                  dict(ref_order=8),
                                  dict(ref_order=6, reference="paper", grain_model="maxwellian")])
def test_zero_frequency_is_converge(opts):
    """omega = 0 is the static problem: the unpivoted complex LU of the spectrum against the
    engine's pivoted real LU, cond(K_n) <= 20 at N = 10: 1e-13 relative (1e-13 absolute on
    eps0 - 1 ~ 1e-4)."""
    alpha = np.array([0.3, 0.6, 0.9])
    r = sonine.spectrum(0.0, order=10, alpha=alpha, **opts)
    c = sonine.converge(order=10, alpha=alpha, **opts)
    np.testing.assert_allclose(r["D_star"][:, 0].real, c["orders"]["D_star"], rtol=1e-13)
    np.testing.assert_allclose(r["lambda_star"][:, 0].real, c["orders"]["lambda_star"], rtol=1e-13)
    np.testing.assert_allclose(r["eps0"][:, 0], c["orders"]["eps0"], rtol=0, atol=1e-13)
    assert np.all(r["D_star"][:, 0].imag == 0)
    # the same reference state from two root solves (the table continues the series order by
    # order, the spectrum solves P directly): 1e-12 relative, 1e-14 absolute on c, c0
    for key in r["state"]:
        np.testing.assert_allclose(r["state"][key], c["state"][key], rtol=1e-12, atol=1e-14,
                                   err_msg=key)


def test_maxwellian_intruder_has_eps0_one_at_every_frequency():
    """c0 = 0 on the paper's state (no other b_p): R(t) = C(t)/T0 exactly, so eps0(omega) = 1;
    roundoff 1e-13."""
    r = sonine.spectrum(W, order=8, c0=0.0, alpha=0.3, mass_ratio=3.0, reference="paper",
                        ref_order=2, grain_model="maxwellian")
    np.testing.assert_allclose(r["eps0"], 1.0, rtol=0, atol=1e-13)


def test_high_frequency_is_the_initial_value():
    """omega Im D* -> tau0 (C(0) = T0/m0) and omega Im lambda* -> 1 (R(0) = 1/m0); at
    omega* = 1e4 the next term is (|K|/omega)^2 <~ 1e-4 relative."""
    r = sonine.spectrum([1e4], order=10, ref_order=11, phi=0.5, alpha=0.3)
    tau0 = r["state"]["T0_over_T"]
    assert abs(1e4 * r["D_star"][0, -1].imag / tau0 - 1) < 2e-4
    assert abs(1e4 * r["lambda_star"][0, -1].imag - 1) < 2e-4


def test_sign_change_of_eps0_minus_1():
    """The default case: T_eff below T0 at low frequency, above at high frequency (N = 10;
    the values are ~1e-4 against a convergence error < 1e-9, so the signs are robust)."""
    r = sonine.spectrum([0.0, 100.0], order=10, ref_order=11)
    e = r["eps0"][:, -1] - 1
    assert e[0] < -1e-4 and e[1] > 3e-4


def test_defaults_are_converge_defaults():
    sig_s = inspect.signature(sonine.spectrum).parameters
    sig_c = inspect.signature(sonine.converge).parameters
    r = sonine.spectrum(1.0)
    c = sonine.converge()
    assert r["D_star"].shape[-1] == c["orders"]["D_star"].shape[-1]
    for key in ("order", "reference", "ref_order", "grain_model"):  # None: converge's default
        assert sig_s[key].default is None or sig_s[key].default == sig_c[key].default


@pytest.mark.parametrize("omega", [np.nan, [1.0, np.inf], [[1.0, 2.0]], []])
def test_bad_omega(omega):
    with pytest.raises(sonine.ParameterError):
        sonine.spectrum(omega)


def test_huge_frequency_is_refused_not_rounded():
    """Beyond the point's largest frequency (~1.8e146 here: Re D* ~ 1/omega^2 would leave the
    normal doubles; at 1e161 it was subnormal and eps0 = 1 exactly, eps = 0.9275) the frequency
    is refused with its value and the valid range: ParameterError, or with errors="nan" NaN
    there and the other frequencies as when evaluated alone.  Up to that limit the values
    follow the high-frequency expansion (tests/test_spectrum.c test_huge_omega)."""
    with pytest.raises(sonine.ParameterError, match=r"omega\* = 1e\+200 is outside its valid "
                       r"range \|omega\*\| <= ") as info:
        sonine.spectrum([1.0, 1e200], order=4)
    bound = float(str(info.value).split("<= ")[1].split()[0])
    assert 1e145 < bound < 1e147
    r = sonine.spectrum([1.0, 1e200, 1e161, bound], order=4, errors="nan")
    assert r["status"] == 2  # SONINE_EDOM
    one = sonine.spectrum([1.0, bound], order=4)
    for key in ("D_star", "lambda_star", "eps0", "eps"):
        assert np.array_equal(r[key][[0, 3]], one[key]), key
        assert np.all(np.isnan(r[key][1:3])), key
    # the plateau eps0(inf) - 1 = 3.98e-4 at N = 4..10 (README), not the 1 of subnormals
    assert abs(one["eps0"][1, -1] - 1.000398) < 2e-6


@pytest.mark.parametrize("omega", [-1.0, [0.0, -1e-300], bytearray(b"ab"), b"1", "2.0", True,
                                   [1.0, 2j], np.array(["1"]),
                                   np.ma.masked_array([1.0, 2.0], mask=[False, True])])
def test_omega_follows_the_rule_of_the_tools(omega):
    """What sonine-converge --omega refuses, spectrum refuses: negative frequencies (the tool's
    range is [0, inf)), and anything that is not a real number: bytes (read by numpy as the
    numbers 97, 98), text, bool, complex, a masked array with a masked value (the mask cannot
    be honoured: it was ignored)."""
    with pytest.raises(sonine.ParameterError, match="omega"):
        sonine.spectrum(omega, order=2)


def test_unmasked_masked_array_is_its_data():
    m = np.ma.masked_array([0.0, 3.0], mask=[False, False])
    assert np.array_equal(sonine.spectrum(m, order=2)["eps0"],
                          sonine.spectrum([0.0, 3.0], order=2)["eps0"])


@pytest.mark.skipif(threading.current_thread() is not threading.main_thread(),
                    reason="signals reach the main thread only")
def test_ctrl_c_stops_a_long_spectrum():
    """One point with 2 million frequencies (about 2 s): Ctrl-C raises KeyboardInterrupt
    within a second, as the other calls do (the frequencies go to C in blocks of ~0.1 s; it
    acted only when the call ended, 12 s after the signal for 2e7 frequencies)."""
    w = np.linspace(0.0, 30.0, 2000000)
    fired = []

    def fire():
        fired.append(time.monotonic())
        os.kill(os.getpid(), signal.SIGINT)

    timer = threading.Timer(0.1, fire)
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            sonine.spectrum(w, order=2)
        late = time.monotonic() - fired[0]
    finally:
        timer.cancel()
    assert late < 1.0, late


def test_bad_order_and_errors_nan():
    with pytest.raises(sonine.ParameterError):
        sonine.spectrum(1.0, order=0)
    r = sonine.spectrum([0.0, 1.0], order=3, alpha=[0.5, 2.0], errors="nan")
    assert list(r["status"] != 0) == [False, True]
    assert np.all(np.isnan(r["eps0"][1])) and np.all(np.isfinite(r["eps0"][0]))
    with pytest.raises(sonine.ParameterError):
        sonine.spectrum(1.0, alpha=[0.5, 2.0])


def test_dsmc_spectrum_short_run():
    """A short DSMC run (the C tests validate it statistically): m0 R(0) = 1 by construction,
    the ratios are 1 at omega = 0, and Re D*(omega)/D*(0), Re lambda*(omega)/lambda*(0) at
    omega* ~ 3 agree with the converged theory within 4 standard errors (jackknife over 8
    blocks) plus 1e-3 (the window's bias there, ~1e-5, and the kick's O(delta^2) residual)."""
    r = sonine.dsmc_spectrum(grains=4000, intruders=3000, time=150, replicas=1, blocks=8, seed=7)
    assert abs(r["R_star"][0] - 1) < 1e-12 and r["omega"][0] == 0
    assert r["D_ratio"].value[0] == 1 and r["lambda_ratio"].value[0] == 1
    assert r["D_star"].dtype == complex and r["D_star"].shape == r["omega"].shape
    j = int(np.argmin(abs(r["omega"] - 3.0)))
    th = sonine.spectrum([0.0, r["omega"][j]], order=10, ref_order=11)  # the full model
    D, L = th["D_star"][:, -1].real, th["lambda_star"][:, -1].real
    for key, ratio in (("D_ratio", D[1] / D[0]), ("lambda_ratio", L[1] / L[0])):
        e = r[key]
        assert abs(e.value[j] - ratio) < 4 * e.stderr[j] + 1e-3, (key, e.value[j], e.stderr[j], ratio)
    with pytest.raises(sonine.ParameterError):
        sonine.dsmc_spectrum(kick=0.0, time=150, blocks=8)
    with pytest.raises(sonine.ParameterError):
        sonine.dsmc_spectrum(alpha=[0.5, 0.6], time=150, blocks=8)


def test_tool_gives_the_same_spectrum(converge_tool):
    """sonine-converge --omega and sonine.spectrum with the same defaults (the full model,
    order 10, P = 11) give the same numbers: the same C code on the same doubles, printed to
    17 digits (rtol 1e-15 allows only for formatting).  Two points and four frequencies."""
    from conftest import run_tool
    w = [0.0, 0.5, 3.0, 30.0]
    pts = run_tool(converge_tool, "--format", "json", "--alpha", "0.3,0.7", "--omega",
                   ",".join(str(x) for x in w))
    r = sonine.spectrum(w, alpha=[0.3, 0.7])
    for i, point in enumerate(pts):
        for e in point["spectrum"]:
            k, n = w.index(e["omega"]), e["N"] - 1
            for key, value in (("D_re", r["D_star"].real), ("D_im", r["D_star"].imag),
                               ("lambda_re", r["lambda_star"].real),
                               ("lambda_im", r["lambda_star"].imag), ("eps0", r["eps0"]),
                               ("eps", r["eps"])):
                np.testing.assert_allclose(e[key], value[i, k, n], rtol=1e-15, atol=0,
                                           err_msg="%s at point %d, w %g, N %d"
                                           % (key, i, e["omega"], n + 1))
        # the best estimate with its truncation error (the library's spectrum_best)
        for k, b in enumerate(point["spectrum_best"]):
            for key, value in (("eps0", r["eps0_best"]["value"]),
                               ("eps0_error", r["eps0_best"]["error"]),
                               ("eps0_change_N", r["eps0_best"]["change_N"]),
                               ("eps0_change_P", r["eps0_best"]["change_P"]),
                               ("eps", r["eps_best"]["value"]),
                               ("eps_error", r["eps_best"]["error"]),
                               ("eps_change_N", r["eps_best"]["change_N"]),
                               ("eps_change_P", r["eps_best"]["change_P"]),
                               ("N", np.repeat(r["eps_best"]["N"][:, None], len(w), 1)),
                               ("D_re", r["D_best"]["value"].real),
                               ("D_error", r["D_best"]["error"]),
                               ("lambda_im", r["lambda_best"]["value"].imag),
                               ("lambda_error", r["lambda_best"]["error"])):
                np.testing.assert_allclose(b[key], value[i, k], rtol=1e-15, atol=0,
                                           err_msg="%s at point %d, w %g" % (key, i, w[k]))


def test_error_at_zero_frequency_is_converge_best_estimate():
    """The spectrum's truncation error at omega = 0 is converge's eps0_best error (the same
    tail rule on the same numbers by a second route: the table's static solves against the
    spectra's complex LU at P and at the two reference orders below): 1e-14 absolute, the
    roundoff of eps0 ~ 1 from either route (measured differences below 1e-15).  At omega > 0
    the error is positive, and its value is the top order at every frequency."""
    alpha = np.array([0.3, 0.6, 0.9])
    r = sonine.spectrum([0.0, 2.0, 1e3], order=6, alpha=alpha)
    c = sonine.converge(order=6, alpha=alpha)
    assert r["eps0_best"]["error"].shape == (3, 3)
    np.testing.assert_allclose(r["eps0_best"]["error"][:, 0], c["eps0_best"]["error"],
                               rtol=0, atol=1e-14)
    np.testing.assert_allclose(r["eps0_best"]["value"][:, 0], c["eps0_best"]["value"],
                               rtol=0, atol=1e-14)
    assert np.all(r["eps0_best"]["error"] > 0) and np.all(r["D_best"]["error"] > 0)
    assert np.array_equal(r["eps0_best"]["value"], r["eps0"][..., -1])
    assert np.array_equal(r["D_best"]["value"], r["D_star"][..., -1])
    # eps(omega): its value at omega = 0 is converge's top order (converge has no eps best
    # estimate to compare the error with: tests/test_converge.c applies the rule to the
    # table's eps column); 1e-14 as above, eps ~ 0.9
    assert np.array_equal(r["eps_best"]["value"], r["eps"][..., -1])
    np.testing.assert_allclose(r["eps_best"]["value"][:, 0], c["orders"]["eps"][:, -1],
                               rtol=0, atol=1e-14)
    assert np.all(r["eps_best"]["error"] > 0) and np.all(r["eps_best"]["N"] == 6)
