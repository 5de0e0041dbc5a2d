"""Random inputs, valid and invalid: the bindings never crash and never hand back a NaN
silently -- every call either returns finite numbers everywhere or raises a SonineError (or
marks the failed points in "status" when errors="nan")."""
import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import sonine

# Any double, including NaN, infinities, zero, negatives, subnormals and extremes.
anything = st.floats(allow_nan=True, allow_infinity=True)
optional = lambda s: st.one_of(st.none(), s)

# Inside (or at the edge of) the valid ranges, so that the solver paths are exercised...
VALID = {
    "d": st.just(3),
    "alpha": st.floats(0.01, 1.0),
    "alpha0": optional(st.floats(0.01, 1.0)),
    "mass_ratio": st.floats(0.01, 100.0),
    "size_ratio": st.floats(0.1, 10.0),
    "phi": st.floats(0.001, 0.5),
    "Tb_star": st.floats(0.01, 100.0),
    "chi": optional(st.floats(0.5, 5.0)),
    "chi0": optional(st.floats(0.5, 5.0)),
    "R": optional(st.floats(0.5, 10.0)),
    "R0": optional(st.floats(0.5, 10.0)),
    "gamma_star": optional(st.floats(0.0, 10.0)),
    "gamma0_star": optional(st.floats(0.0, 10.0)),
    "tau0": optional(st.floats(0.1, 10.0)),
    "c0": optional(st.floats(-0.5, 0.5)),
    "c": optional(st.floats(-0.5, 0.5)),
}
# ...and then up to two fields replaced by anything at all (d by any small integer).
WILD = dict({k: anything for k in VALID}, d=st.integers(-5, 8))


@st.composite
def params(draw):
    kw = {k: draw(s) for k, s in VALID.items()}
    for name in draw(st.lists(st.sampled_from(sorted(VALID)), max_size=2, unique=True)):
        kw[name] = draw(WILD[name])
    return kw


SETTINGS = settings(max_examples=300, deadline=None, derandomize=True,
                    suppress_health_check=[HealthCheck.too_slow])


def _all_finite(mapping):
    for value in mapping.values():
        if isinstance(value, dict):
            if not _all_finite(value):
                return False
        elif np.asarray(value).dtype.kind == "U":
            continue  # a choice's words (params.system, params.field_protocol)
        elif not np.all(np.isfinite(value)):
            return False
    return True


def _finite_except_shifts(r):
    """Every number finite; the shifts of the named approximations may be NaN ("not
    available": the alternative model failed at the corner), the best estimate may not."""
    best = dict(r["eps0_best"])
    best.pop("shift_reference")
    best.pop("shift_grain_model")
    rest = {k: v for k, v in r.items() if k not in ("eps0_best", "reference")}
    ref = {k: v for k, v in r["reference"].items() if k not in ("model", "grain_model")}
    return _all_finite(rest) and _all_finite(best) and _all_finite(ref)


@SETTINGS
@given(params(), st.integers(1, 8), st.sampled_from([None, None, 2, 4]),
       st.sampled_from(["full", "paper"]), st.sampled_from(["sonine", "maxwellian"]))
def test_scalar_calls_are_finite_or_raise(kw, order, ref_order, reference, grains):
    try:
        r = sonine.converge(order=order, ref_order=ref_order, reference=reference,
                            grains=grains, **kw)
    except sonine.SonineError as e:
        assert str(e), "an error without a message"
        assert isinstance(e, (sonine.ParameterError, sonine.NumericalError)), type(e)
        return
    assert _finite_except_shifts(r), r


@SETTINGS
@given(params(), st.lists(st.one_of(st.floats(0.01, 1.0), anything), min_size=1, max_size=6))
def test_vectorised_calls_mark_every_failure(kw, alphas):
    kw = dict(kw, alpha=alphas)
    r = sonine.converge(order=2, errors="nan", **kw)
    ok = r["status"] == 0
    for section in ("state", "paper_state", "closed_form", "orders"):
        for key, value in r[section].items():
            if key == "N":
                continue
            v = np.asarray(value)
            v = v.reshape(ok.shape + (-1,))
            assert np.isfinite(v[ok]).all(), (section, key)
            assert np.isnan(v[~ok]).all(), (section, key)
    # the default errors="raise" raises exactly when some point failed
    try:
        sonine.converge(order=2, **kw)
        assert ok.all()
    except sonine.SonineError as e:
        assert not ok.all()
        assert e.status == r["status"][e.index]


