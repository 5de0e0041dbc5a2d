"""Vectorised evaluation: numpy broadcasting in Python, the loop over points in C.

Every public function takes the model's parameters as keyword arguments; each may be a scalar
or an array, and all are broadcast together as numpy does.  The points go to the C function
``sonine_py_eval`` in chunks (one foreign call per chunk, made without the GIL); the chunks
keep a long sweep responsive to Ctrl-C and let other Python threads run.
"""
import collections
import functools
import math
import threading

import numpy as np

from ._base import FIELDS as RESULT_FIELDS
from ._base import (CONVERGE_DEFAULTS, DEFAULTS, ESTIMATORS, GRAIN_MODELS, NAMES, PARAMETERS,
                    REFERENCE_MODELS, as_choice, as_dimension, as_real_array, check_choice,
                    check_errors, check_int, choice_words, field_shape, small_int)
from ._closures import CLOSURE_NAMES, Closure, is_callable_closure
from ._errors import error_from_status
from ._sonine import ffi, lib

# sonine_py_points.f holds the parameters in the order of the library's table (d first).
FIELDS = NAMES
_KNOWN = frozenset(DEFAULTS)
_FIELD_INDEX = {name: k for k, name in enumerate(FIELDS)}
_CLOSURE_INDEX = {name: k for k, name in enumerate(CLOSURE_NAMES)}
assert len(FIELDS) == lib.SONINE_PARAMS_COUNT == len(ffi.new("sonine_py_points *").f)

# The names of the numbers are the library's (sonine_converge_field_info).
STATE_KEYS = tuple(k for (g, k) in RESULT_FIELDS if g == "state")
CLOSED_KEYS = tuple(k for (g, k) in RESULT_FIELDS if g == "closed_form")
ORDER_KEYS = ("D_star", "lambda_star", "eps", "eps0")
RATIO_KEYS = ("D_ratio", "lambda_ratio")
# The tool's JSON lists these parameters for every point: the real ones of the table and
# the choices (system, field_protocol, as their words).
CHOICE_KEYS = tuple(k for k in NAMES if PARAMETERS[k].kind == "choice")
PARAM_KEYS = NAMES[:7] + CHOICE_KEYS
_CHOICE_WORDS = {k: np.asarray(PARAMETERS[k].choices) for k in CHOICE_KEYS}
assert len(STATE_KEYS) == lib.SONINE_PY_NSTATE and len(CLOSED_KEYS) == lib.SONINE_PY_NCLOSED

# Points per foreign call of the paper's state and closed forms: large enough that the call
# overhead is negligible, small enough that Ctrl-C is honoured within about half a second.
CHUNK = 512


# The converters live in the leaf module; these names are kept for the modules above.
_as_real_array, _as_dimension, _small_int = as_real_array, as_dimension, small_int


