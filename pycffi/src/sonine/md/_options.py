"""The run options of the molecular dynamics: one table for sonine.md.md() and sonine-md.

Each entry: name, default, kind, valid range, help.  The names follow sonine-dsmc where the
concept is the same (grains, intruders, time, warmup, field, seed, msd_window, vacf_time,
vacf_intruders, spectrum, omega); the rest belong to the MD (contact time, LAMMPS, the start
and the stationarity test).  Python validates with check(); the tool builds its --help and
parser from the same table.
"""
import math
import textwrap

from .._numbers import as_flag
from ._checks import _bad, check_range

# (name, default, kind, (lo, hi, lo_open, hi_open) or choices, help)
#   kind: "int", "float", "str", "bool", "choice", "omega", "opt_float"
TABLE = (
    ("grains", 2000, "int", (16, 10 ** 9, False, False),
     "grains N in the periodic cube (its side follows from phi); 16 <= N <= 1e9"),
    ("intruders", None, "opt_int", (4, 10 ** 9, False, False),
     "tagged intruders N0 >= 4, dealt by atom id into the four field groups +E, -E, +2E, "
     "-2E (default: every grain when the intruders are mechanically equal to the grains -- "
     "they are then tagged grains, N0 <= N -- else 5 %% of N, added to the grains)"),
    ("time", 200.0, "float", (0.0, math.inf, True, False),
     "field-free measurement in mean free times 1/nu_b, nu_b = nu(T_b) of (2.17): T*, c, "
     "T0/T, c0, Z, the collision rates, D* (MSD and Green-Kubo)"),
    ("field_time", 200.0, "float", (0.0, math.inf, True, False),
     "measurement under the field (lambda*), mean free times"),
    ("warmup", None, "opt_float", (0.0, math.inf, False, False),
     "warm-up in mean free times (default: automatic, until Z, the collision rate and T* "
     "have reached a plateau, see docs/md.md; a given warm-up must pass the same test at its "
     "end)"),
    ("min_warmup", 20.0, "float", (0.0, math.inf, False, False),
     "shortest automatic warm-up, mean free times (and at least 5 relaxation times of T)"),
    ("max_warmup", 500.0, "float", (0.0, math.inf, True, False),
     "longest automatic warm-up, mean free times; a run without a plateau by then exits 1"),
    ("warmup_msd", None, "opt_float", (0.0, math.inf, False, False),
     "the warm-up lasts until the mean square displacement since the start is at least this "
     "many sigma^2 (default: 0.1 after the random start, beyond the cage of a dense fluid; "
     "1 after the lattice start, whose memory is forgotten only when the particles have "
     "left their sites)"),
    ("warmup_chunk", 5.0, "float", (0.0, math.inf, True, False),
     "the automatic warm-up is tested every this many mean free times"),
    ("field_warmup", 10.0, "float", (0.0, math.inf, False, False),
     "time after the field is switched on before its drift is measured, mean free times"),
    ("field", None, "opt_float", None,
     "E* = E/(nu_b sqrt(m0 T_b)) of the DSMC: 0 (no mobility) or 1e-6..0.5; the groups feel "
     "+-E* and +-2E* (default: automatic, the weakest field that is expected to resolve "
     "lambda* to 10 %% with these intruders and field_time, at most 0.5; 0 without a bath)"),
    ("contact_time", 0.04, "float", (0.0, 0.5, True, False),
     "contact duration t_c of the spring-dashpot in mean free times, (0, 0.5]; the hard-sphere "
     "limit is t_c -> 0 (extrapolate)"),
    ("steps_per_contact", 25, "int", (8, 10 ** 6, False, False),
     "time steps per contact, >= 8 (dt = t_c/steps)"),
    ("msd_window", None, "opt_float", (0.0, math.inf, True, False),
     "MSD window W in mean free times: D* from the slope between W/4 and W (origins every "
     "W/4); at phi >= 0.3 the MSD needs W >= 64 (docs/md.md) (default: 32, or --time if "
     "shorter)"),
    ("vacf_time", None, "opt_float", (0.0, math.inf, True, False),
     "Green-Kubo cut-off of D_star_gk in mean free times (default: 10, or --time/4 if "
     "shorter)"),
    ("vacf_intruders", 1024, "int", (1, 10 ** 9, False, False),
     "tagged particles whose velocities enter the VACF (and the spectrum's C(t))"),
    ("sample_every", 0.1, "float", (0.0, math.inf, True, False),
     "sampling interval of the moments, Z, the contacts and the velocities, mean free times"),
    ("seed", 1, "int", (0, 2 ** 30, False, False),
     "random seed of the start and of the baths, 0..2^30"),
    ("start", "random", "choice", ("random", "lattice"),
     "initial positions: random (uniform, overlaps removed by a soft push-off) or lattice "
     "(random sites of an fcc lattice; keeps its memory for tens of mean free times at "
     "phi >~ 0.4)"),
    ("spectrum", None, "bool", None,
     "also measure C(t) and the response R(t) to random impulses (a separate phase without "
     "the field), and D*(omega), lambda*(omega), eps0(omega) (JSON key spectrum, names of "
     "sonine-dsmc)"),
    ("omega", None, "omega", None,
     "the spectrum's reduced frequencies omega* = omega/nu >= 0, a comma list (implies "
     "--spectrum; default: the grid 2 pi j/(8 T_w*) up to omega* = 30)"),
    ("spectrum_time", 200.0, "float", (0.0, math.inf, True, False),
     "measurement of the response phase, mean free times"),
    ("spectrum_window", 6.0, "float", (0.0, math.inf, True, False),
     "window T_w of C(t), R(t) and of their transforms, mean free times (sonine-dsmc's 6)"),
    ("kick", 0.1, "float", (0.0, 1.0, True, False),
     "impulse of the response phase, delta/sqrt(T_b/m0), along x with a random sign per "
     "particle and kick"),
    ("kick_every", 0.5, "float", (0.0, math.inf, True, False),
     "interval between the response phase's impulses, mean free times"),
    ("np", 1, "int", (1, 4096, False, False),
     "MPI ranks: 1 runs lmp serially, R > 1 runs mpirun -np R lmp"),
    ("calibrate", True, "bool", None,
     "rescale the damping so that the restitution of the discrete dynamics, averaged over "
     "the entry phase of a contact, is alpha"),
    ("lmp", "lmp", "str", None, "the LAMMPS executable"),
    ("mpirun", "mpirun", "str", None, "the MPI launcher (used with np > 1)"),
    ("workdir", None, "str", None,
     "keep the LAMMPS input (in.md, data.md), log and output in this folder (default: a "
     "temporary folder, removed at the end)"),
    ("skin", 0.25, "float", (0.0, 5.0, True, False), "neighbour-list skin in grain diameters"),
)
DEFAULTS = {name: default for name, default, *_ in TABLE}
KIND = {name: kind for name, _, kind, *_ in TABLE}
RANGE = {name: r for name, _, _, r, _ in TABLE}
HELP = {name: h for name, _, _, _, h in TABLE}
_TYPES = {"int": "int", "opt_int": "int, optional", "float": "float",
          "opt_float": "float, optional", "str": "str", "bool": "bool",
          "omega": "list of float, optional"}


