"""Short molecular-dynamics checks (default suite): the mapping onto LAMMPS units against the
DSMC's own set-up and the closed forms, the contact law against an independent integration
and against LAMMPS two-particle collisions, the block analysis against series whose error is
known exactly, the stationarity detector (a start it must refuse), end-to-end runs against
the theory and the exact elastic limit (with the spectrum's exact checks), the trust checks
of the tool with their exit status and message, orphan-free shutdown, and the JSON shape."""
import json
import math
import os
import signal
import subprocess
import sys
import time
import warnings

import numpy as np
import pytest

import sonine
import sonine.md as md
from sonine.md import _analysis as A
from sonine.md import _run as R

TOOL = os.environ.get("SONINE_MD_TOOL")
needs_tool = pytest.mark.skipif(TOOL is None, reason="run by the ctest driver, which names the tool")
# a short automatic warm-up for the small runs below (the plateau test still applies)
SHORT = dict(min_warmup=5)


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
        # the Enskog pressure: Carnahan-Starling when elastic (Z - 1 scales with (1 + alpha)/2)
        phi = kw.get("phi", 0.1)
        cs = (1 + phi + phi ** 2 - phi ** 3) / (1 - phi) ** 3
        assert m["Z_enskog"] - 1 == pytest.approx((cs - 1) * (1 + kw["alpha"]) / 2, rel=1e-12)
    # the bath-free elastic fluid: no friction, the time unit still 1/nu(T_b)
    m = md.mapping(alpha=1.0, mass_ratio=1.0, gamma_star=0.0, gamma0_star=0.0, phi=0.3)
    assert m["gamma"] == 0 and m["gamma0"] == 0 and not m["bath"] and m["mechanically_equal"]


def _integrate_contact(k, eta, m_eff, steps=20000):
    """RK4 of m x'' = -k x - eta x' from x = 0, x' = 1 to the first return to x = 0."""
    w = math.sqrt(k / m_eff)
    h = math.pi / w / steps
    x, v, t = 0.0, 1.0, 0.0
    f = lambda x, v: (v, (-k * x - eta * v) / m_eff)  # noqa: E731
    while True:
        k1 = f(x, v); k2 = f(x + h / 2 * k1[0], v + h / 2 * k1[1])  # noqa: E702
        k3 = f(x + h / 2 * k2[0], v + h / 2 * k2[1]); k4 = f(x + h * k3[0], v + h * k3[1])  # noqa: E702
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


# ------------------------------------------------------------------------------------------
# Block analysis and the plateau test on series whose answer is known
# ------------------------------------------------------------------------------------------

def _ar1(rng, n, rho, reps):
    """reps independent AR(1) series x_t = rho x_{t-1} + e_t with unit stationary variance."""
    x = np.empty((reps, n))
    x[:, 0] = rng.standard_normal(reps)
    e = rng.standard_normal((reps, n)) * math.sqrt(1 - rho * rho)
    for t in range(1, n):
        x[:, t] = rho * x[:, t - 1] + e[:, t]
    return x


def test_blocking_covers_correlated_noise():
    rng = np.random.default_rng(11)
    n, rho, reps = 4096, 0.95, 300
    x = _ar1(rng, n, rho, reps)
    # exact standard error of the mean of an AR(1) series (to O(1/(n(1-rho)))):
    # sqrt((1 + rho)/(1 - rho)/n) = 0.0975 here, 6.2 times the naive sqrt(1/n)
    exact = math.sqrt((1 + rho) / (1 - rho) / n)
    se = np.array([A.blocking(xi)[0] for xi in x])
    # the block analysis recovers it: its mean within 10 % (the chosen level has >= 32
    # blocks, so one estimate scatters by ~13 %; 300 of them average to ~1 %, and the
    # remaining bias of the criterion is a few per cent)
    assert np.mean(se) / exact == pytest.approx(1.0, abs=0.10)
    # and the errors cover the scatter of the 300 means: chi^2/dof = 1 within 4 sigma of a
    # chi^2 with 300 degrees of freedom (sqrt(2/300) = 0.082), plus 0.1 for the 5 % bias
    chi2 = np.mean((x.mean(axis=1) / se) ** 2)
    assert abs(chi2 - 1) < 4 * math.sqrt(2 / reps) + 0.1
    # a test that can fail: the naive error (no blocking) gives chi^2/dof ~ 39
    naive = x.std(axis=1, ddof=1) / math.sqrt(n)
    assert np.mean((x.mean(axis=1) / naive) ** 2) > 10


