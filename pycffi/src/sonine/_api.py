"""The public functions: state, closed_form, transport_ratio, converge, table.

Every function has a keyword-only signature (``inspect.signature`` shows it) with the same
names and defaults as the tool sonine-converge, both read from the library (the parameter
table and sonine_converge_options_default): order 10, the full model (reference "full" to
ref_order = order + 1, grain_model "sonine"), the exact estimator.
"""
import collections.abc
import functools
from typing import Any, Dict, Optional

import numpy as np

from . import _scale
from ._base import CONVERGE_DEFAULTS as _CD
from ._base import ERRORS_DOC, MODEL_DOC, PARAMS_DOC, group_keys, with_params
from ._core import (CLOSED_KEYS, ORDER_KEYS, PARAM_KEYS, RATIO_KEYS, STATE_KEYS, Points,
                    _check_errors, converge_options, corner_size, evaluate, evaluate_converge,
                    evaluate_ratio, evaluate_shifts, layout, run_converge, to_mapping)
from ._errors import error_from_status
from ._results import (CONVERGE_SECTIONS, BestEstimate, Result, Section, converge_json,
                       dims_of, section, table_json)
from ._sonine import ffi, lib

# The keys of each group are the library's (sonine_converge_field_info); the tool's JSON
# leaves out eps_1, eps0_1 of the closed forms (eps0_1 = 1) and prints these of the reference.
_TOOL_CLOSED_KEYS = group_keys("closed_form", exclude=("eps_1", "eps0_1"))
PAPER_STATE_KEYS = group_keys("paper_state")
BEST_KEYS = group_keys("eps0_best")
# the reference's diagnostics in the tool's JSON, after its verdict
REFERENCE_DIAGNOSTICS = ("dT_rel", "dT0_over_T", "a_last", "b_last", "a_ratio", "b_ratio",
                         "T_over_Tb", "consistent")


def _scalar(a):
    """0-d results become numpy scalars, as numpy's ufuncs return."""
    return a[()] if a.ndim == 0 else a


class _LazyBest(BestEstimate):
    """converge()'s eps0_best: value and error at once, the shifts (shift_reference,
    shift_grain_model: two more solves of the table's corner per point) computed on first access."""

    __slots__ = ("_shifts",)

    def __init__(self, values, shifts):
        super().__init__(values, "eps0_best")
        object.__setattr__(self, "_shifts", shifts)

    def __getitem__(self, key):
        if key not in self._data and key in BEST_KEYS:
            self._data.update(self._shifts())
        return super().__getitem__(key)

    def __getattr__(self, name):
        if name in BEST_KEYS:
            return self[name]
        return super().__getattr__(name)

    def __iter__(self):
        return iter(BEST_KEYS)

    def __len__(self):
        return len(BEST_KEYS)

    def __repr__(self):
        if len(self._data) < len(BEST_KEYS) and np.ndim(self._data["value"]) == 0:
            return "eps0_best(value=%.10g, error=%.2g, shifts on access)" % (
                self._data["value"], self._data["error"])
        return super().__repr__()


def _verdict(converging, P, a_ratio, b_ratio, T_over_Tb):
    """The reference series' verdict in words, as sonine-converge prints it."""
    if converging and P < 5:
        return ("converging (no envelope ratio below P = 5: judged by the decay of T*, "
                "T0/T and the coefficients only)")
    if converging:
        return ("converging (the last coefficients still decay: envelope ratios a %.3g, "
                "b %.3g)" % (a_ratio, b_ratio))
    return ("SONINE_ENOCONV (%s): the coefficients stop decaying by P = %d (envelope ratios "
            "a %.3g, b %.3g)%s" % (ffi.string(lib.sonine_strerror(lib.SONINE_ENOCONV)).decode(),
                                   P, a_ratio, b_ratio,
                                   "; T/T_b < 1/2, where the series cannot converge in L²(f_M)"
                                   if T_over_Tb < 0.5 else ""))


