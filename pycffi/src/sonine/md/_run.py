"""One point end to end: options, mapping, plan, calibration, the LAMMPS session with its
automatic warm-up, the measured phases, the analysis and the trust checks.

Phases of a run (docs/md.md): start (random positions and a soft push-off, or fcc sites),
warm-up (chunks of warmup_chunk until the plateau test passes), the field-free measurement
(moments, Z, contacts; positions of the tagged particles for the MSD, velocities of
vacf_intruders of them), with spectrum the response phase (random impulses, no field), and
with a field the field phase (field warm-up, then the drift of the four groups).
"""
import collections.abc
import math
import os
import shutil
import tempfile
import time as _time
import warnings

import numpy as np

from typing import Any, Callable, Optional, Union

from .._base import DEFAULTS as _PDEF
from .._base import MODEL_PARAMS_DOC, ArrayLike, Closure, Estimate, given, refusing
from .._results import Result
from .._errors import NumericalError
from . import _analysis as A
from ._lammps import (FIELD_FACTORS, Session, calibrate_damping, hash_sign, lammps_command,
                      loop_times, sample_fix, setup_lines, write_data)
from ._mapping import PHYSICAL, _bad, mapping, plan, predicted_lambda_error, WARN_SECONDS
from ._options import DEFAULTS as _OPT
from ._options import numpydoc_entries
from ._options import FORMER
from ._options import check as check_options

ESTIMATES = ("T_star", "c", "T0_over_T", "c0", "Z", "coll_freq", "coll_freq0", "D_star",
             "D_star_gk", "D_star_short", "lambda_star", "lambda_star_2E", "linearity", "eps",
             "eps0", "T_star_field", "D_s", "mu_E")
PARAM_KEYS = ("d", "phi", "Tb_star", "alpha", "alpha0", "mass_ratio", "size_ratio")
# lambda* must exceed RESOLVED standard errors; the field's heating of the grains is refused
# beyond HEAT_MAX (relative) and 4 standard errors; the linearity test is the DSMC's
# (|lambda(2E)/lambda(E) - 1| > LINEAR_MAX and 4 standard errors), the 4 taken as the
# Student-t cut of as many blocks as the error rests on (A.significance_cut).
RESOLVED = 3.0
FIELD_AUTO_ERR = 0.1
HEAT_MAX = 0.05
LINEAR_MAX = 0.01
# a measured phase holds at least this many blocks of the block analysis
MIN_BLOCKS = 2


class Interrupted(Exception):
    """Raised inside a run by SIGINT/SIGTERM handlers of the tool (like KeyboardInterrupt)."""


def _relax_rate(m):
    """Relaxation rate of T per mean free time from the energy balance
    dT/dt = 2 gamma (T_b - T) - zeta nu(T) T with nu ~ sqrt(T), linearised about the
    steady state of the theory: r = gamma (3 T_b/T - 1) (0 without a bath)."""
    if m["gamma"] <= 0:
        return 0.0
    return m["gamma"] * (3.0 * m["Tb"] / m["T_star"] - 1.0) / m["nu_b"]


def prepare(phys, kw):
    """Validate everything and plan the run; no LAMMPS yet.  Returns (m, o, pl)."""
    o = check_options(kw)
    m = mapping(**phys)
    if not m["bath"]:
        if o["field"] is not None and o["field"] > 0:
            raise _bad("field = %g with gamma_star = gamma0_star = 0: without a bath the field "
                       "heats the system without bound; give field = 0 (D and Z only)"
                       % o["field"])
        if o["spectrum"]:
            raise _bad("spectrum with gamma_star = gamma0_star = 0: the impulses need a bath "
                       "to take up their momentum and energy")
    plan(m, dict(o, field=o["field"] or 0.0))          # the limits first (no theory needed)
    theory = None
    if m["bath"] and o["field"] != 0:
        from .._api import converge
        try:
            th = converge(order=2, **{k: v for k, v in phys.items() if v is not None})
            theory = dict(D_star=float(th["orders"]["D_star"][-1]),
                          lambda_star=float(th["orders"]["lambda_star"][-1]))
        except NumericalError as e:
            if o["field"] is None:
                raise NumericalError("the automatic field needs the Enskog theory's D* and "
                                     "lambda* at this point, and it failed (%s): give --field"
                                     % e) from None
    o["field_auto"] = o["field"] is None
    if o["field"] is None:
        o["field"] = 0.0
        if m["bath"]:
            # the weakest field expected to resolve lambda* to FIELD_AUTO_ERR (at most 0.5)
            rel1 = predicted_lambda_error(m, o, plan(m, dict(o, field=0.5)), theory, 1.0)
            o["field"] = float("%.3g" % min(0.5, max(1e-6, rel1 / FIELD_AUTO_ERR)))
    pl = plan(m, o)
    lammps_command(o["lmp"], o["mpirun"], o["np"])     # the programs exist (else exit 2)
    r = _relax_rate(m)
    pl["relax_time"] = 1.0 / r if r > 0 else 0.0
    if o["warmup"] is None:
        need = 5.0 * pl["relax_time"]
        if need > o["max_warmup"]:
            raise _bad("max_warmup = %g mean free times is shorter than 5 relaxation times of "
                       "the temperature here (%.3g): give max_warmup >= %.3g"
                       % (o["max_warmup"], need, need))
        q = pl["quantum"]
        pl["warm_min"] = max(pl["warm_min"], int(math.ceil(need * pl["spt"] / q)) * q)
    # the block analysis takes blocks of at least 2 relaxation times of T (Phase.min_block):
    # a phase shorter than 2 such blocks has no error bar at all
    need = 2 * MIN_BLOCKS * pl["relax_time"]
    for name, on in (("time", True), ("field_time", o["field"] > 0),
                     ("spectrum_time", bool(o["spectrum"]))):
        if on and o[name] < need:
            raise _bad("%s = %g mean free times is too short here: the block analysis needs "
                       "%d blocks of 2 relaxation times of the temperature (%.3g mean free "
                       "times each); give %s >= %.3g" % (name, o[name], MIN_BLOCKS,
                                                         2 * pl["relax_time"], name, need))
    if o["field"] > 0 and theory is not None:
        rel = predicted_lambda_error(m, o, pl, theory)
        pl["lambda_rel_err_expected"] = rel
        if rel > 1.0 / RESOLVED:
            raise _bad("intruders = %d, field = %g, field_time = %g: lambda* would not be "
                       "resolved (expected relative error %.2g > 1/%g); give more intruders, "
                       "a stronger field (up to 0.5) or a longer field_time (>= %.3g here)"
                       % (pl["n_tag"], o["field"], o["field_time"], rel, RESOLVED,
                          o["field_time"] * (rel * RESOLVED) ** 2))
    return m, o, pl


