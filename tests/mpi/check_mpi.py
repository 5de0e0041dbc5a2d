"""Checks of the tools over MPI ranks: check_mpi.py MPIEXEC CASE BINARY...

Every case compares the output of R ranks (mpirun -np R, R = 1, 2, 3; 3 is oversubscribed on
a 2-core machine) with one process started without a launcher, byte for byte: the
independent route is the serial program, which never initialises MPI."""
import json
import os
import re
import signal
import subprocess
import sys
import tempfile
import time

MPIEXEC = sys.argv[1]
CASE = sys.argv[2]
BINS = sys.argv[3:]

ENV = dict(os.environ)
ENV.update({
    # Open MPI refuses to run as root without these (CI runs as root)
    "OMPI_ALLOW_RUN_AS_ROOT": "1",
    "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM": "1",
    # shared memory and loopback only; no warnings about missing fast interconnects
    "OMPI_MCA_btl": "self,vader,tcp",
    "OMPI_MCA_btl_tcp_if_include": "lo",
    "OMPI_MCA_oob_tcp_if_include": "lo",
    "OMPI_MCA_btl_base_warn_component_unused": "0",
    "OMPI_MCA_rmaps_base_oversubscribe": "1",
    "PMIX_MCA_gds": "hash",
})


def run(cmd, ranks=None, timeout=150):
    if ranks is not None:
        cmd = [MPIEXEC, "--quiet", "--oversubscribe", "-np", str(ranks)] + cmd
    p = subprocess.run(cmd, env=ENV, capture_output=True, timeout=timeout)
    return p.returncode, p.stdout, p.stderr.decode(errors="replace")


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def same_as_serial(args, ranks=(1, 2, 3), expect_rc=0, same_stderr=False):
    """Outputs under each R equal the serial output (and stderr too when same_stderr);
    returns the serial stderr and R's."""
    rc0, out0, err0 = run(args)
    if rc0 != expect_rc:
        fail(f"serial {args}: exit {rc0}, expected {expect_rc}\n{err0}")
    if not out0 and not err0:
        fail(f"serial {args}: no output")
    errs = {}
    for r in ranks:
        rc, out, err = run(args, r)
        if rc != expect_rc:
            fail(f"-np {r} {args}: exit {rc}, expected {expect_rc}\n{err}")
        if out != out0:
            fail(f"-np {r} {args}: output differs from one process\n--- serial\n"
                 f"{out0.decode()[:2000]}\n--- np {r}\n{out.decode()[:2000]}")
        if same_stderr and err != err0:
            fail(f"-np {r} {args}: stderr differs from one process\n--- serial\n{err0}\n"
                 f"--- np {r}\n{err}")
        errs[r] = err
        print(f"np {r}: {len(out)} bytes identical to one process")
    return err0, errs


def case_selftest_serial():
    rc, out, _ = run([BINS[0], "info"])
    if rc != 0 or out != b"mpi 1 size 1\n":
        fail(f"without a launcher: {out!r} (exit {rc})")
    rc, out, _ = run([BINS[0], "info"], 3)
    if rc != 0 or out != b"mpi 1 size 3\n":
        fail(f"under -np 3: {out!r} (exit {rc}): only rank 0 may print, once")


def case_selftest_sweep():
    n = 40
    err0, errs = same_as_serial([BINS[0], "sweep", str(n)])
    lines = run([BINS[0], "sweep", str(n)])[1].decode().splitlines()
    if [ln.split(":")[0] for ln in lines] != [f"point {k}" for k in range(n)]:
        fail("serial points out of order")
    # dynamic scheduling really spread the points: every rank computed some
    for r, err in errs.items():
        if f"ranks computing: {r} of {r}" not in err:
            fail(f"-np {r}: not every rank computed points: {err}")
    # a point asking to stop: a prefix of the points, exit 1, on any R
    for r in (None, 2, 3):
        rc, out, err = run([BINS[0], "sweepstop", str(n)], r)
        got = out.decode().splitlines()
        if rc != 1 or got != lines[:len(got)] or len(got) > 5:
            fail(f"sweepstop np {r}: exit {rc}, {len(got)} lines")


def case_selftest_share():
    for k in (1, 2, 7, 30):
        same_as_serial([BINS[0], "share", str(k)])


def case_selftest_stop():
    for r in (None, 2, 3):
        rc, out, err = run([BINS[0], "stop"], r)
        text = out.decode()
        if rc != 1 or not text.startswith("stopped 1 after "):
            fail(f"stop np {r}: exit {rc}: {text!r} {err}")
        # every rank heard of the last rank's SIGINT (none ran into its 60 s limit)
        if not text.rstrip().endswith("timed out 0"):
            fail(f"stop np {r}: a rank never saw the stop ({text!r})")
        print(f"np {r}: {text.strip()}")


