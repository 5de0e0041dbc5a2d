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
