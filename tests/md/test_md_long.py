"""Long molecular-dynamics checks (label "long"): the hard-sphere mapping at phi = 0.1
against the theory with a larger system and a shorter contact."""
import sonine
import sonine.md as md


def test_phi_0_1_equal_intruders_against_the_theory():
    r = md.md(alpha=0.5, mass_ratio=1.0, particles=1000, time=60, field_time=60, warmup=10,
              contact_time=0.02, field=0.2, seed=11)
    th = sonine.converge(alpha=0.5, mass_ratio=1.0, order=10)
    T_th = float(th["state"]["T_star"])
    D_th = float(th["orders"]["D_star"][-1])
    # 4 standard errors plus the documented MD allowance at phi = 0.1 (docs/md.md):
    # 0.5 % in T* (soft contact at t_c = 0.02 t_mf, finite N) and 3 % in D*
    assert abs(r["T_star"].value - T_th) < 4 * r["T_star"].err + 0.005 * T_th
    assert abs(r["D_star"].value - D_th) < 4 * r["D_star"].err + 0.03 * D_th
    assert abs(r["eps0"].value - 1) < 4 * r["eps0"].err + 0.03


def test_phi_0_3_beyond_enskog_and_the_elastic_control():
    # docs/md.md: at phi = 0.3 the MD self-diffusion lies well below Enskog's (velocity
    # correlations; D_MD/D_E = 0.93(1) with the 32 t_mf window): held to 2 standard errors
    # below 1.  The elastic control, where the Einstein relation is exact in linear response,
    # to 4 standard errors plus 5 % (the window's and the field's systematic effects on D and
    # lambda, measured at 2-5 % at this density).
    opts = dict(phi=0.3, mass_ratio=1.0, particles=2000, time=150, field_time=120, field=0.2,
                steps_per_contact=25, contact_time=0.04, msd_window=32)
    r = md.md(alpha=0.5, seed=72, **opts)
    D_E = float(sonine.converge(alpha=0.5, mass_ratio=1.0, phi=0.3, order=10,
                                ref_order=11)["orders"]["D_star"][-1])
    assert r["D_star"].value / D_E < 1 - 2 * r["D_star"].err / D_E
    control = md.md(alpha=1.0, seed=71, **opts)
    assert abs(control["eps"].value - 1) < 4 * control["eps"].err + 0.05
