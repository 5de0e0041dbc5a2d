"""Result objects: what the functions of sonine return.

A result is a read-only mapping (``r["state"]["T_star"]``, so code written for the former dicts
runs) with attribute access (``r.state.T_star``), a short ``repr`` that shows the main numbers
(as scipy's ``OptimizeResult``), and three exports:

- ``to_dict()``: plain Python (lists, floats, ``None`` for NaN) that ``json.dumps`` accepts,
  in the shape of the tool's JSON for the same call;
- ``to_pandas()``: a tidy ``DataFrame``, one row per point (and per order or frequency where
  the result has them), the parameters as columns;
- ``to_xarray()``: an ``xarray.Dataset`` whose dimensions are the broadcast axes (named after
  the parameter that varies along each) and the result's own axes (``N``, ``P``, ``omega``),
  the parameters as coordinates, units and descriptions as attributes.

pandas and xarray are optional (``pip install "sonine[tables]"``); without them the export
raises ImportError naming the package and the extra.  This module is a leaf: it imports
numpy only (and pandas or xarray when asked).  The functions at the end give each public
function's result the shape of the tool's JSON for the same call (converge_json, table_json,
spectrum_json, dsmc_json).
"""
import collections.abc
import math

import numpy as np

__all__ = ["Result", "Section", "BestEstimate", "describe", "UNITS", "FORMER_KEYS",
           "converge_json", "table_json", "spectrum_json", "dsmc_json"]

#: Former keys of the results, refused with their replacement named (as Estimate.err).
FORMER_KEYS = {"shift_grains": "shift_grain_model"}

# The units and descriptions of the quantities, for the attributes of to_xarray() (reduced
# units of the paper: lengths in sigma, temperatures in units of m sigma^2 gamma_St^2, rates
# in nu; "1": dimensionless).
UNITS = {
    "d": ("1", "dimension"),
    "phi": ("1", "solid fraction of the grains"),
    "Tb_star": ("1", "reduced bath temperature T_b*"),
    "alpha": ("1", "grain-grain coefficient of restitution"),
    "alpha0": ("1", "intruder-grain coefficient of restitution"),
    "mass_ratio": ("1", "m0/m"),
    "size_ratio": ("1", "sigma0/sigma"),
    "T_star": ("1", "reduced grain temperature T* = T/T_b"),
    "c": ("1", "fourth cumulant of the grains (a_2)"),
    "T0_over_T": ("1", "intruder-to-grain temperature ratio T0/T"),
    "c0": ("1", "fourth cumulant of the intruders (b_2)"),
    "gamma_star": ("1", "reduced drag of the grains gamma*"),
    "gamma0_star": ("1", "reduced drag of the intruders gamma0*"),
    "D_star": ("1", "reduced diffusion coefficient D* = m0 nu D/(T n0), (4.26)"),
    "lambda_star": ("1", "reduced mobility lambda* = m0 nu lambda/n0, (4.26)"),
    "eps": ("1", "Einstein ratio eps = D/(T_b lambda)"),
    "eps0": ("1", "Einstein ratio eps0 = D/(T0 lambda)"),
    "N": ("1", "transport Sonine order"),
    "P": ("1", "reference Sonine order"),
    "omega": ("nu", "reduced frequency omega* = omega/nu"),
}


#: The words of a best estimate's parts ("eps0_best.value" is the best estimate of eps0).
_BEST_PARTS = {"value": "best estimate of %s", "error": "truncation error of the best "
               "estimate of %s", "change_N": "tail change along N of %s", "change_P":
               "tail change along P of %s", "shift_reference": "change of %s with the other "
               "reference model", "shift_grain_model": "change of %s with the other "
               "grain_model"}


def describe(name):
    """(units, description) of a quantity by its key (a best estimate's part by its dotted
    name, "eps0_best.error"); ("", "") when unknown."""
    parts = name.split(".")
    if len(parts) >= 2 and parts[-2].endswith("_best") and parts[-1] in _BEST_PARTS:
        units, text = UNITS.get(parts[-2][:-len("_best")], ("", ""))
        return units, (_BEST_PARTS[parts[-1]] % text.split(" = ")[0]) if text else ""
    name = parts[-1]
    base = name[:-len("_stderr")] if name.endswith("_stderr") else name
    units, text = UNITS.get(base, ("", ""))
    if base != name and text:
        text = "standard error of " + text
    return units, text


