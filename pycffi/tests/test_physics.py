"""Exact anchors of the model through the bindings (independent of the code paths inside):
they also catch a parameter routed to the wrong C field."""
import numpy as np

import sonine

# The paper's model: linearised reference at P = 2 (the paper's state), Maxwellian grains.
PAPER = dict(reference="paper", ref_order=2, grain_model="maxwellian")


def test_elastic_with_bath_is_at_equilibrium():
    # alpha = alpha0 = 1: T = T0 = T_b and Maxwellians, so every Einstein ratio is 1.
    # Tolerances: the state comes from a root finder converged to ~1e-12 relative.
    Tb = np.array([0.5, 1.0, 4.0])
    r = sonine.converge(alpha=1.0, Tb_star=Tb, mass_ratio=[[0.5], [2.0]], order=6)
    np.testing.assert_allclose(r["state"]["T_star"], np.broadcast_to(Tb, (2, 3)), rtol=1e-10)
    np.testing.assert_allclose(r["state"]["T0_over_T"], 1.0, rtol=1e-10)
    np.testing.assert_allclose(r["state"]["c"], 0.0, atol=1e-12)
    np.testing.assert_allclose(r["state"]["c0"], 0.0, atol=1e-12)
    np.testing.assert_allclose(r["orders"]["eps"], 1.0, rtol=1e-10)
    np.testing.assert_allclose(r["orders"]["eps0"], 1.0, rtol=1e-10)


def test_mechanically_equal_intruders():
    # m0 = m, sigma0 = sigma, alpha0 = alpha (the default): the intruders are grains, so
    # T0 = T and c0 = c.  This fails if alpha0 does not follow alpha in the bindings.
    alpha = np.linspace(0.3, 0.95, 6)
    s = sonine.state(alpha=alpha, mass_ratio=1.0, size_ratio=1.0)
    np.testing.assert_allclose(s["T0_over_T"], 1.0, rtol=1e-9)
    np.testing.assert_allclose(s["c0"], s["c"], rtol=1e-8, atol=1e-12)
    np.testing.assert_allclose(s["chi0"], s["chi"], rtol=1e-14)


def test_overrides_reach_the_library():
    s = sonine.state(tau0=1.3, c0=0.02, gamma0_star=2.5, chi=1.7, R=3.0)
    assert s["T0_over_T"] == 1.3 and s["c0"] == 0.02 and s["gamma0_star"] == 2.5
    assert s["chi"] == 1.7 and s["R"] == 3.0


def test_einstein_ratio_with_zero_c0():
    # With c0 forced to 0 on the paper's state the reference intruder distribution is
    # Maxwellian and eps0 = 1 at every order (physics notes, sec. 5); rounding of the order-6
    # solves only.  (In the full model b_3, b_4, ... stay free, so eps0 != 1 there.)
    r = sonine.converge(alpha=np.linspace(0.3, 0.9, 4), c0=0.0, order=6, **PAPER)
    np.testing.assert_allclose(r["orders"]["eps0"], 1.0, rtol=1e-13)


def test_transport_ratio_routes_agree():
    """On the paper's model at N = 2 the ratio comes from the closed forms
    (sonine_closed_form_elastic_ratio); any other model or order from the library's
    sonine_table_elastic_ratio.  Rebuilt here from two converge calls (D ~ D* sqrt(T*)) it
    must agree with both routes (observed ~4e-16; 1e-13 covers the 2x2 solves' rounding)."""
    alpha = np.linspace(0.2, 1.0, 5)
    m = np.array([[0.5], [2.0]])
    c_route = sonine.transport_ratio(alpha=alpha, mass_ratio=m, order=2, **PAPER)
    r = sonine.converge(alpha=alpha, mass_ratio=m, order=2, **PAPER)
    e = sonine.converge(alpha=1.0, mass_ratio=m, order=2, **PAPER)
    D = r["orders"]["D_star"][..., 1] * np.sqrt(r["state"]["T_star"])
    D1 = e["orders"]["D_star"][..., 1] * np.sqrt(e["state"]["T_star"])
    np.testing.assert_allclose(D / D1, c_route["D_ratio"], rtol=1e-13)
    # the table route on the paper's model at N = 2 (P = 3: the table needs a P, the corner
    # at N = 2 then sees b_3, so only approximately): and on the full model at N = 6
    rf = sonine.converge(alpha=alpha, mass_ratio=m, order=6)
    ef = sonine.converge(alpha=1.0, mass_ratio=m, order=6)
    hi = sonine.transport_ratio(alpha=alpha, mass_ratio=m, order=6)
    Df = rf["orders"]["D_star"][..., -1] * np.sqrt(rf["state"]["T_star"])
    Df1 = ef["orders"]["D_star"][..., -1] * np.sqrt(ef["state"]["T_star"])
    np.testing.assert_allclose(Df / Df1, hi["D_ratio"], rtol=1e-13)
    assert hi["D_ratio"].shape == (2, 5)
    np.testing.assert_allclose(hi["D_ratio"][:, -1], 1.0, rtol=1e-13)  # alpha = 1 itself
    # the converged ratio stays near the second-order one (Sonine corrections are small here:
    # |D[6]/D[2] - 1| < 1e-3 over this grid, see converge's orders)
    np.testing.assert_allclose(hi["D_ratio"], c_route["D_ratio"], rtol=2e-3)


