"""Long molecular-dynamics checks (label "long", about 15 minutes on a free core): the seed
scatter of short runs against their reported errors (a chi^2 that fails when the errors are
too small), the bath-free hard-sphere fluid against Carnahan-Starling and its self-diffusion
(after the Yeh-Hummer correction) against Speedy's at phi = 0.1 and against the committed
control at 0.3 and 0.45, the elastic control with the bath (eps = 1 exactly), and phi = 0.1
against the converged theory."""
import math

import numpy as np
import pytest

import sonine
import sonine.md as md
from sonine.md._mapping import fluid

# chi^2 quantile for the seed test: 99.9 % of a chi^2 with k degrees of freedom, by the
# Wilson-Hilferty approximation (good to 1 % at k >= 10)
def _chi2_q999(k):
    z = 3.090232
    return k * (1 - 2 / (9 * k) + z * math.sqrt(2 / (9 * k))) ** 3


def test_seed_scatter_is_covered_by_the_errors():
    # twelve independent seeds of a short run; for each estimate the deviation of each seed
    # from the twelve's weighted mean, in its reported errors, is a Student t with (blocks -
    # 1) degrees of freedom when the errors are right (an error from 6 blocks is itself
    # uncertain, and (x - mean)^2/err^2 has the mean 5/3, not 1): each is mapped to the
    # normal deviate of the same tail, and the pooled chi^2 of those over five estimates
    # (55 degrees of freedom) must lie below its 99.9 % quantile (errors 1.3 times too small
    # fail) and above its 0.1 % quantile (errors too large by 1.3 fail too).  Measured on
    # the test machine: 91.7 (bound 93.2); the contact rate's share is 29.3 of 11 degrees of
    # freedom (docs/md.md, "Estimators and error bars")
    from statistics import NormalDist
    from sonine.md import _analysis as A
    keys = ("T_star", "Z", "coll_freq", "D_star", "lambda_star")
    vals = {k: [] for k in keys}
    for seed in range(401, 413):
        r = md.md(alpha=0.5, mass_ratio=1.0, grains=500, time=40, field_time=40, field=0.2,
                  msd_window=8, seed=seed, min_warmup=10)
        for k in keys:
            vals[k].append((r[k].value, r[k].stderr, r[k].n))
    chi2, dof = 0.0, 0
    for k in keys:
        v = np.array(vals[k], float)
        w = 1 / v[:, 1] ** 2
        mean = (w * v[:, 0]).sum() / w.sum()
        for x, e, n in v:
            z = -NormalDist().inv_cdf(A.student_tail(abs(x - mean) / e, int(n) - 1))
            chi2 += z * z
        dof += len(v) - 1
    lo = 2 * dof - _chi2_q999(dof)            # the 0.1 % quantile, symmetric to first order
    assert lo < chi2 < _chi2_q999(dof), (chi2, dof, vals)


def speedy(phi):
    """Speedy's fit D/D_B = (1 - rho/1.09)(1 + rho^2 (0.4 - 0.83 rho^2)), rho = 6 phi/pi."""
    rho = 6 * phi / math.pi
    return (1 - rho / 1.09) * (1 + rho ** 2 * (0.4 - 0.83 * rho ** 2))


# D_inf/D_E1 of the bath-free fluid at t_c = 0.02 t_mf, N = 2000, seed 201
# (docs/data/md/controls.csv, docs/md.md): at phi = 0.3 and 0.45 it lies 9 % and 13 % above
# Speedy's fit, a departure docs/md.md reports; the test asserts that another seed
# reproduces the committed measurement, and Speedy only where they agree (phi = 0.1)
CONTROL = {0.3: (1.3366, 0.0096), 0.45: (0.938, 0.013)}