def test_trend_test_sees_a_drift_and_passes_a_plateau():
    rng = np.random.default_rng(5)
    t = np.arange(2000) * 0.1
    flat = _ar1(rng, 2000, 0.9, 200)
    # stationary: |z| > 3 in about 0.3 % of series for a Gaussian z (8 block means; the
    # block analysis of the residuals): at most 5 of 200 allowed
    zs = np.array([A.trend(f, t)[1] for f in flat])
    assert np.sum(zs > A.PLATEAU_Z) <= 5
    # a drift of 2.5 over the span: the standard error of the mean is sqrt(19/2000) = 0.097
    # and that of the change over the span sqrt(12) times that, 0.34, so z ~ 7 (P(z < 3) ~
    # 1e-5 per series)
    drift = flat + 2.5 * t / t[-1]
    assert np.all(np.array([A.trend(f, t)[1] for f in drift]) > A.PLATEAU_Z)


# ------------------------------------------------------------------------------------------
# The stationarity detector on LAMMPS runs
# ------------------------------------------------------------------------------------------

def test_lattice_start_at_phi_0_45_is_refused():
    # from fcc sites at phi = 0.45 the particles need ~200 mean free times to move one
    # diameter (docs/md.md): after 30 the start is not forgotten and the run must exit 1
    with pytest.raises(sonine.NumericalError, match="not forgotten"):
        md.md(phi=0.45, alpha=1.0, mass_ratio=1.0, grains=500, start="lattice",
              max_warmup=30, time=10, field=0, seed=3)


def test_a_given_warmup_shorter_than_the_relaxation_is_refused():
    # at T_b* = 1e6 the grains relax from T_b to T* ~ 0.045 T_b in ~35 mean free times; a
    # warm-up of 5 leaves T* falling through the plateau test's last half
    with pytest.raises(sonine.NumericalError, match="T_star has a trend"):
        md.md(Tb_star=1e6, alpha=0.5, mass_ratio=1.0, grains=200, warmup=5, time=50, field=0)
    # and an automatic warm-up that could not reach 5 relaxation times is refused at once
    with pytest.raises(sonine.ParameterError, match="max_warmup"):
        md.md(Tb_star=1e6, alpha=0.5, mass_ratio=1.0, grains=200, max_warmup=50, time=5)
    # so is a measurement shorter than two blocks of 2 relaxation times (12.2 t_mf here):
    # it would have no error bar (formerly "T_star was not measured" after the run)
    with pytest.raises(sonine.ParameterError, match="time = 10 mean free times is too short"):
        md.md(Tb_star=1e6, alpha=0.5, mass_ratio=1.0, grains=200, time=10, field=0)


def test_automatic_warmup_at_Tb_star_1e6_reaches_the_steady_state():
    # the reproducer of a fixed 10 t_mf warm-up: T* = 172,438 against the theory's 44,616;
    # the automatic warm-up (at least 5 relaxation times of T, 61 t_mf here, then the
    # plateau test) must measure the steady state: 5 standard errors plus 10 %.  The MD's
    # steady state lies 6.7(4) % above Enskog's here (T* = 47,605(177), N = 200, seed 9;
    # the weakly driven gas, gamma* = 0.006, in a box of 10 mean free paths: docs/md.md),
    # where the DSMC agrees with the theory; a start not relaxed is 4 times off
    r = md.md(Tb_star=1e6, alpha=0.5, mass_ratio=1.0, grains=200, time=100, field=0, seed=9)
    T_th = float(sonine.state(Tb_star=1e6, alpha=0.5, mass_ratio=1.0)["T_star"])
    relax = 1 / R._relax_rate(md.mapping(Tb_star=1e6, alpha=0.5, mass_ratio=1.0))   # 12.2
    assert r["warmup"]["passed"] and r["warmup"]["time"] >= 5 * relax
    assert abs(r["T_star"].value / T_th - 1) < 5 * r["T_star"].stderr / T_th + 0.10


# ------------------------------------------------------------------------------------------
# End-to-end runs
# ------------------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def equal_run():
    return md.md(alpha=0.5, mass_ratio=1.0, grains=300, time=15, field_time=15, field=0.2,
                 msd_window=8, seed=3, **SHORT)


