"""The result objects' machinery (sonine._results, a leaf): mapping and attribute access, a
repr with the main numbers, and the exports to plain Python (json), pandas and xarray, on a
result built from a converge call.  pandas and xarray are optional: their tests skip without
them, and the message when they are missing is checked by hiding them."""
import builtins
import json

import numpy as np
import pytest

import sonine
from sonine._results import BestEstimate, Result, Section


def _converge_result(**kw):
    r = sonine.converge(order=4, **kw)
    data = {k: (BestEstimate(v, k) if k == "eps0_best" else Section(v, k)) for k, v in r.items()}
    dims = tuple(k for k in ("mass_ratio", "alpha") if np.ndim(kw.get(k, 0)))
    return r, Result(data, "converge", dims=dims or ("dim_0",)[:0],
                     axes={"orders": ("N",), "reference.a": ("p",), "reference.b": ("p",)},
                     summary=("eps0_best",))


def test_mapping_and_attribute_access_agree():
    r, R = _converge_result(alpha=[0.3, 0.5, 0.7])
    assert R.state.T_star is R["state"]["T_star"]
    assert list(R) == list(r) and len(R) == len(r)
    np.testing.assert_array_equal(R.orders.eps0, r["orders"]["eps0"])
    with pytest.raises(AttributeError, match="has no 'T_sta'"):
        R.state.T_sta
    with pytest.raises(AttributeError, match="read-only"):
        R.state = None


def test_repr_shows_the_best_estimate():
    r, R = _converge_result(alpha=0.3)
    text = repr(R)
    want = "eps0_best(value=%.10g, error=%.2g" % (r["eps0_best"]["value"], r["eps0_best"]["error"])
    assert text.startswith("converge, one point") and want in text, text


def test_to_dict_is_json_and_nan_is_null():
    r, R = _converge_result(alpha=[0.3, 0.5])
    d = R.to_dict()
    back = json.loads(json.dumps(d, allow_nan=False))
    assert back["eps0_best"]["value"] == [float(v) for v in r["eps0_best"]["value"]]
    assert back["orders"]["N"] == [1, 2, 3, 4]
    assert Section({"x": np.array([1.0, np.nan])}).to_dict() == {"x": [1.0, None]}


def test_to_pandas_is_tidy():
    pd = pytest.importorskip("pandas")
    r, R = _converge_result(alpha=[0.3, 0.5, 0.7], mass_ratio=[[0.5], [2.0]])
    df = R.to_pandas()
    assert isinstance(df, pd.DataFrame) and len(df) == 2 * 3 * 4     # points x orders N
    row = df[(df.alpha == 0.5) & (df.mass_ratio == 2.0) & (df.N == 4)]
    assert len(row) == 1
    assert row["eps0"].item() == r["orders"]["eps0"][1, 1, 3]
    assert row["eps0_best.value"].item() == r["eps0_best"]["value"][1, 1]  # per point, repeated


def test_to_xarray_names_the_axes_after_the_parameters():
    xr = pytest.importorskip("xarray")
    r, R = _converge_result(alpha=[0.3, 0.5, 0.7], mass_ratio=[[0.5], [2.0]])
    ds = R.to_xarray()
    assert isinstance(ds, xr.Dataset)
    assert ds["eps0"].dims == ("mass_ratio", "alpha", "N")
    assert list(ds.alpha.values) == [0.3, 0.5, 0.7] and list(ds.N.values) == [1, 2, 3, 4]
    assert float(ds["eps0"].sel(alpha=0.5, mass_ratio=2.0, N=4)) == r["orders"]["eps0"][1, 1, 3]
    assert ds.phi.dims == () and float(ds.phi) == 0.1          # a scalar parameter: a scalar coordinate
    assert ds["eps0"].attrs["description"].startswith("Einstein ratio eps0")


@pytest.mark.parametrize("module", ["pandas", "xarray"])
def test_missing_extra_names_the_package(module, monkeypatch):
    real = builtins.__import__

    def hide(name, *a, **k):
        if name == module:
            raise ImportError("hidden")
        return real(name, *a, **k)

    monkeypatch.setattr(builtins, "__import__", hide)
    _, R = _converge_result(alpha=0.3)
    with pytest.raises(ImportError, match=r"%s is needed.*sonine\[tables\]" % module):
        getattr(R, "to_" + module)()