def dry_run(**kw):
    """The plan of a run without running it: steps, atom-steps, estimated seconds, bytes."""
    phys = {k: kw.pop(k) for k in list(kw) if k in PHYSICAL}
    m, o, pl = prepare(phys, kw)
    return _plan_report(m, o, pl)


def _plan_report(m, o, pl):
    t = pl["t_mf"]
    st = lambda s: s * pl["dt"] / t  # noqa: E731
    return dict(dt=pl["dt"] / t, contact_time=o["contact_time"],
                steps_per_contact=o["steps_per_contact"], grains=pl["n_grain"],
                intruders=pl["n_tag"], particles=pl["N"], box=pl["box"],
                warmup_min=st(pl["warm_min"]), warmup_max=st(pl["warm_max"]),
                warmup_auto=o["warmup"] is None, relax_time=pl["relax_time"],
                time=st(pl["free"]), field_time=st(pl["field"]), field=o["field"], field_auto=o["field_auto"],
                spectrum_time=st(pl["resp"]), steps_max=pl["atom_steps_max"] // pl["N"],
                atom_steps_min=pl["atom_steps_min"], atom_steps_max=pl["atom_steps_max"],
                seconds_min=pl["atom_steps_min"] / pl["atom_steps_max"] * pl["seconds"],
                seconds_max=pl["seconds"], bytes=pl["bytes"], gamma_tc=pl["gamma_tc"],
                lambda_rel_err_expected=pl.get("lambda_rel_err_expected", math.nan),
                np=o["np"])