def test_end_to_end_mechanically_equal(equal_run):
    r = equal_run
    th = sonine.converge(alpha=0.5, mass_ratio=1.0, order=2)
    for k in md.ESTIMATES:
        assert r[k].n > 0 and math.isfinite(r[k].value) and math.isfinite(r[k].stderr), k
    # identities of the estimators when all particles are tagged
    assert r["T0_over_T"].value == 1.0 and r["c0"].value == r["c"].value
    # linearity means what it means in the DSMC: lambda(2E)/lambda(E) - 1
    assert r["linearity"].value == pytest.approx(
        r["lambda_star_2E"].value / r["lambda_star"].value - 1, abs=1e-12)
    # T*: 5 standard errors plus 1 % for the soft contact at t_c = 0.04 t_mf and N = 300
    T_th = float(th["state"]["T_star"])
    assert abs(r["T_star"].value - T_th) < 5 * r["T_star"].stderr + 0.01 * T_th
    # D*: 5 standard errors plus 5 % (finite t_c, the MSD window, velocity correlations
    # beyond Enskog at phi = 0.1, which the study measures at the 2 % level); the
    # Green-Kubo D* of the same run within the same allowance
    D_th = float(th["orders"]["D_star"][-1])
    for k in ("D_star", "D_star_gk"):
        assert abs(r[k].value - D_th) < 5 * r[k].stderr + 0.05 * D_th, k
    # Z and the collision rate: near the Enskog values (the driven inelastic fluid's pair
    # correlation at contact exceeds Carnahan-Starling's; docs/md.md measures +14 % at this
    # point), so only the range [1, 1.3] of Enskog is asserted, within 5 errors
    for k, ref in (("Z", r["run"]["Z_enskog"] - 1), ("coll_freq", 1.0)):
        v = r[k].value - (1 if k == "Z" else 0)
        assert 1 - 5 * r[k].stderr / ref < v / ref < 1.3 + 5 * r[k].stderr / ref, k
    assert abs(r["eps0"].value - 1) < 5 * r["eps0"].stderr + 0.05
    assert r["perf"]["atom_steps_per_s"] > 0 and r["perf"]["steps"] > 0
    assert r["warmup"]["passed"] and r["warmup"]["time"] >= 5


def test_json_has_the_dsmc_shape_and_no_nan(equal_run):
    j = md.to_json(equal_run)
    s = json.dumps(j, allow_nan=False)           # raises on NaN or inf
    j = json.loads(s)
    assert isinstance(j, list) and len(j) == 1
    pt = j[0]
    assert list(pt["params"])[:7] == ["d", "phi", "Tb_star", "alpha", "alpha0", "mass_ratio",
                                      "size_ratio"]
    for k in md.ESTIMATES:
        assert set(pt[k]) == {"value", "stderr", "bias", "bias_err", "extrapolated"}, k
    for k in ("grains", "intruders", "time", "warmup", "dt", "contact_time"):
        assert k in pt["run"], k
    assert pt["warmup"]["passed"] and len(pt["warmup"]["series"]["Z"]) > 3
    assert pt["interrupted"] == 0
    # a missing estimate is null, never NaN
    partial = dict(equal_run)
    partial["lambda_star"] = A.NONE
    partial["run"] = dict(partial["run"], Z_enskog=math.nan)
    j = json.loads(json.dumps(md.to_json(partial), allow_nan=False))
    assert j[0]["lambda_star"]["value"] is None and j[0]["run"]["Z_enskog"] is None


def test_md_returns_a_result_whose_to_dict_is_the_tools_json(equal_run):
    """md.md returns a result object (attribute access, params, a repr with the main numbers)
    whose to_dict() is what sonine-md --format json prints for the run (md.to_json)."""
    r = equal_run
    assert r.D_star is r["D_star"] and r.params.alpha == 0.5 and r.run.grains == 300
    assert "D_star = %.6g +- %.2g" % (r.D_star.value, r.D_star.stderr) in repr(r)
    assert json.dumps(r.to_dict(), allow_nan=False) == json.dumps(md.to_json(r), allow_nan=False)


# The measured times of a run, the only numbers that differ between two runs of one seed
# (LAMMPS with one process is deterministic: the same input gives the same trajectory).
MEASURED_TIMES = ("wall_s", "lammps_s", "atom_steps_per_s")


