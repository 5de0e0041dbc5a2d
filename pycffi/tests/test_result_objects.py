"""What the public functions return: result objects with attribute access, params in every
result, the best estimate and the top order first class, and to_dict() in the shape of the
tool's JSON for the same call -- checked against the tools themselves (sonine-converge with
and without --table and --omega, sonine-dsmc): the same keys in the same order, and the same
numbers.  The tools print doubles with %.17g, which round-trips, so the exact computations
agree to rtol 1e-15 (4 ulp, as test_tool.py allows for a formatting path) and the DSMC, whose
random streams depend on the seed and the replica only, bit for bit (its measured wall time
aside)."""
import json
import math
import subprocess
import sys

import numpy as np
import pytest

import sonine
from conftest import run_tool

RTOL = 1e-15


def same(tool, ours, path="", rtol=RTOL, skip=()):
    """tool (parsed JSON) and ours (to_dict()) alike: the same keys in the same order, lists
    of the same length, equal strings, bools and nulls, numbers within rtol."""
    if path in skip:
        return
    if isinstance(tool, dict):
        assert isinstance(ours, dict), path
        assert list(ours) == list(tool), "%s: keys %s, the tool's %s" % (path, list(ours), list(tool))
        for k in tool:
            same(tool[k], ours[k], path + "." + k, rtol, skip)
    elif isinstance(tool, list):
        assert isinstance(ours, list) and len(ours) == len(tool), path
        for j, (a, b) in enumerate(zip(tool, ours)):
            same(a, b, "%s[%d]" % (path, j), rtol, skip)
    elif tool is None or isinstance(tool, (str, bool)) or isinstance(ours, (str, bool)):
        assert ours == tool and type(ours) is type(tool), (path, ours, tool)
    else:
        assert isinstance(ours, (int, float)) and not isinstance(ours, bool), (path, ours)
        if rtol == 0:
            assert ours == tool, (path, ours, tool)
        else:
            assert math.isclose(ours, tool, rel_tol=rtol, abs_tol=0), (path, ours, tool)


def test_same_sees_a_changed_key_a_number_and_an_order():
    same({"a": 1.0, "b": [1, "x"]}, {"a": 1.0, "b": [1, "x"]})
    for bad in ({"b": [1, "x"], "a": 1.0}, {"a": 1.0 + 1e-14, "b": [1, "x"]},
                {"a": 1.0, "b": [1, "y"]}, {"a": 1.0, "b": [1]}, {"a": 1.0, "c": [1, "x"]}):
        with pytest.raises(AssertionError):
            same({"a": 1.0, "b": [1, "x"]}, bad)


# The tool loops phi, Tb*, alpha, mass ratio, size ratio from outermost to innermost: the
# same axes in C order walk the same sequence.
@pytest.mark.parametrize("args, kwargs", [
    ((), {}),
    (("--estimator", "mc", "--samples", "2000", "--seed", "5"),
     dict(estimator="mc", samples=2000, seed=5)),
    (("--reference", "paper", "--grain-model", "maxwellian"),
     dict(reference="paper", grain_model="maxwellian")),
])
def test_converge_to_dict_is_the_tools_json(converge_tool, args, kwargs):
    tool = run_tool(converge_tool, "--format", "json", "--order", "4", "--alpha", "0.3,0.7",
                    "--mass-ratio", "0.5,2", *args)
    r = sonine.converge(order=4, alpha=[[0.3], [0.7]], mass_ratio=[0.5, 2.0], **kwargs)
    ours = json.loads(json.dumps(r.to_dict(), allow_nan=False))
    same(tool, ours)


def test_table_to_dict_has_the_tools_table_and_best_estimate(converge_tool):
    tool = run_tool(converge_tool, "--format", "json", "--order", "3", "--table", "--alpha",
                    "0.3,0.7")
    t = sonine.table(order=3, alpha=[0.3, 0.7])
    ours = json.loads(json.dumps(t.to_dict(), allow_nan=False))
    same([{k: p[k] for k in ("params", "table", "eps0_best")} for p in tool], ours)


