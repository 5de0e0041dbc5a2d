"""DSMC of the model from Python: sonine.dsmc(...).

The simulation runs in a worker thread (the C code spreads replicas over OpenMP threads and
calls the progress callback from them), while the calling thread waits in short slices so
that Ctrl-C reaches it at once: the callback then asks the C code to stop, and the
KeyboardInterrupt is re-raised once the run has returned (never earlier: the workspace and
the callback's handle must outlive the C call).  A progress function that returns
a true value also stops the run; that raises CancelledError carrying the partial result.

Options are validated here (type and the range of their C type) before anything is
allocated, then by the library (sonine_dsmc_resolve), which also chooses the automatic step,
warm-up and windows exactly as for the command line tool.
"""
import warnings
from typing import Any, Callable, Optional, Union

import numpy as np

from . import _progress, _scale, _spectrum
from ._base import DEFAULTS as _DEF
from ._base import (DSMC_DEFAULTS, MODEL_PARAMS_DOC, ArrayLike, Closure, Estimate,
                    as_int_option, as_real_option, dsmc_options, given, with_defaults)
from ._dsmcrun import ESTIMATES, SCALARS, Run, result, run_point
from ._core import PARAM_KEYS, Points
from ._errors import error_from_status
from ._results import Result, dsmc_result
from ._sonine import lib


def _bad(message):
    return error_from_status(lib.SONINE_EDOM, message)


def _seeds(seed, shape, size):
    """The seed of each flat point: a scalar s gives point i the seed s + i (independent
    streams: the library expands each seed by splitmix64, so neighbouring seeds share
    nothing); an array gives each point its own, broadcast to the parameters' shape."""
    if seed is None:
        seed = 1
    if np.ndim(seed) == 0:
        s = as_int_option("seed", seed.item() if isinstance(seed, np.generic) else seed)
        if s + size - 1 > 2**64 - 1:
            raise _bad("seed = %d is outside its valid range [0, 2^64 - %d] for %d points "
                       "(point i uses seed + i)" % (s, size, size))
        return [s + i for i in range(size)]
    arr = np.asarray(seed, dtype=object)
    try:
        arr = np.broadcast_to(arr, shape) if arr.shape != tuple(shape) else arr
    except ValueError:
        raise _bad("seed of shape %s does not broadcast to the parameters' shape %s"
                   % (arr.shape, tuple(shape))) from None
    flat = [as_int_option("seed", v.item() if isinstance(v, np.generic) else v)
            for v in np.asarray(arr).reshape(-1)]
    if not shape and len(flat) != 1:
        raise _bad("seed has %d values for one point" % len(flat))
    return flat


