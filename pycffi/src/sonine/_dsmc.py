"""DSMC of the model from Python: sonine.dsmc(...).

The simulation runs in a worker thread (the C code spreads replicas over OpenMP threads and
calls the progress callback from them), while the calling thread waits in short slices so
that Ctrl-C reaches it at once: the callback then asks the C code to stop, and the
KeyboardInterrupt is re-raised once the run has returned (never earlier: the workspace and
the callback's handle must outlive the C call).  A progress function that returns
a true value also stops the run; that raises CancelledError carrying the partial result.
"""
import collections
import sys
import threading
import time as _time

import numpy as np

from ._core import Points
from ._errors import CancelledError, error_from_status
from ._sonine import ffi, lib

Estimate = collections.namedtuple("Estimate", "value err n")
Estimate.__doc__ = "A DSMC estimate: value, standard error, number of independent estimates."

ESTIMATES = ("T_star", "c", "T0_over_T", "c0", "D_star", "D_star_gk", "lambda_star",
             "lambda_star_2E", "linearity", "eps", "eps0", "coll_freq", "coll_freq0", "D_s",
             "mu_E")
SCALARS = ("n", "chi", "chi0", "gamma", "gamma0", "nu_b", "nu", "dt", "E", "steps",
           "collisions", "collisions0", "candidates", "candidates0", "g_max", "g0_max",
           "wall_s", "measured_time", "interrupted")
OPTIONS = ("grains", "intruders", "replicas", "threads", "seed", "time", "warmup", "dt",
           "field", "msd_window", "vacf_time", "vacf_intruders", "sample_every", "blocks")
_BATH = {"exact": "SONINE_DSMC_BATH_EXACT", "paper": "SONINE_DSMC_BATH_PAPER"}
_SPLIT = {"strang": "SONINE_DSMC_SPLIT_STRANG", "sequential": "SONINE_DSMC_SPLIT_SEQUENTIAL"}

# FFTW's planner, used by the DSMC's set-up, must not run concurrently in one process; a run
# uses every core anyway, so runs from several Python threads simply take turns.
_RUN_LOCK = threading.Lock()


class _Run:
    """State shared between the waiting thread, the worker and the C callback."""

    def __init__(self, callback, offset, scale):
        self.callback, self.offset, self.scale = callback, offset, scale
        self.stop = False          # set by Ctrl-C in the waiting thread
        self.user_stop = False     # set when the user's callback asked to stop
        self.error = None          # an exception raised by the user's callback


@ffi.def_extern(onerror=lambda *exc: 1)
def sonine_py_dsmc_progress(fraction, ctx):
    run = ffi.from_handle(ctx)
    if run.stop:
        return 1
    if run.callback is not None:
        try:
            if run.callback(run.offset + run.scale * fraction):
                run.user_stop = True
                return 1
        except BaseException as e:  # noqa: B902 -- re-raised in the calling thread
            run.error = e
            return 1
    return 0


def _stderr_progress(fraction):
    sys.stderr.write("\rDSMC %5.1f %%" % (100.0 * fraction))
    if fraction >= 1.0:
        sys.stderr.write("\n")
    sys.stderr.flush()


def _options(kw):
    o = ffi.new("sonine_dsmc_options *")
    lib.sonine_dsmc_options_default(o)
    for name in OPTIONS:
        if kw.get(name) is not None:
            setattr(o, name, kw[name])
    bath, split = kw.get("bath", "exact"), kw.get("splitting", "strang")
    if bath not in _BATH:
        raise error_from_status(lib.SONINE_EINVAL, "bath = %r: use 'exact' or 'paper'" % (bath,))
    if split not in _SPLIT:
        raise error_from_status(lib.SONINE_EINVAL,
                                "splitting = %r: use 'strang' or 'sequential'" % (split,))
    o.bath = getattr(lib, _BATH[bath])
    o.splitting = getattr(lib, _SPLIT[split])
    return o


