"""Physical units: from the physical description of a suspension of hard spheres to the
paper's reduced parameters, and back for every output (the C library's sonine_units.h;
docs/units.md has the definitions and a worked example)::

    u = sonine.Units(sigma=100e-6, sigma0=100e-6, rho=2500, rho0=7800, eta_g=1.81e-5,
                     T_b=1.309e-13, phi=0.1, rho_g=1.2)
    r = sonine.converge(**u.params, order=10)          # reduced parameters, full model
    s = r["state"]                                     # the state the transport rests on
    v = u.values(s, D_star=r["orders"]["D_star"][..., -1],
                 lambda_star=r["orders"]["lambda_star"][..., -1])
    v["D_s"]                                           # m^2/s

SI units throughout: diameters in m, densities in kg/m^3, the gas viscosity in Pa s, the bath
temperature as an energy in J (T_b), as a temperature in kelvin (T_b_kelvin: k_B T, a
molecular bath) or as the grains' agitation speed in m/s (v_b: T_b = m v_b^2).  A validity
condition of the model that the suspension fails (docs/units.md: the particle Reynolds
number Re_b << 1) is a ValidityWarning when the Units are made.
"""
import warnings
from typing import Any, Dict, Mapping, Optional

import numpy as np

from ._errors import ValidityWarning, error_from_status
from ._numbers import is_real, not_real, real_array
from ._sonine import ffi, lib

__all__ = ["Units"]

ArrayLike = Any  # a float or a numpy array of floats

PHYSICAL_KEYS = ("sigma", "sigma0", "rho", "rho0", "eta_g", "T_b", "phi", "rho_g")
_BATH_KEYS = ("T_b", "T_b_kelvin", "v_b")  # the bath temperature, given one way
SCALE_KEYS = ("m", "m0", "n", "gamma_St", "gamma0_St", "T_unit", "length", "time", "Re_b")
VALUE_KEYS = ("T", "T0", "nu", "gamma", "gamma0", "D_s", "mu_E")
REDUCED_KEYS = ("phi", "Tb_star", "mass_ratio", "size_ratio")


def _real(name, value):
    """A physical input: a real number (sonine._numbers: no str, bool, None)."""
    if not is_real(value):
        raise not_real(name, value)
    return float(value)


def _raise(err):
    raise error_from_status(err.status, ffi.string(err.message).decode("utf-8", "replace"))


