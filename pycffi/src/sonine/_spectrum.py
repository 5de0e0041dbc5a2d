"""sonine.spectrum: the frequency-resolved Einstein relation (include/sonine_spectrum.h)."""
import numpy as np

from typing import Optional, Union

from ._base import DEFAULTS as _DEF
from ._base import (CONVERGE_DEFAULTS, FORMER_OPTIONS, MODEL_PARAMS_DOC, PARAMS_DOC, ArrayLike,
                    Closure, Estimate, dsmc_options, given, group_keys, refusing, small_int,
                    with_defaults)
from ._core import PARAM_KEYS, STATE_KEYS, Points, converge_options, evaluate_converge, to_mapping
from ._dsmcrun import Run, run_interruptible
from ._errors import error_from_status
from ._numbers import is_real, not_real, real_array
from ._results import Result, dsmc_spectrum_result, spectrum_result
from ._sonine import ffi, lib

_SPECTRUM_KEYS = group_keys("spectrum", exclude=("omega",))
_BEST_KEYS = group_keys("spectrum_best", exclude=("omega", "N"))
_BEST_ORDER = group_keys("spectrum_best")  # the tool's keys of spectrum_best, in its order


def _best_sections(best, n):
    """The best estimates of sonine.spectrum from the fields of spectrum_best (best: key ->
    array, n: the corner's order N per point): eps0_best and eps_best {value, error,
    change_N, change_P, N}, D_best and lambda_best {value (complex), error, N}."""
    n = np.where(np.isfinite(n), n, 0).astype(int)
    n = n[()] if n.ndim == 0 else n
    out = {}
    for q in ("eps0", "eps"):
        out[q + "_best"] = {"value": best[q], "error": best[q + "_error"],
                            "change_N": best[q + "_change_N"],
                            "change_P": best[q + "_change_P"], "N": n}
    for q in ("D", "lambda"):
        out[q + "_best"] = {"value": best[q + "_re"] + 1j * best[q + "_im"],
                            "error": best[q + "_error"], "N": n}
    return out