class Points:
    """Parameters of one call, broadcast to a common shape."""

    def __init__(self, kwargs):
        unknown = kwargs.keys() - _KNOWN
        if unknown:
            raise TypeError("unknown parameter(s): %s" % ", ".join(sorted(unknown)))
        self.given = {}
        self._values = None  # every parameter as the library reads it (full())
        self.closures = {}  # closures given as Python callables (sonine._closures)
        for name in FIELDS:
            value = kwargs.get(name)
            if value is None:
                continue  # the library's default (sonine_params_default)
            if is_callable_closure(name, value):
                self.closures[name] = Closure(name, value)
            elif name == "d":
                self.given[name] = as_dimension(value)
            elif name in CHOICE_KEYS:
                self.given[name] = as_choice(name, value)
            else:
                self.given[name] = as_real_array(name, value)
        shapes = [a.shape for a in self.given.values() if a.ndim]
        try:
            self.shape = np.broadcast_shapes(*shapes) if shapes else ()
        except ValueError:
            shapes = ", ".join("%s%s" % (k, a.shape) for k, a in self.given.items() if a.ndim)
            raise ValueError("parameter shapes do not broadcast together: " + shapes) from None
        self.size = math.prod(self.shape)
        # Scalars are passed once with stride 0; arrays are expanded to the broadcast shape.
        self.flat = {}
        for name, arr in self.given.items():
            arr = arr.astype(np.float64)  # d too: the C side reads doubles (integers)
            if arr.size == 1:
                self.flat[name] = np.ascontiguousarray(arr.reshape(1))
            else:
                self.flat[name] = np.ascontiguousarray(np.broadcast_to(arr, self.shape)).reshape(-1)

    def value(self, name, i):
        arr = self.flat.get(name)
        if arr is None:
            return None
        return arr[0] if arr.size == 1 else arr[i]

    def point(self, i):
        """The parameters of flat point i, as keyword arguments (None: library default)."""
        out = {}
        for name in FIELDS:
            v = self.value(name, i)
            out[name] = (None if v is None else int(v) if name == "d" else
                         PARAMETERS[name].choices[int(v)] if name in CHOICE_KEYS else float(v))
        return out

    def _library_values(self):
        """Every parameter of every point as the library reads it, (count, size)."""
        if self._values is None:
            values = np.empty((lib.SONINE_PARAMS_COUNT, self.size))
            if self.size:
                keep = []
                pts = self.c_points(0, self.size, keep)
                lib.sonine_py_point_values(pts, ffi.from_buffer("double[]", values))
            self._values = values
        return self._values

    def full(self, name):
        """Parameter `name` broadcast to the full shape, as the library reads it (its
        default where not given; alpha0 follows alpha: sonine_params_follow_alpha, by
        sonine_py_point_values; NaN where it has no value)."""
        v = self._library_values()[_FIELD_INDEX[name]].reshape(self.shape).copy()
        if name in CHOICE_KEYS:
            return choice_words(name, v)
        return v.astype(int) if name == "d" else v

    def params(self):
        """The parameters of the tool's JSON (PARAM_KEYS) by name, each full(): 0-d values
        as numpy scalars (to_mapping), the choices as their words."""
        values = self._library_values()
        if self.shape:
            return to_mapping(PARAM_KEYS, [self.full(k) for k in PARAM_KEYS])
        out = {}
        for k in PARAM_KEYS:  # one point: the same numpy scalars, without the 0-d arrays
            v = values[_FIELD_INDEX[k], 0]
            out[k] = (_CHOICE_WORDS[k][int(v)] if k in _CHOICE_WORDS else
                      np.int64(v) if k == "d" else v)
        return out

    def c_points(self, lo, hi, keep):
        pts = ffi.new("sonine_py_points *")  # zeroed: NULL values and closures, stride 0
        pts.n = hi - lo
        f = pts.f
        for name, arr in self.flat.items():
            k = _FIELD_INDEX[name]
            buf = ffi.from_buffer("double[]", arr if arr.size == 1 else arr[lo:hi])
            keep.append(buf)
            f[k].values = buf
            f[k].stride = 0 if arr.size == 1 else 1
        for name, c in self.closures.items():
            pts.closure_ctx[_CLOSURE_INDEX[name]] = c.handle
        return pts

    def raise_closure_errors(self):
        """Re-raise an exception of a callable closure from the last foreign call."""
        for c in self.closures.values():
            c.raise_error()


def _describe(points, i):
    p = points.point(i)
    where = np.unravel_index(i, points.shape) if points.shape else ()
    text = ", ".join("%s=%s" % (k, v) for k, v in p.items() if v is not None)
    return p, tuple(int(w) for w in where), text


Number = float


def converge_options(order, reference, ref_order, grain_model, estimator="exact", samples=None,
                     replicas=None, seed=None):
    """The model and estimator options of converge, table and transport_ratio, validated as the
    tool validates its options (same names, ranges and defaults): a new dict each call, the
    checks of options already seen (by type and value) not made again."""
    args = (order, reference, ref_order, grain_model, estimator, samples, replicas, seed)
    try:
        key = tuple((type(a), a) for a in args)
        hash(key)
    except TypeError:  # an unhashable value: checked (and refused) as it is
        return _checked_options(*args)
    return dict(_options_seen(key))