def case_converge_sweep():
    """sonine-converge sweeps: the same bytes on stdout and stderr and the same exit status as
    one process, in every format, with a failing point (γ* = 0 at α < 1), the sampled
    estimator and the reference table."""
    conv = BINS[0]
    sweeps = [
        (["--phi", "0.1:0.5:0.1", "--alpha", "0.3,0.9", "--order", "6"], 0),
        (["--alpha", "0.5", "--gamma-star", "0.4,0,0.3"], 1),
        (["--reference", "paper", "--order", "3", "--phi", "0.1,0.2,0.3", "--alpha", "0.3,0.6"], 0),
    ]
    for args, rc in sweeps:
        for fmt in ("text", "csv", "json"):
            same_as_serial([conv, "--format", fmt] + args, expect_rc=rc, same_stderr=True)
    same_as_serial([conv, "--format", "json", "--estimator", "mc", "--samples", "1000",
                    "--phi", "0.1:0.3:0.1", "--order", "3"], same_stderr=True)
    # the spectra's CSV (one row per point and frequency), with a failing point and a
    # refused frequency
    same_as_serial([conv, "--format", "csv", "--omega", "0,3,1e200", "--alpha", "0.5",
                    "--gamma-star", "0.4,0,0.3", "--order", "3"], expect_rc=1, same_stderr=True)
    # one point (the single-point report) and a usage error behave as in one process
    same_as_serial([conv, "--order", "4"], ranks=(2,), same_stderr=True)
    same_as_serial([conv, "--order", "0"], ranks=(2,), expect_rc=2, same_stderr=True)


def mask_wall(text):
    """The wall time is the one thing that may differ between two runs of one process."""
    text = re.sub(rb'"wall_s": [^,}]*', b'"wall_s": X', text)
    lines = text.split(b"\n")
    if b"perf.wall_s" in lines[0].split(b","):  # CSV: blank that column
        i = lines[0].split(b",").index(b"perf.wall_s")
        for j in range(1, len(lines)):
            cells = lines[j].split(b",")
            if len(cells) > i:
                cells[i] = b"X"
            lines[j] = b",".join(cells)
        text = b"\n".join(lines)
    return re.sub(rb'(?m)(times \(\d+ while measuring\)); [0-9.e+-]+ s$', rb'\1; X s', text)


def case_dsmc_replicas():
    """mpirun -np R sonine-dsmc --replicas K: the output of one process (the wall time aside)
    for R = 1, 2, 3 and 1 or 2 threads per rank, in every format, with the histogram and
    series files; K = 5 does not divide evenly over 2 or 3 ranks."""
    dsmc = BINS[0]
    base = [dsmc, "--grains", "2000", "--intruders", "1500", "--time", "24", "--warmup", "3",
            "--replicas", "5", "--seed", "9"]
    with tempfile.TemporaryDirectory() as tmp:
        def files(tag):
            return ["--histograms", os.path.join(tmp, f"h{tag}.csv"),
                    "--series", os.path.join(tmp, f"s{tag}.csv")]
        rc0, out0, err0 = run(base + ["--format", "json"] + files("serial"))
        if rc0 != 0:
            fail(f"serial dsmc: exit {rc0}\n{err0}")
        ref = {n: open(os.path.join(tmp, f"{n}serial.csv"), "rb").read() for n in "hs"}
        for r in (1, 2, 3):
            for threads in ("1", "2"):
                tag = f"{r}{threads}"
                rc, out, err = run(base + ["--format", "json", "--threads", threads] + files(tag), r)
                if rc != 0 or mask_wall(out) != mask_wall(out0):
                    fail(f"-np {r} --threads {threads}: exit {rc}, output differs\n{err}")
                for n in "hs":
                    if open(os.path.join(tmp, f"{n}{tag}.csv"), "rb").read() != ref[n]:
                        fail(f"-np {r} --threads {threads}: {n} file differs")
                print(f"np {r} threads {threads}: {len(out)} bytes identical to one process")
        for fmt in ("text", "csv"):
            rc0, out0, _ = run(base + ["--format", fmt])
            rc, out, err = run(base + ["--format", fmt], 3)
            if rc != rc0 or mask_wall(out) != mask_wall(out0):
                fail(f"-np 3 --format {fmt}: differs from one process\n{out0}\n{out}\n{err}")