@needs_tool
def test_md_to_dict_is_a_sonine_md_process_json(tmp_path):
    """md.md(...).to_dict() and the JSON of a sonine-md process with the same options are
    the same object (keys, order, numbers bit for bit), the measured times aside: the tool's
    options map onto md.md's parameters and defaults with nothing lost or added."""
    args = ["--format", "json", "--alpha", "1", "--mass-ratio", "1", "--grains", "100",
            "--time", "4", "--field", "0", "--msd-window", "2", "--seed", "5",
            "--min-warmup", "5"]
    p = _tool(args, cwd=str(tmp_path), timeout=300)
    assert p.returncode == 0, p.stderr
    tool = json.loads(p.stdout)
    r = md.md(alpha=1.0, mass_ratio=1.0, grains=100, time=4, field=0, msd_window=2, seed=5,
              min_warmup=5)
    ours = json.loads(json.dumps(r.to_dict(), allow_nan=False))
    for j in (tool, ours):
        for k in MEASURED_TIMES:
            assert j[0]["perf"].pop(k) > 0, k
    assert ours == tool and json.dumps(ours) == json.dumps(tool)  # the same keys in order


def test_end_to_end_tracer_intruders():
    r = md.md(alpha=0.5, mass_ratio=2.0, grains=400, intruders=20, time=15, field=0,
              msd_window=8, seed=5, **SHORT)
    st = sonine.state(alpha=0.5, mass_ratio=2.0)
    assert r["run"]["intruders"] == 20 and r["run"]["particles"] == 420
    # 20 intruders: loose, 5 errors + 2 % (the theory's T0/T - 1 is -1.1 %)
    assert abs(r["T0_over_T"].value - float(st["T0_over_T"])) < 5 * r["T0_over_T"].stderr + 0.02
    assert abs(r["T_star"].value - float(st["T_star"])) < 5 * r["T_star"].stderr + 0.01
    assert not r["lambda_star"].n                  # no field: lambda not measured (null)


def test_elastic_limit_with_spectrum():
    # alpha = alpha0 = 1 with the bath: equilibrium at T = T_b (any density), c = 0, and the
    # Einstein relation is exact, eps = 1 at omega = 0 and at every omega (R = C/T); an
    # independent check of the Langevin mapping (damp = 1/gamma, noise of fix langevin) and
    # of the response's impulses (the LAMMPS sign hash against kick_signs)
    r = md.md(alpha=1.0, mass_ratio=1.0, Tb_star=1.7, phi=0.2, grains=300, time=30,
              field_time=15, field=0.2, msd_window=8, seed=7, spectrum=True, spectrum_time=40,
              **SHORT)
    # 5 standard errors plus 0.5 %: the velocity Verlet treatment of the friction biases
    # T by O(gamma dt) = 2e-3 here
    assert abs(r["T_star"].value / 1.7 - 1) < 5 * r["T_star"].stderr / 1.7 + 0.005
    assert abs(r["c"].value) < 5 * r["c"].stderr + 1e-3
    assert abs(r["eps"].value - 1) < 5 * r["eps"].stderr + 0.03
    sr = r["spectrum_run"]
    # half of each impulse is in the kick's own sample (velocity Verlet): 2 x lag 0 = 1 to
    # the noise of 300 particles x ~80 kicks (0.1/0.1 v_th impulse: ~0.07)
    assert sr["R0_check"] == pytest.approx(1.0, abs=0.25)
    assert r["spectrum_series"]["C_star"][0] == pytest.approx(1.0, rel=0.05)   # C*(0) = T0/T
    # eps(omega) = 1 at the low frequencies, where the response is resolved (5 sigma + 5 %)
    lo = [s for s in r["spectrum"] if s["omega"] <= 1.5]
    for s in lo:
        assert abs(s["eps"] - 1) < 5 * s["eps_stderr"] + 0.05, s
    # D*(0) of the spectrum is the Green-Kubo integral over the window: near D_star_gk
    assert r["spectrum"][0]["D_re"] == pytest.approx(r["D_star_gk"].value, rel=0.15)


