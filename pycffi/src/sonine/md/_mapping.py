"""The model in LAMMPS units (m = sigma = gamma_St = 1) and the plan of one run.

mapping(): the library's n(phi) of (2.6), nu(T) of (2.17), the solved steady state (gamma*,
gamma0*, T*), the frictions gamma = gamma* nu(T*), gamma0 = gamma0* nu(T*) and the unit of
time 1/nu_b, nu_b = nu(T_b).  contact_coefficients(): the linear spring-dashpot of a contact
of duration t_c and restitution alpha.  plan(): particle numbers, box, time step, the step
counts of every phase, the cost, and the checks that can be made before LAMMPS starts (each
refusal names the option and its valid range here).  docs/md.md derives each step.
"""
import math

from .._base import DEFAULTS
from .._errors import ParameterError
from .._sonine import ffi, lib
from ._checks import _bad, check_range
from ._options import nominal_rate

# The model's physical parameters: the names and defaults of sonine.state and sonine-dsmc.
PHYSICAL = dict(DEFAULTS)
# Theory-only overrides: the MD measures these quantities (refused as by sonine-dsmc).
THEORY_ONLY = ("tau0", "c0", "c")

# Limits of a run.  The bath must not act within a contact: gamma t_c <= 0.2 (beyond, the
# friction during the overlap changes the restitution by ~gamma t_c / 2 and a contact is no
# longer a collision of the theory).  At most 2^40 steps and 1e13 atom-steps (12 days of one
# core, 2 hours of 128) per run; the warning threshold is one hour at the nominal rate.
GAMMA_TC_MAX = 0.2
STEPS_MAX = 2 ** 40
ATOM_STEPS_MAX = 1e13
WARN_SECONDS = 3600.0


def mapping(**params):
    r"""The model in LAMMPS units (:math:`m = \sigma = \gamma_{St} = 1`) at one point.

    Parameters
    ----------
    **params : float or str
        The model's parameters by name, as for :func:`sonine.state`, as scalars
        (``d = 3`` only, the suspension only; the theory's overrides `tau0`, `c0`, `c` are
        refused); those not given take their defaults.

    Returns
    -------
    dict
        The steady state of the theory (``T_star``, ``c``, ``T0_over_T``, ``c0``,
        ``gamma_star``, ``gamma0_star``, ``chi``, ``chi0``, ``R``, ``R0``), ``n`` (number
        density of the grains), ``nu_b`` :math:`= \nu(T_b)` (the unit of time is
        :math:`1/\nu_b`), ``nu`` (at the theory's :math:`T`), ``gamma``, ``gamma0`` (bath
        frictions: the Langevin damping times are :math:`1/\gamma` and :math:`1/\gamma_0`;
        0: no bath on that species), ``Tb``, ``phi``, ``m0``, ``sigma0``, ``alpha``,
        ``alpha0``, ``bath`` (some species has a bath), ``mechanically_equal``
        (:math:`m_0 = m`, :math:`\sigma_0 = \sigma`, :math:`\alpha_0 = \alpha`,
        :math:`\gamma_0 = \gamma`), ``Z_enskog`` and ``eta_enskog``.

    Raises
    ------
    ParameterError
        A parameter outside its range or not one the molecular dynamics simulates.

    Examples
    --------
    >>> import sonine.md
    >>> m = sonine.md.mapping(alpha=0.8)
    >>> round(m["T_star"], 6), round(m["gamma"], 6), m["bath"]
    (0.954821, 2.185906, True)
    """
    from .._api import state
    p = dict(PHYSICAL)
    unknown = set(params) - set(p)
    if unknown:
        raise TypeError("unknown parameter(s): %s" % ", ".join(sorted(unknown)))
    for k in THEORY_ONLY:
        if params.get(k) is not None:
            raise _bad("%s is set: the molecular dynamics measures T0/T, c0 and c and takes no "
                       "override of them (the overrides tau0, c0, c belong to the theory)" % k)
    p.update({k: v for k, v in params.items() if v is not None or k == "alpha0"})
    for k, v in p.items():
        if v is not None and not isinstance(v, (int, float)) and \
                getattr(v, "ndim", 0) != 0:
            raise _bad("%s: molecular dynamics takes one point (a scalar), not an array" % k)
    if p["d"] != 3:
        raise _bad("d = %r: the molecular dynamics is three-dimensional (d = 3 only)" % (p["d"],))
    if p.get("system", "suspension") != "suspension":
        raise _bad("system = %r: the molecular dynamics simulates the suspension only (the "
                   "cooling gas has its DSMC, sonine.dsmc(system='cooling'))" % (p["system"],))
    phi = check_range("phi", p["phi"], 0.0, 0.5)
    # every other physical check (ranges, closures, a bath-free inelastic gas) is the library's
    st = state(**{k: v for k, v in p.items() if v is not None})
    st = {k: float(v) for k, v in st.items()}
    Tb = float(p["Tb_star"])
    n = lib.sonine_model_density(3, phi)
    nu = lib.sonine_model_nu(3, n, st["chi"], st["T_star"])
    nu_b = lib.sonine_model_nu(3, n, st["chi"], Tb)
    alpha = float(p["alpha"])
    alpha0 = alpha if p["alpha0"] is None else float(p["alpha0"])
    m0, s0 = float(p["mass_ratio"]), float(p["size_ratio"])
    out = dict(st)
    gamma, gamma0 = st["gamma_star"] * nu, st["gamma0_star"] * nu
    out.update(n=n, nu=nu, nu_b=nu_b, gamma=gamma, gamma0=gamma0, Tb=Tb, phi=phi, m0=m0,
               sigma0=s0, alpha=alpha, alpha0=alpha0, bath=gamma > 0 or gamma0 > 0,
               mechanically_equal=(m0 == 1.0 and s0 == 1.0 and alpha0 == alpha and
                                   abs(gamma0 - gamma) <= 1e-12 * max(gamma, gamma0)),
               Z_enskog=fluid("enskog_pressure", 3, phi, st["chi"], alpha),
               eta_enskog=fluid("enskog_viscosity", 3, phi, st["chi"], st["T_star"])
               if alpha == 1.0 else math.nan)
    if gamma == 0 and alpha0 < 1.0 and gamma0 == 0:
        raise _bad("gamma0_star = 0 with alpha0 = %g < 1 and no bath on the grains: the "
                   "intruders cool without bound" % alpha0)
    return out


