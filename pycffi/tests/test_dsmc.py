"""The DSMC through Python: a short run agrees with the theory within its error bars (two
independent routes: simulation vs the kinetic theory's steady state), the progress callback
is called and can stop the run, Ctrl-C stops it, and bad options raise ParameterError."""
import os
import signal
import threading
import time

import numpy as np
import pytest

import sonine

# Small, fast runs (~0.3 s each on one core): 2 replicas of 2000 grains.
TINY = dict(grains=2000, intruders=2000, replicas=2, time=20.0, warmup=5.0, msd_window=8.0,
            vacf_time=5.0)


def test_short_run_agrees_with_theory():
    r = sonine.dsmc(seed=3, **TINY)
    s = sonine.state()
    # 4 standard errors: a fixed seed, so the test is deterministic; 4 sigma keeps a seed
    # change from failing it by chance.  Systematic DSMC errors (Strang splitting, exact OU
    # bath: O(dt^2); finite N ~ 1/N) are far below these error bars (~0.2 % on T*).
    for key in ("T_star", "T0_over_T"):
        e = r[key]
        assert e.n > 0 and e.err > 0
        assert abs(e.value - s[key]) < 4 * e.err, (key, e, s[key])
    conv = sonine.converge(order=4)["orders"]
    for key in ("D_star", "lambda_star"):
        e = r[key]
        assert abs(e.value - conv[key][-1]) < 4 * e.err, (key, e, conv[key][-1])
    assert r["interrupted"] == 0


def test_progress_is_reported_and_increasing():
    seen = []
    sonine.dsmc(progress=seen.append, progress_every=0.01, **TINY)
    assert len(seen) >= 2
    assert seen[-1] == 1.0
    assert all(0.0 <= f <= 1.0 for f in seen)
    assert all(a <= b for a, b in zip(seen, seen[1:]))


def test_callback_can_cancel():
    calls = []

    def stop_soon(fraction):
        calls.append(fraction)
        return len(calls) >= 2

    t0 = time.monotonic()
    with pytest.raises(sonine.CancelledError) as info:
        sonine.dsmc(progress=stop_soon, progress_every=0.01, **dict(TINY, time=1e5))
    assert time.monotonic() - t0 < 30
    assert info.value.code == "SONINE_EINTR"
    assert info.value.result["interrupted"] != 0


def test_callback_exception_propagates():
    def broken(fraction):
        raise ZeroDivisionError("from the callback")

    with pytest.raises(ZeroDivisionError, match="from the callback"):
        sonine.dsmc(progress=broken, progress_every=0.01, **dict(TINY, time=1e5))


@pytest.mark.skipif(threading.current_thread() is not threading.main_thread(),
                    reason="signals reach the main thread only")
def test_ctrl_c_stops_the_run():
    timer = threading.Timer(0.5, os.kill, (os.getpid(), signal.SIGINT))
    t0 = time.monotonic()
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            sonine.dsmc(**dict(TINY, time=1e6))  # hours if not stopped
    finally:
        timer.cancel()
    assert time.monotonic() - t0 < 30


def test_array_parameters_give_arrays():
    r = sonine.dsmc(alpha=[0.6, 1.0], **TINY)
    assert r["T_star"].value.shape == (2,)
    assert np.all(r["T_star"].err > 0)
    # alpha = 1: the grains are elastic and the bath sets T = T_b = 1 (4 standard errors)
    assert abs(r["T_star"].value[1] - 1.0) < 4 * r["T_star"].err[1]


@pytest.mark.parametrize("kwargs, word", [
    (dict(grains=0), "grains"),
    (dict(dt=-1.0), "dt"),
    (dict(alpha=1.5), "alpha"),
    (dict(bath="euler"), "bath"),
])
def test_bad_options(kwargs, word):
    with pytest.raises(sonine.ParameterError) as info:
        sonine.dsmc(**dict(TINY, **kwargs))
    assert word in str(info.value)
