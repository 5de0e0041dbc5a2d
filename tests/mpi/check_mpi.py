"""Checks of the tools over MPI ranks: check_mpi.py MPIEXEC CASE BINARY...

Every case compares the output of R ranks (mpirun -np R, R = 1, 2, 3; 3 is oversubscribed on
a 2-core machine) with one process started without a launcher, byte for byte: the
independent route is the serial program, which never initialises MPI."""
import os
import subprocess
import sys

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
        cmd = [MPIEXEC, "--oversubscribe", "-np", str(ranks)] + cmd
    p = subprocess.run(cmd, env=ENV, capture_output=True, timeout=timeout)
    return p.returncode, p.stdout, p.stderr.decode(errors="replace")


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def same_as_serial(args, ranks=(1, 2, 3), expect_rc=0):
    """Outputs under each R equal the serial output; returns the serial stderr and R's."""
    rc0, out0, err0 = run(args)
    if rc0 != expect_rc:
        fail(f"serial {args}: exit {rc0}, expected {expect_rc}\n{err0}")
    if not out0:
        fail(f"serial {args}: no output")
    errs = {}
    for r in ranks:
        rc, out, err = run(args, r)
        if rc != expect_rc:
            fail(f"-np {r} {args}: exit {rc}, expected {expect_rc}\n{err}")
        if out != out0:
            fail(f"-np {r} {args}: output differs from one process\n--- serial\n"
                 f"{out0.decode()[:2000]}\n--- np {r}\n{out.decode()[:2000]}")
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
        done = int(text.split()[3])
        # rank 0 heard of the last rank's SIGINT long before its 100000 steps were over
        if done >= 100000:
            fail(f"stop np {r}: rank 0 ran all its steps ({text!r})")
        print(f"np {r}: {text.strip()}")


globals()["case_" + CASE]()
print("1 passed, 0 failed")
