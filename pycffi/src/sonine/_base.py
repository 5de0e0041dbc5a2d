"""The leaf of the package: what every other module shares, importing nothing of the package
but the compiled extension, the exceptions and the rule of real numbers (_numbers).

- The library's parameter table (sonine_params_info, include/sonine_params.h): every
  parameter's name, command-line option, kind, default, valid range in words, symbol and the
  words the library's messages use for it.  Front-ends take the names and defaults from
  here, never write them again: PARAMETERS, NAMES, DEFAULTS, check_point().
- The one-point pipeline's options (sonine_converge_options_default) and the words of its
  choices (estimator, reference model, grain model), and the names of the numbers of its result
  (sonine_converge_field_info): CONVERGE_DEFAULTS, ESTIMATORS, REFERENCE_MODELS, GRAIN_MODELS,
  FIELDS.
- Estimate, the value of a measurement with its standard error (DSMC, MD).
- The converters of keyword values to what the C side takes, with the library's messages
  (those of the parameters, of the pipeline's options and of the DSMC's options).
"""
import collections
import functools
import inspect
import math
import numbers
from typing import Any, Callable, Union

import numpy as np
from numpy.typing import ArrayLike

from ._errors import error_from_status
from ._numbers import as_flag, is_real, not_real, real_array
from ._sonine import ffi, lib

__all__ = ["Parameter", "PARAMETERS", "NAMES", "DEFAULTS", "check_point", "Estimate",
           "CONVERGE_DEFAULTS", "ESTIMATORS", "REFERENCE_MODELS", "GRAIN_MODELS", "Field", "FIELDS",
           "as_real_array", "as_dimension", "small_int", "check_int", "check_choice",
           "check_errors", "raise_parameter", "params_signature", "DSMC_OPTIONS", "dsmc_options",
           "as_int_option", "as_real_option", "as_choice", "choice_words", "PARAMS_DOC", "MODEL_DOC", "ERRORS_DOC",
           "MODEL_PARAMS_DOC", "DSMC_DEFAULTS", "with_defaults",
           "ArrayLike", "Closure", "given", "refusing", "FORMER_OPTIONS"]

Parameter = collections.namedtuple("Parameter",
                                   "name option kind default range symbol words choices")
Parameter.__doc__ = (
    "One parameter of the model (the library's sonine_param_info): its keyword `name`, the "
    "tools' `option` (without --), `kind` ('dimension', 'real', 'closure', 'override' or "
    "'choice'), `default` (None where the library has none: closures follow their rules, "
    "overrides are solved, alpha0 follows alpha; a choice's word), the valid `range` in words, "
    "the paper's `symbol`, the `words` the library's messages use for it and, for a choice, "
    "its `choices` (the words of the values 0, 1, ...; () otherwise).")

_KINDS = {lib.SONINE_PARAM_DIMENSION: "dimension", lib.SONINE_PARAM_REAL: "real",
          lib.SONINE_PARAM_CLOSURE: "closure", lib.SONINE_PARAM_OVERRIDE: "override",
          lib.SONINE_PARAM_CHOICE: "choice"}


def _string(p):
    return ffi.string(p).decode("utf-8") if p != ffi.NULL else None


def _read_table():
    out = collections.OrderedDict()
    for i in range(lib.SONINE_PARAMS_COUNT):
        e = lib.sonine_params_info(i)
        kind = _KINDS[e.kind]
        default = None if math.isnan(e.value) else (int(e.value) if kind == "dimension"
                                                     else float(e.value))
        words = tuple(_string(w) for w in e.words if w != ffi.NULL)
        choices = tuple(_string(w) for w in e.choices if w != ffi.NULL)
        if kind == "choice":
            default = choices[int(e.value)]
        out[_string(e.name)] = Parameter(_string(e.name), _string(e.option), kind, default,
                                         _string(e.range), _string(e.symbol), words, choices)
    return out


#: name -> Parameter, in the library's order (the tools' loop order of a sweep).
PARAMETERS = _read_table()
#: The keyword names of the parameters, in the table's order.
NAMES = tuple(PARAMETERS)
#: name -> default (None: none of its own, see Parameter).
DEFAULTS = {k: p.default for k, p in PARAMETERS.items()}


def _choices(name_of, values):
    """word -> value of a choice, the words the library's (in the order of values)."""
    return {_string(name_of(v)): v for v in values}