def dsmc(*,
         d: ArrayLike = _DEF["d"], phi: ArrayLike = _DEF["phi"],
         Tb_star: ArrayLike = _DEF["Tb_star"], alpha: ArrayLike = _DEF["alpha"],
         alpha0: Optional[ArrayLike] = _DEF["alpha0"], mass_ratio: ArrayLike = _DEF["mass_ratio"],
         size_ratio: ArrayLike = _DEF["size_ratio"], chi: Closure = _DEF["chi"],
         chi0: Closure = _DEF["chi0"], R: Closure = _DEF["R"], R0: Closure = _DEF["R0"],
         gamma_star: Optional[ArrayLike] = _DEF["gamma_star"],
         gamma0_star: Optional[ArrayLike] = _DEF["gamma0_star"],
         tau0: Optional[ArrayLike] = _DEF["tau0"], c0: Optional[ArrayLike] = _DEF["c0"],
         c: Optional[ArrayLike] = _DEF["c"], system: Union[str, ArrayLike] = _DEF["system"],
         field_protocol: Union[str, ArrayLike] = _DEF["field_protocol"],
         grains: Optional[int] = None, intruders: Optional[int] = None,
         replicas: Optional[int] = None, threads: Optional[int] = None,
         seed: Optional[ArrayLike] = None, time: Optional[float] = None,
         warmup: Optional[float] = None, dt: Optional[float] = None,
         field: Optional[float] = None, bath: str = "exact", splitting: str = "strang",
         msd_window: Optional[float] = None, vacf_time: Optional[float] = None,
         vacf_intruders: Optional[int] = None, sample_every: Optional[int] = None,
         blocks: Optional[int] = None, bias: bool = True, histograms: bool = False,
         hist_bins: Optional[int] = None, hist_max: Optional[float] = None,
         progress: Union[None, bool, Callable[[float], Any]] = None,
         progress_every: Optional[float] = None, executor: Any = None,
         spectrum: Union[None, bool, ArrayLike] = None) -> Result:
    r"""Direct simulation Monte Carlo of grains and intruders in the homogeneous steady state.

    Each point of the (broadcast) parameters is one run of ``sonine-dsmc`` with the same
    options: the grains and intruders of the model in their bath, the intruders' diffusion
    :math:`D^*` from the mean square displacement (and by Green–Kubo) and their mobility
    :math:`\lambda^*` from the drift in the field :math:`E^*`, with the Einstein ratios.  The
    model's parameters are those of :func:`state`, scalars or arrays, which broadcast; the
    theory's overrides `tau0`, `c0`, `c` are refused (the simulation measures them).

    Parameters
    ----------{params}
    grains : int, optional
        Grains per replica, :math:`2 \le N \le 2^{31} - 1` (default {default:grains}).
    intruders : int, optional
        Intruders per replica, split into three groups (fields 0, :math:`E`, :math:`2E`)
        when :math:`E > 0`, so :math:`N_0 \ge 3` then (default {default:intruders}).
    replicas : int, optional
        Independent systems, 1 to 4096 (default {default:replicas}).
    threads : int, optional
        OpenMP threads, 0 to 4096, 0: one per replica (default {default:threads}); the
        results do not depend on it.
    seed : int or array_like of int, optional
        Random seed in :math:`[0, 2^{64} - 1]` (default 1), or an array of them broadcast
        to the parameters' shape.  A scalar seed :math:`s` gives the flat point :math:`i`
        (C order) the seed :math:`s + i`, so that distinct points have independent random
        streams (each seed is expanded by splitmix64); a single point with seed :math:`s`
        is the run of ``sonine-dsmc --seed s``.
    time : float, optional
        Measured time in mean free times :math:`1/\nu_b`, :math:`\nu_b = \nu(T_b)` of
        (2.17) (default {default:time}).
    warmup : float, optional
        Discarded time before measuring, in mean free times (None: automatic, at least 10
        and the temperatures' relaxation time).
    dt : float, optional
        Time step in mean free times, :math:`0 < \Delta t \le 1` (None: automatic, from
        the run's length, so that the bias stays below a third of the error).
    field : float, optional
        :math:`E^* = E/(\nu_b \sqrt{m_0 T_b})`: 0 (no mobility) or 1e-6 to 0.5 (default
        {default:field}).
    bath : {"exact", "paper"}, default "exact"
        The bath's update: the exact Ornstein–Uhlenbeck step, or the paper's first-order
        one (which heats by about :math:`\gamma \Delta t`).
    splitting : {"strang", "sequential"}, default "strang"
        The splitting of the bath and the collisions in a time step.
    msd_window : float, optional
        MSD window :math:`W` in mean free times: :math:`D` from the slope between
        :math:`W/4` and :math:`W` (None: 32, or `time` if shorter).
    vacf_time : float, optional
        Green–Kubo cut-off in mean free times (None: 10, or `time`/2, with one replica
        `time`/4, if shorter; shrunk to fit short runs as the tool does).
    vacf_intruders : int, optional
        Intruders whose velocity autocorrelation is computed (default
        {default:vacf_intruders}).
    sample_every : int, optional
        Time steps between samples of the grains' moments (default {default:sample_every});
        the measurement must hold at least two samples.
    blocks : int, optional
        Blocks per replica for the error bars (default {default:blocks}).
    bias : bool, default True
        Companion replicas at a larger time step estimate the time-step bias of every
        value (the ``bias`` and ``extrapolated`` fields of the estimates).
    histograms : bool, default False
        Also accumulate the speed histograms of both species, with `hist_bins` bins
        (default {default:hist_bins}) in :math:`v/v_{th}` up to `hist_max` (default
        {default:hist_max}).
    hist_bins : int, optional
        See `histograms`.
    hist_max : float, optional
        See `histograms`.
    progress : None, True or callable, optional
        None: silent; True: tqdm's bar when tqdm is installed (a widget in a notebook),
        otherwise a line on stderr with the elapsed time, the rate and the time left
        (warnings raised meanwhile are issued after it ends); or a function
        ``f(fraction)`` called every `progress_every` seconds (default
        {default:progress_every}) with the overall fraction done in [0, 1], and once with
        1.0 at the end: if it returns a true value the run stops and
        :class:`CancelledError` is raised, its ``.result`` holding what was measured.
        Ctrl-C stops the run and raises KeyboardInterrupt.
    progress_every : float, optional
        See `progress`.
    executor : concurrent.futures.Executor, optional
        None: this process (OpenMP threads); or any executor (a ProcessPoolExecutor,
        dask.distributed's ``Client.get_executor()``, mpi4py.futures' MPIPoolExecutor):
        each replica runs as a task in a worker and the replicas are reduced here in
        replica order, so that the result is the serial one bit for bit (``wall_s``
        aside).  Closures must then be given by name or value, not as Python callables; a
        progress callback sees the replicas as they finish, and stopping it cancels those
        still queued (:class:`CancelledError` without a result).
    spectrum : None, bool or array_like, optional
        None or False: no spectrum; True or reduced frequencies :math:`\omega^* \ge 0`:
        also measure the frequency-resolved Einstein relation, in a second run of each
        point with the same options and seed (that of :func:`dsmc_spectrum`, no field),
        at these frequencies (True: the FFT grid up to :math:`\omega^* = 30`).  It
        reports no progress; Ctrl-C stops it too.

    Returns
    -------
    Result
        The estimates ``T_star``, ``c``, ``T0_over_T``, ``c0``, ``D_star``, ``D_star_gk``,
        ``lambda_star``, ``lambda_star_2E``, ``linearity``, ``eps``, ``eps0``,
        ``coll_freq``, ``coll_freq0``, ``D_s``, ``mu_E``, ``zeta_star`` (the cooling rate
        of ``system="cooling"``, NaN otherwise), ``a3``, ``b3`` (the third Sonine
        coefficients), each an :class:`Estimate` (for array parameters each field an
        array of the broadcast shape); the run's scalars (``n``, ``chi``, ...,
        ``wall_s``, ``measured_time``, ``dt_mft``, ``warmup_mft``, ``bias_ratio``,
        ``bias_dominates``, ``steady_z``); ``seed``, ``params``, ``options``; ``series``
        (t in mean free times, vacf, vacf_err, msd, msd_t, msd_direct, msd_direct_err, as
        ``sonine-dsmc --series``), ``choices`` (what the automatic choices were) and, with
        `histograms`, ``histograms``; with `spectrum`, ``spectrum``: the result of
        :func:`dsmc_spectrum` for the same options and seed (for array parameters, object
        arrays of such sections).  ``to_dict()`` is the JSON of ``sonine-dsmc``.

    Raises
    ------
    ParameterError
        Bad input, before any allocation.
    NumericalError
        The run cannot be trusted (steady state not reached, field outside the linear
        regime, non-finite statistics).
    CancelledError
        The progress function asked the run to stop.

    Warns
    -----
    RuntimeWarning
        Some time-step bias exceeds a third of its standard error (``bias_dominates``).

    Examples
    --------
    A short run (a second) against the theory at the same point, within 4 of its standard
    errors (the run is reproducible from its seed; the model's D* and T* are exact to far
    better than the error bars):

    >>> import sonine
    >>> r = sonine.dsmc(alpha=0.8, grains=300, intruders=200, time=20, seed=3)
    >>> r.D_star.n                       # independent estimates behind the error bar
    32
    >>> theory = sonine.converge(alpha=0.8)
    >>> bool(abs(r.D_star.value - theory.top.D_star) < 4 * r.D_star.stderr)
    True
    >>> bool(abs(r.T_star.value - theory.state.T_star) < 4 * r.T_star.stderr)
    True
    """
    params = given(locals())
    kw = dict(grains=grains, intruders=intruders, replicas=replicas, threads=threads,
              time=time, warmup=warmup, dt=dt, field=field, bath=bath, splitting=splitting,
              msd_window=msd_window, vacf_time=vacf_time, vacf_intruders=vacf_intruders,
              sample_every=sample_every, blocks=blocks, bias=bias, histograms=histograms,
              hist_bins=hist_bins, hist_max=hist_max)
    o = dsmc_options(kw)
    # the spectrum run gets the options as given, without the progress callback
    spec = None
    if spectrum is not None and not (isinstance(spectrum, (bool, np.bool_)) and not spectrum):
        so, keep_w = _spectrum.dsmc_spectrum_options(
            omega=None if isinstance(spectrum, (bool, np.bool_)) else spectrum)
        spec = (dsmc_options(kw), so, keep_w)
    # Without a user callback the C code still calls ours, so that Ctrl-C is honoured.
    pe = as_real_option("progress_every", progress_every) if progress_every is not None else None
    o.progress_every = pe if pe is not None else (0.5 if progress else 0.2)
    if not (progress is None or progress is True or progress is False or callable(progress)):
        raise error_from_status(lib.SONINE_EINVAL,
                                "progress = %r is not None, True or a function" % (progress,))
    points = Points(params)
    n = points.size
    seeds = _seeds(seed, points.shape, n)
    spec_pts = None
    if spec is not None:
        spec_keep = []
        spec_pts = points.c_points(0, n, spec_keep)
        for i in range(n):  # bad input is refused before any run
            spec[0].seed = seeds[i]
            _spectrum.dsmc_spectrum_check(points, spec_pts, i, spec[0], spec[1])
    with _progress.session(progress, "DSMC") as callback:
        results = _run_points(points, o, seeds, callback, executor, kw, histograms, spec,
                              spec_pts)
    params = {k: points.full(k) for k in PARAM_KEYS}
    options = {"grains": int(o.grains), "intruders": int(o.intruders),
               "replicas": int(o.replicas), "field": float(o.field), "bath": bath}
    if not points.shape:
        out = dict(results[0], params={k: v[()] for k, v in params.items()}, options=options)
        return dsmc_result(out)
    shape = points.shape
    out = {"params": params, "options": options}
    for k in ESTIMATES:
        out[k] = Estimate(*(np.array([getattr(r[k], f) for r in results]).reshape(shape)
                            for f in Estimate._fields))  # extrapolated included
    for k in SCALARS:
        out[k] = np.array([r[k] for r in results]).reshape(shape)
    out["seed"] = np.array(seeds, dtype=object).reshape(shape)
    # the per-point dicts, also for an empty broadcast shape (no result to look at)
    keys = ["series", "choices"] + (["histograms"] if histograms else []) + \
        (["spectrum"] if spec is not None else [])
    for k in keys:
        arr = np.empty(n, dtype=object)
        for j, r in enumerate(results):
            arr[j] = r[k]
        out[k] = arr.reshape(shape)
    return dsmc_result(out)