@refusing(FORMER_OPTIONS)
def spectrum(omega: ArrayLike, *, order: Optional[int] = None, reference: Optional[str] = None,
             ref_order: Optional[int] = None, grain_model: Optional[str] = None,
             d: ArrayLike = _DEF["d"], phi: ArrayLike = _DEF["phi"],
             Tb_star: ArrayLike = _DEF["Tb_star"], alpha: ArrayLike = _DEF["alpha"],
             alpha0: Optional[ArrayLike] = _DEF["alpha0"],
             mass_ratio: ArrayLike = _DEF["mass_ratio"],
             size_ratio: ArrayLike = _DEF["size_ratio"], chi: Closure = _DEF["chi"],
             chi0: Closure = _DEF["chi0"], R: Closure = _DEF["R"], R0: Closure = _DEF["R0"],
             gamma_star: Optional[ArrayLike] = _DEF["gamma_star"],
             gamma0_star: Optional[ArrayLike] = _DEF["gamma0_star"],
             tau0: Optional[ArrayLike] = _DEF["tau0"], c0: Optional[ArrayLike] = _DEF["c0"],
             c: Optional[ArrayLike] = _DEF["c"], system: Union[str, ArrayLike] = _DEF["system"],
             field_protocol: Union[str, ArrayLike] = _DEF["field_protocol"],
             errors: str = "raise") -> Result:
    r"""The frequency-resolved Einstein relation: :math:`D^*(\omega)`,
    :math:`\lambda^*(\omega)`, :math:`\epsilon_0(\omega)`, :math:`\epsilon(\omega)` at
    Sonine orders :math:`1 \dots N`.

    :math:`D^*(\omega) = \int_0^\infty e^{i\omega t} C(t)\,dt` with
    :math:`C(t) = \langle v_x(t) v_x(0)\rangle`, and :math:`\lambda^*(\omega)` the same
    transform of the response :math:`R(t)` to a force impulse, in the reduced units of
    (4.26), so that the values at :math:`\omega = 0` are those of :func:`converge`;
    :math:`\epsilon_0(\omega) = \mathrm{Re}\,D^*/(\tau_0\,\mathrm{Re}\,\lambda^*) =
    T_{\rm eff}(\omega)/T_0` and
    :math:`\epsilon(\omega) = (T^*/T_b^*)\,\mathrm{Re}\,D^*/\mathrm{Re}\,\lambda^*`.

    Parameters
    ----------
    omega : float or array_like
        Reduced frequency :math:`\omega^* = \omega/\nu` (:math:`\nu` of (2.17)): a scalar
        or a 1-D array of real numbers :math:`\ge 0`, as ``sonine-converge --omega``
        (:math:`D^*(-\omega)` is the complex conjugate of :math:`D^*(\omega)`).  Beyond the
        point's largest frequency (about 1e146, where :math:`\mathrm{Re}\,D^* \sim
        1/\omega^2` leaves the normal doubles: ``sonine_spectrum_omega_max``) a frequency
        is refused: ParameterError, or NaN at that frequency with ``errors="nan"``.
    order, reference, ref_order, grain_model : optional
        The model, as in :func:`converge` (the same names and defaults; None: the full
        model, `order` {order}).  The spectra are the last stage of the same computation
        (``sonine_converge_point`` with the frequencies), on the model's state at
        `ref_order`.{params}

    Returns
    -------
    Result
        ``params``, ``state`` as :func:`converge` (``state``: the state the spectrum rests
        on); ``omega`` (1-D); ``N`` (:math:`1 \dots N`); ``D_star``, ``lambda_star``
        (complex) and ``eps0``, ``eps`` (real), of shape broadcast shape +
        (``len(omega)``, `order`): frequency and Sonine order are the last two axes.
        ``eps0_best``: the best estimate of :math:`\epsilon_0(\omega)` per frequency with
        its truncation error, by the rule of :func:`converge`'s ``eps0_best`` (the corner
        (N, P), N the last valid order; the error the tail change along N plus the tail
        change along P): ``value`` (:math:`\epsilon_0` itself), ``error``, ``change_N``,
        ``change_P``, of shape broadcast shape + (``len(omega)``,); at :math:`\omega = 0`
        it is :func:`converge`'s ``eps0_best``.  ``eps_best``: the same for
        :math:`\epsilon(\omega) = T_{\rm eff}(\omega)/T_b` (its tail along P also holds
        the change of :math:`T^*` with P).  ``D_best``, ``lambda_best``: the same for the
        complex :math:`D^*(\omega)`, :math:`\lambda^*(\omega)` (``value``, ``error``: the
        changes as moduli).  Each has ``N``, the corner's order (the last valid one), of
        the broadcast shape.  ``to_dict()`` gives them as the tool's ``spectrum_best``.

    Examples
    --------
    >>> import sonine
    >>> s = sonine.spectrum([0.0, 1.0, 10.0])
    >>> s["eps0"].shape                       # (frequency, order)
    (3, 10)
    >>> bool(abs(s["eps0"][0, -1] - sonine.converge()["orders"]["eps0"][-1]) < 1e-12)
    True
    """
    params = given(locals())
    opts = converge_options(CONVERGE_DEFAULTS["order"] if order is None else order,
                            CONVERGE_DEFAULTS["reference"] if reference is None else reference,
                            ref_order, CONVERGE_DEFAULTS["grain_model"] if grain_model is None else grain_model)
    w = frequencies(omega)
    if errors not in ("raise", "nan"):
        raise ValueError("errors must be 'raise' or 'nan', not %r" % (errors,))
    fields = ([("state", k) for k in STATE_KEYS] + [("spectrum", k) for k in _SPECTRUM_KEYS] +
              [("spectrum_best", k) for k in _BEST_KEYS + ("N",)])
    # Frequencies per foreign call: at most ~0.1 s of work (about 1 us per frequency at
    # order 3, 5 us at 20), so that Ctrl-C is honoured at once even for one point with 10^7
    # frequencies; each block runs the point's pipeline again (~10 ms at order 10).
    nw, wmax = w.size, max(4096, int(2**17 * min(1.0, (4.0 / opts["order"]) ** 1.5)))
    if nw <= wmax:
        points, out, status = evaluate_converge(params, opts, fields, errors, omega=w)
        cols = {k: out[("spectrum", k)] for k in _SPECTRUM_KEYS}
        best = {k: out[("spectrum_best", k)] for k in _BEST_KEYS}
        nbest = out[("spectrum_best", "N")]
    else:
        points = Points(params)
        parts = []
        for a in range(0, nw, wmax):
            _, out, st = evaluate_converge(params, opts, fields, errors, points=points,
                                           omega=np.ascontiguousarray(w[a:a + wmax]))
            parts.append(out)
            status = st if a == 0 else np.where(status != 0, status, st)
        cols = {k: np.concatenate([o[("spectrum", k)] for o in parts], axis=-2)
                for k in _SPECTRUM_KEYS}
        best = {k: np.concatenate([o[("spectrum_best", k)] for o in parts], axis=-1)
                for k in _BEST_KEYS}
        out = parts[0]
        nbest = out[("spectrum_best", "N")]
    result = {
        "params": to_mapping(PARAM_KEYS, [points.full(k) for k in PARAM_KEYS]),
        "state": {k: (lambda a: a[()] if a.ndim == 0 else a)(out[("state", k)])
                  for k in STATE_KEYS},
        "omega": w,
        "N": np.arange(1, opts["order"] + 1),
        "D_star": cols["D_re"] + 1j * cols["D_im"],
        "lambda_star": cols["lambda_re"] + 1j * cols["lambda_im"],
        "eps0": cols["eps0"],
        "eps": cols["eps"],
    }
    result.update(_best_sections(best, nbest))
    if errors == "nan":
        result["status"] = status
        if out.get("message") is not None:  # a point fails in every block alike
            result["message"] = out["message"]
    return spectrum_result(result, best_keys=_BEST_ORDER)