def test_seeded_fuzz_of_every_keyword():
    """Every keyword of state, closed_form, converge, table and transport_ratio, valid and
    hostile values (seeded, bounded budget): a call either returns finite, admissible numbers
    (T* > 0, D* > 0, lambda* > 0, |c|, |c0| < 1 unless given) or raises a SonineError with a
    message (ParameterError, a ValueError, for bad input; TypeError only for a non-number);
    never another exception, never a crash."""
    import random
    import time
    rng = random.Random(20261215)
    hostile = [0, -1, 1e-300, 1e300, float("nan"), float("inf"), 10**8, 10**30, 2**64, -2**63,
               True, None, "x", 2.5]
    model = {"order": [1, 2, 3, 4], "reference": ["full", "paper"], "ref_order": [None, 2, 3, 5],
             "grain_model": ["sonine", "maxwellian"]}
    mc = {"estimator": ["exact", "mc", "sobol"], "samples": [None, 8, 32],
          "replicas": [None, 2, 4], "seed": [None, 0, 7]}
    phys = {"alpha": (0.05, 1.0), "alpha0": (0.05, 1.0), "mass_ratio": (0.05, 20.0),
            "size_ratio": (0.2, 5.0), "phi": (0.01, 0.5), "Tb_star": (0.05, 20.0),
            "chi": (0.5, 5.0), "chi0": (0.5, 5.0), "R": (0.5, 10.0), "R0": (0.5, 10.0),
            "gamma_star": (0.05, 10.0), "gamma0_star": (0.05, 10.0), "tau0": (0.5, 2.0),
            "c0": (-0.2, 0.4), "c": (-0.2, 0.4)}
    funcs = [(sonine.state, {}), (sonine.closed_form, {}), (sonine.converge, dict(model, **mc)),
             (sonine.table, model), (sonine.transport_ratio, model)]
    t_end = time.monotonic() + 20
    runs = 0
    while time.monotonic() < t_end and runs < 300:
        f, opts = funcs[runs % len(funcs)]
        kw = {}
        for name in rng.sample(sorted(phys), rng.randint(0, 3)):
            kw[name] = rng.choice(hostile) if rng.random() < 0.3 else rng.uniform(*phys[name])
        for name, choices in opts.items():
            if rng.random() < 0.5:
                kw[name] = rng.choice(hostile) if rng.random() < 0.2 else rng.choice(choices)
        if kw.get("estimator", "exact") == "exact":
            for name in ("samples", "replicas", "seed"):
                if kw.get(name) is not None and rng.random() < 0.7:
                    kw.pop(name)
        runs += 1
        try:
            r = f(**kw)
        except sonine.SonineError as e:
            assert str(e), (f.__name__, kw)
            continue
        except TypeError as e:
            # only for a non-number, and the message names the keyword that holds it
            name = str(e).split(" ", 1)[0]
            assert name in kw and (isinstance(kw[name], str) or kw[name] is None), (kw, str(e))
            continue
        if f is sonine.converge:
            assert _finite_except_shifts(r), (kw, r)
            s = r["state"]
            assert np.all(s["T_star"] > 0) and np.all(r["orders"]["D_star"] > 0), kw
            assert np.all(r["orders"]["lambda_star"] > 0), kw
            if kw.get("c") is None:
                assert np.all(np.abs(s["c"]) < 1), kw
            if kw.get("c0") is None:
                assert np.all(np.abs(s["c0"]) < 1), kw
        elif f is sonine.table:
            for key in ("D_star", "lambda_star", "eps", "eps0", "eps0_minus_1", "eps0_error"):
                assert np.all(np.isfinite(r[key])), (kw, key)
        else:
            assert _all_finite(r), (f.__name__, kw, r)
    assert runs >= 50