def _plain(value):
    """value as plain Python for json: arrays to nested lists, NaN and infinities to None,
    numpy scalars to int/float/bool."""
    if isinstance(value, collections.abc.Mapping):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)) and not hasattr(value, "_fields"):
        return [_plain(v) for v in value]
    if hasattr(value, "_fields"):  # a namedtuple (Estimate): its fields by name
        return {k: _plain(getattr(value, k)) for k in value._fields}
    a = np.asarray(value)
    if a.dtype == object:
        return [_plain(v) for v in a.reshape(-1)] if a.ndim else _plain(a.item())
    if a.ndim:
        return [_plain(v) for v in a]
    v = a.item()
    if isinstance(v, float) and not math.isfinite(v):
        return None
    if isinstance(v, complex):
        return {"re": _plain(v.real), "im": _plain(v.imag)}
    return v


def _need(module, extra="tables"):
    try:
        return __import__(module)
    except ImportError:
        raise ImportError("%s is needed for this export and is not installed: "
                          "python3 -m pip install %s (or the package's extra: "
                          "pip install \"sonine[%s]\")" % (module, module, extra)) from None


def _fmt(v):
    if hasattr(v, "_fields"):  # an Estimate: value +- its standard error
        if np.ndim(v[0]) == 0:
            return "%.6g +- %.2g" % (v.value, v.stderr)
        return "Estimate of shape %s" % (np.shape(v[0]),)
    a = np.asarray(v)
    if a.dtype.kind in "fc" and a.ndim == 0:
        return "%.6g" % a
    if a.ndim == 0:
        return repr(a.item())
    if a.size <= 4 and a.dtype.kind in "fiub":
        return np.array2string(a, precision=6, separator=", ")
    return "array%s %s" % (a.shape, a.dtype)


class Section(collections.abc.Mapping):
    """A read-only mapping with attribute access: one section of a result (``r.state``)."""

    __slots__ = ("_data", "_name", "_make")

    def __init__(self, data, name=""):
        object.__setattr__(self, "_data", dict(data))
        object.__setattr__(self, "_name", name)
        object.__setattr__(self, "_make", None)

    @classmethod
    def deferred(cls, make, name=""):
        """A Section whose contents make() (a mapping or (key, value) pairs) gives on first
        use, so that a result's sections cost nothing until they are read; then as any."""
        self = cls.__new__(cls)
        object.__setattr__(self, "_name", name)
        object.__setattr__(self, "_make", make)
        return self

    def __getitem__(self, key):
        try:
            return self._data[key]
        except KeyError:
            raise KeyError(self._former(key) or key) from None

    def _former(self, key):
        """The message refusing a former key (FORMER_KEYS) not in this section, else None."""
        if isinstance(key, str) and key in FORMER_KEYS and key not in self._data:
            return "%s has no %s: it is now %s" % (self._name or type(self).__name__, key,
                                                   FORMER_KEYS[key])
        return None

    def get(self, key, default=None):
        """As dict.get, except that a former key (FORMER_KEYS) is refused, naming its
        replacement, instead of reading as the default."""
        message = self._former(key)
        if message:
            raise KeyError(message)
        try:
            return self[key]
        except KeyError:
            return default

    def __iter__(self):
        return iter(self._data)

    def __len__(self):
        return len(self._data)

    def __getattr__(self, name):
        if name == "_data":  # a deferred section's first use: its contents made once
            make = self._make
            if make is None:
                raise AttributeError("_data")
            try:
                data = dict(make())
            except AttributeError as e:  # not "no _data": that would hide the error
                raise RuntimeError("%s: %s" % (self._name, e)) from e
            object.__setattr__(self, "_data", data)
            object.__setattr__(self, "_make", None)
            return data
        try:
            return self._data[name]
        except KeyError:
            message = self._former(name)
            if message:
                raise AttributeError(message) from None
            raise AttributeError("%s has no %r (it has: %s)"
                                 % (self._name or type(self).__name__, name,
                                    ", ".join(self._data))) from None

    def __setattr__(self, name, value):
        raise AttributeError("results are read-only")

    def __dir__(self):
        return sorted(set(super().__dir__()) | set(self._data))

    def __repr__(self):
        width = max((len(k) for k in self._data), default=0)
        lines = ["%s:" % (self._name or type(self).__name__)]
        lines += ["  %s = %s" % (k.ljust(width), _fmt(v) if not isinstance(v, Section) else
                                 "<%s>" % ", ".join(v)) for k, v in self._data.items()]
        return "\n".join(lines)

    def to_dict(self):
        """Plain Python (lists, floats, None for NaN) that json.dumps accepts."""
        return _plain(self._data)

    def __reduce__(self):
        """Pickled (to another process) as a plain dict of its contents."""
        return (dict, (dict(self.items()),))