def test_spectrum_to_dict_has_the_tools_spectrum_and_its_best_estimate(converge_tool):
    """The spectrum and spectrum_best (its corner with the truncation errors of eps0, eps,
    D*, lambda*): the same keys in the same order, numbers to RTOL; a frequency beyond the
    point's largest (1e200) null in both, the point itself kept whole (a partial point, not
    a failed one: errors="nan" gives it a nonzero status)."""
    run = subprocess.run([converge_tool, "--format", "json", "--order", "3", "--omega",
                          "0,0.5,4,1e200", "--alpha", "0.3,0.7"], capture_output=True, text=True,
                         timeout=120)
    assert run.returncode == 1, run.stderr  # 1: the refused frequency
    tool = json.loads(run.stdout)
    s = sonine.spectrum([0, 0.5, 4, 1e200], order=3, alpha=[0.3, 0.7], errors="nan")
    ours = json.loads(json.dumps(s.to_dict(), allow_nan=False))
    assert [b["omega"] for b in ours[0]["spectrum_best"]] == [0, 0.5, 4, 1e200]
    assert ours[0]["spectrum_best"][3]["eps_error"] is None
    same([{k: p[k] for k in ("params", "state", "spectrum_best")} for p in tool],
         [{k: p[k] for k in ("params", "state", "spectrum_best")} for p in ours])
    # the spectrum's rows: the tool prints the valid orders of every frequency, a refused
    # frequency's as nulls
    same([p["spectrum"] for p in tool], [p["spectrum"] for p in ours])
    # and the whole point in the tool's order: the sections the result holds, then the
    # partial point's notes (the library's message on the refused frequency)
    keys = ("params", "state", "spectrum", "spectrum_best", "notes")
    same([{k: p[k] for k in keys} for p in tool], ours)
    assert "1e+200 is outside its valid range" in ours[0]["notes"][0]


DSMC_CASE = dict(alpha=0.8, grains=300, intruders=200, time=20, seed=3)


def test_dsmc_to_dict_is_the_tools_json_bit_for_bit(dsmc_tool):
    tool = run_tool(dsmc_tool, "--format", "json", "--alpha", "0.8", "--grains", "300",
                    "--intruders", "200", "--time", "20", "--seed", "3")
    r = sonine.dsmc(**DSMC_CASE)
    ours = json.loads(json.dumps(r.to_dict(), allow_nan=False))
    # the wall time is measured, the one number that differs between two runs
    same(tool, ours, rtol=0, skip=("[0].perf.wall_s",))


def test_attributes_are_the_mapping_and_the_top_order_is_the_last():
    r = sonine.converge(order=4, alpha=[0.3, 0.5, 0.7])
    assert r.eps0_best.value is r["eps0_best"]["value"] and r.state.T_star is r["state"]["T_star"]
    np.testing.assert_array_equal(r.top.eps0, r["orders"]["eps0"][:, -1])
    np.testing.assert_array_equal(r.top.D_star, r["orders"]["D_star"][:, -1])
    # the best estimate has its error and its shifts by attribute
    b = r.eps0_best
    assert b.error.shape == (3,) and b.shift_reference.shape == (3,) and b.shift_grain_model.shape == (3,)
    t = sonine.table(order=4, alpha=0.3)
    assert t.top.eps0 == t["eps0"][-1, -1] and t.top.eps0 - 1 == t.eps0_minus_1
    s = sonine.spectrum([0.0, 2.0], order=4, alpha=0.3)
    np.testing.assert_array_equal(s.top.eps0, s["eps0"][:, -1])
    with pytest.raises(AttributeError, match="read-only"):
        r.eps0_best = 1


def test_repr_shows_the_main_numbers():
    r = sonine.converge(order=4, alpha=0.3)
    text = repr(r)
    assert "converge, one point" in text and "eps0_best(value=%.10g" % r.eps0_best.value in text
    assert "T_star = %.6g" % r.state.T_star in text
    d = sonine.dsmc(**DSMC_CASE)
    assert "D_star = %.6g +- %.2g" % (d.D_star.value, d.D_star.stderr) in repr(d)
    assert repr(sonine.state(alpha=[0.3, 0.5])).startswith("state, shape (2,) (alpha)")