def _top(orders, N):
    return lambda: Section({k: np.asarray(v)[..., -1] for k, v in orders.items() if k != "N"},
                           "top (N = %d)" % N)


# converge()'s fields in its rows: the scalars (by section, in these slices of the scalar
# group), then the orders, then the reference's coefficients (one Layout group each)
_REF_SCALARS = ("T_star", "T0_over_T", "converging") + REFERENCE_DIAGNOSTICS
_SCALARS = ([("state", k) for k in STATE_KEYS] + [("paper_state", k) for k in PAPER_STATE_KEYS]
            + [("closed_form", k) for k in _TOOL_CLOSED_KEYS]
            + [("reference", k) for k in _REF_SCALARS]
            + [("eps0_best", "value"), ("eps0_best", "error"), ("orders", "n_valid")])


def _slices(*counts):
    out, lo = [], 0
    for n in counts:
        out.append(slice(lo, lo + n))
        lo += n
    return out


_AT_STATE, _AT_PAPER, _AT_CLOSED, _AT_REF, _AT_BEST = _slices(
    len(STATE_KEYS), len(PAPER_STATE_KEYS), len(_TOOL_CLOSED_KEYS), len(_REF_SCALARS), 2)
_AT_N_VALID = len(_SCALARS) - 1
_CONVERGE_AXES = {"orders": ("N",), "engine.cond": ("N",), "engine.check": ("N",),
                  "reference.a": ("p",), "reference.b": ("p",)}
_CONVERGE_SUMMARY = ("eps0_best", "state.T_star", "state.T0_over_T")


@functools.lru_cache(maxsize=16)
def _converge_layout(N, P, sampled):
    """converge()'s Layout at orders N, P (and its order keys), made once per options."""
    order_keys = ORDER_KEYS + (tuple(k + "_stderr" for k in ORDER_KEYS) if sampled else ())
    fields = (_SCALARS + [("orders", k) for k in order_keys + ("cond", "check")]
              + [("reference", "a"), ("reference", "b")])
    lay = layout(tuple(fields), N, P, 0)
    assert [g[3][0] for g in lay.groups] == [_SCALARS[0], ("orders", "D_star"),
                                             ("reference", "a")]
    return lay, order_keys


def _converge_result(data):
    """converge()'s sections (plain mappings, or a result again) as its Result."""
    data = dict(data)
    best = data["eps0_best"]
    if not isinstance(best, BestEstimate):
        best = BestEstimate(best, "eps0_best")
    out = {k: section(data[k], k) for k in CONVERGE_SECTIONS if k != "eps0_best"}
    out["eps0_best"] = best
    for k in ("status", "message"):
        if k in data:
            out[k] = data[k]
    shape = np.shape(next(iter(out["params"].values())))
    N = int(np.asarray(out["orders"]["N"])[-1]) if np.size(out["orders"]["N"]) else 0
    return Result(out, "converge", dims=dims_of(out["params"], shape), axes=_CONVERGE_AXES,
                  summary=_CONVERGE_SUMMARY, json=converge_json, top=_top(out["orders"], N))


def _point_result(data, name, keys):
    """A result of one section's keys beside params (state, closed_form, transport_ratio)."""
    shape = np.shape(next(iter(data["params"].values())))
    return Result({k: section(v, k) if isinstance(v, collections.abc.Mapping) else v
                   for k, v in data.items()}, name, dims=dims_of(data["params"], shape),
                  summary=keys, hidden=("params",))


_PARAMS_DOC, _MODEL_DOC, _ERRORS_DOC = PARAMS_DOC, MODEL_DOC, ERRORS_DOC


def _add_status(result, out, errors):
    """errors="nan": the status of every point (0: success) and, where the evaluation gave
    them, the library's messages of the failed points ("" elsewhere)."""
    if errors == "nan":
        result["status"] = out["status"]
        if out.get("message") is not None:
            result["message"] = out["message"]
    return result


def _params(points):
    return to_mapping(PARAM_KEYS, [points.full(k) for k in PARAM_KEYS])