def dims_of(params, shape):
    """The names of the broadcast axes: each after the first parameter (in the table's
    order) that varies along it, dim_k where none does."""
    out = []
    for i, n in enumerate(shape):
        name = "dim_%d" % i
        for k, v in params.items():
            v = np.broadcast_to(np.asarray(v), shape)
            if n > 1 and not np.all(v == np.take(v, [0], axis=i)) and k not in out:
                name = k
                break
        out.append(name)
    return tuple(out)


def section(data, name=""):
    """data as a Section, its nested mappings as Sections too."""
    return Section({k: section(v, k) if isinstance(v, collections.abc.Mapping)
                    and not isinstance(v, Section) else v for k, v in data.items()}, name)


class BestEstimate(Section):
    """The converged best estimate of a quantity: ``value``, its truncation ``error`` (the tail
    of the (N, P) table) and the shifts the paper's two approximations would cause
    (``shift_reference``, ``shift_grain_model``)."""

    __slots__ = ()

    def __repr__(self):
        v, e = np.asarray(self["value"]), np.asarray(self["error"])
        if v.ndim == 0:
            return "%s(value=%.10g, error=%.2g, shift_reference=%.2g, shift_grain_model=%.2g)" % (
                self._name or "BestEstimate", v, e, self["shift_reference"], self["shift_grain_model"])
        return "%s(value=array%s, error=array%s, ...)" % (self._name or "BestEstimate",
                                                          v.shape, e.shape)