spectrum.__doc__ = (spectrum.__doc__.replace("{params}", PARAMS_DOC)
                    .replace("{order}", str(CONVERGE_DEFAULTS["order"])))

_DSMC_OPTIONS = ("grains", "intruders", "replicas", "threads", "seed", "time", "warmup", "dt",
                 "sample_every", "blocks")
_DSMC_SPECTRUM_OPTIONS = ("window", "kick", "omega_max", "pad")


def frequencies(omega, name="omega"):
    """Reduced frequencies as a contiguous 1-D float array, validated as the tools validate
    --omega (the same rule for sonine.spectrum, dsmc_spectrum and dsmc(spectrum=...)): real
    numbers (sonine._numbers), a scalar or a non-empty 1-D array, every value finite and
    >= 0."""
    w = real_array(omega)
    if w is None:
        raise not_real(name, omega, "a real number or a 1-D array of real numbers")
    if w.ndim > 1 or w.size == 0:
        raise error_from_status(lib.SONINE_EINVAL, "%s must be a scalar or a non-empty 1-D "
                                "array, not of shape %s" % (name, w.shape))
    w = np.ascontiguousarray(np.atleast_1d(w))
    bad = ~(np.isfinite(w) & (w >= 0))
    if bad.any():
        j = int(np.argmax(bad))
        raise error_from_status(lib.SONINE_ENONFINITE if not np.isfinite(w[j]) else lib.SONINE_EDOM,
                                "%s[%d] = %g is outside its valid range [0, inf) (reduced "
                                "frequency omega* = omega/nu)" % (name, j, w[j]))
    return w


def dsmc_frequencies(omega):
    """The frequencies of a DSMC spectrum as a contiguous float array (None: the FFT grid),
    validated as the library does (finite, >= 0, at most SONINE_DSMC_SPECTRUM_NOMEGA_MAX)."""
    if omega is None:
        return None
    w = frequencies(omega)
    if w.size > lib.SONINE_DSMC_SPECTRUM_NOMEGA_MAX:
        raise error_from_status(lib.SONINE_EDOM, "omega has %d values: at most %d"
                                % (w.size, lib.SONINE_DSMC_SPECTRUM_NOMEGA_MAX))
    return w


def dsmc_spectrum_options(window=None, kick=None, omega_max=None, pad=None, omega=None):
    """The sonine_dsmc_spectrum_options of these values (None: the library's default) and
    what must stay alive while they are used (the frequencies)."""
    so = ffi.new("sonine_dsmc_spectrum_options *")
    lib.sonine_dsmc_spectrum_options_default(so)
    for name, value in (("window", window), ("kick", kick), ("omega_max", omega_max),
                        ("pad", pad)):
        if value is not None:
            if name != "pad" and not is_real(value):
                raise not_real(name, value)
            setattr(so, name, small_int(name, value) if name == "pad" else float(value))
    w = dsmc_frequencies(omega)
    keep = None
    if w is not None:
        keep = ffi.from_buffer("double[]", w)
        so.nomega = w.size
        so.omega = keep
    return so, (w, keep)


def dsmc_spectrum_check(points, pts, i, o, so):
    """sonine_dsmc_spectrum_check at point i of points (pts: its C points): ParameterError
    before any run, or the exception a callable closure raised."""
    err = ffi.new("sonine_py_error *")
    st = lib.sonine_py_dsmc_spectrum_check(pts, i, o, so, err)
    points.raise_closure_errors()
    if st:
        raise error_from_status(st, ffi.string(err.message).decode("utf-8", "replace"), index=i)