def test_every_result_has_params_and_json():
    kw = dict(alpha=[0.3, 0.6], mass_ratio=2.0)
    results = [sonine.state(**kw), sonine.closed_form(**kw), sonine.transport_ratio(order=3, **kw),
               sonine.converge(order=3, **kw), sonine.table(order=3, **kw),
               sonine.spectrum([0.0, 1.0], order=3, **kw)]
    for r in results:
        assert list(r.params.alpha) == [0.3, 0.6] and list(r["params"]["mass_ratio"]) == [2, 2]
        json.dumps(r.to_dict(), allow_nan=False)
    # the former dicts' keys are kept: state's iteration is its quantities only
    assert list(results[0]) == ["T_star", "c", "T0_over_T", "c0", "gamma_star", "gamma0_star",
                                "chi", "chi0", "R", "R0"]
    d = sonine.dsmc(**DSMC_CASE)
    assert d.params.alpha == 0.8 and d.params.alpha0 == 0.8 and d.params.system == "suspension"
    # 100 mean free times of one replica: 16 windows, enough for the 16 jackknife blocks
    ds = sonine.dsmc_spectrum(alpha=0.8, grains=300, intruders=200, replicas=1, time=100,
                              seed=3, omega=[0.0, 1.0])
    assert ds.params.alpha == 0.8 and ds.eps0.value.shape == (2,)
    json.dumps(ds.to_dict())


def test_to_xarray_of_a_converge_sweep():
    xr = pytest.importorskip("xarray")
    r = sonine.converge(order=3, alpha=[0.3, 0.5, 0.7], mass_ratio=[[0.5], [2.0]])
    ds = r.to_xarray()
    assert isinstance(ds, xr.Dataset)
    assert ds["eps0"].dims == ("mass_ratio", "alpha", "N") and ds["eps0"].shape == (2, 3, 3)
    assert ds["eps0_best.value"].dims == ("mass_ratio", "alpha")
    assert ds["eps0_best.error"].attrs["description"].startswith("truncation error of the best")
    assert list(ds.alpha.values) == [0.3, 0.5, 0.7] and list(ds.N.values) == [1, 2, 3]
    assert ds.alpha0.dims == ("alpha",)                              # alpha0 follows alpha
    assert float(ds["eps0"].sel(alpha=0.5, mass_ratio=2.0, N=3)) == r.orders.eps0[1, 1, 2]
    assert ds["D_star"].attrs["units"] == "1" and "diffusion" in ds["D_star"].attrs["description"]
    s = sonine.spectrum([0.0, 1.0, 5.0], order=3, alpha=[0.3, 0.7]).to_xarray()
    assert s["eps0"].dims == ("alpha", "omega", "N") and list(s.omega.values) == [0, 1, 5]
    assert s.omega.attrs["description"].startswith("reduced frequency")


def test_to_pandas_is_tidy():
    pd = pytest.importorskip("pandas")
    r = sonine.converge(order=3, alpha=[0.3, 0.5, 0.7], mass_ratio=[[0.5], [2.0]])
    df = r.to_pandas()
    assert isinstance(df, pd.DataFrame) and len(df) == 2 * 3 * 3     # points x orders
    row = df[(df.alpha == 0.7) & (df.mass_ratio == 0.5) & (df.N == 2)]
    assert len(row) == 1 and row["eps0"].item() == r.orders.eps0[0, 2, 1]
    # per point, repeated over N; a name that repeats across sections with its section, and
    # so does a name that says nothing alone (the best estimate's value, error and shifts)
    assert {"eps0_best.value", "eps0_best.error", "eps0_best.shift_reference", "state.T_star",
            "paper_state.T_star"} <= set(df.columns)
    assert not {"value", "error", "shift_reference"} & set(df.columns)
    assert (df["eps0_best.value"] == np.repeat(r.eps0_best.value.reshape(-1), 3)).all()
    d = sonine.dsmc(**DSMC_CASE).to_pandas()
    assert len(d) == 1 and d["D_star"].item() == sonine.dsmc(**DSMC_CASE).D_star.value
    assert "D_star_stderr" in d.columns and "D_star_extrapolated" in d.columns and d["alpha"].item() == 0.8