@refusing(FORMER)
def md(*,
       d: ArrayLike = _PDEF["d"], phi: ArrayLike = _PDEF["phi"],
       Tb_star: ArrayLike = _PDEF["Tb_star"], alpha: ArrayLike = _PDEF["alpha"],
       alpha0: Optional[ArrayLike] = _PDEF["alpha0"], mass_ratio: ArrayLike = _PDEF["mass_ratio"],
       size_ratio: ArrayLike = _PDEF["size_ratio"], chi: Closure = _PDEF["chi"],
       chi0: Closure = _PDEF["chi0"], R: Closure = _PDEF["R"], R0: Closure = _PDEF["R0"],
       gamma_star: Optional[ArrayLike] = _PDEF["gamma_star"],
       gamma0_star: Optional[ArrayLike] = _PDEF["gamma0_star"],
       tau0: Optional[ArrayLike] = _PDEF["tau0"], c0: Optional[ArrayLike] = _PDEF["c0"],
       c: Optional[ArrayLike] = _PDEF["c"], system: Union[str, ArrayLike] = _PDEF["system"],
       field_protocol: Union[str, ArrayLike] = _PDEF["field_protocol"],
       grains: int = _OPT["grains"], intruders: Optional[int] = _OPT["intruders"],
       time: float = _OPT["time"], field_time: float = _OPT["field_time"],
       warmup: Optional[float] = _OPT["warmup"], min_warmup: float = _OPT["min_warmup"],
       max_warmup: float = _OPT["max_warmup"], warmup_msd: Optional[float] = _OPT["warmup_msd"],
       warmup_chunk: float = _OPT["warmup_chunk"], field_warmup: float = _OPT["field_warmup"],
       field: Optional[float] = _OPT["field"], contact_time: float = _OPT["contact_time"],
       steps_per_contact: int = _OPT["steps_per_contact"],
       msd_window: Optional[float] = _OPT["msd_window"],
       vacf_time: Optional[float] = _OPT["vacf_time"],
       vacf_intruders: int = _OPT["vacf_intruders"], sample_every: float = _OPT["sample_every"],
       seed: int = _OPT["seed"], start: str = _OPT["start"],
       spectrum: Optional[bool] = _OPT["spectrum"], omega: Optional[ArrayLike] = _OPT["omega"],
       spectrum_time: float = _OPT["spectrum_time"],
       spectrum_window: float = _OPT["spectrum_window"], kick: float = _OPT["kick"],
       kick_every: float = _OPT["kick_every"], np: int = _OPT["np"],
       calibrate: Optional[bool] = _OPT["calibrate"], lmp: Optional[str] = _OPT["lmp"],
       mpirun: Optional[str] = _OPT["mpirun"], workdir: Optional[str] = _OPT["workdir"],
       skin: float = _OPT["skin"],
       progress: Union[None, bool, Callable[[float, str], Any]] = None) -> Result:
    r"""Molecular dynamics of grains and intruders with LAMMPS at one point of the model.

    Soft spheres (a spring-dashpot contact of duration `contact_time`, calibrated to the
    restitution :math:`\alpha`) in the bath of the model, so that the velocity correlations
    the Enskog equation neglects are present (docs/md.md).  The model's parameters are
    those of :func:`sonine.state`, as scalars, with :math:`d = 3` only; the theory's
    overrides `tau0`, `c0`, `c` are refused (the simulation measures them);
    ``gamma_star = gamma0_star = 0`` with ``alpha = alpha0 = 1`` is the bath-free
    hard-sphere fluid, NVE at the temperature :math:`T_b` of the start.  The run options
    are the table of ``sonine.md.OPTIONS`` (the same as ``sonine-md --help``).

    Parameters
    ----------{params}{options}
    progress : None, True or callable, optional
        None: silent; True: a line on stderr; or ``f(fraction, phase)`` called after every
        chunk of the run.

    Returns
    -------
    Result
        :class:`~sonine.Estimate` (value, stderr, ..., n) for ``T_star``, ``c``,
        ``T0_over_T``, ``c0``, ``Z``, ``coll_freq``, ``coll_freq0``, ``D_star``,
        ``D_star_gk``, ``D_star_short``, ``lambda_star``, ``lambda_star_2E``,
        ``linearity`` (:math:`\lambda(2E)/\lambda(E) - 1`), ``eps``, ``eps0``,
        ``T_star_field``, ``D_s``, ``mu_E`` (missing: NaN, n = 0); ``params``, ``run``,
        ``perf``, ``warmup`` (the plateau test and the Z(t), collision rate and T*(t)
        series from the start), ``series`` (MSD at lags 1, 2, 4, ... frames; the VACF),
        with `spectrum` ``spectrum`` (a list of sections, one per :math:`\omega^*`, the
        names of sonine-dsmc), ``spectrum_series`` and ``spectrum_run``, and ``mapping``
        (the model in LAMMPS units, :func:`mapping`).  ``to_dict()`` is the JSON of
        ``sonine-md``.

    Raises
    ------
    ParameterError
        Bad input, and runs that cannot be trusted by design (too few intruders for a
        resolved :math:`\lambda`, the bath acting within a contact, beyond the cost
        limits).
    NumericalError
        LAMMPS fails or the run cannot be trusted (no plateau in the warm-up, a drift in the
        measurement, :math:`\lambda` not resolved or not positive, a field outside linear
        response).

    Warns
    -----
    RuntimeWarning
        The run is estimated to take more than an hour.

    Notes
    -----
    Ctrl-C ends LAMMPS, removes the temporary folder and raises KeyboardInterrupt.

    Examples
    --------
    The plan of a run (no LAMMPS needed), then the run itself, which is skipped here: it
    starts LAMMPS and takes about a minute.

    >>> import sonine.md
    >>> plan = sonine.md.dry_run(alpha=0.8, grains=2000, time=50)
    >>> plan["grains"], plan["intruders"], plan["contact_time"]
    (2000, 100, 0.04)
    >>> r = sonine.md.md(alpha=0.8, grains=2000, time=50)   # doctest: +SKIP
    >>> r.D_star.value, r.D_star.stderr                     # doctest: +SKIP
    """
    values = locals()
    kw = dict(given(values), **{k: values[k] for k in _OPT})
    return result_of(run(progress=progress, on_interrupt="raise", **kw))


md.__doc__ = md.__doc__.replace("{params}", MODEL_PARAMS_DOC).replace("{options}",
                                                                      numpydoc_entries())


def result_of(r):
    """A run's dict as a result object: to_dict() is the JSON of sonine-md."""
    from .._results import section

    def json(res):
        return to_json(res)

    data = {k: section(v, k) if isinstance(v, dict) else v for k, v in r.items()}
    return Result(data, "md", summary=tuple(k for k in ("D_star", "lambda_star", "eps0", "T_star")
                                            if k in data), json=json)