def dsmc_spectrum_point(points, pts, i, o, so):
    """sonine_dsmc_spectrum_run at point i of points (pts: its C points), as the dict of
    dsmc_spectrum.  Ctrl-C stops the run within a progress interval (KeyboardInterrupt); an
    exception of a callable closure is re-raised as itself."""
    outp = ffi.new("sonine_dsmc_spectrum_result **")
    err = ffi.new("sonine_py_error *")
    o.progress_every = 0.2  # no user callback: ours, often enough that Ctrl-C acts at once
    st = run_interruptible(lambda: lib.sonine_py_dsmc_spectrum(pts, i, o, so, outp, err), o,
                           Run(None, 0.0, 1.0),
                           lambda: lib.sonine_dsmc_spectrum_result_free(outp[0]))
    if st:
        lib.sonine_dsmc_spectrum_result_free(outp[0])
        points.raise_closure_errors()
        raise error_from_status(st, ffi.string(err.message).decode("utf-8", "replace"))
    r = outp[0]
    try:
        nt, nw = r.nt, r.nomega

        def arr(ptr, n):
            return np.frombuffer(ffi.buffer(ptr, n * ffi.sizeof("double")), dtype=np.float64).copy()

        def est(ptr):
            return Estimate(np.array([ptr[j].value for j in range(nw)]),
                            np.array([ptr[j].err for j in range(nw)]),
                            n=np.array([ptr[j].n for j in range(nw)]))

        Dre, Dim, Lre, Lim = est(r.D_re), est(r.D_im), est(r.lambda_re), est(r.lambda_im)
        out = {
            "t_star": arr(r.t_star, nt), "C_star": arr(r.C_star, nt), "C_err": arr(r.C_err, nt),
            "R_star": arr(r.R_star, nt), "R_err": arr(r.R_err, nt),
            "omega": arr(r.omega, nw),
            "D_star": Dre.value + 1j * Dim.value, "D_err": Dre.stderr + 1j * Dim.stderr,
            "lambda_star": Lre.value + 1j * Lim.value, "lambda_err": Lre.stderr + 1j * Lim.stderr,
            "D_re": Dre, "D_im": Dim, "lambda_re": Lre, "lambda_im": Lim,
            "D_ratio": est(r.D_ratio), "lambda_ratio": est(r.lambda_ratio), "eps0": est(r.eps0),
            "eps": est(r.eps),
            "T_star": Estimate(r.T_star.value, r.T_star.err, n=r.T_star.n),
            "T0_over_T": Estimate(r.T0_over_T.value, r.T0_over_T.err, n=r.T0_over_T.n),
            "h_star": r.h_star, "nu": r.nu, "segments": r.segments, "blocks": r.blocks,
            "wall_s": r.wall_s,
        }
    finally:
        lib.sonine_dsmc_spectrum_result_free(r)
    return out