def test_spectrum_tables_carry_the_best_estimates_per_frequency():
    """A spectrum's eps0_best, eps_best, D_best and lambda_best (one value and error per
    omega) are in to_xarray() with dims (broadcast..., omega) and in to_pandas() repeated
    along N, equal to the result's own arrays."""
    pd = pytest.importorskip("pandas")
    xr = pytest.importorskip("xarray")
    s = sonine.spectrum([0.0, 1.0, 5.0], order=3, alpha=[0.3, 0.7])
    ds = s.to_xarray()
    assert isinstance(ds, xr.Dataset)
    for sec in ("eps0_best", "eps_best", "D_best", "lambda_best"):
        for f in ("value", "error"):
            assert ds[sec + "." + f].dims == ("alpha", "omega"), (sec, f)
            assert np.array_equal(ds[sec + "." + f].values, s[sec][f]), (sec, f)
    df = s.to_pandas()
    assert isinstance(df, pd.DataFrame) and len(df) == 2 * 3 * 3     # points x omega x N
    rows = df[(df.alpha == 0.7) & (df.omega == 5.0)]
    assert list(rows.N) == [1, 2, 3] and (rows["eps0_best.error"] == s.eps0_best.error[1, 2]).all()
    assert (rows["eps0"].values == s.eps0[1, 2]).all()


@pytest.mark.parametrize("module", ["pandas", "xarray"])
def test_missing_extra_is_a_clear_import_error(module, monkeypatch):
    r = sonine.converge(order=3, alpha=0.3)
    monkeypatch.setitem(sys.modules, module, None)    # import raises ImportError
    with pytest.raises(ImportError, match=r"%s is needed.*pip install \"sonine\[tables\]\"" % module):
        getattr(r, "to_" + module)()


# A point that fails numerically (gamma* = 0 with alpha < 1: a freely cooling gas has no
# steady state) beside one that succeeds: the tool prints the failed point as {"params",
# "error": {"status", "message"}} and errors="nan" must give the same object, with the
# library's own message, while the good point keeps its sections.
FAILING = ("--order", "3", "--alpha", "0.5", "--gamma-star", "0.4,0")
FAILING_KW = dict(order=3, alpha=0.5, gamma_star=[0.4, 0.0], errors="nan")


@pytest.mark.parametrize("extra, call, keys", [
    ((), lambda: sonine.converge(**FAILING_KW), None),
    (("--table",), lambda: sonine.table(**FAILING_KW), ("params", "table", "eps0_best")),
    (("--omega", "0,1"), lambda: sonine.spectrum([0, 1], **FAILING_KW),
     ("params", "state", "spectrum", "spectrum_best")),
])
def test_failed_points_to_dict_are_the_tools_error_objects(converge_tool, extra, call, keys):
    p = subprocess.run([converge_tool, "--format", "json", *FAILING, *extra],
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 1, p.stderr  # a numerical failure: exit 1 with the valid points
    tool = json.loads(p.stdout)
    r = call()
    assert list(r["status"]) == [0, tool[1]["error"]["status"]]
    assert r["message"][0] == "" and "no steady state" in r["message"][1]
    ours = json.loads(json.dumps(r.to_dict(), allow_nan=False))
    if keys:
        tool[0] = {k: tool[0][k] for k in keys}
    same(tool, ours)


DSMC_SPECTRUM_ARGS = ("--grains", "2000", "--intruders", "1500", "--replicas", "1", "--time",
                      "120", "--seed", "11", "--omega", "0,0.7,3")
DSMC_SPECTRUM_KW = dict(grains=2000, intruders=1500, replicas=1, time=120, seed=11)


def test_dsmc_with_spectrum_to_dict_is_the_tools_json_bit_for_bit(dsmc_tool):
    """dsmc(spectrum=omega).to_dict() and dsmc_spectrum(omega=...).to_dict() have sonine-dsmc
    --omega's "spectrum" (rows of X and X_stderr), "spectrum_series" and "spectrum_run",
    bit for bit with the same seed (the same C runs), the measured wall times aside."""
    tool = run_tool(dsmc_tool, "--format", "json", *DSMC_SPECTRUM_ARGS)
    wall = ("[0].perf.wall_s", "[0].spectrum_run.wall_s")
    r = sonine.dsmc(spectrum=[0, 0.7, 3], **DSMC_SPECTRUM_KW)
    same(tool, json.loads(json.dumps(r.to_dict(), allow_nan=False)), rtol=0, skip=wall)
    s = sonine.dsmc_spectrum(omega=[0, 0.7, 3], **DSMC_SPECTRUM_KW)
    keys = ("params", "spectrum", "spectrum_series", "spectrum_run")
    same([{k: tool[0][k] for k in keys}], json.loads(json.dumps(s.to_dict(), allow_nan=False)),
         rtol=0, skip=wall)