#: The words of the pipeline's choices (the library's), word -> its C value.
ESTIMATORS = _choices(lib.sonine_converge_estimator_name,
                      (lib.SONINE_CONVERGE_EXACT, lib.SONINE_CONVERGE_MC, lib.SONINE_CONVERGE_SOBOL))
REFERENCE_MODELS = _choices(lib.sonine_converge_reference_name,
                            (lib.SONINE_REFERENCE_PAPER, lib.SONINE_REFERENCE_FULL))
GRAIN_MODELS = _choices(lib.sonine_converge_grain_model_name,
                  (lib.SONINE_GRAIN_MODEL_MAXWELLIAN, lib.SONINE_GRAIN_MODEL_SONINE))


def _converge_defaults():
    o = ffi.new("sonine_converge_options *")
    lib.sonine_converge_options_default(o)
    return {"order": int(o.order), "reference": _string(lib.sonine_converge_reference_name(
                o.reference_model)), "ref_order": int(o.ref_order) or None,
            "grain_model": _string(lib.sonine_converge_grain_model_name(o.grain_model)),
            "estimator": _string(lib.sonine_converge_estimator_name(o.estimator)),
            "samples": int(o.samples), "replicas": int(o.replicas), "seed": int(o.seed)}


#: The defaults of the pipeline's options (sonine_converge_options_default; ref_order None:
#: order + 1, at most SONINE_REFERENCE_PMAX).
CONVERGE_DEFAULTS = _converge_defaults()

Field = collections.namedtuple("Field", "index group key symbol doc shape stage")
Field.__doc__ = ("One number (or array) of a result of the pipeline, by name (the library's "
                 "sonine_converge_field): its index, group, key, symbol, meaning, shape code "
                 "(SONINE_CONVERGE_SCALAR, _PER_ORDER, ...) and the stage that computes it.")


def _read_fields():
    out = collections.OrderedDict()
    i = 0
    while True:
        f = lib.sonine_converge_field_info(i)
        if f == ffi.NULL:
            return out
        out[(_string(f.group), _string(f.key))] = Field(i, _string(f.group), _string(f.key),
                                                        _string(f.symbol), _string(f.doc),
                                                        int(f.shape), int(f.stage))
        i += 1


#: (group, key) -> Field: every number either front-end prints, in the order of the tool's JSON.
FIELDS = _read_fields()


def field_shape(field, N, P, nomega=0):
    """The trailing shape of a field for orders N, reference order P and nomega frequencies."""
    return {lib.SONINE_CONVERGE_SCALAR: (), lib.SONINE_CONVERGE_PER_ORDER: (N,),
            lib.SONINE_CONVERGE_PER_CELL: (P - 1, N), lib.SONINE_CONVERGE_PER_P: (P - 1,),
            lib.SONINE_CONVERGE_PER_COEFF: (P + 1,),
            lib.SONINE_CONVERGE_PER_OMEGA: (nomega, N),
            lib.SONINE_CONVERGE_PER_FREQUENCY: (nomega,)}[field.shape]


def group_keys(group, exclude=()):
    """The keys of a group of the result, in the library's order."""
    return tuple(k for (g, k) in FIELDS if g == group and k not in exclude)


def check_point(**params):
    """Validate one point as the library does (sonine_params_check and the closures):
    ParameterError naming the parameter and its valid range.  params: scalars by name
    (None or left out: the default)."""
    unknown = set(params) - set(NAMES)
    if unknown:
        raise TypeError("unknown parameter(s): %s" % ", ".join(sorted(unknown)))
    values = ffi.new("double[]", lib.SONINE_PARAMS_COUNT)
    for k, name in enumerate(NAMES):
        v = params.get(name)
        if v is not None and PARAMETERS[name].kind == "choice":
            v = float(as_choice(name, v))
        values[k] = math.nan if v is None else float(v)
    err = ffi.new("sonine_py_error *")
    st = lib.sonine_py_params_check(values, err)
    if st:
        raise error_from_status(st, ffi.string(err.message).decode("utf-8", "replace"))


def _default(name):
    v = DEFAULTS[name]
    return "None" if v is None else "%g" % v


def _range(name):
    return PARAMETERS[name].range


