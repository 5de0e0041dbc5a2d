"""The public functions: state, closed_form, transport_ratio, converge."""
import numpy as np

from ._core import (CLOSED_KEYS, ORDER_KEYS, PARAM_KEYS, RATIO_KEYS, STATE_KEYS, evaluate,
                    evaluate_table, to_mapping)
from ._sonine import lib

_TOOL_CLOSED_KEYS = CLOSED_KEYS[:10]  # the tool's JSON leaves out eps_1, eps0_1 (eps0_1 = 1)

_PARAMS_DOC = """
    Parameters (keyword only; each a scalar or an array, all broadcast together)
    ----------
    d : int, dimension 2 or 3 (default 3)
    alpha : grain-grain coefficient of restitution in (0, 1] (default 0.5)
    alpha0 : intruder-grain coefficient of restitution (default None: same as alpha)
    mass_ratio : m0/m > 0 (default 0.5)
    size_ratio : sigma0/sigma > 0 (default 1)
    phi : solid fraction of the grains (default 0.1)
    Tb_star : reduced bath temperature T_b* > 0 (default 1)
    chi, chi0, R, R0 : closures as plain values, callables of keyword parameters among d,
        alpha, alpha0, mass_ratio, size_ratio, phi, Tb_star (e.g. chi=lambda phi: ...), or
        None for the library's default (d = 3: Carnahan-Starling chi, the paper's R, chi0,
        R0; d = 2 has no default R, nor R0 unless size_ratio = 1).  A user chi carries chi0
        with it (chi0 = chi at size_ratio = 1) and a user R carries R0, unless they are given
    gamma_star, gamma0_star, tau0, c0, c : overrides of derived quantities, None to solve
    errors : "raise" (default) raises at the first failing point; "nan" fills failing points
        with NaN and adds an integer array "status" (0 = success) to the result
"""


def _add_status(result, out, errors):
    if errors == "nan":
        result["status"] = out["status"]
    return result


def state(*, errors="raise", **params):
    """Steady homogeneous state of grains and intruders.

    Returns a dict with T_star, c, T0_over_T, c0, gamma_star, gamma0_star, chi, chi0, R, R0,
    each an array of the broadcast shape of the parameters.
    """
    _, out = evaluate(params, state=True, errors=errors)
    return _add_status(to_mapping(STATE_KEYS, out["state"]), out, errors)


def closed_form(*, errors="raise", **params):
    """The paper's closed-form transport quantities at the solved steady state.

    Returns a dict with nu1..nu4, D1, D2, lambda1, lambda2, eps_2, eps0_2 (as in the tool's
    JSON) and eps_1, eps0_1, each an array of the broadcast shape.
    """
    _, out = evaluate(params, closed=True, errors=errors)
    return _add_status(to_mapping(CLOSED_KEYS, out["closed"]), out, errors)


def transport_ratio(*, order=2, errors="raise", reference=None, reference_model="full",
                    grain_order=0, **params):
    """D(alpha)/D(1) and lambda(alpha)/lambda(1) of the paper's Figs. 5-6 at Sonine order N.

    The elastic reference sets alpha = alpha0 = 1 and keeps every other parameter (m, m0,
    sigma, sigma0, n, n0, the gas viscosity and T_b); each order is normalised by its own
    elastic value.  Orders 1 and 2 on the paper's reference state come from the library's
    closed forms (sonine_transport_elastic_ratio); otherwise the engine (see converge for
    reference, reference_model, grain_order), with D proportional to D* sqrt(T*) and lambda
    to lambda*/sqrt(T*) at fixed densities (nu ~ chi sqrt(T)).
    Returns a dict with D_ratio, lambda_ratio.
    """
    order = _check_order(order)
    if order <= 2 and reference is None and not grain_order:
        _, out = evaluate(params, ratio_order=order, errors=errors)
        return _add_status(to_mapping(RATIO_KEYS, out["ratio"]), out, errors)
    order = _check_order(order, max_order())
    elastic = dict(params, alpha=1.0, alpha0=1.0)
    opts = dict(order=order, errors=errors, reference=reference, reference_model=reference_model,
                grain_order=grain_order)
    r = converge(**opts, **params)
    e = converge(**opts, **elastic)

    def scaled(res, key, power):
        return res["orders"][key][..., -1] * np.sqrt(res["state"]["T_star"]) ** power

    with np.errstate(invalid="ignore"):
        result = {"D_ratio": scaled(r, "D_star", 1) / scaled(e, "D_star", 1),
                  "lambda_ratio": scaled(r, "lambda_star", -1) / scaled(e, "lambda_star", -1)}
    if errors == "nan":
        s1, s2 = np.broadcast_arrays(r["status"], e["status"])
        result["status"] = np.where(s1 != 0, s1, s2)
    return {k: (v[()] if np.ndim(v) == 0 else v) for k, v in result.items()}