@functools.lru_cache(maxsize=64)
def _options_seen(key):
    return _checked_options(*(a for _, a in key))


def _checked_options(order, reference, ref_order, grain_model, estimator, samples, replicas,
                     seed):
    order = check_int("order", order, 1, int(lib.SONINE_ENGINE_N_TESTED))
    check_choice("reference", reference, tuple(REFERENCE_MODELS))
    pmax = int(lib.SONINE_REFERENCE_PMAX)
    if ref_order is None:
        ref_order = min(order + 1, pmax)
    ref_order = check_int("ref_order", ref_order, 2, pmax)
    check_choice("grain_model", grain_model, tuple(GRAIN_MODELS))
    check_choice("estimator", estimator, tuple(ESTIMATORS))
    mc = {"samples": (samples, 2, int(lib.SONINE_ENGINE_MC_SAMPLES_MAX)),
          "replicas": (replicas, 2, int(lib.SONINE_ENGINE_MC_REPLICAS_MAX)),
          "seed": (seed, 0, int(lib.SONINE_ENGINE_MC_SEED_MAX))}
    out = {"order": order, "reference": reference, "ref_order": ref_order, "grain_model": grain_model,
           "estimator": estimator,
           "paper_model": reference == "paper" and ref_order == 2 and grain_model == "maxwellian"}
    for name, (value, lo, hi) in mc.items():
        if value is not None and estimator == "exact":
            raise error_from_status(lib.SONINE_EINVAL, "%s: only the sampled estimators use it "
                                    "(give estimator='mc' or 'sobol')" % name)
        out[name] = CONVERGE_DEFAULTS[name] if value is None else check_int(name, value, lo, hi)
    return out


_check_errors = check_errors


def _raise_first(points, n, lo, m, err):
    i = lo + err.index if err.index < m else lo
    message = ffi.string(err.message).decode("utf-8", "replace")
    p, where, text = _describe(points, i)
    if n > 1:
        message += " [at index %s: %s]" % (where, text)
    raise error_from_status(err.status, message, index=where, params=p)


#: Bytes kept of each failed point's message (the library's messages are one line).
_MESSAGE_SIZE = 512


def _message_buffer(err, m, stop):
    """errors="nan" (stop 0): a buffer for the messages of a chunk's m points, given to err."""
    if stop:
        return None
    text = ffi.new("char[]", m * _MESSAGE_SIZE)
    err.messages, err.message_size = text, _MESSAGE_SIZE
    return text


def _keep_messages(err, text, st, messages, lo):
    """The messages of a chunk's failed points (status st) into messages[lo:]."""
    if text is None:
        return
    for j in np.flatnonzero(st):
        msg = ffi.string(text + j * _MESSAGE_SIZE) or lib.sonine_strerror(int(st[j]))
        messages[lo + j] = (msg if isinstance(msg, bytes) else ffi.string(msg)).decode(
            "utf-8", "replace")
    err.messages = ffi.NULL


def run_batches(points, step, layout, call, errors):
    """The chunked foreign-call loop of every evaluator: at most `step` points per call, so
    that a call stays short (Ctrl-C is honoured) and the GIL is released per chunk.  `layout`
    maps each output key to (leading, trailing) axes around the point axis; `call(pts, bufs,
    st, stop, err)` fills the chunk's buffers and status for the C points `pts`.  Returns the
    outputs with the point axis replaced by the broadcast shape, and "status"."""
    n = points.size
    full = {k: np.empty(b + (n,) + a) for k, (b, a) in layout.items()}
    status = np.zeros(n, dtype=np.intc)
    err = ffi.new("sonine_py_error *")
    stop = 1 if errors == "raise" else 0
    # errors="nan": every failed point's message ("" where it succeeded)
    messages = None if stop else np.full(n, "", dtype=object)
    for lo in range(0, n, step):
        hi = min(n, lo + step)
        m = hi - lo
        keep = []
        pts = points.c_points(lo, hi, keep)
        # the chunk of an output with the point axis first is filled in place (a contiguous
        # view of the whole); one with leading axes is filled apart and copied in
        bufs = {k: full[k][lo:hi] if not b else np.empty(b + (m,) + a)
                for k, (b, a) in layout.items()}
        keep.extend(bufs.values())
        st = status[lo:hi]
        text = _message_buffer(err, m, stop)
        call(pts, bufs, st, stop, err)
        points.raise_closure_errors()
        _keep_messages(err, text, st, messages, lo)
        for k, (b, _) in layout.items():
            if b:
                full[k][(slice(None),) * len(b) + (slice(lo, hi),)] = bufs[k]
        if err.nfailed and stop:
            _raise_first(points, n, lo, m, err)
    out = {k: full[k].reshape(b + points.shape + a) for k, (b, a) in layout.items()}
    out["status"] = status.reshape(points.shape)
    if not stop:
        out["message"] = messages.reshape(points.shape)
    return out