def test_kick_signs_are_balanced_and_independent():
    ids = np.arange(1, 20001)
    s = md.kick_signs(ids[:, None], np.arange(64)[None, :])          # (atoms, kicks)
    # mean and correlations of +-1 signs over 1.28e6 draws: 4 sigma of 1/sqrt(n)
    assert abs(s.mean()) < 4 / math.sqrt(s.size)
    c_kick = np.mean(s[:, 1:] * s[:, :-1])      # successive kicks of one atom
    c_atom = np.mean(s[1:] * s[:-1])            # neighbouring ids at one kick
    assert abs(c_kick) < 4 / math.sqrt(s[:, 1:].size) and abs(c_atom) < 4 / math.sqrt(s[1:].size)


def test_parameter_errors():
    with pytest.raises(ValueError, match="phi"):
        md.md(phi=0.6)
    with pytest.raises(ValueError, match="contact_time"):
        md.md(contact_time=0)
    with pytest.raises(ValueError, match="d = 2"):
        md.md(d=2, R=1, R0=1)
    with pytest.raises(ValueError, match="msd_window"):
        md.md(alpha=0.5, mass_ratio=1.0, grains=100, time=5, msd_window=32)
    with pytest.raises(ValueError, match="use grains"):
        md.md(particles=1000)
    # a yes/no option is True or False: 'no' was taken as True (sonine._numbers.as_flag)
    for bad in ("no", 0, 1.0):
        with pytest.raises(sonine.ParameterTypeError, match="calibrate = .* is not True or False"):
            md.md(calibrate=bad)
    with pytest.raises(ValueError, match="tau0 is set"):
        md.md(tau0=-5)
    with pytest.raises(ValueError, match="freely cooling"):
        md.md(alpha=0.5, gamma_star=0, gamma0_star=0)
    with pytest.raises(ValueError, match="field = 0.05 with gamma_star = gamma0_star = 0"):
        md.md(alpha=1.0, mass_ratio=1.0, gamma_star=0, gamma0_star=0, field=0.05)
    # cost: a run beyond an hour at the nominal rate warns before LAMMPS starts
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(RuntimeWarning, match="may take up to"):
            md.md(alpha=0.5, mass_ratio=1.0, contact_time=0.001, field=0.2)


def test_trust_checks_on_results():
    base = dict(T_star=A.Estimate(1.0, 0.01, n=10), D_star=A.Estimate(0.5, 0.01, n=10))
    res = {k: A.NONE for k in md.ESTIMATES}
    res.update(base, run=dict(warmup=10.0))
    m, o, pl = R.prepare(dict(alpha=0.5, mass_ratio=1.0), dict(field=0.2, **SHORT))

    def fails(match, **kw):
        r = dict(res, **kw)
        with pytest.raises(sonine.NumericalError, match=match):
            R.trust(r, m, o, pl)
    fails("not resolved", lambda_star=A.Estimate(0.5, 0.2, n=10))
    fails("not positive", lambda_star=A.Estimate(-0.5, 0.01, n=10))
    fails("linear regime", lambda_star=A.Estimate(0.5, 0.01, n=10),
          linearity=A.Estimate(0.05, 0.005, n=10))
    fails("temperature by", lambda_star=A.Estimate(0.5, 0.01, n=10),
          T_star_field=A.Estimate(1.08, 0.005, n=10))
    fails("lambda_star was not measured")            # the field phase's output is missing
    fails("not finite", lambda_star=A.Estimate(math.nan, 0.1, n=3))
    fails("drifts between the halves", lambda_star=A.Estimate(0.5, 0.01, n=10), steady_z=7.0)
    R.trust(dict(res, lambda_star=A.Estimate(0.5, 0.01, n=10)), m, o, pl)   # a good one passes
    # the long seed test's seed 403 (N = 500, 40 t_mf at E* = 0.2): linearity -0.255 +- 0.040
    # from 4 blocks, where twelve seeds scatter by 0.14 -- a valid run, not refused; the same
    # number resting on 64 blocks is a real 6-sigma effect and is refused
    lam = A.Estimate(0.5, 0.01, n=10)
    R.trust(dict(res, lambda_star=lam, linearity=A.Estimate(-0.255, 0.040, n=4)), m, o, pl)
    fails("linear regime", lambda_star=lam, linearity=A.Estimate(-0.255, 0.040, n=64))


