"""LAMMPS: a driven session of lmp (or mpirun -np R lmp), the input of a run, and the
two-particle restitution test that calibrates the damping to the integrator.

A session reads its commands from a pipe (LAMMPS reads standard input when no -in is given;
mpirun forwards it to rank 0), so that the warm-up can be extended chunk by chunk until the
plateau test passes.  After each chunk the session writes a marker into sync.txt (LAMMPS's
print ... append, which closes the file) and the driver waits for it while watching the
process.  Every command sent is also written to in.md, so a kept workdir holds the input
as run.

No orphans: lmp (or mpirun) runs in its own process group, asks the kernel for SIGTERM when
its parent dies (prctl PR_SET_PDEATHSIG; mpirun passes SIGTERM on to its ranks), and reads
end-of-file on its input when the parent goes away; Session.kill() ends the whole group
(SIGTERM, then SIGKILL after 3 s).
"""
import ctypes
import math
import os
import shutil
import signal
import subprocess
import time as _time

import numpy as np

from .._errors import NumericalError
from ._mapping import _bad, contact_coefficients

# Field groups: the tagged particles are dealt by atom id into four groups feeling
# +E, -E, +2E, -2E along x (no net force up to one particle).
FIELD_FACTORS = (1.0, -1.0, 2.0, -2.0)
# Atom types: 1 untagged grains, 2..5 the tagged particles' field groups.
TAG_TYPES = (2, 3, 4, 5)
NTYPES = 5

_PR_SET_PDEATHSIG = 1


def _die_with_parent(parent):
    """preexec_fn: SIGTERM to the child when the parent dies; exit at once if it already has."""
    def f():
        try:
            libc = ctypes.CDLL(None, use_errno=True)
            libc.prctl(_PR_SET_PDEATHSIG, signal.SIGTERM, 0, 0, 0)
        except (OSError, AttributeError):
            pass
        if os.getppid() != parent:
            os._exit(1)
    return f


def lammps_command(lmp, mpirun, nproc):
    """The command line of LAMMPS (without the input): lmp, or mpirun -np R lmp."""
    exe = shutil.which(lmp)
    if exe is None:
        raise _bad("lmp = %r: no such executable (the README's set-up installs the Debian "
                   "package lammps)" % lmp)
    tail = [exe, "-log", "log.lammps", "-screen", "none", "-nocite"]
    if nproc == 1:
        return tail
    mp = shutil.which(mpirun)
    if mp is None:
        raise _bad("mpirun = %r: no such executable (np = %d needs an MPI launcher)"
                   % (mpirun, nproc))
    cmd = [mp, "-np", str(nproc)]
    if os.geteuid() == 0:
        cmd.append("--allow-run-as-root")
    if nproc > (os.cpu_count() or 1):
        cmd.append("--oversubscribe")
    return cmd + tail