class Result(Section):
    """What a sonine function returns: a read-only mapping with attribute access.

    Attributes (each also a key) depend on the function; every result has ``params``, the
    parameters of each point as the library read them (broadcast shape).  The main numbers
    are in the ``repr``; the exports are :meth:`to_dict`, :meth:`to_pandas` and
    :meth:`to_xarray`.
    """

    __slots__ = ("_dims", "_axes", "_summary", "_json", "_top", "_hidden")

    def __init__(self, data, name, *, dims=(), axes=None, summary=(), json=None, top=None,
                 hidden=()):
        if callable(data):  # the contents made on first use, as Section.deferred
            object.__setattr__(self, "_name", name)
            object.__setattr__(self, "_make", data)
        else:
            super().__init__(data, name)
        # keys reached by name (r.params, r["params"]) but left out of the iteration, where
        # the former dicts had only the quantities (state, closed_form, transport_ratio)
        object.__setattr__(self, "_hidden", frozenset(hidden))
        object.__setattr__(self, "_top", top)                # () -> the top order's Section
        object.__setattr__(self, "_dims", tuple(dims))      # names of the broadcast axes
        object.__setattr__(self, "_axes", dict(axes or {}))  # key -> names of its own axes
        object.__setattr__(self, "_summary", tuple(summary))
        object.__setattr__(self, "_json", json)              # r -> the tool's JSON shape

    def __iter__(self):
        return (k for k in self._data if k not in self._hidden)

    def __len__(self):
        return len(self._data) - len(self._hidden & set(self._data))

    def __reduce__(self):
        return (dict, (dict(self._data),))

    @property
    def top(self):
        """The quantities at the largest Sonine order (the last entry of the order axis),
        each of the broadcast shape (and of the frequencies for a spectrum)."""
        if self._top is None:
            raise AttributeError("%s has no Sonine orders" % self._name)
        return self._top()

    @property
    def shape(self):
        """The broadcast shape of the parameters (() for one point)."""
        return tuple(np.shape(self._data["params"][next(iter(self._data["params"]))]))

    def __repr__(self):
        lines = ["%s, %s" % (self._name, "one point" if not self.shape else
                             "shape %s (%s)" % (self.shape, ", ".join(self._dims)))]
        for path in self._summary:
            v = self
            for part in path.split("."):
                v = v[part]
            if isinstance(v, BestEstimate):
                lines.append("  %s: %s" % (path, v))
            else:
                lines.append("  %s = %s" % (path, _fmt(v)))
        lines.append("  keys: " + ", ".join(self._data))  # params too
        return "\n".join(lines)

    def _own_axes(self, path):
        """The result's own axes of the leaf at path (after the broadcast axes): given for the
        leaf ("orders.D_star") or for its section ("orders")."""
        for k in range(len(path), 0, -1):
            own = self._axes.get(".".join(path[:k]))
            if own is not None:
                return tuple(own)
        return ()

    def _axis_values(self, axis, n):
        for path in ((axis,), ) + tuple((s, axis) for s in self._data if
                                        isinstance(self._data[s], collections.abc.Mapping)):
            v = self._data
            try:
                for part in path:
                    v = v[part]
                return np.asarray(v)
            except (KeyError, TypeError):
                continue
        return np.arange(n)

    def _leaves(self):
        """(name, array, own axes) of every numeric leaf of the broadcast shape (the
        parameters and the axes themselves left out); a name that repeats across sections
        is given with its section (state.T_star, reference.T_star)."""
        shape = self.shape
        leaves, seen = [], collections.Counter()
        axes = {ax for own in self._axes.values() for ax in own}

        def walk(prefix, data):
            for k, v in data.items():
                path = prefix + (k,)
                if isinstance(v, collections.abc.Mapping):
                    walk(path, v)
                    continue
                if k in axes:
                    continue
                if hasattr(v, "_fields"):  # an Estimate: one leaf per field
                    walk(prefix, {k + "_" + f if f != "value" else k: getattr(v, f)
                                  for f in v._fields})
                    continue
                a = np.asarray(v)
                own = self._own_axes(path)
                if a.dtype.kind not in "biufc" or a.shape[:len(shape)] != shape \
                        or a.ndim != len(shape) + len(own):
                    continue
                seen[k] += 1
                leaves.append((path, a, own))

        walk((), {k: v for k, v in self._data.items() if k != "params"})
        return [(p[-1] if seen[p[-1]] == 1 and p[-1] not in _GENERIC else ".".join(p), a, own)
                for p, a, own in leaves]

    def to_dict(self):
        """The result as plain Python (lists, floats, None for NaN) that json.dumps accepts,
        in the shape of the tool's JSON for the same call."""
        if self._json is not None:
            return self._json(self)
        return _plain(self._data)

    def to_xarray(self):
        """An ``xarray.Dataset``: the broadcast axes as dimensions named after the parameter
        that varies along each (``dim_k`` where none or several do), the result's own axes
        (``N``, ``P``, ``omega``) as dimensions with their values as coordinates, every
        parameter as a coordinate, units and descriptions as attributes."""
        xr = _need("xarray")
        dims, shape = self._dims, self.shape

        def attrs(name):
            return dict(zip(("units", "description"), describe(name)))

        coords = {}
        for k, v in self._data["params"].items():
            v = np.broadcast_to(np.asarray(v), shape)
            varying = [i for i in range(len(shape))
                       if shape[i] > 1 and not np.all(v == np.take(v, [0], axis=i))]
            if not varying:
                coords[k] = xr.Variable((), v.reshape(-1)[0] if v.size else np.nan, attrs(k))
            elif len(varying) == 1:
                i = varying[0]
                line = v[tuple(slice(None) if j == i else 0 for j in range(len(shape)))]
                coords[k] = xr.Variable((dims[i],), line, attrs(k))
            else:
                coords[k] = xr.Variable(dims, v, attrs(k))
        data = {name: xr.Variable(dims + own, a, attrs(name)) for name, a, own in self._leaves()}
        for name, a, own in self._leaves():
            for j, ax in enumerate(own):
                coords.setdefault(ax, xr.Variable((ax,), self._axis_values(ax, a.shape[len(shape) + j]),
                                                  attrs(ax)))
        return xr.Dataset(data, coords=coords, attrs={"result": self._name})

    def to_pandas(self):
        """A tidy ``pandas.DataFrame``: one row per point (and per order N, reference order
        P or frequency omega where the result has them), the parameters and those axes as
        columns, every quantity of that shape as a column (per-point quantities repeated
        along the result's own axes)."""
        pd = _need("pandas")
        shape = self.shape
        leaves = self._leaves()
        own = max((o for _, _, o in leaves), key=len, default=())
        ext = next((a.shape[len(shape):] for _, a, o in leaves if o == own), ())
        full = shape + ext

        def spread(a, k):  # a of shape (shape + k own axes) to the full shape, flattened
            return np.broadcast_to(np.asarray(a).reshape(np.shape(a) + (1,) * (len(own) - k)),
                                   full).reshape(-1)

        cols = {k: spread(np.broadcast_to(np.asarray(v), shape), 0)
                for k, v in self._data["params"].items()}
        for j, ax in enumerate(own):
            shp = [1] * len(full)
            shp[len(shape) + j] = ext[j]
            cols[ax] = np.broadcast_to(self._axis_values(ax, ext[j]).reshape(shp), full).reshape(-1)
        for name, a, o in leaves:
            if o == own:
                cols[name] = a.reshape(-1)
            elif tuple(own[:len(o)]) == tuple(o):  # per point, or per omega of a spectrum:
                cols[name] = spread(a, len(o))     # repeated along the axes it lacks
        return pd.DataFrame(cols)