def evaluate(kwargs, state=False, closed=False, ratio_order=None, errors="raise"):
    """Run sonine_py_eval (the paper's state, closed forms, closed-form ratios) over the
    broadcast points.  Returns (points, dict of arrays)."""
    _check_errors(errors)
    points = Points(kwargs)
    layout = {}
    if state:
        layout["state"] = ((lib.SONINE_PY_NSTATE,), ())
    if closed:
        layout["closed"] = ((lib.SONINE_PY_NCLOSED,), ())
    if ratio_order is not None:
        layout["ratio"] = ((lib.SONINE_PY_NRATIO,), ())

    def call(pts, bufs, st, stop, err):
        out = ffi.new("sonine_py_out *")
        out.state = ffi.from_buffer("double[]", bufs["state"]) if state else ffi.NULL
        out.closed = ffi.from_buffer("double[]", bufs["closed"]) if closed else ffi.NULL
        out.ratio = ffi.from_buffer("double[]", bufs["ratio"]) if ratio_order is not None else ffi.NULL
        out.ratio_order = ratio_order or 0
        out.status = ffi.from_buffer("int[]", st)
        lib.sonine_py_eval(pts, out, stop, err)

    return points, run_batches(points, CHUNK, layout, call, errors)


def _model_chunk(order):
    """Points per foreign call of the model (~5 ms a point at order 10, ~N^3 beyond): a
    chunk stays well under a second, so Ctrl-C is honoured."""
    return max(1, int(32 * min(1.0, (10.0 / order) ** 3)))


# Workspaces of the pipeline per thread (a workspace serves one thread at a time), by their
# options: the plans and tensors of a sweep are made once and kept across calls.
_LOCAL = threading.local()
_WORKSPACES_KEPT = 4


def _workspace(opts, shifts, omega):
    key = (opts["order"], opts["ref_order"], opts["reference"], opts["grain_model"],
           opts["estimator"], opts["samples"], opts["replicas"], opts["seed"], bool(shifts),
           None if omega is None else omega.tobytes())
    cache = getattr(_LOCAL, "workspaces", None)
    if cache is None:
        cache = _LOCAL.workspaces = collections.OrderedDict()
    ws = cache.get(key)
    if ws is not None:
        cache.move_to_end(key)
        return ws
    o = ffi.new("sonine_converge_options *")
    lib.sonine_converge_options_default(o)
    o.order, o.ref_order = opts["order"], opts["ref_order"]
    o.reference_model = REFERENCE_MODELS[opts["reference"]]
    o.grain_model = GRAIN_MODELS[opts["grain_model"]]
    o.estimator = ESTIMATORS[opts["estimator"]]
    o.samples, o.replicas, o.seed = opts["samples"], opts["replicas"], opts["seed"]
    o.shifts = 1 if shifts else 0
    keep = None
    if omega is not None:
        keep = ffi.from_buffer("double[]", omega)
        o.nomega, o.omega = omega.size, keep
    err = ffi.new("sonine_py_error *")
    raw = lib.sonine_py_converge_alloc(o, err)
    del keep  # the workspace holds its own copy of the frequencies
    if raw == ffi.NULL:
        raise error_from_status(err.status, ffi.string(err.message).decode("utf-8", "replace"))
    ws = ffi.gc(raw, lib.sonine_py_converge_free)
    while len(cache) >= _WORKSPACES_KEPT:
        cache.popitem(last=False)
    cache[key] = ws
    return ws