def _run_point(points, i, o, run):
    keep = []
    pts = points.c_points(0, points.size, keep)
    res = ffi.new("sonine_dsmc_result *")
    err = ffi.new("sonine_py_error *")
    handle = ffi.new_handle(run)
    o.progress = lib.sonine_py_dsmc_progress
    o.progress_ctx = handle
    box = {}
    # Completion is signalled by an Event, not Thread.join(): in CPython 3.11 a Ctrl-C that
    # interrupts join() can mark a still-running thread as stopped (bpo-45274's fix releases
    # the thread's lock), and the next run would then overlap this one.
    done = threading.Event()

    def work():
        try:
            with _RUN_LOCK:
                box["status"] = lib.sonine_py_dsmc_run(pts, i, o, res, err)
        finally:
            done.set()

    worker = threading.Thread(target=work, name="sonine-dsmc", daemon=True)
    worker.start()
    try:
        while not done.wait(0.1):
            pass
    except KeyboardInterrupt:
        run.stop = True
        while not done.is_set():  # the C code stops at its next progress call
            try:
                done.wait(0.1)
            except KeyboardInterrupt:
                pass
        raise
    st = box["status"]
    if run.error is not None:
        raise run.error
    points.raise_closure_errors()
    if st:
        message = ffi.string(err.message).decode("utf-8", "replace")
        e = error_from_status(st, message, index=i)
        if isinstance(e, CancelledError):
            e.result = _result(res)
        raise e
    return res


def _result(res):
    out = {k: Estimate(getattr(res, k).value, getattr(res, k).err, getattr(res, k).n)
           for k in ESTIMATES}
    out.update({k: getattr(res, k) for k in SCALARS})
    return out


def dsmc(*, progress=None, grains=None, intruders=None, replicas=None, threads=None, seed=None,
         time=None, warmup=None, dt=None, field=None, bath="exact", splitting="strang",
         msd_window=None, vacf_time=None, vacf_intruders=None, sample_every=None, blocks=None,
         progress_every=None, **params):
    """Direct simulation Monte Carlo of grains and intruders in the homogeneous steady state.

    Parameters: the model's keyword arguments as for sonine.state (scalars or arrays, which
    broadcast; each point is one run) and the run options of sonine_dsmc_options (None: the
    library's default): grains, intruders, replicas, threads, seed, time, warmup, dt (mean
    free times), field, bath ("exact" Ornstein-Uhlenbeck or "paper"), splitting ("strang" or
    "sequential"), msd_window, vacf_time, vacf_intruders, sample_every, blocks.
    progress: None, True (a line on stderr) or a function f(fraction) called every
    progress_every seconds (default 0.5) with the overall fraction done in [0, 1], and once
    with 1.0 at the end; if it
    returns a true value the run stops and CancelledError is raised, its .result holding
    what was measured.  Ctrl-C stops the run and raises KeyboardInterrupt.

    Returns a dict: the estimates T_star, c, T0_over_T, c0, D_star, D_star_gk, lambda_star,
    lambda_star_2E, linearity, eps, eps0, coll_freq, coll_freq0, D_s, mu_E as Estimate(value,
    err, n) -- for array parameters each field an array of the broadcast shape -- and the run's
    scalars (n, chi, ..., wall_s, measured_time).
    """
    kw = dict(grains=grains, intruders=intruders, replicas=replicas, threads=threads, seed=seed,
              time=time, warmup=warmup, dt=dt, field=field, bath=bath, splitting=splitting,
              msd_window=msd_window, vacf_time=vacf_time, vacf_intruders=vacf_intruders,
              sample_every=sample_every, blocks=blocks)
    o = _options(kw)
    # Without a user callback the C code still calls ours, so that Ctrl-C is honoured.
    o.progress_every = progress_every if progress_every is not None else (0.5 if progress else 0.2)
    callback = _stderr_progress if progress is True else (progress or None)
    points = Points(params)
    n = points.size
    results = []
    for i in range(n):
        run = _Run(callback, i / n, 1.0 / n)
        results.append(_result(_run_point(points, i, o, run)))
    if callback is not None:
        callback(1.0)  # the C code's last call may come before the end of the run
    if not points.shape:
        return results[0]
    shape = points.shape
    out = {}
    for k in ESTIMATES:
        out[k] = Estimate(*(np.array([getattr(r[k], f) for r in results]).reshape(shape)
                            for f in ("value", "err", "n")))
    for k in SCALARS:
        out[k] = np.array([r[k] for r in results]).reshape(shape)
    return out
