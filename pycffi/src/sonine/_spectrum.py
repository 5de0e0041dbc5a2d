"""sonine.spectrum: the frequency-resolved Einstein relation (include/sonine_spectrum.h)."""
import inspect

import numpy as np

from . import _api
from ._core import REFERENCE_MODELS, _small_int, engine_plan, evaluate, to_mapping
from ._errors import error_from_status
from ._sonine import ffi, lib

_SPECTRUM_KEYS = ("D_re", "D_im", "lambda_re", "lambda_im", "eps0", "eps")
assert len(_SPECTRUM_KEYS) == lib.SONINE_PY_NSPECTRUM


def _converge_default(name):
    """converge's default for option `name`: spectrum answers the same question the same way."""
    return inspect.signature(_api.converge).parameters[name].default


def spectrum(omega, *, order=None, errors="raise", reference=None, reference_model=None,
             grain_order=None, **params):
    """D*(omega), lambda*(omega), eps0(omega), eps(omega) at Sonine orders 1..order.

    omega: reduced frequency omega* = omega/nu (nu of (2.17)), a scalar or a 1-D array of
    finite values.  D*(omega) = int_0^inf e^{i omega t} C(t) dt with C(t) = <v_x(t) v_x(0)>
    and lambda*(omega) the same transform of the response R(t) to a force impulse, in the
    reduced units of (4.26), so that the values at omega = 0 are those of converge().
    eps0(omega) = Re D* / (tau0 Re lambda*) = T_eff(omega)/T0 and
    eps(omega) = (T*/T_b*) Re D* / Re lambda*.

    order, reference, reference_model, grain_order: as in converge (same defaults).  The
    parameters broadcast as in converge.  Returns a dict with
      params, state   as converge (state: the state the spectrum rests on),
      omega           the frequencies (1-D),
      N               1..order,
      D_star, lambda_star  complex, shape broadcast shape + (len(omega), order),
      eps0, eps            real, the same shape:
    frequency and Sonine order are the last two axes (order last).
    """
    if order is None:
        order = _converge_default("order")
    if reference_model is None:
        reference_model = _converge_default("reference_model")
    if grain_order is None:
        grain_order = _converge_default("grain_order")
    order = _api._check_order(order, _api.max_order())
    w = np.asarray(omega)
    if w.dtype == object or w.dtype.kind not in "biuf":
        raise TypeError("omega must be a real number or a 1-D array of real numbers")
    w = np.ascontiguousarray(np.atleast_1d(w).astype(np.float64))
    if w.ndim != 1 or w.size == 0:
        raise error_from_status(lib.SONINE_EINVAL, "omega must be a scalar or a non-empty 1-D "
                                "array, not of shape %s" % (np.shape(omega),))
    if not np.all(np.isfinite(w)):
        raise error_from_status(lib.SONINE_ENONFINITE, "omega = %r is not finite"
                                % float(w[~np.isfinite(w)][0]))
    if errors not in ("raise", "nan"):
        raise ValueError("errors must be 'raise' or 'nan', not %r" % (errors,))
    if reference_model not in REFERENCE_MODELS:
        raise error_from_status(lib.SONINE_EINVAL, "reference_model = %r: use 'full' or 'paper'"
                                % (reference_model,))
    ref_P = _small_int("reference", reference, allow_none=True)
    grain_order = _small_int("grain_order", grain_order)
    # params and state: exactly as converge reports them.
    points, st_out = evaluate(params, state=True, errors=errors, reference=reference,
                              reference_model=reference_model, grain_order=grain_order)
    n, shape, nw = points.size, points.shape, w.size
    spec = np.empty((lib.SONINE_PY_NSPECTRUM, n, nw, order))
    status = np.zeros(n, dtype=np.intc)
    plans = [ffi.NULL, ffi.NULL]
    if n:
        for d in np.unique(points.flat["d"]):
            if d in (2, 3):
                plans[d - 2] = engine_plan(d, order, grain_order)
    err = ffi.new("sonine_py_error *")
    stop = 1 if errors == "raise" else 0
    wbuf = ffi.from_buffer("double[]", w)
    step = max(1, 4096 // max(1, nw))  # points per foreign call
    for lo in range(0, n, step):
        hi = min(n, lo + step)
        m = hi - lo
        keep = []
        pts = points.c_points(lo, hi, keep)
        buf = np.empty((lib.SONINE_PY_NSPECTRUM, m, nw, order))
        st = np.zeros(m, dtype=np.intc)
        out = ffi.new("sonine_py_spectrum_out *")
        out.order = order
        out.plans[0], out.plans[1] = plans
        out.grain_order = grain_order
        out.ref_P = ref_P
        out.ref_model = getattr(lib, REFERENCE_MODELS[reference_model])
        out.nomega = nw
        out.omega = wbuf
        out.spectrum = ffi.from_buffer("double[]", buf)
        out.status = ffi.from_buffer("int[]", st)
        lib.sonine_py_spectrum(pts, out, stop, err)
        spec[:, lo:hi] = buf
        status[lo:hi] = st
        if err.nfailed and stop:
            i = lo + err.index
            message = ffi.string(err.message).decode("utf-8", "replace")
            where = np.unravel_index(i, shape) if shape else ()
            where = tuple(int(x) for x in where)
            p = points.point(i)
            if n > 1:
                message += " [at index %s: %s]" % (where, ", ".join(
                    "%s=%s" % (k, v) for k, v in p.items() if v is not None))
            raise error_from_status(err.status, message, index=where, params=p)
    spec = spec.reshape((spec.shape[0],) + shape + (nw, order))
    cols = dict(zip(_SPECTRUM_KEYS, spec))
    result = {
        "params": to_mapping(_api.PARAM_KEYS, [points.full(k) for k in _api.PARAM_KEYS]),
        "state": to_mapping(_api.STATE_KEYS, st_out["state"]),
        "omega": w,
        "N": np.arange(1, order + 1),
        "D_star": cols["D_re"] + 1j * cols["D_im"],
        "lambda_star": cols["lambda_re"] + 1j * cols["lambda_im"],
        "eps0": cols["eps0"],
        "eps": cols["eps"],
    }
    if errors == "nan":
        result["status"] = np.where(st_out["status"] != 0, st_out["status"],
                                    status.reshape(shape))
    return result


spectrum.__doc__ += _api._PARAMS_DOC