@pytest.mark.parametrize("phi", [0.1, 0.3, 0.45])
def test_bath_free_fluid_against_the_literature(phi):
    T, W = {0.1: (100, 16), 0.3: (150, 32), 0.45: (200, 64)}[phi]
    r = md.md(alpha=1.0, mass_ratio=1.0, gamma_star=0.0, gamma0_star=0.0, field=0.0,
              phi=phi, grains=2000, time=T, msd_window=W, seed=501, contact_time=0.02)
    m = md.mapping(alpha=1.0, mass_ratio=1.0, gamma_star=0.0, gamma0_star=0.0, phi=phi)
    cs = (1 + phi + phi ** 2 - phi ** 3) / (1 - phi) ** 3
    # Z against Carnahan-Starling: 4 errors plus 1 % (the soft contact at t_c = 0.02 t_mf
    # moves Z by < 1 %: Z/Z_CS - 1 = -0.008(2), -0.004(4), +0.002(4) in controls.csv)
    assert abs(r["Z"].value / cs - 1) < 4 * r["Z"].stderr / cs + 0.01
    assert abs(r["coll_freq"].value - 1) < 4 * r["coll_freq"].stderr + 0.02
    # D after Yeh-Hummer: D_inf = D_L + xi T/(6 pi eta L), eta of Enskog
    Tm = r["T_star"].value
    eta = fluid("enskog_viscosity", 3, phi, m["chi"], Tm)
    shift = fluid("yeh_hummer", Tm, eta, r["run"]["box"])
    D_inf = r["D_s"].value + shift
    D_E1 = 3.0 / (8 * m["n"]) * math.sqrt(Tm / math.pi) / m["chi"]
    ratio, err = D_inf / D_E1, r["D_s"].stderr / D_E1
    if phi in CONTROL:
        # another seed reproduces the committed control (4 combined errors; the block
        # errors' own uncertainty is covered by the factor 4)
        ref, ref_err = CONTROL[phi]
        assert abs(ratio - ref) < 4 * math.hypot(err, ref_err), (ratio, ref)
    else:
        # Speedy within 4 errors plus 5 %: the soft contact at t_c = 0.02 (D falls by 1 %
        # from t_c = 0.02 to 0.01 at phi = 0.1), the window, and the spread of the MD
        # Speedy's fit summarises (a few per cent)
        assert ratio == pytest.approx(speedy(phi) * m["chi"], abs=4 * err + 0.05 * ratio)


@pytest.mark.parametrize("phi", [0.3, 0.45])
def test_elastic_control_with_the_bath(phi):
    # alpha = 1 with the bath is equilibrium: eps = D/(T_b lambda) = 1 exactly in linear
    # response; a weak field and a long MSD window (docs/md.md: at phi = 0.45 the MSD needs
    # 64 t_mf and the field E* <~ 0.05); 4 errors plus 5 % for the residual field effect
    W = {0.3: 32, 0.45: 64}[phi]
    r = md.md(alpha=1.0, mass_ratio=1.0, phi=phi, grains=2000, time=200, msd_window=W,
              field=0.05, field_time=300, seed=502)
    assert abs(r["eps"].value - 1) < 4 * r["eps"].stderr + 0.05


def test_phi_0_1_equal_intruders_against_the_theory():
    r = md.md(alpha=0.5, mass_ratio=1.0, grains=1000, time=60, field_time=60,
              contact_time=0.02, field=0.2, seed=11)
    th = sonine.converge(alpha=0.5, mass_ratio=1.0, order=10)
    T_th = float(th["state"]["T_star"])
    D_th = float(th["orders"]["D_star"][-1])
    # 4 standard errors plus the documented MD allowance at phi = 0.1 (docs/md.md):
    # 0.5 % in T* (soft contact at t_c = 0.02 t_mf, finite N) and 3 % in D*
    assert abs(r["T_star"].value - T_th) < 4 * r["T_star"].stderr + 0.005 * T_th
    assert abs(r["D_star"].value - D_th) < 4 * r["D_star"].stderr + 0.03 * D_th
    assert abs(r["eps0"].value - 1) < 4 * r["eps0"].stderr + 0.03