class Session:
    """One running LAMMPS process, driven through its standard input."""

    def __init__(self, workdir, lmp="lmp", mpirun="mpirun", nproc=1, script="in.md"):
        self.workdir = workdir
        cmd = lammps_command(lmp, mpirun, nproc)
        self.sync_path = os.path.join(workdir, "sync.txt")
        for name in ("sync.txt", "log.lammps"):
            if os.path.exists(os.path.join(workdir, name)):
                os.remove(os.path.join(workdir, name))
        self.script = open(os.path.join(workdir, script), "w")
        self.out = open(os.path.join(workdir, "lmp.out"), "w")
        env = dict(os.environ, OMP_NUM_THREADS="1")
        self.nsync = 0
        self.lmp = lmp
        try:
            self.p = subprocess.Popen(cmd, cwd=workdir, stdin=subprocess.PIPE, stdout=self.out,
                                      stderr=subprocess.STDOUT, env=env, text=True,
                                      start_new_session=True,
                                      preexec_fn=_die_with_parent(os.getpid()))
        except OSError as e:
            self.script.close()
            self.out.close()
            raise _bad("lmp = %r cannot be started: %s" % (lmp, e)) from None

    # -- commands ------------------------------------------------------------------------
    def send(self, lines):
        text = lines if isinstance(lines, str) else "\n".join(lines)
        text = text.rstrip("\n") + "\n"
        self.script.write(text)
        self.script.flush()
        try:
            self.p.stdin.write(text)
            self.p.stdin.flush()
        except (BrokenPipeError, OSError):
            self.fail()

    def sync(self, poll=0.01):
        """Wait until LAMMPS has executed everything sent so far.

        The marker file is polled every 10 ms: a stat is cheap beside a chunk (0.3-3 s),
        and a poll that grew to 0.2 s cost 0.1 s a chunk, 1.2 s of a 40 t_mf run's 4.5 s of
        overhead over the bare LAMMPS run (docs/md.md, "Cost, measured")."""
        self.nsync += 1
        marker = "SONINE_SYNC %d" % self.nsync
        self.send('print "%s" append sync.txt screen no universe no' % marker)
        size = -1
        while True:
            try:
                st = os.stat(self.sync_path)
                if st.st_size != size:
                    size = st.st_size
                    with open(self.sync_path) as fh:
                        if marker in fh.read().split("\n"):
                            return
            except FileNotFoundError:
                pass
            if self.p.poll() is not None:
                self.fail()
            _time.sleep(poll)

    def log(self):
        path = os.path.join(self.workdir, "log.lammps")
        if not os.path.exists(path):
            return ""
        with open(path, errors="replace") as fh:
            return fh.read()

    def fail(self):
        """Raise NumericalError with LAMMPS's message (the process is ended first)."""
        rc = self.p.poll()
        if rc is None:
            self.kill()
            rc = self.p.returncode
        self.out.flush()
        text = self.log()
        try:
            with open(os.path.join(self.workdir, "lmp.out"), errors="replace") as fh:
                text += fh.read()
        except OSError:
            pass
        lines = [l.strip() for l in text.splitlines() if "ERROR" in l]
        if lines:
            msg = lines[0]
        elif not self.log():
            msg = ("%s wrote no LAMMPS log: it is not LAMMPS, or it failed before reading "
                   "its input" % self.lmp)
        else:
            msg = "it stopped without an error message"
        self.close_files()
        raise NumericalError("LAMMPS failed (exit status %s): %s" % (rc, msg))

    def close(self, timeout=60.0):
        """End of input: LAMMPS finishes and exits; its log is returned."""
        try:
            self.p.stdin.close()
        except (BrokenPipeError, OSError):
            pass
        try:
            rc = self.p.wait(timeout)
        except subprocess.TimeoutExpired:
            self.kill()
            rc = self.p.returncode
        if rc != 0:
            self.fail()
        self.close_files()
        log = self.log()
        if "ERROR" in log:
            self.fail()
        return log

    def kill(self):
        """End the process group (lmp, or mpirun and its ranks)."""
        if self.p.poll() is None:
            for sig, wait in ((signal.SIGTERM, 3.0), (signal.SIGKILL, 10.0)):
                try:
                    os.killpg(self.p.pid, sig)
                except (ProcessLookupError, PermissionError):
                    break
                try:
                    self.p.wait(wait)
                    break
                except subprocess.TimeoutExpired:
                    continue
        try:
            os.killpg(self.p.pid, signal.SIGKILL)   # ranks that outlived mpirun
        except (ProcessLookupError, PermissionError):
            pass
        self.close_files()

    def close_files(self):
        for f in (self.script, self.out):
            try:
                f.close()
            except OSError:
                pass
        try:
            if self.p.stdin:
                self.p.stdin.close()
        except (BrokenPipeError, OSError):
            pass


def loop_times(log):
    """(seconds, procs, steps, atoms) of every 'Loop time' line of a LAMMPS log."""
    out = []
    for line in log.splitlines():
        if line.startswith("Loop time of"):
            w = line.split()
            out.append((float(w[3]), int(w[5]), int(w[8]), int(w[11])))
    return out


HEADER = ["units lj", "atom_style sphere", "atom_modify map array", "boundary p p p",
          "comm_modify vel yes"]


def pair_lines(types, coeff):
    """pair_coeff lines of the granular contact; coeff(i, j) -> (k, eta)."""
    out = ["pair_style granular"]
    for i in range(1, types + 1):
        for j in range(i, types + 1):
            k, eta = coeff(i, j)
            out.append("pair_coeff %d %d hooke %.17g %.17g tangential linear_nohistory 0.0 0.0 "
                       "damping velocity" % (i, j, k, eta))
    return out


def run_script(workdir, lines, lmp="lmp"):
    """Run one LAMMPS input to the end (orphan-safe); returns the log."""
    s = Session(workdir, lmp=lmp, script="in.script")
    try:
        s.send(lines)
        return s.close()
    except BaseException:
        s.kill()
        raise