def run(*, progress=None, on_interrupt="raise", **kw):
    phys = {k: kw.pop(k) for k in list(kw) if k in PHYSICAL}
    m, o, pl = prepare(phys, kw)
    if pl["seconds"] > WARN_SECONDS:
        warnings.warn("sonine.md: the run may take up to %.3g h (%.3g atom-steps at %.3g "
                      "atom-steps per second and rank)" % (
                          pl["seconds"] / 3600.0, pl["atom_steps_max"],
                          pl["atom_steps_max"] / pl["seconds"] / o["np"]),
                      RuntimeWarning, stacklevel=3)
    own = o["workdir"] is None
    if own:
        wd = tempfile.mkdtemp(prefix="sonine-md-")
    else:
        wd = o["workdir"]
        if os.path.exists(wd) and not os.path.isdir(wd):
            raise _bad("workdir = %r exists and is not a folder" % wd)
        try:
            os.makedirs(wd, exist_ok=True)
            probe = os.path.join(wd, ".sonine-md-probe")
            with open(probe, "w"):
                pass
            os.remove(probe)
        except OSError as e:
            raise _bad("workdir = %r cannot be written: %s" % (wd, e.strerror or e)) from None
    try:
        return _run(wd, m, o, pl, phys, progress, on_interrupt)
    finally:
        if own:
            shutil.rmtree(wd, ignore_errors=True)


class _Progress:
    def __init__(self, progress, total):
        self.f = progress
        self.total = max(total, 1)
        self.done = 0
        self.t0 = _time.monotonic()

    def __call__(self, steps, phase):
        self.done += steps
        frac = min(1.0, self.done / self.total)
        if self.f is True:
            import sys
            sys.stderr.write("\rMD %-8s %5.1f %%  %.0f s " % (phase, 100 * frac,
                                                              _time.monotonic() - self.t0))
            sys.stderr.flush()
        elif callable(self.f):
            self.f(frac, phase)

    def end(self):
        if self.f is True:
            import sys
            sys.stderr.write("\n")


def _run(wd, m, o, pl, phys, progress, on_interrupt):
    t_start = _time.monotonic()
    info = dict(phases={}, interrupted=False, warmup=None)
    scales = (1.0, 1.0)
    sess = None
    prog = _Progress(progress, pl["warm_min"] + pl["free"] + pl["resp_warmup"] + pl["resp"] +
                     pl["field_warmup"] + pl["field"])
    log = ""
    try:
        if o["calibrate"]:
            al = [m["alpha"], m["alpha0"]]
            ma = [(1.0, 1.0), (1.0, m["m0"])]
            scales = tuple(float(s) for s in calibrate_damping(al, ma, pl["t_c"],
                                                                o["steps_per_contact"],
                                                                lmp=o["lmp"]))
        write_data(wd, m, o, pl)
        sess = Session(wd, lmp=o["lmp"], mpirun=o["mpirun"], nproc=o["np"])
        sess.send(setup_lines(m, o, pl, scales))
        sess.send("reset_timestep 0")
        _warmup(sess, wd, m, o, pl, info, prog)
        _free(sess, pl, info, prog)
        if pl["resp"]:
            _response(sess, m, pl, info, prog)
        if pl["field"]:
            _field(sess, pl, info, prog)
        log = sess.close()
        sess = None
    except (KeyboardInterrupt, Interrupted):
        info["interrupted"] = True
        if sess is not None:
            sess.kill()
            log = sess.log()
            sess = None
        if on_interrupt == "raise":
            raise
    except BaseException:
        if sess is not None:
            sess.kill()
        raise
    finally:
        prog.end()
    res = analyse(wd, m, o, pl, info, scales)
    loops = loop_times(log)
    loop_s = sum(l[0] for l in loops)
    atom_steps = sum(l[2] * l[3] for l in loops)
    res["perf"] = dict(steps=int(sum(l[2] for l in loops)), atom_steps=int(atom_steps),
                       wall_s=_time.monotonic() - t_start, lammps_s=loop_s,
                       atom_steps_per_s=atom_steps / loop_s if loop_s > 0 else math.nan)
    res["params"] = _params(m, phys)
    if not info["interrupted"]:
        trust(res, m, o, pl)
    return res


def _params(m, phys):
    p = dict(d=3, phi=m["phi"], Tb_star=m["Tb"], alpha=m["alpha"], alpha0=m["alpha0"],
             mass_ratio=m["m0"], size_ratio=m["sigma0"])
    for k in ("gamma_star", "gamma0_star", "chi", "chi0", "R", "R0"):
        if phys.get(k) is not None:
            p[k] = float(phys[k])
    return p


def _chunks(sess, total, chunk, prog, phase):
    done = 0
    while done < total:
        n = min(chunk, total - done)
        sess.send("run %d" % n)
        sess.sync()
        done += n
        prog(n, phase)


def _warmup(sess, wd, m, o, pl, info, prog):
    # the mean square displacement of every atom from its position at the start (sigma^2)
    sess.send(["compute msdw all msd", sample_fix("s_warm", pl, "samples_warm.txt",
                                                    "c_msdw[4]")])
    path = os.path.join(wd, "samples_warm.txt")
    done, chunk = 0, pl["chunk"]
    report = None
    h_mft = pl["dt"] / pl["t_mf"]
    while True:
        if done < pl["warm_min"]:
            n = min(chunk, pl["warm_min"] - done)
        else:
            n = chunk
        if done + n > pl["warm_max"] and done >= pl["warm_min"]:
            break
        sess.send("run %d" % n)
        sess.sync()
        done += n
        prog(n if done <= pl["warm_min"] else 0, "warm-up")
        if done >= pl["warm_min"]:
            ph = A.Phase(A.read_samples(path, A.NBASE + 1), m, pl)
            passed, report = A.plateau(ph, 0, h_mft, ph.extra[:, 0], o["warmup_msd"])
            if passed or o["warmup"] is not None:
                break
    info["warmup"] = dict(steps=done, time=done * h_mft, auto=o["warmup"] is None,
                          report=report)
    sess.send(["unfix s_warm", "uncompute msdw"])
    info["phases"]["warm"] = (0, done)
    if not (report and report["passed"]):
        info["warmup"]["failed"] = True
        z = report["z"] if report else {}
        why = ["%s has a trend of %.1f standard errors over the last half" % (k, v)
               for k, v in z.items() if v > A.PLATEAU_Z]
        if report and not report["msd"] >= o["warmup_msd"]:
            why.append("the particles have moved %.3g sigma rms from the start (at least "
                       "%.3g needed: the start is not forgotten)"
                       % (math.sqrt(max(report["msd"], 0.0)), math.sqrt(o["warmup_msd"])))
        raise NumericalError(
            "no steady state after a warm-up of %.4g mean free times: %s; give a longer %s"
            % (done * h_mft, "; ".join(why) or "too short to test",
               "--max-warmup" if o["warmup"] is None else "--warmup (or none: automatic)"))