def numpydoc_entries():
    """The options as the entries of a numpydoc Parameters section (sonine.md.md's
    docstring): name, type, default and the help of the table."""
    out = []
    for name, default, kind, r, h in TABLE:
        if kind == "choice":
            typ = "{%s}, default %r" % (", ".join('"%s"' % c for c in r), default)
        elif default is None:
            typ = _TYPES[kind] if _TYPES[kind].endswith("optional") else _TYPES[kind] + ", optional"
        else:
            typ = "%s, default %r" % (_TYPES[kind], default)
        text = h.replace("%%", "%").replace(" -- ", " – ")
        text = text[0].upper() + text[1:] + ("" if text.endswith(".") else ".")
        out.append("    %s : %s\n%s" % (name, typ, textwrap.fill(
            text, 88, initial_indent=" " * 8, subsequent_indent=" " * 8)))
    return "\n" + "\n".join(out)


# Former spellings, refused with their replacement named.
FORMER = {"particles": "grains (the grains; intruders are counted by intruders)",
          "x0": "intruders (a count, not a fraction)",
          "blocks": "none: the error bars come from a block analysis of each series "
                    "(Flyvbjerg-Petersen), with no block count to choose"}

# Nominal throughput for the cost estimate: LAMMPS's granular pair style measured at
# 1.0-1.1e7 atom-steps per second per core on a free core of the test machine (docs/md.md).
_NOMINAL_RATE = 1.0e7


def nominal_rate():
    return _NOMINAL_RATE


def check(kw):
    """The options of one run, validated, defaults filled in.  Raises ParameterError
    naming the option, TypeError for an unknown keyword."""
    for k in kw:
        if k in FORMER:
            raise _bad("%s is no longer an option: use %s" % (k, FORMER[k]))
    unknown = set(kw) - set(DEFAULTS)
    if unknown:
        raise TypeError("unknown option(s): %s" % ", ".join(sorted(unknown)))
    o = dict(DEFAULTS)
    o.update({k: v for k, v in kw.items() if v is not None})
    for name, kind in KIND.items():
        v, r = o[name], RANGE[name]
        if v is None:
            continue
        if kind in ("int", "opt_int"):
            o[name] = check_range(name, v, *r, integer=True)
        elif kind in ("float", "opt_float") and r is not None:
            o[name] = check_range(name, v, *r)
        elif kind == "choice" and v not in r:
            raise _bad("%s = %r: choose one of %s" % (name, v, ", ".join(r)))
        elif kind == "str" and not isinstance(v, str):
            raise _bad("%s = %r is not a string" % (name, v))
        elif kind == "bool":  # True or False only: 'no' or 0 must not flip an option
            o[name] = as_flag(name, v)
    f = o["field"]
    if f is None:                    # automatic: chosen in plan() from the expected error
        return _finish(o)
    f = check_range("field", f, -math.inf, math.inf)
    if not (f == 0 or 1e-6 <= f <= 0.5):
        raise _bad("field = %s is outside its valid range: 0 (no mobility) or [1e-6, 0.5] "
                   "(beyond 0.5 the drift leaves the linear regime, below 1e-6 the response "
                   "drowns in the thermal noise)" % ("%g" % f))
    o["field"] = f
    return _finish(o)


def _finish(o):
    if o["omega"] is not None:
        om = [check_range("omega", w, 0.0, math.inf, lo_open=False) for w in o["omega"]]
        if not om:
            raise _bad("omega: give at least one frequency")
        o["omega"] = om
        o["spectrum"] = True
    o["spectrum"] = True if o["spectrum"] else None
    # automatic windows, as the DSMC's library chooses them
    if o["msd_window"] is None:
        o["msd_window"] = min(32.0, o["time"])
    if o["warmup_msd"] is None:
        o["warmup_msd"] = 1.0 if o["start"] == "lattice" else 0.1
    if o["vacf_time"] is None:
        o["vacf_time"] = min(10.0, o["time"] / 4.0)
    if o["workdir"] is not None and o["workdir"] == "":
        raise _bad("workdir = '': give a folder name")
    return o