def restitution_test(alphas, masses, t_c, steps_per_contact, beta_scale=1.0, phases=16,
                     lmp="lmp", workdir=None):
    """Head-on collisions of isolated pairs in LAMMPS with the contact law of the model.

    For each (alpha, (m_i, m_j)) a row of `phases` pairs of unit-diameter spheres meets at
    relative speed 1, each pair entering contact at a different fraction of a time step.
    beta_scale multiplies beta = -ln(alpha)/t_c (the damping), the oscillation frequency
    pi/t_c being kept.  Returns an array of shape (len(alphas), phases): the measured
    restitution -(g'.n)/(g.n) of every pair.  Momentum conservation is checked to 1e-12.
    """
    import tempfile
    dt = t_c / steps_per_contact
    rows = len(alphas)
    types = 2 * rows
    lines = list(HEADER) + [
        "region box block -4 4 %g %g %g %g" % (-2, 3.0 * phases + 2, -2, 3.0 * rows + 2),
        "create_box %d box" % types]
    vel = []
    for r, (alpha, (mi, mj)) in enumerate(zip(alphas, masses)):
        for p in range(phases):
            # each particle moves at its centre-of-mass speed; the gap closes at speed 1
            gap = 0.05 + (p + 0.5) / phases * dt
            lines.append("create_atoms %d single %.17g %.17g %.17g" % (2 * r + 1, -0.5 - gap / 2,
                                                                       3.0 * p, 3.0 * r))
            lines.append("create_atoms %d single %.17g %.17g %.17g" % (2 * r + 2, 0.5 + gap / 2,
                                                                       3.0 * p, 3.0 * r))
            vel.append((mj / (mi + mj), -mi / (mi + mj)))
    for r, (alpha, (mi, mj)) in enumerate(zip(alphas, masses)):
        for t, m in ((2 * r + 1, mi), (2 * r + 2, mj)):
            lines.append("set type %d diameter 1.0\nset type %d density %.17g" % (
                t, t, 6 * m / math.pi))
    lines.append("velocity all set 0 0 0")
    ids = 0
    for va, vb in vel:
        lines.append("set atom %d vx %.17g\nset atom %d vx %.17g" % (ids + 1, va, ids + 2, vb))
        ids += 2

    def coeff(i, j):
        ri, rj = (i - 1) // 2, (j - 1) // 2
        if ri != rj or i == j:      # only the two types of one row ever meet
            return contact_coefficients(0.5, 1.0, t_c)
        alpha, (mi, mj) = alphas[ri], masses[ri]
        m_eff = mi * mj / (mi + mj)
        beta = -math.log(alpha) / t_c * beta_scale
        return m_eff * ((math.pi / t_c) ** 2 + beta ** 2), 2 * m_eff * beta
    lines += pair_lines(types, coeff)
    lines.append("neighbor 0.3 bin\nneigh_modify delay 0 every 1 check yes")
    lines.append("fix 1 all nve\ntimestep %.17g" % dt)
    lines.append("run %d" % int(math.ceil((0.1 + 3 * t_c) / dt)))
    lines.append("write_dump all custom final.txt id vx modify sort id format float %.17g")
    own = workdir is None
    wd = tempfile.mkdtemp(prefix="sonine-md-") if own else workdir
    try:
        run_script(wd, lines, lmp=lmp)
        try:
            data = np.loadtxt(os.path.join(wd, "final.txt"), skiprows=9, ndmin=2)
        except (OSError, ValueError):
            raise NumericalError("restitution test: LAMMPS wrote no final velocities") from None
    finally:
        if own:
            shutil.rmtree(wd, ignore_errors=True)
    if data.shape != (2 * rows * phases, 2):
        raise NumericalError("restitution test: LAMMPS wrote %d velocities, expected %d"
                             % (len(data), 2 * rows * phases))
    v = data[np.argsort(data[:, 0]), 1].reshape(rows, phases, 2)
    m = np.array([masses[r] for r in range(rows)], dtype=float)
    p_before = np.array([[mi * va + mj * vb for va, vb in vel[r * phases:(r + 1) * phases]]
                         for r, (mi, mj) in enumerate(m)])
    p_after = m[:, None, 0] * v[:, :, 0] + m[:, None, 1] * v[:, :, 1]
    if np.max(np.abs(p_after - p_before)) > 1e-12:
        raise NumericalError("restitution test: momentum not conserved")
    return v[:, :, 1] - v[:, :, 0]   # relative velocity after / before (before: -1)