#: Leaf names that say nothing without their section (a best estimate's value and error, its
#: tail changes and shifts): a table column keeps the section, "eps0_best.value".
_GENERIC = frozenset(("value", "error", "change_N", "change_P", "shift_reference",
                      "shift_grain_model"))


# ---- the tool's JSON shape of each result ----------------------------------------------------

def _at(v, shape, i):
    """Point i (flat, C order) of v, an array of the broadcast shape (plus trailing axes of
    its own) or a scalar that holds for every point."""
    if hasattr(v, "_fields"):
        return type(v)(*(_at(f, shape, i) for f in v))
    if isinstance(v, collections.abc.Mapping):
        return v
    a = np.asarray(v)
    if a.shape[:len(shape)] != tuple(shape):
        return v
    return a.reshape((-1,) + a.shape[len(shape):])[i]


def _each(r):
    shape = r.shape
    return shape, range(int(np.prod(shape)))


def _section(sec, shape, i):
    return {k: _plain(_at(v, shape, i)) for k, v in sec.items()}


def _failed(r, shape, i):
    """Point i as the tools print a failed point, {"params", "error": {"status",
    "message"}}, or None where it succeeded (or the result has no status: errors="raise")."""
    if "status" not in r:
        return None
    st = int(np.asarray(_at(r["status"], shape, i)))
    if st == 0:
        return None
    # a partial point (orders or frequencies refused, a series not converged: no stage
    # stopped) keeps its values and the tool prints it whole; a stopped one has none (NaN
    # everywhere, its state too)
    state = r.get("state")
    if state is not None and any(np.isfinite(np.asarray(_at(v, shape, i), dtype=float)).any()
                                 for v in state.values()):
        return None
    msg = _at(r["message"], shape, i) if "message" in r else ""
    return {"params": _section(r["params"], shape, i),
            "error": {"status": st, "message": str(msg)}}


def _notes(r, shape, i, pt):
    """A partial point (its status not a success, its values kept: _failed gave None) ends,
    as the tools print it, with "notes": the library's message of what was refused."""
    if "status" in r and int(np.asarray(_at(r["status"], shape, i))) != 0:
        msg = str(_at(r["message"], shape, i)) if "message" in r else ""
        pt["notes"] = [msg] if msg else []
    return pt


#: The sections of a point of `sonine-converge --format json`, in its order.
CONVERGE_SECTIONS = ("params", "state", "paper_state", "closed_form", "orders", "engine",
                     "reference", "eps0_best")