class Units:
    r"""The scales of one physical suspension (keyword arguments, SI units).

    The bath temperature is given once: as an energy `T_b`, as a temperature `T_b_kelvin`
    (:math:`T_b = k_B T`) or as the grains' agitation speed `v_b` (:math:`T_b = m v_b^2`).
    The reduced parameters follow from :math:`m = \rho \pi \sigma^3/6`, the Stokes drag
    :math:`\gamma_{St} = 3\pi\eta_g\sigma/m` and the unit of temperature
    :math:`m\sigma^2\gamma_{St}^2` (docs/units.md).

    Parameters
    ----------
    sigma : float
        Grain diameter :math:`\sigma` [m], > 0.
    sigma0 : float
        Intruder diameter :math:`\sigma_0` [m], > 0.
    rho : float
        Grain material density [kg/m³], > 0.
    rho0 : float
        Intruder material density [kg/m³], > 0.
    eta_g : float
        Dynamic viscosity :math:`\eta_g` of the gas [Pa s], > 0.
    phi : float
        Solid fraction :math:`\phi` of the grains, in (0, 1) (the closures limit it further).
    T_b : float, optional
        Bath temperature as an energy [J], > 0.
    T_b_kelvin : float, optional
        Bath temperature in kelvin (a molecular bath), > 0.
    v_b : float, optional
        Agitation speed of the grains [m/s], > 0 (the gas-induced agitation of
        docs/units.md).
    rho_g : float, default 0
        Gas density [kg/m³], >= 0; 0: not given (the particle Reynolds number is then 0).

    Returns
    -------
    Units
        With the attributes ``params`` (d, phi, Tb_star, mass_ratio, size_ratio: keyword
        arguments for :func:`state`, :func:`converge`, :func:`table`, :func:`dsmc`),
        ``scales`` (m, m0 [kg], n [1/m³], gamma_St, gamma0_St [1/s], T_unit [J], length [m],
        time [s], Re_b, the particle Reynolds number :math:`\rho_g \sigma
        \sqrt{2T_b/m}/\eta_g`), ``physical`` (the inputs, T_b in J) and ``warnings`` (the
        validity conditions of docs/units.md that fail, in words; each is also a
        :class:`ValidityWarning` when made).  The methods ``values(result)`` (a result in
        SI: T, T0, nu, gamma, gamma0, D_s [m²/s], mu_E [s/kg]; NaN where an input is
        missing), ``spectrum(result)`` (a spectrum in SI) and ``reduce(...)`` (back to the
        reduced quantities) convert the numbers.

    Raises
    ------
    ParameterError
        A physical input outside its range, or the bath temperature given not exactly once.

    Examples
    --------
    Glass beads of 100 µm in air, agitated at 1 cm/s, with steel intruders:

    >>> import sonine
    >>> u = sonine.Units(sigma=100e-6, sigma0=100e-6, rho=2500, rho0=7800, eta_g=1.81e-5,
    ...                  v_b=0.01, phi=0.1, rho_g=1.2)
    >>> round(u.params["mass_ratio"], 4), round(u.params["Tb_star"], 2)
    (3.12, 58.88)
    >>> round(u.scales["Re_b"], 3)                 # below 0.1: Stokes's drag holds
    0.094
    >>> v = u.values(sonine.converge(**u.params))
    >>> bool(v["D_s"] > 0)                         # the intruders' diffusion in m²/s
    True
    """

    def __init__(self, *, sigma: float, sigma0: float, rho: float, rho0: float,
                 eta_g: float, phi: float, T_b: Optional[float] = None,
                 T_b_kelvin: Optional[float] = None, v_b: Optional[float] = None,
                 rho_g: float = 0.0) -> None:
        values = dict(sigma=sigma, sigma0=sigma0, rho=rho, rho0=rho0, eta_g=eta_g, T_b=T_b,
                      phi=phi, rho_g=rho_g, T_b_kelvin=T_b_kelvin, v_b=v_b)
        x = ffi.new("sonine_units_physical *")
        for k in PHYSICAL_KEYS + _BATH_KEYS[1:]:
            if values[k] is None and k in _BATH_KEYS:
                continue  # 0: not given (the library says when none or several are)
            setattr(x, k, _real(k, values[k]))
        self._u = ffi.new("sonine_units *")
        reduced = ffi.new("double[4]")
        err = ffi.new("sonine_py_error *")
        if lib.sonine_py_units_init(self._u, x, reduced, err):
            _raise(err)
        self.physical = {k: getattr(self._u.phys, k) for k in PHYSICAL_KEYS}
        self.scales = {k: getattr(self._u, k) for k in SCALE_KEYS}
        self.params = dict(d=3, **{k: reduced[i] for i, k in enumerate(REDUCED_KEYS)})
        buf = ffi.new("char[]", 1024)
        self.warnings = []
        if lib.sonine_py_units_validity(self._u, buf, 1024):
            self.warnings = [ffi.string(buf).decode("utf-8", "replace")]
        for w in self.warnings:
            warnings.warn("sonine.Units: " + w, ValidityWarning, stacklevel=2)

    def __repr__(self):
        return "Units(%s)" % ", ".join("%s=%r" % kv for kv in self.physical.items())

    def physical_from_params(self, *, phi: float, Tb_star: float, mass_ratio: float,
                             size_ratio: float, d: int = 3) -> Dict[str, float]:
        r"""The physical inputs with this suspension's σ, ρ, η_g, ρ_g whose reduced
        parameters are the given ones.

        Parameters
        ----------
        phi : float
            Solid fraction :math:`\phi`.
        Tb_star : float
            Reduced bath temperature :math:`T_b^*` (:math:`T_b = T_b^*\,m\sigma^2\gamma_{St}^2`).
        mass_ratio : float
            :math:`m_0/m` (:math:`\rho_0 = (m_0/m)\,\rho/(\sigma_0/\sigma)^3`).
        size_ratio : float
            :math:`\sigma_0/\sigma` (:math:`\sigma_0` = `size_ratio` :math:`\sigma`).
        d : int, default 3
            The dimension: physical units are defined for hard spheres, :math:`d = 3`.

        Returns
        -------
        dict
            The keyword arguments of :class:`Units` (sigma, sigma0, rho, rho0, eta_g, T_b,
            phi, rho_g).

        Examples
        --------
        >>> import sonine
        >>> u = sonine.Units(sigma=100e-6, sigma0=100e-6, rho=2500, rho0=7800, eta_g=1.81e-5,
        ...                  v_b=0.01, phi=0.1, rho_g=1.2)
        >>> p = u.physical_from_params(phi=0.2, Tb_star=u.params["Tb_star"], mass_ratio=1.0,
        ...                            size_ratio=2.0)
        >>> p["sigma0"], p["rho0"]
        (0.0002, 312.5)
        """
        if d != 3:
            raise error_from_status(lib.SONINE_EDIM, "d = %r: physical units are defined for "
                                    "hard spheres, d = 3" % (d,))
        reduced = ffi.new("double[4]", [_real("phi", phi), _real("Tb_star", Tb_star),
                                        _real("mass_ratio", mass_ratio),
                                        _real("size_ratio", size_ratio)])
        x = ffi.new("sonine_units_physical *")
        err = ffi.new("sonine_py_error *")
        if lib.sonine_py_units_physical(self._u, reduced, x, err):
            _raise(err)
        return {k: getattr(x, k) for k in PHYSICAL_KEYS}

    def values(self, result: Mapping[str, Any], *, D_star: Optional[ArrayLike] = None,
               lambda_star: Optional[ArrayLike] = None) -> Dict[str, ArrayLike]:
        r"""Every output in physical units at solved points.

        Parameters
        ----------
        result : Result or mapping
            What :func:`converge` returns (its state and its top transport order are taken:
            :math:`D^*`, :math:`\lambda^*` at :math:`N` = `order`), or a state (the result of
            :func:`state` or ``converge().state``: T_star, T0_over_T, gamma_star,
            gamma0_star, chi).
        D_star : float or array_like, optional
            :math:`D^*` instead of the result's (with a state: none by default).
        lambda_star : float or array_like, optional
            :math:`\lambda^*` instead of the result's (with a state: none by default).

        Returns
        -------
        dict
            T, T0 [J], nu, gamma, gamma0 [1/s], D_s [m²/s], mu_E [s/kg]: numbers for one
            point and arrays of the broadcast shape otherwise; D_s, mu_E are NaN where no
            transport coefficient is given.

        Examples
        --------
        >>> import numpy as np, sonine
        >>> u = sonine.Units(sigma=100e-6, sigma0=100e-6, rho=2500, rho0=7800, eta_g=1.81e-5,
        ...                  v_b=0.01, phi=0.1, rho_g=1.2)
        >>> v = u.values(sonine.converge(**u.params))
        >>> "%.4g m^2/s, %.4g 1/s" % (v["D_s"], v["nu"])
        '5.254e-07 m^2/s, 139 1/s'
        >>> bool(np.isnan(u.values(sonine.state(**u.params))["D_s"]))   # no transport given
        True
        """
        state = result
        if "state" in result and "orders" in result:
            state = result["state"]
            orders = result["orders"]
            if D_star is None:
                D_star = np.asarray(orders["D_star"])[..., -1]
            if lambda_star is None:
                lambda_star = np.asarray(orders["lambda_star"])[..., -1]
        cols = [state["T_star"], state["T0_over_T"], state["gamma_star"],
                state["gamma0_star"], state["chi"]]
        names = ["T_star", "T0_over_T", "gamma_star", "gamma0_star", "chi"]
        have = D_star is not None or lambda_star is not None
        if have:
            cols += [np.nan if D_star is None else D_star,
                     np.nan if lambda_star is None else lambda_star]
            names += ["D_star", "lambda_star"]
        arrs = _broadcast(names, cols)
        shape, n = arrs[0].shape, arrs[0].size
        flat = [np.ascontiguousarray(a.reshape(-1)) for a in arrs]
        out = np.empty((len(VALUE_KEYS), n))
        err = ffi.new("sonine_py_error *")
        ptr = [ffi.from_buffer("double[]", a) for a in flat]
        st = lib.sonine_py_units_values(self._u, n, ptr[0], ptr[1], ptr[2], ptr[3], ptr[4],
                                        ptr[5] if have else ffi.NULL,
                                        ptr[6] if have else ffi.NULL,
                                        ffi.from_buffer("double[]", out), err)
        if st:
            _raise(err)
        return {k: _shaped(out[j], shape) for j, k in enumerate(VALUE_KEYS)}

    def spectrum(self, result: Mapping[str, Any]) -> Dict[str, ArrayLike]:
        r"""A spectrum of :func:`spectrum` in physical units.

        Parameters
        ----------
        result : Result
            What :func:`spectrum` returns, for this suspension's parameters.

        Returns
        -------
        dict
            ``omega`` [1/s] (the reduced frequencies times the collision frequency
            :math:`\nu` of each point), ``D_s`` [m²/s] and ``mu_E`` [s/kg] (complex, of the
            shape of the spectrum's D_star: broadcast shape + (frequency, order)), ``eps0``
            and ``eps`` (dimensionless, unchanged) and ``nu`` [1/s] (broadcast shape).

        Examples
        --------
        >>> import sonine
        >>> u = sonine.Units(sigma=100e-6, sigma0=100e-6, rho=2500, rho0=7800, eta_g=1.81e-5,
        ...                  v_b=0.01, phi=0.1, rho_g=1.2)
        >>> s = u.spectrum(sonine.spectrum([0.0, 1.0], **u.params))
        >>> s["omega"].round(2).tolist(), s["D_s"].shape     # nu = 139 1/s here
        ([0.0, 139.0], (2, 10))
        """
        state = result["state"]
        t, c = _broadcast(["T_star", "chi"], [state["T_star"], state["chi"]])
        shape, n = t.shape, t.size
        out = np.empty((3, n))
        err = ffi.new("sonine_py_error *")
        ft, fc = (np.ascontiguousarray(a.reshape(-1)) for a in (t, c))
        if lib.sonine_py_units_factors(self._u, n, ffi.from_buffer("double[]", ft),
                                       ffi.from_buffer("double[]", fc),
                                       ffi.from_buffer("double[]", out), err):
            _raise(err)
        nu, fD, fL = (out[k].reshape(shape) for k in range(3))
        w = np.asarray(result["omega"], dtype=float)
        ex = (Ellipsis,) + (None,) * 2
        return {"omega": nu[..., None] * w, "nu": _shaped(nu, shape),
                "D_s": fD[ex] * np.asarray(result["D_star"]),
                "mu_E": fL[ex] * np.asarray(result["lambda_star"]),
                "eps0": np.asarray(result["eps0"]), "eps": np.asarray(result["eps"])}

    def reduce(self, *, T: Optional[ArrayLike] = None,
               state: Optional[Mapping[str, ArrayLike]] = None,
               D_s: Optional[ArrayLike] = None, mu_E: Optional[ArrayLike] = None
               ) -> Dict[str, ArrayLike]:
        r"""Back to reduced outputs.

        Parameters
        ----------
        T : float or array_like, optional
            A temperature [J], to :math:`T^*`.
        state : mapping, optional
            The state (its T_star and chi) that `D_s` and `mu_E` belong to.
        D_s : float or array_like, optional
            A diffusion coefficient [m²/s], to :math:`D^*`.
        mu_E : float or array_like, optional
            A mobility [s/kg], to :math:`\lambda^*`.

        Returns
        -------
        dict
            The keys asked for: ``T_star``, ``D_star``, ``lambda_star``.

        Examples
        --------
        >>> import sonine
        >>> u = sonine.Units(sigma=100e-6, sigma0=100e-6, rho=2500, rho0=7800, eta_g=1.81e-5,
        ...                  v_b=0.01, phi=0.1, rho_g=1.2)
        >>> r = sonine.converge(**u.params)
        >>> v = u.values(r)
        >>> back = u.reduce(T=v["T"], state=r.state, D_s=v["D_s"], mu_E=v["mu_E"])
        >>> bool(abs(back["D_star"] - r.top.D_star) < 1e-12 * r.top.D_star)  # rounding only
        True
        """
        res = {}
        if T is not None:
            (t,) = _broadcast(["T"], [T])
            res["T_star"] = self._reduce(t, None, None, None, None)[0]
        if D_s is not None or mu_E is not None:
            if state is None:
                raise error_from_status(lib.SONINE_EINVAL, "reduce: D_s and mu_E need the state "
                                        "(T_star, chi) they belong to")
            names = ["T_star", "chi", "D_s", "mu_E"]
            cols = [state["T_star"], state["chi"], np.nan if D_s is None else D_s,
                    np.nan if mu_E is None else mu_E]
            t, c, d, m = _broadcast(names, cols)
            _, D, L = self._reduce(None, t, c, d, m)
            if D_s is not None:
                res["D_star"] = D
            if mu_E is not None:
                res["lambda_star"] = L
        return res

    def _reduce(self, T, T_star, chi, D_s, mu_E):
        ref = T if T is not None else T_star
        shape, n = ref.shape, ref.size
        flat = {}
        for k, a in (("T", T), ("T_star", T_star), ("chi", chi), ("D_s", D_s), ("mu_E", mu_E)):
            flat[k] = None if a is None else np.ascontiguousarray(a.reshape(-1))
        ptr = {k: ffi.NULL if a is None else ffi.from_buffer("double[]", a) for k, a in flat.items()}
        out = np.empty((3, n))
        err = ffi.new("sonine_py_error *")
        if lib.sonine_py_units_reduce(self._u, n, ptr["T"], ptr["T_star"], ptr["chi"], ptr["D_s"],
                                      ptr["mu_E"], ffi.from_buffer("double[]", out), err):
            _raise(err)
        return [_shaped(out[k], shape) for k in range(3)]


def _broadcast(names, cols):
    arrs = []
    for name, c in zip(names, cols):
        a = real_array(c)
        if a is None:
            raise not_real(name, c, "real numbers")
        arrs.append(a)
    try:
        return list(np.broadcast_arrays(*arrs))
    except ValueError:
        raise error_from_status(lib.SONINE_EINVAL, "shapes do not broadcast: " + ", ".join(
            "%s%s" % (k, a.shape) for k, a in zip(names, arrs))) from None


def _shaped(row, shape):
    r = row.reshape(shape)
    return r[()] if r.ndim == 0 else r