def _keyed(points, name, values, out, errors, summary):
    """A result of per-point quantities (state, closed_form, transport_ratio): the
    quantities by name beside params."""
    data = dict(values)
    data["params"] = _params(points)
    return _point_result(_add_status(data, out, errors), name, summary)


@with_params
def state(*, errors: str = "raise", **params: Any) -> Dict[str, Any]:
    r"""The paper's steady homogeneous state of grains and intruders, (2.15)–(3.15).

    The grains' reduced temperature :math:`T^* = T/T_b` from the energy balance (2.19) with
    their fourth cumulant :math:`c` (2.15), and the intruders' :math:`T_0/T` and
    :math:`c_0` (3.14)–(3.15), in the paper's linearised second-Sonine approximation.  The
    full model's state, to any Sonine order, is ``converge()["state"]``.

    Parameters
    ----------{params}

    Returns
    -------
    dict
        ``T_star``, ``c``, ``T0_over_T``, ``c0``, ``gamma_star``, ``gamma0_star``, ``chi``,
        ``chi0``, ``R``, ``R0``: arrays of the broadcast shape of the parameters (numpy
        scalars for scalar parameters).
{errors}

    See Also
    --------
    converge : the full model's state and transport.

    Examples
    --------
    >>> import sonine
    >>> s = sonine.state()                  # the paper's default case
    >>> print("%.6f %.6f" % (s["T_star"], s["T0_over_T"]))
    0.912044 1.014839
    >>> sonine.state(alpha=[0.3, 0.9])["T_star"].round(4)
    array([0.896 , 0.9754])
    """
    points, out = evaluate(params, state=True, errors=errors)
    return _keyed(points, "state", to_mapping(STATE_KEYS, out["state"]), out, errors,
                  ("T_star", "T0_over_T"))


@with_params
def closed_form(*, errors: str = "raise", **params: Any) -> Dict[str, Any]:
    r"""The paper's closed-form transport coefficients at its steady state, (4.27)–(4.31).

    The collision frequencies :math:`\nu_1^* \dots \nu_4^*`, the reduced diffusion
    coefficient :math:`D^* = m_0 \nu D/(T n_0)` and mobility :math:`\lambda^* = m_0 \nu
    \lambda / n_0` at the first and second Sonine orders, and the Einstein ratios
    :math:`\epsilon = D/(T_b \lambda)` and :math:`\epsilon_0 = D/(T_0 \lambda)`.

    Parameters
    ----------{params}

    Returns
    -------
    dict
        ``nu1`` … ``nu4``, ``D1``, ``D2``, ``lambda1``, ``lambda2``, ``eps_2``, ``eps0_2``
        (the keys of the tool's JSON) and ``eps_1``, ``eps0_1``: arrays of the broadcast
        shape.
{errors}

    Examples
    --------
    >>> import sonine
    >>> cf = sonine.closed_form()
    >>> print("D* = %.5f, eps0 - 1 = %.4e" % (cf["D2"], cf["eps0_2"] - 1))
    D* = 0.29670, eps0 - 1 = -1.4672e-04
    """
    points, out = evaluate(params, closed=True, errors=errors)
    return _keyed(points, "closed_form", to_mapping(CLOSED_KEYS, out["closed"]), out, errors,
                  ("D2", "lambda2", "eps0_2"))