# The numpydoc entries shared by the public functions ({params}, {model} and {errors} in
# their docstrings): the parameters and the options of the model, with the names, defaults
# and ranges of the library (the parameter table and sonine_converge_options_default).
PARAMS_DOC = r"""
    d : int or array_like of int, default %s
        Dimension, %s.
    alpha : float or array_like, default %s
        Grain–grain coefficient of normal restitution :math:`\alpha \in %s`.
    alpha0 : float or array_like, optional
        Intruder–grain coefficient of restitution :math:`\alpha_0 \in %s`; by default
        equal to `alpha`, point by point.
    mass_ratio : float or array_like, default %s
        :math:`m_0/m %s`.
    size_ratio : float or array_like, default %s
        :math:`\sigma_0/\sigma %s`.
    phi : float or array_like, default %s
        Solid fraction :math:`\phi` of the grains (the default closures allow
        %s).
    Tb_star : float or array_like, default %s
        Reduced bath temperature :math:`T_b^* %s`.
    chi, chi0, R, R0 : float, array_like, callable or None, default None
        The closures :math:`\chi`, :math:`\chi_0` (pair correlations at contact) and
        :math:`R`, :math:`R_0` (drag): plain values, callables of keyword parameters among
        `d`, `alpha`, `alpha0`, `mass_ratio`, `size_ratio`, `phi`, `Tb_star` (as
        ``chi=lambda phi: 1 / (1 - phi)**2``), or None for the library's default (in
        :math:`d = 3` Carnahan–Starling :math:`\chi` and the paper's :math:`R`; :math:`d = 2`
        has no default `R`).  A user `chi` carries `chi0` with it (:math:`\chi_0 = \chi` at
        `size_ratio` = 1) and a user `R` carries `R0`, unless they are given.
    gamma_star, gamma0_star, tau0, c0, c : float, array_like or None, default None
        Overrides of the derived quantities :math:`\gamma^*`, :math:`\gamma_0^*`,
        :math:`\tau_0 = T_0/T`, :math:`c_0`, :math:`c`; None: solved.
    system : {"suspension", "cooling"} or array_like of them, default "%s"
        The physical system: grains and intruders in a bath (the paper), or the freely
        cooling granular gas in its homogeneous cooling state, every number in the scaled
        units of docs/cooling.md (no bath: `Tb_star`, `R`, `R0` play no part and
        `gamma_star`, `gamma0_star` are refused).
    field_protocol : {"constant", "scaled"} or array_like of them, default "%s"
        The field on the intruders constant in time, or scaled with the temperature; the
        two give different mobilities in the cooling system only.
    errors : {"raise", "nan"}, default "raise"
        "raise" raises at the first failing point; "nan" fills failing points with NaN and
        adds an integer array ``"status"`` (0 = success) and a string array ``"message"``
        (the library's message of each failed point, "" elsewhere) to the result; its
        ``to_dict()`` gives a failed point as the tools print it, ``{"params", "error":
        {"status", "message"}}``.""" % (
    _default("d"), _range("d"), _default("alpha"), _range("alpha"), _range("alpha0"),
    _default("mass_ratio"), _range("mass_ratio"), _default("size_ratio"), _range("size_ratio"),
    _default("phi"), _range("phi"), _default("Tb_star"), _range("Tb_star"),
    DEFAULTS["system"], DEFAULTS["field_protocol"])

#: PARAMS_DOC without its ``errors`` entry: the model's parameters of the functions that run
#: one simulation per point (dsmc, dsmc_spectrum, md) and take no ``errors``.
MODEL_PARAMS_DOC = PARAMS_DOC[:PARAMS_DOC.index("\n    errors : ")]


def _dsmc_defaults():
    o = ffi.new("sonine_dsmc_options *")
    lib.sonine_dsmc_options_default(o)
    return {k: (getattr(o, k) if isinstance(getattr(o, k), float) else int(getattr(o, k)))
            for k in ("grains", "intruders", "replicas", "threads", "seed", "time", "field",
                      "vacf_intruders", "sample_every", "blocks", "hist_bins", "hist_max",
                      "progress_every")}


#: The defaults of the DSMC's run options (sonine_dsmc_options_default), for the docstrings.
DSMC_DEFAULTS = _dsmc_defaults()


def with_defaults(doc, defaults):
    """doc with every ``{default:name}`` replaced by the default of name (%g)."""
    for k, v in defaults.items():
        doc = doc.replace("{default:%s}" % k, "%g" % v)
    return doc


