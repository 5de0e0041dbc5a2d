#!/usr/bin/env python3
"""Scaling of sonine-dsmc over MPI ranks (opt-in study; its CSV is committed beside it).

  sonine-bench-mpi.py BUILD_DIR [--grains N] [--intruders N0] [--time T] [--repeat n]
                      [--csv FILE] [phys options of sonine-dsmc, e.g. --phi 0.5 ...]

Strong scaling: one fixed job (K = 4 replicas, one thread per rank) on R = 1 and 2 ranks;
efficiency = t(1) / (R t(R)).  Weak scaling: 2 replicas per rank (K = 2R); the cost per
replica is R t(R) / (K T) core-seconds per mean free time.  Medians of --repeat runs.  The
statistical scaling σ(ε0) ∝ (K T)^(-1/2) is measured from the same runs (K = 2, 4 at T) and
one at (K = 2, 2T); the fitted exponent is printed.  Every run checks that the output of R
ranks is the serial one (the wall time aside)."""
import argparse
import csv
import json
import math
import os
import re
import statistics
import subprocess
import sys

ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
           OMPI_MCA_btl="self,vader,tcp", OMPI_MCA_btl_tcp_if_include="lo",
           OMPI_MCA_oob_tcp_if_include="lo", OMPI_MCA_rmaps_base_oversubscribe="1")


def run(tool, args, ranks):
    cmd = ([tool] if ranks is None else
           ["mpirun", "--quiet", "--oversubscribe", "--bind-to", "none", "-np", str(ranks), tool])
    p = subprocess.run(cmd + args + ["--format", "json"], env=ENV, capture_output=True)
    if p.returncode not in (0, 1):
        sys.exit("run failed: %s\n%s" % (" ".join(cmd + args), p.stderr.decode()))
    row = json.loads(p.stdout)[0]
    return row, re.sub(rb'"wall_s": [^,}]*', b"", p.stdout)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build")
    ap.add_argument("--grains", default="20000")
    ap.add_argument("--intruders", default="6000")
    ap.add_argument("--time", type=float, default=100.0)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--csv", default=None)
    a, phys = ap.parse_known_args()
    tool = os.path.join(a.build, "tools", "sonine-dsmc")
    base = ["--grains", a.grains, "--intruders", a.intruders, "--threads", "1",
            "--seed", "3"] + phys
    rows = []

    def measure(K, T, R):
        args = base + ["--replicas", str(K), "--time", "%g" % T]
        walls, sig, ref = [], None, None
        for _ in range(a.repeat):
            row, masked = run(tool, args, R)
            walls.append(row["perf"]["wall_s"])
            sig = row["eps0"]["stderr"]
            if ref is None:
                ref = run(tool, args, None)[1] if R else masked
            if masked != ref:
                sys.exit("R = %d ranks: the output differs from one process" % R)
        t = statistics.median(walls)
        rows.append(dict(kind="", replicas=K, time=T, ranks=R or 1, wall_median_s=t,
                         cost_core_s_per_replica_mft=(R or 1) * t / (K * T), sigma_eps0=sig,
                         eps0=row["eps0"]["value"]))
        return rows[-1]

    s1 = measure(4, a.time, 1)
    s1["kind"] = "strong"
    s2 = measure(4, a.time, 2)
    s2["kind"] = "strong"
    w1 = measure(2, a.time, 1)
    w1["kind"] = "weak"
    w2 = s2.copy()
    w2["kind"] = "weak"
    rows.append(w2)
    lt = measure(2, 2 * a.time, 1)
    lt["kind"] = "sigma"
    eff = s1["wall_median_s"] / (2 * s2["wall_median_s"])
    pts = [(w1["replicas"] * w1["time"], w1["sigma_eps0"]), (s1["replicas"] * s1["time"],
           s1["sigma_eps0"]), (lt["replicas"] * lt["time"], lt["sigma_eps0"])]
    xs = [math.log(x) for x, _ in pts]
    ys = [math.log(y) for _, y in pts]
    mx, my = statistics.mean(xs), statistics.mean(ys)
    slope = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)
    csig = statistics.mean(y * math.sqrt(x) for x, y in pts)
    print("strong scaling, K = 4, T = %g: t(1) = %.2f s, t(2) = %.2f s, speed-up %.2f, "
          "efficiency %.2f" % (a.time, s1["wall_median_s"], s2["wall_median_s"],
                               s1["wall_median_s"] / s2["wall_median_s"], eff))
    print("weak scaling, 2 replicas per rank: cost per replica-mft %.4g core-s (R = 1), "
          "%.4g core-s (R = 2)" % (w1["cost_core_s_per_replica_mft"],
                                    w2["cost_core_s_per_replica_mft"]))
    print("sigma(eps0) ~ (K T)^%.3f (expected -0.5); sigma * sqrt(K T) = %.4g"
          % (slope, csig))
    if a.csv:
        with open(a.csv, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0]))
            w.writeheader()
            w.writerows(rows)
            f.write("# strong efficiency %.4f; sigma exponent %.4f; sigma*sqrt(K T) %.6g; "
                    "grains %s intruders %s %s\n" % (eff, slope, csig, a.grains, a.intruders,
                                                     " ".join(phys)))


if __name__ == "__main__":
    main()