@with_params
def transport_ratio(*, order: int = _CD["order"], reference: str = _CD["reference"],
                    ref_order: Optional[int] = None, grain_model: str = _CD["grain_model"],
                    errors: str = "raise", **params: Any) -> Dict[str, Any]:
    r"""The ratios :math:`D(\alpha)/D(1)` and :math:`\lambda(\alpha)/\lambda(1)` of the
    paper's Figs. 5–6 at Sonine order :math:`N`.

    The elastic reference sets :math:`\alpha = \alpha_0 = 1` and keeps every other
    parameter (:math:`m`, :math:`m_0`, :math:`\sigma`, :math:`\sigma_0`, :math:`n`,
    :math:`n_0`, the gas viscosity and :math:`T_b`); each order is normalised by its own
    elastic value, with :math:`D \propto D^* \sqrt{T^*}` and
    :math:`\lambda \propto \lambda^*/\sqrt{T^*}` (the C function
    ``sonine_table_elastic_ratio``).  On the paper's model (``reference="paper"``,
    ``ref_order=2``, ``grain_model="maxwellian"``) at order 1 or 2 these are the closed forms
    (``sonine_closed_form_elastic_ratio``).

    Parameters
    ----------{model}{params}

    Returns
    -------
    dict
        ``D_ratio``, ``lambda_ratio``: arrays of the broadcast shape.
{errors}

    Examples
    --------
    >>> import sonine
    >>> r = sonine.transport_ratio(alpha=0.5)          # the full model, N = 10
    >>> print("%.5f %.5f" % (r["D_ratio"], r["lambda_ratio"]))
    1.00884 1.09012
    """
    opts = converge_options(order, reference, ref_order, grain_model)
    if opts["order"] <= 2 and opts["paper_model"]:
        points, out = evaluate(params, ratio_order=opts["order"], errors=errors)
    else:
        points, out = evaluate_ratio(params, opts, errors)
    return _keyed(points, "transport_ratio", to_mapping(RATIO_KEYS, out["ratio"]), out, errors,
                  ("D_ratio", "lambda_ratio"))


def max_order() -> int:
    """The highest transport order :math:`N` that :func:`converge` accepts.

    Returns
    -------
    int
        The engine's tested range (``SONINE_ENGINE_N_TESTED``); orders beyond it are refused.

    Examples
    --------
    >>> import sonine
    >>> sonine.max_order()
    40
    """
    return int(lib.sonine_py_max_order())