def dsmc_spectrum(*,
                  d: ArrayLike = _DEF["d"], phi: ArrayLike = _DEF["phi"],
                  Tb_star: ArrayLike = _DEF["Tb_star"], alpha: ArrayLike = _DEF["alpha"],
                  alpha0: Optional[ArrayLike] = _DEF["alpha0"],
                  mass_ratio: ArrayLike = _DEF["mass_ratio"],
                  size_ratio: ArrayLike = _DEF["size_ratio"], chi: Closure = _DEF["chi"],
                  chi0: Closure = _DEF["chi0"], R: Closure = _DEF["R"], R0: Closure = _DEF["R0"],
                  gamma_star: Optional[ArrayLike] = _DEF["gamma_star"],
                  gamma0_star: Optional[ArrayLike] = _DEF["gamma0_star"],
                  tau0: Optional[ArrayLike] = _DEF["tau0"], c0: Optional[ArrayLike] = _DEF["c0"],
                  c: Optional[ArrayLike] = _DEF["c"],
                  system: Union[str, ArrayLike] = _DEF["system"],
                  field_protocol: Union[str, ArrayLike] = _DEF["field_protocol"],
                  grains: Optional[int] = None, intruders: Optional[int] = None,
                  replicas: Optional[int] = None, threads: Optional[int] = None,
                  seed: Optional[int] = None, time: Optional[float] = None,
                  warmup: Optional[float] = None, dt: Optional[float] = None,
                  bath: str = "exact", splitting: str = "strang",
                  sample_every: Optional[int] = None, blocks: Optional[int] = None,
                  window: Optional[float] = None, kick: Optional[float] = None,
                  omega_max: Optional[float] = None, pad: Optional[int] = None,
                  omega: Optional[ArrayLike] = None) -> Result:
    r"""The frequency-resolved Einstein relation measured by DSMC (sonine_dsmc_spectrum.h).

    One run for one parameter point: the velocity autocorrelation :math:`C(t)` of the
    intruders and their response :math:`R(t)` to force impulses (twins re-synchronised with
    their partners at the start of every window and kicked by :math:`\pm` `kick`; :math:`C(t)`
    the all-origins VACF), and their transforms :math:`D^*(\omega)`,
    :math:`\lambda^*(\omega)`, :math:`\epsilon_0(\omega)`, :math:`\epsilon(\omega)`,
    the measured counterparts of :func:`spectrum`.  The model's parameters are those of
    :func:`state`, as scalars; the theory's overrides `tau0`, `c0`, `c` are refused.

    Parameters
    ----------{params}
    grains, intruders, replicas, threads, seed, time, warmup, dt : optional
        The run, as for :func:`dsmc` (None: the library's default; `seed` a scalar).
    bath, splitting, sample_every, blocks : optional
        As for :func:`dsmc`.
    window : float, optional
        Segment length :math:`T_w` of :math:`C(t)`, :math:`R(t)` and of their transforms,
        in mean free times (default {default:window}).
    kick : float, optional
        The impulse :math:`\delta/\sqrt{T_b/m_0}` (default {default:kick}).
    omega_max : float, optional
        Largest :math:`\omega^*` of the FFT grid (default {default:omega_max}).
    pad : int, optional
        Zero padding of the FFT: its length is `pad` times the samples per segment
        (default {default:pad}).
    omega : array_like, optional
        The reduced frequencies :math:`\omega^* \ge 0` to report, as ``sonine-dsmc
        --omega`` (None: the FFT grid :math:`2\pi j/(\mathrm{pad}\,T_w^*)` up to
        `omega_max`).

    Returns
    -------
    Result
        ``t_star``, ``C_star``, ``C_err``, ``R_star``, ``R_err``: the series (reduced
        units, :math:`t^* = \nu t`); ``omega``: the frequencies :math:`\omega^*`;
        ``D_star``, ``lambda_star``: complex, with ``D_err``, ``lambda_err`` (complex: the
        errors of the real and imaginary parts); ``D_re``, ``D_im``, ``lambda_re``,
        ``lambda_im``, ``eps0``, ``eps``, ``D_ratio``, ``lambda_ratio``: :class:`Estimate`
        arrays over omega (the names of the JSON of ``sonine-dsmc --spectrum``, stderr its
        X_stderr); ``T_star``, ``T0_over_T``: :class:`Estimate`; ``h_star``, ``nu``,
        ``segments``, ``blocks``, ``wall_s``, ``params``.

    Raises
    ------
    ParameterError
        Bad input, or a run too short for its windows and blocks (the message gives the
        time that would do).

    Notes
    -----
    The same run is ``sonine.dsmc(..., spectrum=omega)["spectrum"]`` and the "spectrum" of
    ``sonine-dsmc --spectrum --format json`` with the same options and seed.

    Examples
    --------
    A short run (a second) against the theory at two frequencies, within 4 standard errors
    (the run is reproducible from its seed):

    >>> import numpy as np, sonine
    >>> s = sonine.dsmc_spectrum(alpha=0.8, grains=300, intruders=200, time=100, seed=3,
    ...                          omega=[0.0, 1.0])
    >>> s.omega
    array([0., 1.])
    >>> theory = sonine.spectrum([0.0, 1.0], alpha=0.8)
    >>> bool(np.all(abs(s.D_re.value - theory.D_star[:, -1].real) < 4 * s.D_re.stderr))
    True
    """
    params = given(locals())
    o = dsmc_options(dict(grains=grains, intruders=intruders, replicas=replicas, threads=threads,
                      seed=seed, time=time, warmup=warmup, dt=dt, bath=bath, splitting=splitting,
                      sample_every=sample_every, blocks=blocks))
    so, keep_w = dsmc_spectrum_options(window, kick, omega_max, pad, omega)
    points = Points(params)
    if points.shape:
        raise error_from_status(lib.SONINE_EINVAL, "dsmc_spectrum takes scalar parameters "
                                "(one run), not arrays of shape %s" % (points.shape,))
    keep = []
    pts = points.c_points(0, 1, keep)
    out = dsmc_spectrum_point(points, pts, 0, o, so)
    del keep_w
    out["params"] = {k: points.full(k)[()] for k in PARAM_KEYS}
    return dsmc_spectrum_result(out)


def _dsmc_spectrum_defaults():
    so = ffi.new("sonine_dsmc_spectrum_options *")
    lib.sonine_dsmc_spectrum_options_default(so)
    return {"window": so.window, "kick": so.kick, "omega_max": so.omega_max, "pad": so.pad}


dsmc_spectrum.__doc__ = with_defaults(dsmc_spectrum.__doc__.replace("{params}", MODEL_PARAMS_DOC),
                                      _dsmc_spectrum_defaults())
