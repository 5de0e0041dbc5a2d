#!/usr/bin/env python3
"""Time-step study of sonine-dsmc at the paper's default case (opt-in; minutes of CPU):
D*, lambda*, T0/T, eps0 (and T*, c, c0) with their standard errors and the estimated
time-step bias at dt = 0.1, 0.05, 0.025, 0.0125 mean free times, N = 1e5 grains, N0 = 3e4
intruders, 2 replicas, one seed, --time T each.  Writes CSV (one row per dt and quantity)
to stdout or to --out.

    python3 tools/sonine-dsmc-dt-study.py build/tools/sonine-dsmc --time 400 \\
        --out tools/sonine-dsmc-dt-study.csv
"""
import argparse
import csv
import json
import subprocess
import sys

KEYS = ("T_star", "c", "T0_over_T", "c0", "D_star", "lambda_star", "eps0")

ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
ap.add_argument("binary")
ap.add_argument("--time", type=float, default=400.0)
ap.add_argument("--seed", type=int, default=1)
ap.add_argument("--dt", default="0.1,0.05,0.025,0.0125")
ap.add_argument("--out")
a = ap.parse_args()
out = open(a.out, "w", newline="") if a.out else sys.stdout
w = csv.writer(out)
w.writerow(["dt", "quantity", "value", "stderr", "bias", "bias_err", "bias_ratio", "time",
            "seed", "wall_s"])
for dt in a.dt.split(","):
    p = subprocess.run([a.binary, "--dt", dt, "--time", str(a.time), "--seed", str(a.seed),
                        "--format", "json"], capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit("dt = %s: exit %d: %s" % (dt, p.returncode, p.stderr))
    r = json.loads(p.stdout)[0]
    for k in KEYS:
        e = r[k]
        w.writerow([dt, k, repr(e["value"]), repr(e["stderr"]), repr(e["bias"]),
                    repr(e["bias_err"]), r["run"]["bias_ratio"], r["run"]["time"], a.seed,
                    r["perf"]["wall_s"]])
    out.flush()