@with_params
def converge(*, order: int = _CD["order"], reference: str = _CD["reference"],
             ref_order: Optional[int] = None, grain_model: str = _CD["grain_model"],
             estimator: str = _CD["estimator"], samples: Optional[int] = None,
             replicas: Optional[int] = None, seed: Optional[int] = None,
             errors: str = "raise", executor: Any = None, **params: Any) -> Dict[str, Any]:
    r"""Transport coefficients at Sonine orders :math:`1 \dots N` and the converged
    :math:`\epsilon_0` with its error: the computation of the tool ``sonine-converge``, with
    its defaults and the keys of its JSON.

    Per point: the model's state (the reference state of grains and intruders to order
    :math:`P`), the paper's state and closed forms, the orders :math:`n = 1 \dots N` of
    :math:`D^*`, :math:`\lambda^*`, :math:`\epsilon`, :math:`\epsilon_0` on the reference of
    order :math:`P`, and the best estimate of :math:`\epsilon_0`: the corner
    :math:`(N, P)` of the table of the model (see :func:`table`), whose error is the tail of
    the table along :math:`N` and :math:`P`, with the shifts that the paper's two
    approximations would cause.

    Parameters
    ----------{model}
    estimator : {"exact", "mc", "sobol"}, default "exact"
        The collision integrals of the orders: exact Gauss quadrature, or the library's
        Monte Carlo estimator on the same reference (pseudo-random or Sobol), with standard
        errors (``--estimator``).
    samples, replicas, seed : int, optional
        Of the sampled estimators only (defaults %(samples)d, %(replicas)d and %(seed)d; ``--samples``,
        ``--replicas``, ``--seed``).{params}
    executor : concurrent.futures.Executor, optional
        None (default): this process.  Otherwise each point is a one-point call in a
        worker, and the results are assembled in point order into what one call returns
        (closures by name or value only; a failing point raises as its one-point call does).

    Returns
    -------
    dict
        The sections of the tool's JSON, each a dict of arrays of the broadcast shape:

        ``params``
            ``d``, ``phi``, ``Tb_star``, ``alpha``, ``alpha0``, ``mass_ratio``,
            ``size_ratio``, as the library read them.
        ``state``
            The model's state: ``T_star``, ``c`` (:math:`a_2`), ``T0_over_T``, ``c0``
            (:math:`b_2`), ``gamma_star``, ``gamma0_star``, ``chi``, ``chi0``, ``R``, ``R0``.
        ``paper_state``
            ``T_star``, ``c``, ``T0_over_T``, ``c0``, ``gamma_star``, ``gamma0_star`` of
            (2.15)–(3.15).
        ``closed_form``
            ``nu1`` … ``nu4``, ``D1``, ``D2``, ``lambda1``, ``lambda2``, ``eps_2``,
            ``eps0_2`` on the paper's state.
        ``orders``
            ``N`` (:math:`1 \dots N`) and ``D_star``, ``lambda_star``, ``eps``, ``eps0`` of
            shape broadcast shape + (`order`,) at :math:`P` = `ref_order`: the order is the
            last axis (and ``D_star_stderr``, … with a sampled estimator).
        ``reference``
            ``model``, ``order``, ``grain_model``, the coefficients ``a`` and ``b`` (broadcast
            shape + (:math:`P + 1`,)), ``T_star``, ``T0_over_T``, ``converging`` (bool).
        ``eps0_best``
            ``value`` (:math:`\epsilon_0` at the table's corner), ``error`` (its truncation
            in :math:`N` and :math:`P`), ``shift_reference``, ``shift_grain_model`` (the change
            of :math:`\epsilon_0` if `reference` or `grain_model` were switched; NaN where not
            available).
{errors}

    See Also
    --------
    table : the whole :math:`(N, P)` table behind ``eps0_best``.

    Examples
    --------
    >>> import numpy as np, sonine
    >>> r = sonine.converge(alpha=0.3)               # the full model, N = 10, P = 11
    >>> best = r["eps0_best"]
    >>> print("eps0 - 1 = %.5e +- %.0e" % (best["value"] - 1, best["error"]))
    eps0 - 1 = -2.50525e-04 +- 4e-11
    >>> r = sonine.converge(alpha=[0.3, 0.5, 0.7], mass_ratio=[[0.5], [2]])
    >>> r["eps0_best"]["value"].shape, r["orders"]["eps0"].shape
    ((2, 3), (2, 3, 10))
    """
    if executor is not None:
        return _converge_result(_scale.converge_over(
            executor, converge, dict(order=order, reference=reference, ref_order=ref_order,
                                     grain_model=grain_model, estimator=estimator, samples=samples,
                                     replicas=replicas, seed=seed, errors=errors),
            params))
    opts = converge_options(order, reference, ref_order, grain_model, estimator, samples,
                            replicas, seed)
    _check_errors(errors)
    N, P = opts["order"], opts["ref_order"]
    sampled = opts["estimator"] != "exact"
    lay, order_keys = _converge_layout(N, P, sampled)
    points = Points(params)
    shape = points.shape
    corners = np.zeros((points.size, corner_size()), dtype=np.uint8)
    values, status, messages = run_converge(points, opts, lay, errors, corners=corners)
    n_orders = len(order_keys)

    def take(group, at=slice(None)):
        """Fields at.start..at.stop-1 of a group of the layout: 0 the scalars, 1 the
        orders, 2 the reference's coefficients."""
        return lay.take(values, shape, group, at.start or 0, at.stop)

    def shifts():
        """The shifts, computed on first access from what the points left (their corners):
        the two solves of each corner, not the points again."""
        sr, sg = evaluate_shifts(points, opts, corners, errors)
        return {"shift_reference": _scalar(sr), "shift_grain_model": _scalar(sg)}

    def orders():
        out = {"N": np.arange(1, N + 1)}
        out.update(zip(order_keys, take(1, slice(0, n_orders))))
        return out

    def engine():
        (n_valid,) = take(0, slice(_AT_N_VALID, _AT_N_VALID + 1))
        cond, check = take(1, slice(n_orders, n_orders + 2))
        out = {"estimator": opts["estimator"], "N": N,
               "n_valid": n_valid.astype(int) if errors == "raise" else n_valid,
               "cond": cond, "check": check}
        if sampled:
            out.update(samples=opts["samples"], replicas=opts["replicas"], seed=opts["seed"])
        return out

    def reference_():
        r = dict(zip(_REF_SCALARS, take(0, _AT_REF)))
        converging = np.asarray(r["converging"] == 1)
        if shape:
            verdict = np.empty(shape, dtype=object)
            verdict.reshape(-1)[:] = [_verdict(bool(c), P, float(ar), float(br), float(t))
                                      for c, ar, br, t in zip(converging.flat, r["a_ratio"].flat,
                                                              r["b_ratio"].flat,
                                                              r["T_over_Tb"].flat)]
        else:
            verdict = _verdict(bool(converging), P, float(r["a_ratio"]), float(r["b_ratio"]),
                               float(r["T_over_Tb"]))
        a, b = take(2)
        out = {"model": reference, "order": P, "grain_model": grain_model, "a": a, "b": b,
               "T_star": r["T_star"], "T0_over_T": r["T0_over_T"],
               "converging": converging[()], "verdict": verdict}
        out.update((k, r[k]) for k in REFERENCE_DIAGNOSTICS)
        out["consistent"] = np.asarray(r["consistent"] == 1)[()]
        return out

    # the result and its sections are made from the values when first read (Section.deferred)
    sections = Section.deferred
    params = sections(points.params, "params")
    orders_ = sections(orders, "orders")  # the result's top too

    def contents():
        out = {"params": params,
               "state": sections(lambda: zip(STATE_KEYS, take(0, _AT_STATE)), "state"),
               "paper_state": sections(lambda: zip(PAPER_STATE_KEYS, take(0, _AT_PAPER)),
                                       "paper_state"),
               "closed_form": sections(lambda: zip(_TOOL_CLOSED_KEYS, take(0, _AT_CLOSED)),
                                       "closed_form"),
               "orders": orders_, "engine": sections(engine, "engine"),
               "reference": sections(reference_, "reference"),
               "eps0_best": _LazyBest(dict(zip(("value", "error"), take(0, _AT_BEST))), shifts)}
        if errors == "nan":
            out["status"], out["message"] = status, messages
        return out

    return Result(contents, "converge", dims=dims_of(params, shape) if shape else (),
                  axes=_CONVERGE_AXES, summary=_CONVERGE_SUMMARY, json=converge_json,
                  top=_top(orders_, N))