def fluid(name, *args):
    """A function of sonine_fluid.h (sonine_fluid_<name>), its result or ParameterError."""
    out = ffi.new("double *")
    st = getattr(lib, "sonine_fluid_" + name)(*args, out)
    if st:
        raise _bad(ffi.string(lib.sonine_last_error()).decode("utf-8", "replace"))
    return out[0]


def contact_coefficients(alpha, m_eff, t_c):
    """Spring k and dashpot eta of the linear contact m_eff x'' = -k x - eta x' that lasts
    t_c and has restitution alpha (exact solution of the continuous dynamics):
    beta = -ln(alpha)/t_c, k = m_eff ((pi/t_c)^2 + beta^2), eta = 2 m_eff beta."""
    beta = -math.log(alpha) / t_c
    return m_eff * ((math.pi / t_c) ** 2 + beta ** 2), 2.0 * m_eff * beta


def _lcm(a, b):
    return a * b // math.gcd(a, b)


def plan(m, o):
    """Particle numbers, types, box, step counts and cost of one run (LAMMPS units).

    o: the resolved run options.  Raises ParameterError, naming the option, for runs that
    cannot be trusted or done (too few intruders, the bath acting within a contact, a
    window longer than the run, a cost beyond the limits)."""
    eq = m["mechanically_equal"]
    n_grain = o["grains"]
    if eq:
        n_tag = n_grain if o["intruders"] is None else o["intruders"]
        if n_tag > n_grain:
            raise _bad("intruders = %d > grains = %d: mechanically equal intruders are tagged "
                       "grains (at most all of them)" % (n_tag, n_grain))
        N = n_grain
    else:
        n_tag = max(4, int(round(0.05 * n_grain))) if o["intruders"] is None else o["intruders"]
        N = n_grain + n_tag
    if n_tag < 4:
        raise _bad("intruders = %d: at least 4 are needed (one per field group)" % n_tag)
    box = (n_grain * math.pi / 6.0 / m["phi"]) ** (1.0 / 3.0)
    if box < 2.0 * max(1.0, m["sigma0"]) + 2 * o["skin"]:
        raise _bad("grains = %d at phi = %g: the box (%.3g sigma) is smaller than two contact "
                   "ranges; give more grains" % (n_grain, m["phi"], box))
    t_mf = 1.0 / m["nu_b"]
    t_c = o["contact_time"] * t_mf
    dt = t_c / o["steps_per_contact"]
    rate = max(m["gamma"], m["gamma0"])
    if rate * t_c > GAMMA_TC_MAX:
        raise _bad("contact_time = %g mean free times: the bath acts within a contact "
                   "(gamma t_c = %.3g > %g, so the restitution is not alpha); valid here: "
                   "contact_time <= %.3g" % (o["contact_time"], rate * t_c, GAMMA_TC_MAX,
                                             GAMMA_TC_MAX / (rate * t_mf)))
    spt = t_mf / dt                               # steps per mean free time
    n_sample = max(1, int(round(o["sample_every"] * spt)))
    h = n_sample * dt / t_mf                      # sample spacing, mean free times
    W = o["msd_window"]
    if W > o["time"]:
        raise _bad("msd_window = %g mean free times is longer than the measurement "
                   "(time = %g): give msd_window <= time" % (W, o["time"]))
    m_msd = max(1, int(round(W / 32.0 / h)))      # frames of positions every W/32
    if W < 8 * m_msd * h * 0.999 or W / h < 8:
        raise _bad("msd_window = %g mean free times holds fewer than 8 samples "
                   "(sample_every = %g): give a longer msd_window" % (W, o["sample_every"]))
    spectrum = o["spectrum"] is not None
    m_kick = max(1, int(round(o["kick_every"] / h))) if spectrum else 1
    # frames of positions every m_msd samples, a multiple of the kick interval so that the
    # phases (multiples of both) are not much longer than asked
    m_msd = m_kick * max(1, int(round(m_msd / m_kick)))
    quantum = n_sample * _lcm(m_msd, m_kick)

    def steps(t, minimum=0):
        s = int(math.ceil(t * spt / quantum - 1e-9)) * quantum
        return max(s, minimum * quantum)
    chunk = steps(o["warmup_chunk"], 1)
    if o["warmup"] is None:
        warm_min, warm_max = steps(o["min_warmup"]), steps(o["max_warmup"])
        warm_max = max(warm_max, warm_min)
    else:
        warm_min = warm_max = steps(o["warmup"])
    free = steps(o["time"], 1)
    E = o["field"] * m["nu_b"] * math.sqrt(m["m0"] * m["Tb"])
    field_w = steps(o["field_warmup"]) if E > 0 else 0
    field = steps(o["field_time"], 1) if E > 0 else 0
    resp_w = resp = 0
    J = 0
    if spectrum:
        J = int(math.ceil(o["spectrum_window"] / (m_kick * h) - 1e-9))
        resp_w = steps(o["spectrum_window"])
        resp = steps(o["spectrum_time"], 1)
        if o["spectrum_time"] < 4 * o["spectrum_window"]:
            raise _bad("spectrum_time = %g mean free times holds fewer than 4 spectrum windows "
                       "(spectrum_window = %g)" % (o["spectrum_time"], o["spectrum_window"]))
        Tw = J * m_kick * h                       # the window as sampled
        if free < 4 * Tw * spt - 1e-9:
            raise _bad("time = %g mean free times holds fewer than 2 segments of C(t) (twice "
                       "the spectrum window, %.4g mean free times, each): give time >= %.4g"
                       % (o["time"], Tw, 4 * Tw))
    total_max = warm_max + free + field_w + field + resp_w + resp
    atom_steps = N * total_max
    if total_max > STEPS_MAX or atom_steps > ATOM_STEPS_MAX:
        raise _bad("the run needs %.3g steps and %.3g atom-steps (contact_time = %g, "
                   "steps_per_contact = %d): beyond the limits of %.3g steps and %.3g "
                   "atom-steps; give a longer contact_time or a shorter run"
                   % (total_max, atom_steps, o["contact_time"], o["steps_per_contact"],
                      STEPS_MAX, ATOM_STEPS_MAX))
    vacf = min(n_tag, o["vacf_intruders"])
    frames_msd = free // (n_sample * m_msd) + 1
    frames_vel = free // n_sample + 1
    bytes_ = 8.0 * (frames_msd * n_tag * 4 + frames_vel * vacf * 4)
    seconds = atom_steps / (nominal_rate() * o["np"])
    return dict(N=N, n_tag=n_tag, n_grain=n_grain, n_vacf=vacf, eq=eq, box=box, t_mf=t_mf,
                t_c=t_c, dt=dt, spt=spt, n_sample=n_sample, h=h, m_msd=m_msd, m_kick=m_kick,
                quantum=quantum, chunk=chunk, warm_min=warm_min, warm_max=warm_max,
                free=free, field_warmup=field_w, field=field, resp_warmup=resp_w, resp=resp,
                J=J, E=E, kick=o["kick"] * math.sqrt(m["Tb"] / m["m0"]) if spectrum else 0.0,
                atom_steps_max=atom_steps,
                atom_steps_min=N * (warm_min + free + field_w + field + resp_w + resp),
                seconds=seconds, bytes=bytes_, gamma_tc=rate * t_c, gamma_dt=rate * dt)


def predicted_lambda_error(m, o, pl, theory, field=None):
    """Relative standard error of lambda* expected from a run (before it is made).

    The drift of a field group of n_g tagged particles over a time T_f has the thermal error
    sqrt(2 D_s/(n_g T_f)); lambda comes from the difference of the +E and -E groups, so in
    reduced units err(lambda*)/lambda* = sqrt(4 D*/(n_g t_f)) (T/T_b)^(3/4)/(2 E* lambda*),
    t_f = field_time in mean free times (D*, lambda* of the theory: an estimate)."""
    E = o["field"] if field is None else field
    n_g = pl["n_tag"] / 4.0
    D, lam = theory["D_star"], theory["lambda_star"]
    if not (E > 0 and D > 0 and lam > 0):
        return math.inf
    return math.sqrt(4.0 * D / (n_g * o["field_time"])) * (m["T_star"] / m["Tb"]) ** 0.75 / \
        (2.0 * E * lam)
