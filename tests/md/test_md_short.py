"""Short molecular-dynamics checks (default suite, a few seconds): the mapping onto LAMMPS
units against the DSMC's own set-up and the closed forms, the contact law against an
independent integration of its equation of motion and against LAMMPS two-particle
collisions, and an end-to-end run (input, LAMMPS, parsing, estimators) against the theory."""
import json
import math
import os
import subprocess
import sys

import numpy as np
import pytest

import sonine
import sonine.md as md

TOOL = os.environ.get("SONINE_MD_TOOL")


def test_mapping_matches_the_dsmc_setup_and_closed_forms():
    for kw in (dict(alpha=0.5, mass_ratio=1.0), dict(alpha=0.9, mass_ratio=2.0, phi=0.3),
               dict(alpha=0.5, alpha0=0.7, mass_ratio=0.5, size_ratio=1.5, phi=0.45)):
        m = md.mapping(**kw)
        # the DSMC's C set-up (a tiny run) computes n, chi, gamma, gamma0, nu_b by its own code
        d = sonine.dsmc(grains=64, intruders=3, time=2, msd_window=1, vacf_time=0.5,
                        field=0, **kw)
        for key in ("n", "chi", "gamma", "gamma0", "nu_b"):
            assert m[key] == pytest.approx(d[key], rel=1e-12), key  # same formulas: rounding
        # closed forms: gamma = gamma_St R, gamma0 = (sigma0/sigma)(m/m0) gamma_St R0 (2.27),
        # nu = n chi sigma^2 sqrt(16 pi T/m), n = 6 phi/pi
        s0 = kw.get("size_ratio", 1.0)
        assert m["gamma"] == pytest.approx(m["R"], rel=1e-12)
        assert m["gamma0"] == pytest.approx(s0 / kw["mass_ratio"] * m["R0"], rel=1e-12)
        n = 6 * kw.get("phi", 0.1) / math.pi
        assert m["nu_b"] == pytest.approx(n * m["chi"] * math.sqrt(16 * math.pi), rel=1e-12)


def _integrate_contact(k, eta, m_eff, steps=20000):
    """RK4 of m x'' = -k x - eta x' from x = 0, x' = 1 to the first return to x = 0."""
    w = math.sqrt(k / m_eff)
    h = math.pi / w / steps
    x, v, t = 0.0, 1.0, 0.0
    f = lambda x, v: (v, (-k * x - eta * v) / m_eff)  # noqa: E731
    while True:
        k1 = f(x, v); k2 = f(x + h / 2 * k1[0], v + h / 2 * k1[1])
        k3 = f(x + h / 2 * k2[0], v + h / 2 * k2[1]); k4 = f(x + h * k3[0], v + h * k3[1])
        xn = x + h / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0])
        vn = v + h / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1])
        if t > 0 and xn <= 0.0:
            s = x / (x - xn)                   # linear interpolation of the crossing
            return t + s * h, -(v + s * (vn - v))
        x, v, t = xn, vn, t + h


@pytest.mark.parametrize("alpha,m_eff", [(0.5, 0.5), (0.9, 2.0 / 3.0), (0.3, 1.0 / 3.0)])
def test_contact_coefficients_give_alpha_and_t_c(alpha, m_eff):
    t_c = 0.02
    k, eta = md.contact_coefficients(alpha, m_eff, t_c)
    tc, a = _integrate_contact(k, eta, m_eff)
    # RK4 at 2e4 steps per contact: errors ~1e-15 in the state; the crossing is located by
    # linear interpolation within one step, error ~ (h/t_c)^2 ~ 3e-9 relative
    assert tc == pytest.approx(t_c, rel=1e-7)
    assert a == pytest.approx(alpha, rel=1e-7)


def test_lammps_restitution_two_particles():
    t_c, nc = 0.02, 50
    alphas, masses = [0.5, 0.9, 0.5], [(1.0, 1.0), (1.0, 1.0), (1.0, 2.0)]
    e = md.restitution_test(alphas, masses, t_c, nc, phases=16)
    rel = e.mean(axis=1) / np.array(alphas) - 1
    # uncalibrated: the velocity Verlet error of a dashpot is first order in dt/t_c = 0.02,
    # a mean shift of -0.4 % at alpha = 0.5 (measured), so it must lie within 1 %, and it
    # must be there (a larger-than-rounding shift shows the test resolves the integrator)
    assert np.all(np.abs(rel) < 1e-2)
    assert abs(rel[0]) > 1e-3
    # the mass ratio does not enter (linear law, m_eff scales out): same numbers to rounding
    np.testing.assert_allclose(e[0], e[2], rtol=1e-9)
    scales = md.calibrate_damping(alphas, masses, t_c, nc)
    # calibrated, on a different set of 41 entry phases: the phase average is the integral
    # of a function with O(dt/t_c) jumps, sampled on an equally spaced grid: its error is
    # far below 1e-3 (measured 1e-4); the uncalibrated shift is 4e-3
    for i, a in enumerate(alphas):
        ec = md.restitution_test([a], [masses[i]], t_c, nc, beta_scale=scales[i], phases=41)
        assert ec.mean() == pytest.approx(a, rel=1e-3)