def _free(sess, pl, info, prog):
    s0 = info["phases"]["warm"][1]
    L = [sample_fix("s_free", pl, "samples_free.txt"),
         "dump msd tagged custom %d pos_free.bin id xu yu zu" % (pl["n_sample"] * pl["m_msd"]),
         "dump_modify msd sort id",
         "dump vel vacf custom %d vel_free.bin id vx vy vz" % pl["n_sample"],
         "dump_modify vel sort id"]
    sess.send(L)
    _chunks(sess, pl["free"], max(pl["chunk"], pl["free"] // 20), prog, "free")
    sess.send(["undump msd", "undump vel", "unfix s_free"])
    info["phases"]["free"] = (s0, s0 + pl["free"])


def _response(sess, m, pl, info, prog):
    s0 = info["phases"]["free"][1]
    K = pl["n_sample"] * pl["m_kick"]
    # the impulse m delta as a force over one step, on the steps that are multiples of K
    # (velocity Verlet gives half of it at the end of that step, half at the next)
    L = ["variable sk0 atom %s" % hash_sign(0, K, s0),
         "variable fkick atom v_sk0*mass*%.17g" % (pl["kick"] / pl["dt"]),
         "fix kick tagged addforce v_fkick 0.0 0.0 every %d" % K]
    sess.send(L)
    _chunks(sess, pl["resp_warmup"], pl["chunk"], prog, "response")
    cols = []
    for j in range(pl["J"]):
        if j:
            sess.send("variable sk%d atom %s" % (j, hash_sign(j, K, s0)))
        sess.send(["variable vs%d atom vx*v_sk%d" % (j, j),
                   "compute rs%d tagged reduce sum v_vs%d" % (j, j)])
        cols.append("c_rs%d" % j)
    s1 = s0 + pl["resp_warmup"]
    sess.send(sample_fix("s_resp", pl, "samples_resp.txt", " ".join(cols)))
    _chunks(sess, pl["resp"], max(pl["chunk"], pl["resp"] // 20), prog, "response")
    sess.send(["unfix s_resp", "unfix kick"])
    info["phases"]["resp"] = (s1, s1 + pl["resp"])
    info["kick_step0"] = s0


def _field(sess, pl, info, prog):
    s0 = info["phases"]["resp"][1] if "resp" in info["phases"] else info["phases"]["free"][1]
    L = []
    for g, f in enumerate(FIELD_FACTORS):
        L.append("fix field%d f%d addforce %.17g 0.0 0.0" % (g, g, f * pl["E"]))
        L.append("variable X%d equal xcm(f%d,x)" % (g, g))
    sess.send(L)
    _chunks(sess, pl["field_warmup"], pl["chunk"], prog, "field")
    s1 = s0 + pl["field_warmup"]
    sess.send(sample_fix("s_field", pl, "samples_field.txt", "v_X0 v_X1 v_X2 v_X3"))
    _chunks(sess, pl["field"], max(pl["chunk"], pl["field"] // 20), prog, "field")
    sess.send("unfix s_field")
    info["phases"]["field"] = (s1, s1 + pl["field"])


# ------------------------------------------------------------------------------------------
# Analysis of a finished (or interrupted) run
# ------------------------------------------------------------------------------------------

def _phase(wd, name, m, pl, extra=0):
    rows = A.read_samples(os.path.join(wd, "samples_%s.txt" % name), A.NBASE + extra)
    return A.Phase(rows, m, pl)


def analyse(wd, m, o, pl, info, scales):
    """Every estimate the run's files allow (NaN, n = 0 where a phase is missing)."""
    res = {k: A.NONE for k in ESTIMATES}
    h_sim = pl["n_sample"] * pl["dt"]           # sample spacing, simulation units
    m0 = 1.0 if pl["eq"] else m["m0"]
    res["warmup"] = _warmup_report(wd, m, o, pl, info)
    free = _phase(wd, "free", m, pl)
    T = A.NONE
    if len(free) >= 8:
        st = A.state_estimates(free)
        res.update(st)
        T = st["T_star"]
        res["steady_z"] = max((A.halves_drift(s, free.min_block) for s in (
            free.T_series(), free.Z_series(), free.coll_series())),
            key=lambda z: -1 if math.isnan(z) else z)
    nu = A._nu_vec(m, np.array([T.value]))[0] if T.n else math.nan
    series = {}
    # D from the MSD
    steps, x = A.read_dump(os.path.join(wd, "pos_free.bin"), 4)
    if len(x) and T.n:
        order = np.argsort(x[0, :, 0])
        xs = x[:, order, 1:4]
        h_frame = h_sim * pl["m_msd"]
        W = int(round(o["msd_window"] / (pl["h"] * pl["m_msd"])))
        W -= W % 4
        D_s, lags = A.msd_estimates(steps, xs, h_frame, W)
        if D_s.n:
            k = m0 * nu / T.value
            res["D_s"] = D_s
            res["D_star"] = Estimate(D_s.value * k, math.hypot(D_s.stderr * k, D_s.value * k *
                                                               0.5 * T.stderr / T.value), n=D_s.n)
            Ws = W // 4 - (W // 4) % 4
            Dsh, _ = A.msd_estimates(steps, xs, h_frame, Ws) if Ws >= 4 else (A.NONE, None)
            if Dsh.n:
                res["D_star_short"] = Estimate(Dsh.value * k, Dsh.stderr * k, n=Dsh.n)
            series["msd_t"] = [l[0] * m["nu_b"] for l in lags]      # mean free times
            series["msd"] = [l[1] for l in lags]
            series["msd_err"] = [l[2] for l in lags]
            series["msd_reduce"] = k       # D* = k * slope of msd/6 (simulation units)
    # VACF: C(t) and the Green-Kubo D
    vsteps, v = A.read_dump(os.path.join(wd, "vel_free.bin"), 4)
    vv = None
    if len(v) and T.n:
        order = np.argsort(v[0, :, 0])
        vv = v[:, order, 1:4]
        lags = max(2, int(round(o["vacf_time"] / pl["h"])) + 1)
        gk = A.green_kubo_series(vv, lags, h_sim)
        if len(gk) >= 16:
            Dg = A.est(gk, min_block=lags)          # origins closer than the cut-off overlap
            k = m0 * nu / T.value
            res["D_star_gk"] = Estimate(Dg.value * k, Dg.stderr * k, n=Dg.n)
            series["vacf_t"] = list(np.arange(lags) * pl["h"])
            series["vacf"] = list(A.vacf_mean(vv, lags) * m0 / T.value)   # C* = m0 C/T
    res["series"] = series
    # the field: drift of the four groups
    fld = _phase(wd, "field", m, pl, 4)
    if len(fld) >= 8 and pl["field"]:
        X = fld.extra
        u = np.diff(X, axis=0) / h_sim
        E = pl["E"]
        # the drifts relax with the velocities (a few mean free times at most, beyond
        # which the block analysis decides): blocks of at least 2 mean free times
        bv = max(fld.min_block, int(math.ceil(2.0 / pl["h"])))
        mu1 = A.est((u[:, 0] - u[:, 1]) / (2.0 * E), min_block=bv)
        mu2 = A.est((u[:, 2] - u[:, 3]) / (4.0 * E), min_block=bv)
        Tf = A.est(fld.T_series(drift=True), min_block=fld.min_block)
        nuf = A._nu_vec(m, np.array([Tf.value]))[0]
        res["mu_E"], res["T_star_field"] = mu1, Tf
        kf = m0 * nuf
        res["lambda_star"] = Estimate(mu1.value * kf, mu1.stderr * kf, n=mu1.n)
        res["lambda_star_2E"] = Estimate(mu2.value * kf, mu2.stderr * kf, n=mu2.n)
        lin = A.est_ratio(u[:, 2] - u[:, 3], u[:, 0] - u[:, 1], 1.0, -1.0, 0.5, bv)
        res["linearity"] = Estimate(lin.value - 1.0, lin.stderr, n=lin.n)
        if res["D_star"].n:
            ratio = A.combine(res["D_star"], res["lambda_star"])
            res["eps0"] = A.combine(ratio, res["T0_over_T"])
            res["eps"] = A.combine(ratio, res["T_star"], 1.0, 1.0, 1.0 / m["Tb"])
    # the spectrum
    if pl["resp"]:
        _spectrum(res, wd, m, o, pl, info, vv, T, nu, h_sim, m0)
    res["run"] = _run_report(m, o, pl, info, scales)
    res["interrupted"] = int(info["interrupted"])
    res["mapping"] = m
    return res


def _warmup_report(wd, m, o, pl, info):
    w = info.get("warmup") or {}
    ph = _phase(wd, "warm", m, pl, 1)
    rep = w.get("report") or {}
    out = dict(time=w.get("time", math.nan), auto=w.get("auto", True),
               passed=bool(rep.get("passed")), windows=rep.get("windows", []),
               z=rep.get("z", {}), change=rep.get("change", {}), msd=rep.get("msd", math.nan),
               criterion=(
                   "over the last half of the warm-up the linear trend of Z, the collision "
                   "rate and T* (8 block means, block-analysis errors) is within %g standard "
                   "errors of zero, the mean square displacement since the start is at least "
                   "%g sigma^2, and the warm-up is at least %.4g mean free times"
                   % (A.PLATEAU_Z, o["warmup_msd"], pl["warm_min"] * pl["dt"] / pl["t_mf"])))
    if len(ph) >= 2:
        tm = ph.step * pl["dt"] / pl["t_mf"]
        nb = max(1, int(round(1.0 / pl["h"])))      # bins of about one mean free time
        n = (len(ph) // nb) * nb
        binm = lambda s: s[:n].reshape(-1, nb).mean(axis=1)  # noqa: E731
        out["series"] = dict(t=list(binm(tm)), Z=list(binm(ph.Z_series())),
                             coll_freq=list(binm(ph.coll_series())),
                             T_star=list(binm(ph.T_series())), msd=list(binm(ph.extra[:, 0])))
    return out


def _run_report(m, o, pl, info, scales):
    t = pl["t_mf"]
    ph = info["phases"]
    span = lambda k: (ph[k][1] - ph[k][0]) * pl["dt"] / t if k in ph else 0.0  # noqa: E731
    return dict(grains=pl["n_grain"], intruders=pl["n_tag"], particles=pl["N"],
                box=pl["box"], n=m["n"], chi=m["chi"], gamma=m["gamma"], gamma0=m["gamma0"],
                nu=m["nu"], nu_b=m["nu_b"], E=pl["E"], field=o["field"],
                field_auto=o["field_auto"], dt=pl["dt"] / t,
                contact_time=o["contact_time"], steps_per_contact=o["steps_per_contact"],
                t_c=pl["t_c"], time=span("free"), field_time=span("field"),
                spectrum_time=span("resp"), warmup=span("warm"),
                warmup_auto=o["warmup"] is None, start=o["start"], seed=o["seed"],
                np=o["np"], msd_window=o["msd_window"], vacf_time=o["vacf_time"],
                beta_scale=list(scales), Z_enskog=m["Z_enskog"], bath=m["bath"],
                mechanically_equal=pl["eq"])


def _spectrum(res, wd, m, o, pl, info, vv, T, nu, h_sim, m0):
    resp = _phase(wd, "resp", m, pl, pl["J"])
    if len(resp) < 8 or vv is None or not T.n:
        return
    Cseg = A.vacf_segments(vv, pl["J"] * pl["m_kick"])
    if len(Cseg) < 2:
        return
    Tr = A.est(resp.T_series(), min_block=resp.min_block)
    nur = A._nu_vec(m, np.array([Tr.value]))[0]
    nlag = pl["J"] * pl["m_kick"]
    # R*(lag) per kick: sample a (from the kick phase's origin) and j give the kick
    # k = floor(a/m_kick) - j at lag a - k m_kick samples
    s0 = info["kick_step0"]
    a = ((resp.step - s0) // pl["n_sample"]).astype(np.int64)
    nk = int(a.max() // pl["m_kick"]) + 1
    R = np.full((nk, nlag), np.nan)
    norm = pl["n_tag"] * pl["kick"]
    for j in range(pl["J"]):
        k = a // pl["m_kick"] - j
        lag = a - k * pl["m_kick"]
        ok = (k >= 0) & (lag < nlag)
        R[k[ok], lag[ok]] = resp.extra[ok, j] / norm
    full = np.all(np.isfinite(R), axis=1)
    R = R[full]
    if len(R) < 8:
        return
    R0_check = 2.0 * R[:, 0].mean()             # half the impulse is in the kick's own sample
    R[:, 0] = 1.0                               # m0 R(0+) = 1 exactly
    nC = nlag
    Cs = Cseg * m0 / T.value                    # C*(t) = m0 C/T
    hC, hR = nu * h_sim, nur * h_sim            # sample steps in units of 1/nu
    Tw = pl["J"] * pl["m_kick"] * pl["h"]       # mean free times
    if o["omega"] is None:
        dw = 2.0 * math.pi / (8.0 * Tw * nu / m["nu_b"])
        omega = np.arange(0, int(30.0 / dw) + 1) * dw
    else:
        omega = np.array(o["omega"], float)
    DC = np.array([A.transform(c, hC, omega) for c in Cs])      # (segments, 2, omega)
    LR = np.array([A.transform(r, hR, omega) for r in R])       # (kicks, 2, omega)
    out = []
    tau0 = res["T0_over_T"]
    for i, w in enumerate(omega):
        Dre, Dim = A.est(DC[:, 0, i]), A.est(DC[:, 1, i])
        # the responses of successive kicks share the window (J kicks): blocks of >= J
        Lre, Lim = A.est(LR[:, 0, i], min_block=pl["J"]), A.est(LR[:, 1, i], min_block=pl["J"])
        e0 = A.combine(A.combine(Dre, Lre), tau0)
        e = A.combine(A.combine(Dre, Lre), T, 1.0, 1.0, 1.0 / m["Tb"])
        Dr = A.est_ratio(DC[:, 0, i], DC[:, 0, 0])
        Lr = A.est_ratio(LR[:, 0, i], LR[:, 0, 0], min_block=pl["J"])
        row = dict(omega=float(w))
        for name, x in (("D_re", Dre), ("D_im", Dim), ("lambda_re", Lre), ("lambda_im", Lim),
                        ("eps0", e0), ("eps", e), ("D_ratio", Dr), ("lambda_ratio", Lr)):
            row[name], row[name + "_stderr"] = x.value, x.stderr
        out.append(row)
    res["spectrum"] = out
    tR = np.arange(nlag) * hR
    res["spectrum_series"] = dict(t_star=list(np.arange(nC) * hC), C_star=list(Cs.mean(axis=0)),
                                  C_stderr=list(Cs.std(axis=0, ddof=1) / math.sqrt(len(Cs))),
                                  t_star_R=list(tR), R_star=list(R.mean(axis=0)),
                                  R_stderr=list(R.std(axis=0, ddof=1) / math.sqrt(len(R))))
    res["spectrum_run"] = dict(T_star=Tr.value, T_star_stderr=Tr.stderr, T0_over_T=tau0.value,
                               T0_over_T_stderr=tau0.stderr, h_star=hC, nu=nu, nu_response=nur,
                               segments=int(len(Cs)), kicks=int(len(R)), window=Tw,
                               kick=o["kick"], kick_every=pl["m_kick"] * pl["h"],
                               R0_check=float(R0_check))


# ------------------------------------------------------------------------------------------
# Trust checks of a finished run (the DSMC's, plus the MD's own)
# ------------------------------------------------------------------------------------------

def trust(res, m, o, pl):
    for k in ESTIMATES:
        e = res[k]
        if e.n and not (math.isfinite(e.value) and math.isfinite(e.stderr)):
            raise NumericalError("%s is not finite: the run cannot be trusted" % k)
    for k, name in (("T_star", "T*"), ("T0_over_T", "T0/T"), ("D_star", "D*"),
                    ("lambda_star", "lambda*")):
        e = res[k]
        if e.n and not (e.value > 0):
            raise NumericalError("%s = %g is not positive: the run is too short or too noisy "
                                 "to be trusted" % (name, e.value))
    for k in ("T_star", "D_star"):
        if not res[k].n:
            raise NumericalError("%s was not measured: the output of LAMMPS is missing or "
                                 "truncated" % k)
    if pl["field"] and not res["lambda_star"].n:
        raise NumericalError("lambda_star was not measured: the output of LAMMPS is missing "
                             "or truncated")
    sz = res.get("steady_z", math.nan)
    if sz > A.DRIFT_Z:
        raise NumericalError("no steady state: T*, Z or the collision rate drifts between the "
                             "halves of the measurement by %.1f standard errors (warm-up %.4g "
                             "mean free times): give a longer --warmup or --min-warmup"
                             % (sz, res["run"]["warmup"]))
    lam = res["lambda_star"]
    if lam.n and lam.value < RESOLVED * lam.stderr:
        raise NumericalError("lambda* = %.3g +- %.2g is not resolved (below %g standard "
                             "errors): give more --intruders, a stronger --field (up to 0.5) or "
                             "a longer --field-time" % (lam.value, lam.stderr, RESOLVED))
    lin = res["linearity"]
    # "4 standard errors" with the Student-t cut of the blocks the error rests on: a short
    # run's error from 4 blocks refused valid runs (1 of 12 seeds of the long seed test)
    if lin.n and abs(lin.value) > LINEAR_MAX and \
            abs(lin.value) > A.significance_cut(4.0, lin.n) * lin.stderr:
        raise NumericalError("field = %g is outside the linear regime here: lambda(2E)/lambda(E)"
                             " - 1 = %.3g +- %.2g (more than %g); use a smaller field"
                             % (o["field"], lin.value, lin.stderr, LINEAR_MAX))
    Tf, T = res["T_star_field"], res["T_star"]
    if Tf.n and T.n:
        heat = Tf.value / T.value - 1.0
        err = math.hypot(Tf.stderr / T.value, Tf.value * T.stderr / T.value ** 2)
        if abs(heat) > HEAT_MAX and abs(heat) > 4.0 * err:
            raise NumericalError("field = %g is outside linear response here: it changes the "
                                 "grains' temperature by %+.1f %% (more than %g %%); use a "
                                 "smaller field" % (o["field"], 100 * heat, 100 * HEAT_MAX))


# The JSON of sonine-md (the tool's output and a result's to_dict()): here rather than in
# _cli, which imports this module, so that the two do not import each other.
def _num(x):
    """A JSON number, or None (null) where not finite."""
    if isinstance(x, bool):
        return x
    if isinstance(x, (int,)):
        return x
    try:
        v = float(x)
    except (TypeError, ValueError):
        return x
    return v if math.isfinite(v) else None


def _clean(x):
    if isinstance(x, collections.abc.Mapping):
        return {k: _clean(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_clean(v) for v in x]
    if isinstance(x, str) or x is None:
        return x
    return _num(x)


def to_json(r):
    """The DSMC's shape: a list of one point with its params (non-finite numbers as null)."""
    p = dict(r["params"])
    pt = {"params": {k: p[k] for k in PARAM_KEYS}}
    pt["params"].update({k: v for k, v in p.items() if k not in PARAM_KEYS})
    for k in ESTIMATES:
        e = r[k]
        ok = e.n > 0
        pt[k] = {"value": e.value if ok else None, "stderr": e.stderr if ok else None,
                 "bias": None, "bias_err": None, "extrapolated": None}
    for k in ("run", "warmup", "perf"):
        pt[k] = r.get(k, {})
    pt["interrupted"] = int(r.get("interrupted", 0))
    for k in ("spectrum", "spectrum_series", "spectrum_run"):
        if k in r:
            pt[k] = r[k]
    return [_clean(pt)]