TABLE_SCALARS = ("eps0_minus_1", "eps0_error", "eps0_change_N", "eps0_change_P", "consistent",
                 "shift_reference", "shift_grain_model")


@with_params
def table(*, order: int = _CD["order"], ref_order: Optional[int] = None,
          reference: str = _CD["reference"], grain_model: str = _CD["grain_model"],
          errors: str = "raise", **params: Any) -> Dict[str, Any]:
    r"""The :math:`(N, P)` table of :math:`D^*`, :math:`\lambda^*`, :math:`\epsilon`,
    :math:`\epsilon_0` and the best estimate of :math:`\epsilon_0 - 1` (the C function
    ``sonine_table_compute``).

    :math:`\epsilon_0 - 1` is driven by the non-Gaussian part of the intruders' reference
    distribution: at transport order :math:`N` it needs the reference state to order
    :math:`P \ge N + 1`.  The table holds every transport order :math:`N = 1 \dots` `order`
    on every reference order :math:`P = 2 \dots` `ref_order`; its corner is the best
    estimate, and the error is the larger tail change along :math:`N` and along :math:`P`
    (each the largest of the last two steps), summed.

    Parameters
    ----------{model}{params}

    Returns
    -------
    dict
        ``N``, ``P``
            The orders of the two grid axes (1-D).
        ``D_star``, ``lambda_star``, ``eps``, ``eps0``
            Shape broadcast shape + (`ref_order` − 1, `order`): entry ``[..., P - 2, N - 1]``
            is transport order :math:`N` on the reference state of order :math:`P`.
        ``n_valid``
            Broadcast shape + (`ref_order` − 1,): the orders that passed the engine's checks.
        ``eps0_minus_1``, ``eps0_error``, ``eps0_change_N``, ``eps0_change_P``
            The corner :math:`\epsilon_0 - 1`, its error and the two tail changes.
        ``shift_reference``, ``shift_grain_model``
            The change of :math:`\epsilon_0` at the corner with the other reference model
            and with the other `grain_model` (NaN where not available).
        ``consistent``
            True where `ref_order` :math:`\ge` `order` + 1.
{errors}

    See Also
    --------
    converge : the same best estimate with the state and the orders.

    Examples
    --------
    >>> import sonine
    >>> t = sonine.table()                       # N = 1..10, P = 2..11 at the default case
    >>> t["eps0"].shape
    (10, 10)
    >>> print("%.5e +- %.0e" % (t["eps0_minus_1"], t["eps0_error"]))
    -1.47617e-04 +- 1e-10
    """
    opts = converge_options(order, reference, ref_order, grain_model)
    N, P = opts["order"], opts["ref_order"]
    fields = ([("table", k) for k in ORDER_KEYS] + [("table", "n_valid")]
              + [("table", k) for k in TABLE_SCALARS[:4]] + [("reference", "consistent")]
              + [("eps0_best", k) for k in TABLE_SCALARS[5:]])
    points, out, status = evaluate_converge(params, opts, fields, errors, shifts=True)
    grid = [out[("table", k)] for k in ORDER_KEYS]
    # a success carries only finite numbers: a grid with orders refused below P = ref_order
    # (the table's n_valid) is not one here
    bad = (status == 0) & ~np.all([np.isfinite(g).all(axis=(-2, -1)) for g in grid], axis=0)
    if bad.any():
        i = int(np.flatnonzero(np.ravel(bad))[0])
        message = ("the (N, P) table has orders refused below P = %d (n_valid %s) although "
                   "the point succeeded" % (P, np.reshape(out[("table", "n_valid")], (-1, P - 1))[i]))
        if errors == "raise":
            raise error_from_status(lib.SONINE_ESANITY, message)
        status = np.where(bad, lib.SONINE_ESANITY, status)
        if "message" in out:
            out["message"] = np.where(bad, message, out["message"]).astype(object)
        for g in grid:
            g[bad] = np.nan
    result = {"params": _params(points), "N": np.arange(1, N + 1), "P": np.arange(2, P + 1)}
    result.update(zip(ORDER_KEYS, grid))
    result.update({k: _scalar(out[("table", k)]) for k in TABLE_SCALARS[:4]})
    result.update({k: _scalar(out[("eps0_best", k)]) for k in TABLE_SCALARS[5:]})
    result["consistent"] = np.asarray(out[("reference", "consistent")] == 1)[()]
    n_valid = out[("table", "n_valid")]
    result["n_valid"] = n_valid.astype(int) if errors == "raise" else n_valid
    result = _add_status(result, {"status": status, "message": out.get("message")}, errors)
    shape = points.shape
    corner = {k: np.asarray(result[k])[..., -1, -1] for k in ORDER_KEYS}
    return Result({k: section(v, k) if isinstance(v, collections.abc.Mapping) else v
                   for k, v in result.items()}, "table", dims=dims_of(result["params"], shape),
                  axes=dict({k: ("P", "N") for k in ORDER_KEYS}, n_valid=("P",)),
                  summary=("eps0_minus_1", "eps0_error"), json=table_json,
                  top=lambda: Section(corner, "top (N = %d, P = %d)" % (N, P)))


converge.__doc__ = converge.__doc__.replace("%(samples)d, %(replicas)d and %(seed)d",
                                            "%(samples)d, %(replicas)d and %(seed)d" % _CD)

for _f in (state, closed_form, transport_ratio, converge, table):
    _f.__doc__ = (_f.__doc__.replace("{model}", _MODEL_DOC).replace("{params}", _PARAMS_DOC)
                  .replace("{errors}", _ERRORS_DOC))
