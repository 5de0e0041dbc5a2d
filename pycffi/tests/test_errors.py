"""Error mapping: each class of C failure raises the documented Python exception with the
library's message, for scalar and vectorised calls, and messages stay per thread."""
import threading

import numpy as np
import pytest

import sonine
from sonine._errors import STATUS_NAMES, error_from_status
from sonine._sonine import lib

PARAMETER_CODES = ["SONINE_EINVAL", "SONINE_EDOM", "SONINE_ENONFINITE", "SONINE_EDIM",
                   "SONINE_ECLOSURE", "SONINE_ENOSTEADY"]
NUMERICAL_CODES = ["SONINE_ENOROOT", "SONINE_EMAXITER", "SONINE_ESING", "SONINE_ELOSS",
                   "SONINE_ENOCONV", "SONINE_ESANITY"]


def test_every_status_code_has_a_class():
    assert len(STATUS_NAMES) == 14
    for name in PARAMETER_CODES:
        e = error_from_status(getattr(lib, name), "m")
        assert isinstance(e, sonine.ParameterError) and isinstance(e, ValueError), name
        assert e.code == name
    for name in NUMERICAL_CODES:
        e = error_from_status(getattr(lib, name), "m")
        assert isinstance(e, sonine.NumericalError) and isinstance(e, RuntimeError), name
        assert not isinstance(e, ValueError)
    assert isinstance(error_from_status(lib.SONINE_ENOMEM, "m"), MemoryError)
    assert isinstance(error_from_status(lib.SONINE_EINTR, "m"), sonine.CancelledError)
    # an empty message falls back to the library's name of the status
    assert str(error_from_status(lib.SONINE_ESING, "")) == "singular matrix"


@pytest.mark.parametrize("kwargs, code, word", [
    (dict(alpha=1.5), "SONINE_EDOM", "alpha"),
    (dict(alpha=0.0), "SONINE_EDOM", "alpha"),
    (dict(alpha0=-0.1), "SONINE_EDOM", "alpha0"),
    (dict(mass_ratio=-1.0), "SONINE_EDOM", "mass_ratio"),
    (dict(size_ratio=0.0), "SONINE_EDOM", "size_ratio"),
    (dict(phi=0.7), "SONINE_EDOM", "phi"),
    (dict(Tb_star=-1.0), "SONINE_EDOM", "Tb_star"),
    (dict(c0=2.0), "SONINE_EDOM", "c0"),
    (dict(alpha=np.nan), "SONINE_ENONFINITE", "alpha"),
    (dict(mass_ratio=np.inf), "SONINE_ENONFINITE", "mass_ratio"),
    (dict(tau0=-np.inf), "SONINE_ENONFINITE", "tau0"),
    (dict(d=4), "SONINE_EDIM", "d"),
    (dict(d=2.5), "SONINE_EDOM", "d"),
    (dict(d=2), "SONINE_ECLOSURE", "R"),
    (dict(chi=-1.0), "SONINE_ECLOSURE", "chi"),
    (dict(R0=0.0), "SONINE_ECLOSURE", "R0"),
    (dict(alpha=0.5, gamma_star=0.0), "SONINE_ENOSTEADY", "gamma_star"),
])
def test_bad_input_raises_value_error_naming_the_parameter(kwargs, code, word):
    with pytest.raises(ValueError) as info:
        sonine.converge(**kwargs)
    e = info.value
    assert isinstance(e, sonine.ParameterError)
    assert e.code == code, str(e)
    assert word in str(e)


@pytest.mark.parametrize("call", [
    lambda: sonine.transport_ratio(order=0),  # the library's own range check
    lambda: sonine.transport_ratio(order=-7),
    lambda: sonine.transport_ratio(order=sonine.max_order() + 1),
    lambda: sonine.converge(order=0),
    lambda: sonine.converge(order=2.5),
    lambda: sonine.converge(order=sonine.max_order() + 1),
])
def test_bad_order_is_einval(call):
    with pytest.raises(sonine.ParameterError) as info:
        call()
    assert info.value.code == "SONINE_EINVAL"
    assert "order" in str(info.value)


def test_vectorised_error_reports_the_point():
    alpha = np.full((2, 3), 0.5)
    alpha[1, 2] = 1.2
    with pytest.raises(sonine.ParameterError) as info:
        sonine.state(alpha=alpha, mass_ratio=[1, 2, 3])
    e = info.value
    assert e.index == (1, 2)
    assert e.params["alpha"] == 1.2 and e.params["mass_ratio"] == 3.0
    assert str(e).startswith("alpha = 1.2 is outside its valid range")
    assert "(1, 2)" in str(e)


def test_numerical_failure_raises_numerical_error():
    """Inputs at the edge of what the solver can handle; the library must either succeed
    with finite numbers or say it failed.  At least one of these is a numerical failure in
    this library version (no bracketed root or a failed finiteness check)."""
    candidates = [dict(mass_ratio=1e-300), dict(mass_ratio=1e300),
                  dict(gamma0_star=0.0, alpha0=0.01), dict(size_ratio=1e-300)]
    kinds = []
    for kw in candidates:
        try:
            r = sonine.converge(**kw)
        except sonine.NumericalError as e:
            assert isinstance(e, RuntimeError) and str(e)
            kinds.append(e.code)
        except sonine.ParameterError:
            pass
        else:
            assert all(np.isfinite(v).all() for v in r["state"].values())
    assert kinds, "no candidate raised NumericalError"


def test_library_prints_nothing(capfd):
    with pytest.raises(ValueError):
        sonine.state(alpha=2.0)
    out, err = capfd.readouterr()
    assert out == "" and err == ""


def test_messages_are_per_thread():
    """Two threads fail concurrently with different values: each sees its own message."""
    barrier = threading.Barrier(2)
    problems = []

    def worker(bad):
        barrier.wait()
        for _ in range(300):
            try:
                sonine.state(alpha=[0.5, bad])
            except sonine.ParameterError as e:
                if not str(e).startswith("alpha = %g " % bad):
                    problems.append(str(e))
            else:
                problems.append("no error for %g" % bad)

    threads = [threading.Thread(target=worker, args=(b,)) for b in (1.25, 1.75)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not problems, problems[:3]


@pytest.mark.parametrize("kwargs, word", [
    (dict(reference=1), "P"),
    (dict(reference=2.5), "reference"),
    (dict(reference=6, reference_model="exact"), "reference_model"),
    (dict(grain_order=1), "grain_order"),
    (dict(grain_order=-2), "grain_order"),
])
def test_bad_engine_options(kwargs, word):
    with pytest.raises(sonine.ParameterError) as info:
        sonine.converge(order=4, **kwargs)
    assert word in str(info.value)


def test_gsl_failure_is_an_exception_not_an_abort():
    """Found by the hypothesis test: with an absurd chi0 the engine's SVD (condition number)
    fails inside GSL, whose default handler would abort the interpreter.  The bindings turn
    GSL's handler off, so the call must return or raise a SonineError."""
    try:
        r = sonine.converge(order=4, chi0=1e152, mass_ratio=30.0, tau0=4.2)
    except sonine.SonineError:
        return
    assert all(np.isfinite(v).all() for v in r["orders"].values())