def test_significance_cut_is_students_t():
    # textbook quantiles of Student's t (an independent route: printed tables, 6 digits):
    # t(0.975; 3) = 3.182446, t(0.995; 10) = 3.169273, t(0.9995; 20) = 3.849516,
    # t(0.975; 1) = 12.706205, t(0.95; 2) = 2.919986
    for p, dof, t in ((0.025, 3, 3.182446), (0.005, 10, 3.169273), (0.0005, 20, 3.849516),
                      (0.025, 1, 12.706205), (0.05, 2, 2.919986)):
        assert A.student_tail(t, dof) == pytest.approx(p, rel=2e-6)   # 6-digit tables
    # the normal limit and the few-block growth: 4 normal errors stay 4 with many blocks
    # (to 1/(4 dof) at first order), become 33 with 4 blocks; no error from 1 block
    assert A.significance_cut(4.0, 10 ** 6) == pytest.approx(4.0, rel=1e-5)
    assert A.significance_cut(4.0, 1001) == pytest.approx(4.0 * (1 + 17 / 4000), rel=1e-3)
    assert 30 < A.significance_cut(4.0, 4) < 35
    assert A.significance_cut(4.0, 1) == math.inf
    cuts = [A.significance_cut(4.0, n) for n in (2, 4, 8, 16, 64, 1000)]
    assert all(a > b for a, b in zip(cuts, cuts[1:]))


def test_readers_drop_a_truncated_end(tmp_path):
    wd = tmp_path / "run"
    md.md(alpha=1.0, mass_ratio=1.0, grains=100, time=4, field=0, msd_window=2,
          workdir=str(wd), **SHORT)
    steps, x = md.read_dump(str(wd / "pos_free.bin"), 4)
    raw = (wd / "pos_free.bin").read_bytes()
    (wd / "cut.bin").write_bytes(raw[:len(raw) - 100])
    s2, x2 = md.read_dump(str(wd / "cut.bin"), 4)
    assert len(s2) == len(steps) - 1 and np.array_equal(x2, x[:-1])
    assert x.shape[1] == 100 and np.all(np.diff(steps) > 0)
    rows = md.read_samples(str(wd / "samples_free.txt"), A.NBASE)
    txt = (wd / "samples_free.txt").read_text()
    (wd / "cut.txt").write_text(txt[:-5])
    assert len(md.read_samples(str(wd / "cut.txt"), A.NBASE)) == len(rows) - 1


# ------------------------------------------------------------------------------------------
# The tool: exit status and messages, shutdown
# ------------------------------------------------------------------------------------------

def _tool(args, **kw):
    return subprocess.run([sys.executable, TOOL] + args, capture_output=True, text=True, **kw)


@needs_tool
@pytest.mark.parametrize("args,rc,word", [
    (["--alpha", "1.5"], 2, "alpha"), (["--phi", "0"], 2, "phi"),
    (["--steps-per-contact", "2"], 2, "steps_per_contact"),
    (["--particles", "500"], 2, "use grains"), (["--x0", "0.05"], 2, "use intruders"),
    (["--blocks", "16"], 2, "block analysis"),
    (["--grains", "500", "--time", "20", "--field-time", "20", "--msd-window", "5",
      "--intruders", "25", "--field", "0.2"], 2, "would not be resolved"),
    (["--field", "1e-12"], 2, "field"), (["--field", "50"], 2, "field"),
    (["--tau0", "-5"], 2, "tau0 is set"), (["--Tb-star", "1e-9"], 2, "contact_time"),
    (["--Tb-star", "1e-6"], 2, "contact_time"), (["--contact-time", "1e-6"], 2, "atom-steps"),
    (["--workdir", "/dev/null"], 2, "not a folder"), (["--workdir", ""], 2, "workdir"),
    (["--mpirun", "/nonexistent", "--np", "2", "--mass-ratio", "1", "--grains", "100",
      "--time", "2", "--field", "0"], 2, "mpirun"),
    (["--lmp", "/nonexistent"], 2, "lmp"),
    (["--lmp", "/bin/true", "--mass-ratio", "1", "--alpha", "1", "--grains", "100", "--time",
      "2", "--field", "0"], 1, "no LAMMPS log"),
    (["--d", "2"], 2, "three-dimensional"),
    (["--gamma-star", "0", "--gamma0-star", "0"], 2, "freely cooling"),
])
def test_tool_refuses_with_a_message(args, rc, word):
    p = _tool(args)
    assert p.returncode == rc and word in p.stderr, (args, p.returncode, p.stderr)
    assert "Traceback" not in p.stderr