def calibrate_damping(alphas, masses, t_c, steps_per_contact, phases=16, lmp="lmp",
                      iterations=2):
    """beta scale factors that make the phase-averaged restitution of the discrete dynamics
    equal to each alpha (secant steps on ln alpha, starting from the exact continuous
    value).  alpha = 1 needs none (scale 1)."""
    scales = np.ones(len(alphas))
    todo = [i for i, a in enumerate(alphas) if a < 1.0]
    if not todo:
        return scales
    sel = [alphas[i] for i in todo]
    mas = [masses[i] for i in todo]
    s = np.ones(len(todo))
    for _ in range(iterations):
        e = np.array([restitution_test([a], [mm], t_c, steps_per_contact, beta_scale=si,
                                       phases=phases, lmp=lmp)[0].mean()
                      for a, mm, si in zip(sel, mas, s)])
        s = s * np.log(sel) / np.log(e)
    scales[todo] = s
    return scales


# ------------------------------------------------------------------------------------------
# The suspension
# ------------------------------------------------------------------------------------------

def _fcc_sites(count, box, rng):
    """`count` random distinct sites of the smallest fcc lattice with >= count sites."""
    k = int(math.ceil((count / 4.0) ** (1.0 / 3.0)))
    a = box / k
    base = np.array([[0, 0, 0], [0.5, 0.5, 0], [0.5, 0, 0.5], [0, 0.5, 0.5]])
    g = np.array([[i, j, l] for i in range(k) for j in range(k) for l in range(k)], float)
    sites = ((g[:, None, :] + base[None, :, :]).reshape(-1, 3) + 0.25) * a
    return sites[rng.choice(len(sites), size=count, replace=False)], a / math.sqrt(2.0)


def write_data(workdir, m, o, pl):
    """data.md: positions (random or fcc sites), types, diameters and densities.

    Atom ids 1..n_tag are the tagged particles (the intruders, or the tagged grains when the
    intruders are mechanically equal), dealt into the field groups 2..5 by id; the rest are
    grains (type 1).  Velocities are created later (after the push-off)."""
    rng = np.random.default_rng(o["seed"])
    N, box = pl["N"], pl["box"]
    if o["start"] == "lattice":
        pos, nn = _fcc_sites(N, box, rng)
        if nn <= max(1.0, (1.0 + m["sigma0"]) / 2):
            raise _bad("start = 'lattice': phi = %g is too dense for the fcc start (nearest "
                       "sites %.3g sigma apart); use start = 'random'" % (m["phi"], nn))
    else:
        pos = rng.uniform(0.0, box, size=(N, 3))
    n_tag = pl["n_tag"]
    types = np.ones(N, int)
    types[:n_tag] = 2 + np.arange(n_tag) % 4
    tagged_is_intruder = not pl["eq"]
    mass = np.ones(N)
    diam = np.ones(N)
    if tagged_is_intruder:
        mass[:n_tag] = m["m0"]
        diam[:n_tag] = m["sigma0"]
    with open(os.path.join(workdir, "data.md"), "w") as fh:
        fh.write("sonine-md start\n\n%d atoms\n%d atom types\n\n" % (N, NTYPES))
        for ax in "xyz":
            fh.write("0 %.17g %slo %shi\n" % (box, ax, ax))
        fh.write("\nAtoms # sphere\n\n")
        rho = mass / (math.pi / 6.0 * diam ** 3)
        for i in range(N):
            fh.write("%d %d %.17g %.17g %.17g %.17g %.17g\n" % (
                i + 1, types[i], diam[i], rho[i], *pos[i]))


def _is_grain(pl, t):
    return pl["eq"] or t == 1