class Layout:
    """Where the named fields of a pipeline call sit in its rows: grouped by their shape
    (the scalars together, the per-order fields together, ..., in the order each kind first
    appears in the fields), so that a call's
    values are split by one view per group, not one per field.  The same for every call of
    a sweep's options: made once (layout()), as the workspace is."""

    __slots__ = ("fields", "groups", "stride", "index", "nfields")

    def __init__(self, fields, N, P, nw):
        self.fields = fields
        entries = [RESULT_FIELDS[f] for f in fields]
        by_shape = {}  # (shape code, trailing shape) -> positions in fields, first seen first
        for j, e in enumerate(entries):
            by_shape.setdefault((e.shape, field_shape(e, N, P, nw)), []).append(j)
        groups, order, off = [], [], 0
        for (_, sh), js in by_shape.items():
            size = math.prod(sh)
            groups.append((off, off + len(js) * size, (len(js),) + sh,
                           tuple(fields[j] for j in js)))
            off += len(js) * size
            order += js
        self.groups = tuple(groups)
        self.stride = off
        self.nfields = len(order)
        self.index = ffi.new("int[]", [entries[j].index for j in order])

    def take(self, values, shape, group, start=0, stop=None):
        """Fields start..stop-1 of a group (in layout order) from values (shape + the
        stride): views of shape + the field's shape, by one view of the run; for one point
        (shape ()) a scalar field is a numpy scalar."""
        lo, _, sh, keys = self.groups[group]
        stop = len(keys) if stop is None else stop
        size = math.prod(sh[1:])
        if not shape:
            return list(values[lo + start * size:lo + stop * size].reshape((stop - start,) + sh[1:]))
        k = len(shape)
        b = values[..., lo + start * size:lo + stop * size].reshape(shape + (stop - start,) + sh[1:])
        # the field axis (after the k point axes) to the front
        return list(b.transpose((k,) + tuple(range(k)) + tuple(range(k + 1, k + len(sh)))))

    def split(self, values, shape):
        """{(group, key): array of shape + the field's shape} in the order of the fields, 0-d
        arrays for the scalars of one point."""
        got = {}
        for g, (_, _, sh, keys) in enumerate(self.groups):
            arrays = self.take(values, shape, g)
            if not shape and len(sh) == 1:
                arrays = [np.asarray(a) for a in arrays]
            got.update(zip(keys, arrays))
        return {f: got[f] for f in self.fields}


@functools.lru_cache(maxsize=64)
def layout(fields, N, P, nw):
    """The Layout of the named fields (a tuple of (group, key)) at orders N, P, nw
    frequencies, made once per distinct call."""
    return Layout(fields, N, P, nw)


def run_converge(points, opts, lay, errors="raise", shifts=False, omega=None, corners=None):
    """Run the pipeline (sonine_py_converge) over the points for the fields of the Layout
    lay and return (values: shape + (lay.stride,), status: shape, messages: shape, the
    library's message of each failed point, "" elsewhere, or None with errors="raise").  shifts: compute the best
    estimate's shifts; omega: the frequencies of the spectra (a float array) or None;
    corners: None, or a zeroed uint8 array of (points, corner_size()) that receives what each
    point leaves for its shifts later (evaluate_shifts)."""
    ws = _workspace(opts, shifts, omega)
    index, nfields, n = lay.index, lay.nfields, points.size
    values = np.empty((n, lay.stride))
    status = np.zeros(n, dtype=np.intc)
    err = ffi.new("sonine_py_error *")
    stop = 1 if errors == "raise" else 0
    messages = None if stop else np.full(n, "", dtype=object)
    step = _model_chunk(opts["order"])  # ~1 to 10 ms a point at order 10, ~N^3 beyond
    for lo in range(0, n, step):  # as run_batches, on contiguous views of the whole
        hi = min(n, lo + step)
        keep = []
        pts = points.c_points(lo, hi, keep)
        text = _message_buffer(err, hi - lo, stop)
        lib.sonine_py_converge(pts, ws, index, nfields, ffi.from_buffer("double[]", values[lo:hi]),
                               ffi.from_buffer("int[]", status[lo:hi]),
                               ffi.NULL if corners is None else
                               ffi.from_buffer("unsigned char[]", corners[lo:hi]), stop, err)
        points.raise_closure_errors()
        _keep_messages(err, text, status[lo:hi], messages, lo)
        if err.nfailed and stop:
            _raise_first(points, n, lo, hi - lo, err)
    return (values.reshape(points.shape + (lay.stride,)), status.reshape(points.shape),
            None if messages is None else messages.reshape(points.shape))