def test_reference_state_at_p2_paper_model_is_the_default():
    """The arbitrary-order reference solver, linearised at P = 2, is (2.15) and (3.14)-(3.15)
    again; it is a different solver (moment equations by quadrature, Newton/secant), so the
    agreement is that of two root finders converged to ~1e-12."""
    alpha = np.linspace(0.3, 1.0, 4)
    m = np.array([[0.5], [2.0]])
    ref = sonine.converge(alpha=alpha, mass_ratio=m, order=6, **PAPER)
    base = sonine.state(alpha=alpha, mass_ratio=m)
    for key in ("T_star", "T0_over_T"):
        np.testing.assert_allclose(ref["state"][key], base[key], rtol=1e-10)
        np.testing.assert_allclose(ref["paper_state"][key], base[key], rtol=0)
    for key in ("c", "c0"):
        np.testing.assert_allclose(ref["state"][key], base[key], rtol=1e-8, atol=1e-12)


def test_full_reference_state_moves_eps0_slightly():
    # b_3 and the nonlinear terms change eps0 - 1 by about 1 % of itself (docs/engine.md:
    # -1.4585e-4 with b2 only, -1.4759e-4 with the full P = 6 state) but leave eps0 within
    # 1e-3 of 1 in the default case.
    base = sonine.converge(order=12, **PAPER)["orders"]["eps0"][-1]
    full = sonine.converge(order=12, ref_order=6)["orders"]["eps0"][-1]
    assert abs(full - base) > 1e-7
    assert abs(full - 1) < 1e-3 and abs((full - 1) / (base - 1) - 1) < 0.05


def test_table_against_converge():
    """sonine_table_compute builds the (N, P) grid from the reference solver and the engine;
    its P = 2 row with the linearised model is the paper's state (root finders ~1e-12, see
    above), and its corner is converge with reference=P_max (same calls: rounding only)."""
    alpha = np.array([0.4, 0.9])
    t = sonine.table(alpha=alpha, order=5, ref_order=6, reference="paper", grain_model="maxwellian")
    assert t["D_star"].shape == (2, 5, 5) and list(t["P"]) == [2, 3, 4, 5, 6]
    base = sonine.converge(alpha=alpha, order=5, **PAPER)
    np.testing.assert_allclose(t["D_star"][:, 0, :], base["orders"]["D_star"], rtol=1e-10)
    np.testing.assert_allclose(t["eps0"][:, 0, :], base["orders"]["eps0"], rtol=1e-10)
    corner = sonine.converge(alpha=alpha, order=5, ref_order=6, reference="paper",
                             grain_model="maxwellian")
    np.testing.assert_allclose(t["eps0"][:, -1, :], corner["orders"]["eps0"], rtol=1e-12)
    np.testing.assert_allclose(t["eps0_minus_1"], t["eps0"][:, -1, -1] - 1, rtol=1e-12)
    assert np.all(t["consistent"]) and np.all(t["n_valid"] == 5)
    # The small table's error estimate must cover the distance to a much larger table's
    # value (observed: 0.3-1.5 % of the estimate, i.e. the estimate is conservative).
    big = sonine.table(alpha=alpha, order=10, ref_order=12, reference="paper", grain_model="maxwellian")
    assert np.all(np.abs(t["eps0_minus_1"] - big["eps0_minus_1"]) <= t["eps0_error"])
    assert np.all(big["eps0_error"] < t["eps0_error"])


def test_default_table_is_converge():
    """table() and converge() share the defaults (order 10, full reference to P = 11, the
    grains' series in the collisions): converge's best estimate is table's corner exactly."""
    t = sonine.table(alpha=0.3)
    r = sonine.converge(alpha=0.3)
    assert list(t["P"])[-1] == 11 and list(t["N"])[-1] == 10
    assert t["eps0_minus_1"] == r["eps0_best"]["value"] - 1
    assert t["eps0_error"] == r["eps0_best"]["error"]
    assert t["shift_grain_model"] == r["eps0_best"]["shift_grain_model"]
    # the measurement: -2.50525e-4 (full model) and -2.50434e-4 with Maxwellian grains
    assert abs(t["eps0_minus_1"] + 2.50525e-4) < 1e-9
    assert abs(t["eps0_minus_1"] + t["shift_grain_model"] + 2.50434e-4) < 1e-9


def test_shifts_on_access_are_the_tables_and_run_no_point_again():
    """converge()'s eps0_best shifts, read after the call, are table()'s (one pass with the
    shifts) bit for bit at every point of a broadcast sweep, and reading them solves the
    corners the points left (sonine_py_converge_shifts), not the points again
    (sonine_py_converge)."""
    from sonine import _core
    kw = dict(alpha=[0.3, 0.7, 0.95], mass_ratio=[[0.5], [5.0]])
    t = sonine.table(**kw)
    r = sonine.converge(**kw)
    real, calls = _core.lib, []

    class Counted:
        def __getattr__(self, name):
            calls.append(name)
            return getattr(real, name)

    _core.lib = Counted()
    try:
        sr, sg = r["eps0_best"]["shift_reference"], r["eps0_best"]["shift_grain_model"]
    finally:
        _core.lib = real
    assert "sonine_py_converge" not in calls and "sonine_py_converge_shifts" in calls
    assert sr.shape == (2, 3) and np.all(np.isfinite(sr)) and np.all(np.isfinite(sg))
    assert np.array_equal(sr, t["shift_reference"]) and np.array_equal(sg, t["shift_grain_model"])