def converge_json(r):
    """sonine-converge's JSON for converge()'s result r: a list, one object per point (C
    order of the broadcast shape, the tool's loop order), the orders as a list of
    {N, D_star, ...}, the engine's cond and check up to its n_valid."""
    shape, points = _each(r)
    out = []
    for i in points:
        pt = _failed(r, shape, i)
        if pt is not None:
            out.append(pt)
            continue
        pt = {}
        for sec in CONVERGE_SECTIONS:
            if sec == "orders":
                o = r["orders"]
                N = np.asarray(o["N"])
                rows = {k: _at(v, shape, i) for k, v in o.items() if k != "N"}
                pt[sec] = [dict([("N", int(n))] + [(k, _plain(v[j])) for k, v in rows.items()])
                           for j, n in enumerate(N)]
            elif sec == "engine":
                e = _section(r[sec], shape, i)
                # an integer as the tool prints it (errors="nan" keeps it a float array)
                nv = e["n_valid"] = int(e["n_valid"] or 0)
                e["cond"], e["check"] = e["cond"][:nv], e["check"][:nv]
                pt[sec] = e
            else:
                pt[sec] = _section(r[sec], shape, i)
        out.append(_notes(r, shape, i, pt))
    return out


_GRID = ("D_star", "lambda_star", "eps", "eps0")


def table_json(r):
    """The keys of sonine-converge --table's JSON that table()'s result r holds: per point
    its params, "table" (a list of {N, P, D_star, lambda_star, eps, eps0}, P outer, N up to
    the orders valid at P) and eps0_best."""
    shape, points = _each(r)
    out = []
    for i in points:
        failed = _failed(r, shape, i)
        if failed is not None:
            out.append(failed)
            continue
        grid = {k: _at(r[k], shape, i) for k in _GRID}
        n_valid = np.asarray(_at(r["n_valid"], shape, i))
        rows = []
        for j, P in enumerate(np.asarray(r["P"])):
            for k, N in enumerate(np.asarray(r["N"])[:int(n_valid[j])]):
                rows.append(dict([("N", int(N)), ("P", int(P))] +
                                 [(q, _plain(grid[q][j, k])) for q in _GRID]))
        best = {"value": _plain(_at(r["eps0_minus_1"], shape, i) + 1.0),
                "error": _plain(_at(r["eps0_error"], shape, i)),
                "shift_reference": _plain(_at(r["shift_reference"], shape, i)),
                "shift_grain_model": _plain(_at(r["shift_grain_model"], shape, i))}
        out.append({"params": _section(r["params"], shape, i), "table": rows,
                    "eps0_best": best})
    return out


def _best_value(r, key):
    """The array of spectrum_best's key in spectrum()'s result r: "<q>" the value of q_best,
    "<q>_error", "<q>_change_N", "<q>_change_P" its fields, "<q>_re", "<q>_im" the parts of
    its complex value."""
    for suffix, field in (("_error", "error"), ("_change_N", "change_N"),
                          ("_change_P", "change_P"), ("_re", "real"), ("_im", "imag")):
        if key.endswith(suffix) and key[:-len(suffix)] + "_best" in r:
            sec = r[key[:-len(suffix)] + "_best"]
            if field in ("real", "imag"):
                return getattr(np.asarray(sec["value"]), field)
            return sec[field]
    return r[key + "_best"]["value"]


def spectrum_json(r, best_keys=()):
    """The keys of sonine-converge --omega's JSON that spectrum()'s result r holds: per
    point its params, state, "spectrum" (a list of {omega, N, D_re, D_im, lambda_re,
    lambda_im, eps0, eps, ...}, omega outer, N inner; complex quantities as their real and
    imaginary parts, every other quantity of shape (omega, N) by its name) and
    "spectrum_best" (a list, one object per frequency, of best_keys: omega, N, then the
    fields of the *_best sections by the tool's names, _best_value)."""
    shape, points = _each(r)
    w, N = np.asarray(r["omega"]), np.asarray(r["N"])
    names = {"D_star": ("D_re", "D_im"), "lambda_star": ("lambda_re", "lambda_im")}
    per = [k for k, v in r.items() if k not in ("omega", "N") and not isinstance(v, Section)
           and np.ndim(v) == len(shape) + 2 and np.shape(v)[len(shape):] == (w.size, N.size)]
    out = []
    for i in points:
        failed = _failed(r, shape, i)
        if failed is not None:
            out.append(failed)
            continue
        cols = {k: np.asarray(_at(r[k], shape, i)) for k in per}
        rows = []
        for a, om in enumerate(w):
            for b, n in enumerate(N):
                row = {"omega": _plain(om), "N": int(n)}
                for k in per:
                    if k in names:
                        row[names[k][0]] = _plain(cols[k][a, b].real)
                        row[names[k][1]] = _plain(cols[k][a, b].imag)
                    else:
                        row[k] = _plain(cols[k][a, b])
                rows.append(row)
        pt = {"params": _section(r["params"], shape, i),
              "state": _section(r["state"], shape, i), "spectrum": rows}
        if best_keys:
            vals = {k: np.asarray(_at(_best_value(r, k), shape, i))
                    for k in best_keys if k not in ("omega", "N")}
            n = int(np.asarray(_at(r["eps0_best"]["N"], shape, i)))
            pt["spectrum_best"] = [
                {k: _plain(om) if k == "omega" else n if k == "N" else _plain(vals[k][a])
                 for k in best_keys} for a, om in enumerate(w)]
        out.append(_notes(r, shape, i, pt))
    return out