def evaluate_converge(kwargs, opts, fields, errors="raise", shifts=False, omega=None,
                      points=None, corners=None):
    """Run the pipeline (sonine_py_converge) over the broadcast points and return (points,
    {(group, key): array of the broadcast shape + the field's shape}, status) for the fields
    named (group, key) in `fields` (shifts, omega, corners: as run_converge)."""
    _check_errors(errors)
    points = Points(kwargs) if points is None else points
    nw = 0 if omega is None else omega.size
    lay = layout(tuple(fields), opts["order"], opts["ref_order"], nw)
    values, status, messages = run_converge(points, opts, lay, errors, shifts, omega, corners)
    result = lay.split(values, points.shape)
    if messages is not None:  # errors="nan": the library's message of each failed point
        result["message"] = messages
    return points, result, status


@functools.lru_cache(maxsize=None)
def corner_size():
    """Bytes per point of the corners of evaluate_converge (a sonine_converge_corner)."""
    return int(lib.sonine_py_corner_size())


def evaluate_shifts(points, opts, corners, errors="raise"):
    """The best estimate's shifts of the points from the corners their evaluate_converge
    (shifts off, the same options) kept: (shift_reference, shift_grain_model) arrays of the
    broadcast shape, the same numbers as a pipeline run with shifts (sonine_converge_shifts:
    the two solves of the corner only, not the point again)."""
    ws = _workspace(opts, False, None)
    done = [0]

    def call(pts, bufs, st, stop, err):
        c = ffi.from_buffer("unsigned char[]", corners[done[0]:done[0] + pts.n])
        done[0] += pts.n
        lib.sonine_py_converge_shifts(pts, ws, c, ffi.from_buffer("double[]", bufs["v"]),
                                      ffi.from_buffer("int[]", st), stop, err)

    out = run_batches(points, _model_chunk(opts["order"]), {"v": ((), (2,))}, call, errors)
    return out["v"][..., 0], out["v"][..., 1]


def evaluate_ratio(kwargs, opts, errors="raise"):
    """Run sonine_py_ratio (sonine_table_elastic_ratio) over the broadcast points."""
    _check_errors(errors)
    points = Points(kwargs)

    def call(pts, bufs, st, stop, err):
        out = ffi.new("sonine_py_ratio_out *")
        out.order, out.ref_order = opts["order"], opts["ref_order"]
        out.reference_model = REFERENCE_MODELS[opts["reference"]]
        out.grain_model = GRAIN_MODELS[opts["grain_model"]]
        out.ratio = ffi.from_buffer("double[]", bufs["ratio"])
        out.status = ffi.from_buffer("int[]", st)
        lib.sonine_py_ratio(pts, out, stop, err)

    return points, run_batches(points, _model_chunk(opts["order"]),
                               {"ratio": ((lib.SONINE_PY_NRATIO,), ())}, call, errors)


def to_mapping(keys, block):
    """Rows of block as a dict; 0-d results become numpy scalars, as numpy's ufuncs return."""
    return {k: (block[j][()] if block[j].ndim == 0 else block[j]) for j, k in enumerate(keys)}