MODEL_DOC = r"""
    order : int, default %(order)d
        Largest transport order :math:`N`, 1 to %(nmax)d (``--order``).
    reference : {"full", "paper"}, default "%(reference)s"
        The reference distributions: solved to order `ref_order` with every nonlinear term
        ("full"), or linearised as in the paper ("paper"; ``--reference``).
    ref_order : int, optional
        Sonine order :math:`P` of the reference state, 2 to %(pmax)d; by default `order` + 1
        (at most %(pmax)d), which order :math:`N` needs (``--ref-order``).
    grain_model : {"sonine", "maxwellian"}, default "%(grain_model)s"
        The grains inside the collision integrals: their Sonine series ("sonine") or a
        Maxwellian, as in the paper ("maxwellian"; ``--grain-model``).  The former name
        ``grains`` is refused (grains are a count, as in :func:`dsmc`).""" % dict(
    CONVERGE_DEFAULTS, nmax=lib.SONINE_ENGINE_N_TESTED, pmax=lib.SONINE_REFERENCE_PMAX)

ERRORS_DOC = r"""
    Raises
    ------
    ParameterError
        A parameter outside its valid range (the message names it and the range), a bad
        option, or parameters that do not broadcast together.
    NumericalError
        A numerical failure at some point (no root, a diverging Sonine series, an order the
        engine refuses); with ``errors="nan"`` the point is NaN instead."""


def params_signature(fn, leading=()):
    """fn's signature with its **params replaced by the model's parameters as keyword-only
    arguments with the table's defaults (so that inspect.signature and help() show them),
    after `leading` (inspect.Parameter objects)."""
    sig = inspect.signature(fn)
    out = list(leading)
    for p in sig.parameters.values():
        if p.kind == p.VAR_KEYWORD:
            out += [inspect.Parameter(k, inspect.Parameter.KEYWORD_ONLY, default=DEFAULTS[k])
                    for k in NAMES]
        else:
            out.append(p)
    return sig.replace(parameters=out)


#: Former keywords of the model's options, refused with their replacement named.
FORMER_OPTIONS = {"grains": "grain_model (the grains' model in the collision integrals, "
                            "'sonine' or 'maxwellian'; grains are a count, as in dsmc)"}


def with_params(fn):
    """Give fn(**params) the signature of params_signature and refuse unknown keywords as
    Python does ("got an unexpected keyword argument"), former ones naming their
    replacement (ParameterError)."""
    sig = params_signature(fn)
    names = set(sig.parameters)

    def wrapper(*args, **kwargs):
        for k in kwargs:
            if k in FORMER_OPTIONS and k not in names:
                raise error_from_status(lib.SONINE_EINVAL, "%s() has no %s: use %s"
                                        % (fn.__name__, k, FORMER_OPTIONS[k]))
            if k not in names:
                raise TypeError("%s() got an unexpected keyword argument %r" % (fn.__name__, k))
        return fn(*args, **kwargs)

    wrapper.__name__, wrapper.__qualname__ = fn.__name__, fn.__qualname__
    wrapper.__doc__, wrapper.__module__ = fn.__doc__, fn.__module__
    wrapper.__signature__ = sig
    wrapper.__wrapped__ = fn
    return wrapper


#: The type of a closure parameter (chi, chi0, R, R0): a value, an array, a callable of
#: keyword parameters or None (the library's default).
Closure = Union[ArrayLike, Callable[..., Any], None]


def given(values):
    """The model's parameters among values (a function's locals()) that were given: those
    not None (None is the parameter's rule: alpha0 follows alpha, closures and overrides
    their defaults)."""
    return {k: values[k] for k in NAMES if values[k] is not None}


def refusing(former):
    """Refuse the former spellings of keywords (name -> its replacement in words) with a
    ParameterError naming the replacement, before fn runs; fn's signature is kept."""
    def wrap(fn):
        @functools.wraps(fn)
        def wrapper(*args, **kwargs):
            for k in kwargs:
                if k in former:
                    raise error_from_status(lib.SONINE_EINVAL, "%s() has no %s: use %s"
                                            % (fn.__name__, k, former[k]))
            return fn(*args, **kwargs)
        return wrapper
    return wrap