#: The estimates in a point of `sonine-dsmc --format json`, in its order.
DSMC_JSON_ESTIMATES = ("T_star", "c", "T0_over_T", "c0", "D_star", "D_star_gk", "lambda_star",
                       "lambda_star_2E", "linearity", "eps", "eps0", "coll_freq", "coll_freq0",
                       "zeta_star", "a3", "b3")


def estimate_json(e):
    """An Estimate as the tools print it: value, stderr, bias, bias_err, extrapolated."""
    return {k: _plain(float(getattr(e, k))) for k in _ESTIMATE_FIELDS}


_ESTIMATE_FIELDS = ("value", "stderr", "bias", "bias_err", "extrapolated")


def dsmc_json(r):
    """sonine-dsmc's JSON for dsmc()'s result r: a list, one object per point, with its
    params, the estimates as {value, stderr, bias, bias_err, extrapolated}, "perf", "run"
    and "interrupted" (and with spectrum=..., "spectrum" as plain Python)."""
    shape, points = _each(r)
    out = []
    for i in points:
        at = lambda k: _at(r[k], shape, i)  # noqa: E731
        pt = {"params": _section(r["params"], shape, i)}
        for k in DSMC_JSON_ESTIMATES:
            pt[k] = estimate_json(at(k))
        opt = _section(r["options"], shape, i)
        ch = at("choices")
        pt["perf"] = {"collisions": _plain(at("collisions")),
                      "collisions0": _plain(at("collisions0")),
                      "candidates": _plain(at("candidates")),
                      "candidates0": _plain(at("candidates0")),
                      "raises": _plain(at("raises")), "raises0": _plain(at("raises0")),
                      "raises_measured": _plain(at("raises_measured") + at("raises0_measured")),
                      "wall_s": _plain(at("wall_s")), "steps": _plain(at("steps"))}
        pt["run"] = {"grains": opt["grains"], "intruders": opt["intruders"],
                     "replicas": opt["replicas"], "time": _plain(at("measured_time")),
                     "dt": _plain(at("dt_mft")), "dt_auto": int(ch["dt_auto"]),
                     "warmup": _plain(at("warmup_mft")), "warmup_auto": int(ch["warmup_auto"]),
                     "bias_ratio": _plain(at("bias_ratio")),
                     "bias_dominates": _plain(at("bias_dominates")), "field": opt["field"],
                     "bath": opt["bath"], "seed": str(_plain(at("seed"))),
                     "gamma": _plain(at("gamma")), "gamma0": _plain(at("gamma0")),
                     "nu": _plain(at("nu")), "n": _plain(at("n"))}
        pt["interrupted"] = int(_plain(at("interrupted")))
        if "spectrum" in r:
            pt.update(dsmc_spectrum_sections(at("spectrum")))
        out.append(pt)
    return out


#: The spectrum's quantities in a row of `sonine-dsmc --spectrum`'s "spectrum", in its order
#: (each followed by its X_stderr).
DSMC_SPECTRUM_JSON = ("D_re", "D_im", "lambda_re", "lambda_im", "eps0", "eps", "D_ratio",
                      "lambda_ratio")