@needs_tool
def test_tool_refuses_an_existing_file_as_workdir(tmp_path):
    f = tmp_path / "file"
    f.write_text("x")
    p = _tool(["--workdir", str(f)])
    assert p.returncode == 2 and "not a folder" in p.stderr


@needs_tool
def test_tool_dry_run_and_help():
    p = _tool(["--dry-run", "--phi", "0.45", "--mass-ratio", "1"])
    assert p.returncode == 0, p.stderr
    plan = json.loads(p.stdout)
    for k in ("steps_max", "atom_steps_max", "seconds_max", "bytes", "dt", "warmup_min"):
        assert plan[k] > 0, k
    h = _tool(["--help"])
    assert h.returncode == 0
    # every option is listed
    for opt in ("--phi", "--alpha", "--gamma-star", "--grains", "--intruders", "--field",
                "--contact-time", "--warmup", "--max-warmup", "--spectrum", "--kick", "--np",
                "--workdir", "--dry-run"):
        line = [l for l in h.stdout.splitlines() if l.strip().startswith(opt)]
        assert line, opt
    # and every option of the parser (physical ones included) has a description of its own
    from sonine.md import _cli
    for a in _cli._parser()._actions:
        if a.help != "==SUPPRESS==":
            assert a.help and len(a.help) > 10, a.option_strings


def _children(pid):
    """pids of the processes whose parent is pid (from /proc)."""
    out = []
    for d in os.listdir("/proc"):
        if d.isdigit():
            try:
                with open("/proc/%s/stat" % d) as fh:
                    st = fh.read().rsplit(")", 1)[1].split()
                if int(st[1]) == pid and st[0] != "Z":
                    out.append(int(d))
            except (OSError, IndexError, ValueError):
                pass
    return out


def _alive(pid):
    try:
        with open("/proc/%d/stat" % pid) as fh:
            return fh.read().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


def _wait_for_lammps(p, timeout=60):
    t0 = time.time()
    while time.time() - t0 < timeout:
        kids = [c for c in _children(p.pid)]
        if kids:
            time.sleep(1.0)            # inside the warm-up
            return kids
        time.sleep(0.1)
    raise AssertionError("LAMMPS did not start")


LONG_RUN = ["--alpha", "1", "--mass-ratio", "1", "--grains", "500", "--time", "1000", "--field", "0"]


@needs_tool
@pytest.mark.parametrize("sig,np_", [(signal.SIGTERM, 1), (signal.SIGINT, 1),
                                     (signal.SIGTERM, 2)])
def test_tool_signal_ends_lammps_and_prints_what_was_measured(tmp_path, sig, np_):
    env = dict(os.environ, TMPDIR=str(tmp_path))
    p = subprocess.Popen([sys.executable, TOOL] + LONG_RUN + ["--np", str(np_), "--format",
                                                             "json"],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    kids = _wait_for_lammps(p)
    grandkids = [g for k in kids for g in _children(k)]
    p.send_signal(sig)
    out, err = p.communicate(timeout=60)
    assert p.returncode == 1 and "Traceback" not in err, err
    assert "interrupted" in err
    j = json.loads(out)
    assert j[0]["interrupted"] == 1 and j[0]["params"]["phi"] == 0.1
    time.sleep(0.5)
    for k in kids + grandkids:
        assert not _alive(k), "process %d outlived sonine-md" % k
    left = [f for f in os.listdir(tmp_path) if f.startswith("sonine-md")]
    assert left == [], "temporary files left behind"     # (OpenMPI keeps its session folder)


@needs_tool
def test_killed_tool_leaves_no_lammps(tmp_path):
    p = subprocess.Popen([sys.executable, TOOL] + LONG_RUN, stdout=subprocess.DEVNULL,
                         stderr=subprocess.DEVNULL, env=dict(os.environ, TMPDIR=str(tmp_path)))
    kids = _wait_for_lammps(p)
    p.kill()                            # no handler runs: the kernel's death signal must
    p.wait()
    t0 = time.time()
    while any(_alive(k) for k in kids) and time.time() - t0 < 10:
        time.sleep(0.1)
    assert not any(_alive(k) for k in kids), "LAMMPS outlived a killed sonine-md"