def max_order():
    """Highest Sonine order that :func:`converge` can compute with this build."""
    return int(lib.sonine_py_max_order())


def _check_order(order, highest=None):
    """order as a C int; a non-integer, or one above `highest`, is a bad option (EINVAL)."""
    try:
        ok = int(order) == order and not isinstance(order, bool)
    except (TypeError, ValueError, OverflowError):
        ok = False
    if ok and highest is not None:
        ok = 1 <= int(order) <= highest
    if not ok:
        from ._errors import error_from_status
        raise error_from_status(lib.SONINE_EINVAL, "order = %r is outside its valid range [1, %s]"
                                % (order, highest if highest is not None else "max"))
    # Far out-of-range values stay out of range as a C int; the library rejects them.
    return int(max(-2**31, min(2**31 - 1, int(order))))


def converge(*, order=2, errors="raise", reference=None, reference_model="full", grain_order=0,
             **params):
    """Transport coefficients at Sonine orders 1..order, with the state they rest on.

    Returns a dict with the keys of the JSON of the tool sonine-converge:
      params      d, phi, Tb_star, alpha, alpha0, mass_ratio, size_ratio (broadcast shape)
      state       T_star, c, T0_over_T, c0, gamma_star, gamma0_star, chi, chi0, R, R0
      closed_form nu1..nu4, D1, D2, lambda1, lambda2, eps_2, eps0_2
      orders      N (1..order) and D_star, lambda_star, eps, eps0 of shape
                  broadcast shape + (order,): the Sonine order is the last axis.
    The orders come from the arbitrary-order engine (orders 1 and 2 agree with the closed
    forms to rounding).  By default the engine rests on the paper's reference state (b2 = c0
    of (3.14), Maxwellian grains in the collision integrals).  reference=P (2..16) uses the
    steady reference distributions to Sonine order P instead (sonine_reference_solve with
    reference_model "full", every nonlinear term, or "paper", linearised); the "state"
    section then reports that state (c = a_2, c0 = b_2).  grain_order=P (>= 2, with
    reference) also puts the grains' series a_2..a_P inside the collision block.
    """
    order = _check_order(order, max_order())
    points, out = evaluate(params, state=True, closed=True, order=order, errors=errors,
                           reference=reference, reference_model=reference_model,
                           grain_order=grain_order)
    result = {
        "params": to_mapping(PARAM_KEYS, [points.full(k) for k in PARAM_KEYS]),
        "state": to_mapping(STATE_KEYS, out["state"]),
        "closed_form": to_mapping(_TOOL_CLOSED_KEYS, out["closed"][:10]),
        "orders": dict(N=np.arange(1, order + 1), **to_mapping(ORDER_KEYS, out["orders"])),
    }
    return _add_status(result, out, errors)


TABLE_SCALARS = ("eps0_minus_1", "eps0_error", "eps0_change_N", "eps0_change_P", "consistent")


def table(*, N_max=10, P_max=12, reference_model="full", grains_in_collisions=False,
          errors="raise", **params):
    """D*, lambda*, eps, eps0 on the grid of transport order N and reference order P, with the
    best estimate of eps0 - 1 (sonine_table_compute).

    eps0 - 1 is driven by the non-Gaussian part of the intruders' reference distribution: at
    transport order N it needs the reference state to order P >= N + 1.  Returns a dict with
      N (1..N_max), P (2..P_max),
      D_star, lambda_star, eps, eps0  of shape broadcast shape + (P_max - 1, N_max): entry
                 [..., P - 2, N - 1] is transport order N on the reference state of order P,
      n_valid    broadcast shape + (P_max - 1,): orders that passed the engine's checks per P,
      eps0_minus_1, eps0_error, eps0_change_N, eps0_change_P: the converged corner and its
                 error (the larger tail change along N and along P, summed),
      consistent True where P_max >= N_max + 1.
    A reference series that does not converge (SONINE_ENOCONV) or an order that fails the
    engine's checks at P_max (SONINE_ELOSS) raises NumericalError (or gives NaN with
    errors="nan").
    """
    _, out = evaluate_table(params, N_max, P_max, reference_model, grains_in_collisions,
                            errors)
    result = {"N": np.arange(1, N_max + 1), "P": np.arange(2, P_max + 1)}
    result.update(to_mapping(ORDER_KEYS, out["grid"]))
    result.update(to_mapping(TABLE_SCALARS, out["scalar"]))
    result["consistent"] = np.asarray(result["consistent"] == 1)[()]
    result["n_valid"] = out["n_valid"].astype(int) if errors == "raise" else out["n_valid"]
    return _add_status(result, out, errors)


for _f in (state, closed_form, transport_ratio, converge, table):
    _f.__doc__ += _PARAMS_DOC