def dsmc_spectrum_sections(s):
    """The three sections sonine-dsmc --spectrum adds to a point, from a dsmc_spectrum
    result (or the "spectrum" of a dsmc result) s: "spectrum" (one row per frequency:
    omega, then each quantity and its X_stderr), "spectrum_series" and "spectrum_run"."""
    rows = []
    for j, w in enumerate(np.asarray(s["omega"])):
        row = {"omega": _plain(w)}
        for k in DSMC_SPECTRUM_JSON:
            row[k] = _plain(np.asarray(s[k].value)[j])
            row[k + "_stderr"] = _plain(np.asarray(s[k].stderr)[j])
        rows.append(row)
    series = {"t_star": _plain(s["t_star"]), "C_star": _plain(s["C_star"]),
              "C_stderr": _plain(s["C_err"]), "R_star": _plain(s["R_star"]),
              "R_stderr": _plain(s["R_err"])}
    run = {}
    for k in ("T_star", "T0_over_T"):
        run[k], run[k + "_stderr"] = _plain(s[k].value), _plain(s[k].stderr)
    run.update({k: _plain(s[k]) for k in ("h_star", "nu", "segments", "blocks", "wall_s")})
    # a result is returned only from a run that finished (Ctrl-C raises KeyboardInterrupt)
    run["interrupted"] = int(_plain(s["interrupted"])) if "interrupted" in s else 0
    return {"spectrum": rows, "spectrum_series": series, "spectrum_run": run}


def dsmc_spectrum_json(r):
    """The keys of sonine-dsmc --spectrum's JSON that dsmc_spectrum()'s result r holds (one
    run, a list of one point as the tool prints it): params, "spectrum", "spectrum_series",
    "spectrum_run"."""
    return [dict({"params": _plain(r["params"])}, **dsmc_spectrum_sections(r))]


def _shape_of(data):
    return np.shape(next(iter(data["params"].values())))


def spectrum_result(data, best_keys=()):
    """sonine.spectrum's result: frequency and order as its own axes (omega, N); best_keys:
    the tool's keys of spectrum_best, in its order (to_dict)."""
    data = {k: section(v, k) if isinstance(v, collections.abc.Mapping) else v
            for k, v in data.items()}
    per = {k: ("omega", "N") for k, v in data.items() if not isinstance(v, Section)
           and np.ndim(v) == len(_shape_of(data)) + 2}
    # the best estimates (eps0_best, eps_best, D_best, lambda_best): one value per frequency,
    # so that to_xarray and to_pandas carry them ("eps0_best.value", "eps0_best.error", ...)
    best = {k: ("omega",) for k, v in data.items() if k.endswith("_best")
            and isinstance(v, Section)}
    N = int(np.asarray(data["N"])[-1])
    return Result(data, "spectrum", dims=dims_of(data["params"], _shape_of(data)),
                  axes=dict(per, **best),
                  summary=("omega", "eps0_best"), json=lambda r: spectrum_json(r, best_keys),
                  top=lambda: Section({k: np.asarray(data[k])[..., -1] for k in per},
                                      "top (N = %d)" % N))


def dsmc_spectrum_result(data):
    """sonine.dsmc_spectrum's result (one run): the frequencies as its own axis."""
    data = {k: section(v, k) if isinstance(v, collections.abc.Mapping) else v
            for k, v in data.items()}
    axes = {}
    for k in ("D_star", "D_err", "lambda_star", "lambda_err", "D_re", "D_im", "lambda_re",
              "lambda_im", "D_ratio", "lambda_ratio", "eps0", "eps"):
        axes[k] = ("omega",)
        axes.update({k + "_" + f: ("omega",) for f in ("stderr", "bias", "bias_err",
                                                            "extrapolated", "n")})
    axes.update({k: ("t_star",) for k in ("C_star", "C_err", "R_star", "R_err")})
    return Result(data, "dsmc_spectrum", axes=axes, summary=("T_star", "T0_over_T"),
                  json=dsmc_spectrum_json)


def dsmc_result(data):
    """sonine.dsmc's result: the estimates, the run's scalars and its sections."""
    data = {k: section(v, k) if isinstance(v, collections.abc.Mapping) else v
            for k, v in data.items()}
    return Result(data, "dsmc", dims=dims_of(data["params"], _shape_of(data)),
                  summary=("D_star", "lambda_star", "eps0", "T_star"), json=dsmc_json)