def setup_lines(m, o, pl, scales):
    """Read the start, push overlaps apart (random start), create velocities at T_b, the
    contacts, the baths and the computes every phase samples."""
    t_c = pl["t_c"]
    L = list(HEADER) + ["read_data data.md"]
    sig = lambda t: 1.0 if _is_grain(pl, t) else m["sigma0"]  # noqa: E731
    if o["start"] == "random":
        # soft push-off: E = A (1 + cos(pi r/r_c)), r_c the contact distance, A ramped to 100
        # with displacements limited to 0.02 sigma per step and a viscous drag; at phi <= 0.5
        # this removes every overlap (checked below by the contact count)
        L.append("pair_style soft 1.0")
        for i in range(1, NTYPES + 1):
            for j in range(i, NTYPES + 1):
                L.append("pair_coeff %d %d 0.0 %.17g" % (i, j, 0.5 * (sig(i) + sig(j))))
        L += ["variable A_push equal ramp(0,100)",
              "fix push_a all adapt 1 pair soft a * * v_A_push",
              "fix push_l all nve/limit 0.02", "fix push_v all viscous 2.0",
              "timestep 0.005", "thermo 1000", "run 3000",
              "unfix push_a", "unfix push_l", "unfix push_v"]
        L += ["variable A_push delete"]
    L.append("velocity all create %.17g %d dist gaussian mom yes rot no" % (
        m["Tb"], o["seed"] * 2 + 7))
    L.append("velocity all scale %.17g" % m["Tb"])

    def coeff(i, j):
        gi, gj = _is_grain(pl, i), _is_grain(pl, j)
        mi = 1.0 if gi else m["m0"]
        mj = 1.0 if gj else m["m0"]
        a, s = (m["alpha"], scales[0]) if gi and gj else (m["alpha0"], scales[1])
        m_eff = mi * mj / (mi + mj)
        beta = -math.log(a) / t_c * s
        return m_eff * ((math.pi / t_c) ** 2 + beta ** 2), 2.0 * m_eff * beta
    L += pair_lines(NTYPES, coeff)
    L += ["neighbor %.6g bin" % o["skin"], "neigh_modify delay 0 every 1 check yes",
          "timestep %.17g" % pl["dt"],
          "group tagged id 1:%d" % pl["n_tag"],
          "group vacf id 1:%d" % pl["n_vacf"]]
    for g, t in enumerate(TAG_TYPES):
        L.append("group f%d type %d" % (g, t))
    if pl["eq"]:
        if m["gamma"] > 0:
            L.append("fix bath_g all langevin %.17g %.17g %.17g %d" % (
                m["Tb"], m["Tb"], 1.0 / m["gamma"], o["seed"] * 2 + 11))
    else:
        L.append("group grains type 1")
        if m["gamma"] > 0:
            L.append("fix bath_g grains langevin %.17g %.17g %.17g %d" % (
                m["Tb"], m["Tb"], 1.0 / m["gamma"], o["seed"] * 2 + 11))
        if m["gamma0"] > 0:
            L.append("fix bath_i tagged langevin %.17g %.17g %.17g %d" % (
                m["Tb"], m["Tb"], 1.0 / m["gamma0"], o["seed"] * 2 + 12))
    L.append("fix move all nve")
    # per-type moments <vx>, <vy>, <vz>, <v^2>, <v^4>; the virial part of the pressure (the
    # contact forces; the baths and the field are external forces, not in the virial); the
    # number of contacts (pairs closer than their contact distance), of all atoms and of the
    # tagged ones
    L += ["variable v2 atom vx*vx+vy*vy+vz*vz", "variable v4 atom v_v2*v_v2"]
    for t in range(1, NTYPES + 1):
        L.append("group t%d type %d" % (t, t))
        L.append("compute m%d t%d reduce ave vx vy vz v_v2 v_v4" % (t, t))
    L += ["compute pvir all pressure NULL virial", "compute cn all contact/atom",
          "compute ncall all reduce sum c_cn", "compute nctag tagged reduce sum c_cn",
          "thermo_style custom step temp press c_ncall", "thermo %d" % max(1, pl["chunk"])]
    return L


# columns every phase records: step, 5 per type, virial pressure, contacts (all, tagged)
BASE_COLUMNS = " ".join("c_m%d[*]" % t for t in range(1, NTYPES + 1)) + " c_pvir c_ncall c_nctag"
NBASE = 1 + 5 * NTYPES + 3


def sample_fix(name, pl, path, extra=""):
    n = pl["n_sample"]
    return "fix %s all ave/time %d 1 %d %s %s file %s" % (name, n, n, BASE_COLUMNS, extra, path)


def hash_sign(j, K, step0):
    """LAMMPS atom-style formula of the sign (+-1) of the kick of atom `id` with index
    k = floor((step - step0)/K) - j: a fixed integer hash of (id, k), exact in doubles (every
    intermediate is an integer below 2^53).  kick_signs() is the same in numpy."""
    k = "(floor((step-%d)/%d)-%d)" % (step0, K, j)
    x1 = "((id*40503+%s*9973+1000000007)%%65521)" % k
    x2 = "((%s^2+12345)%%65521)" % x1
    x3 = "((%s^2+id)%%65521)" % x2
    return "2*(%s<32760)-1" % x3


def kick_signs(ids, k):
    """numpy twin of hash_sign for atom ids and kick indices k (broadcast)."""
    ids = np.asarray(ids, np.int64)
    k = np.asarray(k, np.int64)
    x1 = np.mod(ids * 40503 + k * 9973 + 1000000007, 65521)
    x2 = np.mod(x1 * x1 + 12345, 65521)
    x3 = np.mod(x2 * x2 + ids, 65521)
    return np.where(x3 < 32760, 1, -1)