class Estimate(collections.namedtuple("Estimate", "value stderr bias bias_err extrapolated n")):
    r"""A measured value (DSMC, MD) in the words of the tools' JSON.

    A named tuple: its fields are those of the estimates in the JSON of ``sonine-dsmc`` and
    ``sonine-md``, in that order.  Fields may be arrays (one entry per point or frequency).

    Parameters
    ----------
    value : float or ndarray
        The measured value.
    stderr : float or ndarray
        Its standard error (the spread of independent replicas or blocks over
        :math:`\sqrt{n}`).
    bias : float or ndarray, default NaN
        The estimated time-step bias of `value` (from companion runs at another
        :math:`\Delta t`); NaN: not estimated.
    bias_err : float or ndarray, default NaN
        The statistical error of `bias`.
    extrapolated : float or ndarray, optional
        The value extrapolated to :math:`\Delta t \to 0`, ``value - bias``; by default
        computed from them (NaN when the bias is not estimated).
    n : int or ndarray, default 0
        The number of independent estimates behind `stderr` (0: not measured).

    Returns
    -------
    Estimate
        The named tuple (value, stderr, bias, bias_err, extrapolated, n).

    Notes
    -----
    ``err``, the former name of `stderr`, is refused with its replacement named.

    Examples
    --------
    >>> from sonine import Estimate
    >>> e = Estimate(1.5, 0.1, bias=0.25, bias_err=0.05, n=7)
    >>> e.value, e.stderr, e.extrapolated
    (1.5, 0.1, 1.25)
    >>> Estimate(2.0, 0.1).extrapolated         # no bias estimated: nothing to extrapolate
    nan
    >>> e.err
    Traceback (most recent call last):
    ...
    AttributeError: Estimate has no err: its standard error is stderr
    """

    __slots__ = ()

    def __new__(cls, value, stderr, bias=math.nan, bias_err=math.nan, extrapolated=None, n=0):
        if extrapolated is None:
            extrapolated = np.subtract(value, bias)[()] if np.ndim(value) or np.ndim(bias) \
                else value - bias
        return super().__new__(cls, value, stderr, bias, bias_err, extrapolated, n)

    @property
    def err(self):
        raise AttributeError("Estimate has no err: its standard error is stderr")


def raise_parameter(message):
    raise error_from_status(lib.SONINE_EDOM, message)


def as_real_array(name, value):
    """A parameter as float64 (sonine._numbers: real numbers only)."""
    arr = real_array(value)
    if arr is None:
        raise not_real(name, value, "a real number or an array of real numbers")
    return arr


def as_choice(name, value):
    """A choice parameter (system, field_protocol) given by its words (a string or an array
    of strings) as the library's values (float64, as the C side reads every parameter)."""
    choices = PARAMETERS[name].choices
    arr = np.asarray(value, dtype=object)
    out = np.empty(arr.shape, dtype=np.float64)
    for idx, w in np.ndenumerate(arr):
        if not isinstance(w, str) or w not in choices:
            raise_parameter("%s = %r is not one of its choices: %s" % (
                name, w, ", ".join(repr(c) for c in choices)))
        out[idx] = choices.index(w)
    return out


def choice_words(name, values):
    """The words of a choice parameter's values (the inverse of as_choice), as a str array."""
    choices = np.asarray(PARAMETERS[name].choices)
    return np.asarray(choices[np.asarray(values).astype(int)])


def as_dimension(value):
    arr = real_array(value)
    if arr is None:
        raise not_real("d", value, "an integer (2 or 3) or an array of integers")
    if arr.dtype.kind == "f":
        ok = np.isfinite(arr) & (arr == np.round(arr))
        if not np.all(ok):
            bad = arr[~ok].flat[0]
            raise_parameter("d = %r is not an integer: d must be 2 or 3" % float(bad))
    # Values far outside int range are clipped into it; the library then rejects them (EDIM).
    return np.clip(arr, -2**31, 2**31 - 1).astype(np.intc)


def small_int(name, value, allow_none=False):
    """An int option for the C side (None -> 0 where allowed); EINVAL for anything else."""
    if value is None and allow_none:
        return 0
    try:
        ok = int(value) == value and not isinstance(value, bool)
    except (TypeError, ValueError, OverflowError):
        ok = False
    if not ok:
        raise error_from_status(lib.SONINE_EINVAL, "%s = %r is not an integer" % (name, value))
    return int(max(-2**31, min(2**31 - 1, int(value))))


def check_choice(name, value, choices):
    """value must be one of the strings in choices; ParameterError naming name otherwise."""
    if not isinstance(value, str) or value not in choices:
        raise error_from_status(lib.SONINE_EINVAL, "%s = %r is not valid (valid: %s)"
                                % (name, value, ", ".join(repr(c) for c in choices)))
    return value