dsmc.__doc__ = with_defaults(dsmc.__doc__.replace("{params}", MODEL_PARAMS_DOC), DSMC_DEFAULTS)


def _run_points(points, o, seeds, callback, executor, kw, histograms, spec, spec_pts):
    """Every point of sonine.dsmc in turn, with the overall fraction done to callback."""
    n = points.size
    results = []
    for i in range(n):
        run = Run(callback, i / n, 1.0 / n)
        o.seed = seeds[i]
        if executor is None:
            res, extra = run_point(points, i, o, run, bool(histograms))
        else:
            res, extra = _scale.dsmc_point(points, i, o, run, bool(histograms), executor, kw)
        r = result(res)
        r.update(extra)
        r["seed"] = seeds[i]
        if spec is not None:
            spec[0].seed = seeds[i]
            r["spectrum"] = _spectrum.dsmc_spectrum_point(points, spec_pts, i, spec[0], spec[1])
        if r["bias_dominates"]:
            warnings.warn("sonine.dsmc: the time-step bias of some quantity exceeds a third "
                          "of its standard error (dt = %g%s): use a smaller dt, or quote "
                          "value - bias" % (r["dt_mft"], "" if n == 1 else ", point %d" % i),
                          RuntimeWarning, stacklevel=3)  # the caller of sonine.dsmc
        results.append(r)
    if callback is not None:
        callback(1.0)  # the C code's last call may come before the end of the run
    return results