@pytest.fixture(scope="module")
def equal_run():
    return md.md(alpha=0.5, mass_ratio=1.0, particles=300, time=15, field_time=15, warmup=5,
                 field=0.2, seed=3)


def test_end_to_end_mechanically_equal(equal_run):
    r = equal_run
    th = sonine.converge(alpha=0.5, mass_ratio=1.0, order=2)
    for k in md.ESTIMATES:
        assert math.isfinite(r[k].value) and r[k].err > 0 or k in ("T0_over_T",), k
    # identities of the estimators when all particles are tagged
    assert r["T0_over_T"].value == 1.0 and r["c0"].value == r["c"].value
    # T*: 5 standard errors plus 1 % for the soft contact at t_c = 0.04 t_mf and N = 300
    T_th = float(th["state"]["T_star"])
    assert abs(r["T_star"].value - T_th) < 5 * r["T_star"].err + 0.01 * T_th
    # D*: 5 standard errors plus 5 % (finite t_c, the MSD window, velocity correlations
    # beyond Enskog at phi = 0.1, which the study measures at the 1 % level)
    D_th = float(th["orders"]["D_star"][-1])
    assert abs(r["D_star"].value - D_th) < 5 * r["D_star"].err + 0.05 * D_th
    # lambda at E and 2E agree (linear response) and eps0 = 1 within 5 errors + 5 %
    assert abs(r["linearity"].value - 1) < 5 * r["linearity"].err + 0.05
    assert abs(r["eps0"].value - 1) < 5 * r["eps0"].err + 0.05
    # atom-steps per second: a positive number measured from LAMMPS's loop times
    assert r["atom_steps_per_s"] > 0 and r["steps"] > 0


def test_end_to_end_tracer_intruders():
    r = md.md(alpha=0.5, mass_ratio=2.0, particles=400, x0=0.05, time=15, field_time=15,
              warmup=5, field=0.3, seed=5)
    st = sonine.state(alpha=0.5, mass_ratio=2.0)
    assert r["tagged"] == 20
    # 20 intruders: loose, 5 errors + 2 % (the theory's T0/T - 1 is -1.1 %)
    assert abs(r["T0_over_T"].value - float(st["T0_over_T"])) < 5 * r["T0_over_T"].err + 0.02
    assert abs(r["T_star"].value - float(st["T_star"])) < 5 * r["T_star"].err + 0.01


def test_parameter_errors():
    with pytest.raises(ValueError, match="phi"):
        md.md(phi=0.6)
    with pytest.raises(ValueError, match="contact_time"):
        md.md(contact_time=0)
    with pytest.raises(ValueError, match="x0"):
        md.md(x0=0.001, particles=100)
    with pytest.raises(ValueError, match="d = 2"):
        md.md(d=2, R=1, R0=1)


@pytest.mark.skipif(TOOL is None, reason="run by the ctest driver, which names the tool")
def test_tool_exit_codes_and_json():
    for args, word in ((["--alpha", "1.5"], "alpha"), (["--phi", "0"], "phi"),
                       (["--steps-per-contact", "2"], "steps_per_contact")):
        p = subprocess.run([sys.executable, TOOL] + args, capture_output=True, text=True)
        assert p.returncode == 2 and word in p.stderr, (args, p.stderr)
    p = subprocess.run([sys.executable, TOOL, "--mass-ratio", "1", "--particles", "200",
                        "--time", "10", "--field-time", "10", "--warmup", "2", "--field",
                        "0.2", "--format", "json"], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    j = json.loads(p.stdout)
    for k in ("T_star", "c", "T0_over_T", "c0", "D_star", "lambda_star", "eps", "eps0"):
        assert set(j[k]) == {"value", "stderr"} and math.isfinite(j[k]["value"])
    assert j["perf"]["atom_steps_per_s"] > 0