def check_int(name, value, lo, hi):
    """An integer option in [lo, hi], checked before anything is allocated; ParameterError
    naming it for a non-integer, a bool or a value out of range (however large)."""
    try:
        ok = not isinstance(value, (bool, np.bool_)) and int(value) == value
    except (TypeError, ValueError, OverflowError):
        ok = False
    if not ok or not lo <= int(value) <= hi:
        raise error_from_status(lib.SONINE_EINVAL, "%s = %r is outside its valid range [%d, %d]"
                                % (name, value, lo, hi))
    return int(value)


def check_errors(errors):
    if errors not in ("raise", "nan"):
        raise error_from_status(lib.SONINE_EINVAL, "errors = %r is not valid (valid: 'raise', "
                                "'nan')" % (errors,))


# ---- the DSMC's options ------------------------------------------------------------------

# Integer options and their valid ranges (those of the library; seed: its uint64_t).
DSMC_INTS = dict(grains=(2, 2**31 - 1), intruders=(1, 2**31 - 1), replicas=(1, 4096),
             threads=(0, 4096), seed=(0, 2**64 - 1), vacf_intruders=(1, 2**31 - 1),
             sample_every=(1, 10**6), blocks=(2, 100000), hist_bins=(1, 100000))
DSMC_REALS = ("time", "warmup", "dt", "field", "msd_window", "vacf_time", "hist_max",
          "progress_every")
DSMC_OPTIONS = tuple(DSMC_INTS) + DSMC_REALS
DSMC_BATH = {"exact": "SONINE_DSMC_BATH_EXACT", "paper": "SONINE_DSMC_BATH_PAPER"}
DSMC_SPLIT = {"strang": "SONINE_DSMC_SPLIT_STRANG", "sequential": "SONINE_DSMC_SPLIT_SEQUENTIAL"}


def _bad(message):
    return error_from_status(lib.SONINE_EDOM, message)


def as_int_option(name, v):
    """An integer option: int, numpy integer or an integral float, inside its C range."""
    lo, hi = DSMC_INTS[name]
    if not is_real(v):
        raise not_real(name, v, "an integer (valid: [%d, %d])" % (lo, hi))
    if not isinstance(v, numbers.Integral):
        f = float(v)
        if not math.isfinite(f) or f != math.floor(f):
            raise error_from_status(lib.SONINE_EINVAL, "%s = %r is not an integer (valid: "
                                    "[%d, %d])" % (name, v, lo, hi))
        if not lo <= f <= hi:
            raise _bad("%s = %g is outside its valid range [%d, %d]" % (name, f, lo, hi))
        v = int(f)
    v = int(v)
    if not lo <= v <= hi:
        raise _bad("%s = %d is outside its valid range [%d, %d]" % (name, v, lo, hi))
    return v


def as_real_option(name, v):
    if not is_real(v):
        raise not_real(name, v)
    f = float(v)
    if not math.isfinite(f):
        raise error_from_status(lib.SONINE_ENONFINITE, "%s = %r is not finite" % (name, v))
    return f


def dsmc_options(kw):
    """The sonine_dsmc_options of the keyword values kw (None or absent: the library's
    default), each checked for its type and the range of its C type before anything is
    allocated (the library validates the values themselves)."""
    o = ffi.new("sonine_dsmc_options *")
    lib.sonine_dsmc_options_default(o)
    for name in DSMC_INTS:
        if kw.get(name) is not None:
            setattr(o, name, as_int_option(name, kw[name]))
    for name in DSMC_REALS:
        if kw.get(name) is not None:
            setattr(o, name, as_real_option(name, kw[name]))
    bath, split = kw.get("bath", "exact"), kw.get("splitting", "strang")
    if bath not in DSMC_BATH:
        raise error_from_status(lib.SONINE_EINVAL, "bath = %r: use 'exact' or 'paper'" % (bath,))
    if split not in DSMC_SPLIT:
        raise error_from_status(lib.SONINE_EINVAL,
                                "splitting = %r: use 'strang' or 'sequential'" % (split,))
    o.bath = getattr(lib, DSMC_BATH[bath])
    o.splitting = getattr(lib, DSMC_SPLIT[split])
    for name, default in (("bias", True), ("histograms", False)):
        setattr(o, name, 1 if as_flag(name, kw.get(name, default)) else 0)
    return o