def cpu_seconds(pid):
    """User + system CPU time of a process (0 once it has gone)."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            fields = f.read().rsplit(")", 1)[1].split()
        return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")
    except (OSError, IndexError, ValueError):
        return 0.0


def catches(pid, signals):
    """Whether process pid has handlers installed for every signal in signals (the SigCgt
    mask of /proc/PID/status; False once it has gone)."""
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                if line.startswith("SigCgt:"):
                    mask = int(line.split()[1], 16)
                    return all(mask >> (s - 1) & 1 for s in signals)
    except (OSError, ValueError):
        pass
    return False


def children(pid):
    """Process ids whose parent is pid (the ranks that mpirun started)."""
    kids = []
    for d in os.listdir("/proc"):
        if d.isdigit():
            try:
                with open(f"/proc/{d}/stat") as f:
                    fields = f.read().rsplit(")", 1)[1].split()
                if int(fields[1]) == pid:
                    kids.append(int(d))
            except (OSError, IndexError, ValueError):
                pass
    return sorted(kids)


def case_dsmc_interrupt():
    """SIGINT on one rank (the last one started) or on mpirun (which passes SIGTERM on to the
    ranks) stops every rank; rank 0 prints what was measured, marked interrupted, exit 1, as
    one process does on Ctrl-C."""
    dsmc = BINS[0]
    args = [dsmc, "--grains", "2000", "--intruders", "1500", "--time", "100000", "--warmup",
            "1", "--replicas", "3", "--format", "json"]
    for target in ("rank", "mpirun"):
        cmd = [MPIEXEC, "--quiet", "--oversubscribe", "-np", "3"] + args
        env = dict(ENV)
        if target == "mpirun":
            # On SIGINT, Open MPI's mpirun sends SIGTERM to the ranks and SIGKILL
            # odls_base_sigkill_timeout seconds later (default 1): on a loaded machine the
            # ranks' reduction and rank 0's printing can take longer, and were killed with
            # nothing printed (exit 1, empty stderr: the failure seen under ctest -j2 at load
            # 7).  mpirun waits the whole timeout twice even when the ranks are done (60 s:
            # 117 s measured), so the ranks get 10 s, not more; docs/mpi.md tells users.
            env["OMPI_MCA_odls_base_sigkill_timeout"] = "10"
        p = subprocess.Popen(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        kids = []
        t0 = time.time()
        while len(kids) < 3 and time.time() - t0 < 30:
            time.sleep(0.2)
            kids = children(p.pid)
        # Every rank must be in its measurement before the signal.  Two observations from
        # outside, neither a fixed sleep: (1) each rank has installed its SIGINT and SIGTERM
        # handlers (tool_mpi_catch_signals, before the workspace and the run; until then a
        # signal would kill it), seen in /proc/PID/status; (2) from that moment each rank has
        # used 1 s of CPU, while what remains before the measurement (allocating 2000
        # grains, a warm-up of one mean free time) takes a few milliseconds.  CPU time
        # spent in MPI start-up (which may spin while other ranks start) does not count, so
        # a loaded machine only makes the wait longer; 300 s of wall time is the hang guard.
        t0 = time.time()
        ready = {}
        while time.time() - t0 < 300:
            for k in kids:
                if k not in ready and catches(k, (signal.SIGINT, signal.SIGTERM)):
                    ready[k] = cpu_seconds(k)
            if len(ready) == len(kids) and all(cpu_seconds(k) - c0 >= 1.0
                                                for k, c0 in ready.items()):
                break
            time.sleep(0.1)
        else:
            p.kill()
            fail(f"SIGINT to {target}: the ranks did not reach their measurement in 300 s")
        os.kill(kids[-1] if target == "rank" else p.pid, signal.SIGINT)
        try:
            out, err = p.communicate(timeout=60)
        except subprocess.TimeoutExpired:
            p.kill()
            fail(f"SIGINT to {target}: the ranks did not stop")
        err = err.decode(errors="replace")
        if p.returncode != 1 or "interrupted; printing what was measured" not in err:
            fail(f"SIGINT to {target}: exit {p.returncode}\n{err}")
        row = json.loads(out)[0]
        if row["interrupted"] != 1 or not row["T_star"]["value"] > 0:
            fail(f"SIGINT to {target}: {row}")
        print(f"SIGINT to {target}: exit 1, interrupted, T* = {row['T_star']['value']:.4f} "
              f"measured over all ranks")


def case_mismatched_args():
    """Ranks started with different command lines (mpirun -np 1 A : -np 1 B, an MPMD launch):
    before any work every rank compares its arguments with rank 0's, and all exit 2 with one
    message naming both command lines; nothing on stdout, never a hang.  Seeded mutations of
    one rank's arguments (of a middle rank with 3): a changed value, an added or dropped
    option, a bad value, another --format, another program.  On main: exit 0 with rank 0's
    label on mixed numbers (alpha = 0.5 printed, T* of 0.5 and 0.9 mixed), "out of memory
    gathering the replicas", a hang > 60 s for a bad value on one rank, mixed phi in a
    converge sweep, JSON printed for --format csv."""
    import random
    rng = random.Random(20261222)
    conv, dsmc = BINS
    bases = {
        conv: ["--alpha", "0.3:0.9:0.1", "--order", "3", "--format", "csv"],
        dsmc: ["--grains", "500", "--intruders", "300", "--time", "6", "--dt", "0.05",
               "--format", "json"],
    }
    mutations = [
        lambda a, prog: a + ["--alpha", "0.9"] if prog == dsmc else a + ["--phi", "0.3"],
        lambda a, prog: a[:-2],                                    # drop --format
        lambda a, prog: a[:-1] + ["json" if a[-1] == "csv" else "csv"],
        lambda a, prog: a + ["--alpha", "1.9"],                    # bad only on this rank
        lambda a, prog: [x if x != a[1] else a[1] + "0" for x in a],  # a changed value
        lambda a, prog: a + ["--intruders", "600"] if prog == dsmc else a + ["--order", "4"],
    ]
    # each refused launch costs ~1.5 s (mpirun's handling of a non-zero exit): four seeded
    # mutations, one of them with three ranks, and another program
    launches = []
    for i, mut in enumerate(rng.sample(mutations, 4)):
        prog = rng.choice((conv, dsmc))
        base = bases[prog]
        launches.append((prog, base, prog, mut(list(base), prog), 3 if i == 0 else 2))
    launches.append((conv, bases[conv], dsmc, bases[dsmc], 2))    # another program
    for prog, base, prog2, other, ranks in launches:
        if ranks == 2:
            cmd = [MPIEXEC, "--quiet", "--oversubscribe", "-np", "1", prog] + base + \
                [":", "-np", "1", prog2] + other
        else:
            cmd = [MPIEXEC, "--quiet", "--oversubscribe", "-np", "1", prog] + base + \
                [":", "-np", "1", prog2] + other + [":", "-np", "1", prog] + base
        try:
            p = subprocess.run(cmd, env=ENV, capture_output=True, timeout=60)
        except subprocess.TimeoutExpired:
            fail(f"{cmd}: a hang (60 s)")
        err = p.stderr.decode(errors="replace")
        lines = [ln for ln in err.splitlines() if ln.strip()]
        if p.returncode != 2 or p.stdout or len(lines) != 1 or \
                "different arguments" not in lines[0] or "rank 1:" not in lines[0]:
            fail(f"{cmd}: exit {p.returncode}, stdout {p.stdout[:200]!r}\n{err}")
    # (the same arguments everywhere still run: mpi_converge_sweep, mpi_dsmc_replicas)
    print(f"{len(launches)} mismatched launches refused with exit 2 on every rank")


def case_converge_interrupt():
    """SIGINT on a rank of an MPI sweep (rank 0, which hands out the points, or the last
    worker) stops every rank after its point in progress; rank 0 prints the points done in
    order (a valid JSON list of k points, the same as the first k points of one process) and
    says "interrupted after k of n points", exit 1, as one process does on Ctrl-C (before:
    exit 1 or 130 with no output).  The signal waits until every rank has installed its
    handler (SigCgt) and then 0.5 s."""
    conv = BINS[0]
    args = [conv, "--alpha", "0.1:1:0.002", "--order", "12", "--format", "json"]
    for target in ("rank0", "last"):
        cmd = [MPIEXEC, "--quiet", "--oversubscribe", "-np", "2"] + args
        p = subprocess.Popen(cmd, env=ENV, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        t0 = time.time()
        kids = []
        while time.time() - t0 < 60:
            kids = sorted(children(p.pid))
            if len(kids) == 2 and all(catches(k, (signal.SIGINT, signal.SIGTERM)) for k in kids):
                break
            time.sleep(0.05)
        else:
            p.kill()
            fail(f"SIGINT to {target}: the ranks did not install their handlers in 60 s")
        time.sleep(0.5)
        os.kill(kids[0] if target == "rank0" else kids[-1], signal.SIGINT)
        try:
            out, err = p.communicate(timeout=120)
        except subprocess.TimeoutExpired:
            p.kill()
            fail(f"SIGINT to {target}: the ranks did not stop")
        err = err.decode(errors="replace")
        m = re.search(r"interrupted after (\d+) of 451 points; printing those", err)
        if p.returncode != 1 or not m:
            fail(f"SIGINT to {target}: exit {p.returncode}\n{err}")
        got = json.loads(out)
        k = int(m.group(1))
        if len(got) != k or k >= 451:
            fail(f"SIGINT to {target}: {len(got)} points printed, stderr says {k}")
        ref = subprocess.run([conv, "--alpha", f"0.1:{0.1 + 0.002 * (k - 1):.3f}:0.002",
                              "--order", "12", "--format", "json"], capture_output=True,
                             text=True, timeout=300)
        if k and json.loads(ref.stdout) != got:
            fail(f"SIGINT to {target}: the {k} points differ from one process's")
        print(f"SIGINT to {target}: exit 1, {k} of 451 points printed, as one process's")


globals()["case_" + CASE]()
print("1 passed, 0 failed")
