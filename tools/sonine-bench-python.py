#!/usr/bin/env python3
"""Cost of a point through the Python package against the C library, in one run:

- a paper-model point (the paper's reference at P = 2, Maxwellian grains, Sonine orders
  1..N) through sonine.converge, against the engine's "table N = 1..N, plan reused" line of
  tools/sonine-bench (target: Python within 1.3 x) and its "paper model, one point" line (the
  same point through sonine_converge in C: what the bindings add);
- the Python side alone: converge's time outside its foreign call (the result's sections
  are made when first read), and the call with every section read (all but the shifts);
- a full-model point (N = 10, P = 11) with its shifts (read from eps0_best, computed on that
  access) and a 100-point full-model alpha sweep through Python.

    tools/sonine-bench-python.py [--order 10] [--repeat 101] [--rounds 3] [--build-dir DIR]

Medians: each Python timing is the median of --repeat calls; C and Python alternate for
--rounds rounds, so that both see the same load of the shared machine, and the median over
rounds is reported.  Exit 1 when the paper-model ratio exceeds the target.
"""
import argparse
import os
import statistics
import subprocess
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.abspath(os.path.join(HERE, ".."))
PAPER = dict(reference="paper", ref_order=2, grain_model="maxwellian")
TARGET = 1.3


def import_sonine(build):
    try:
        import sonine
    except ImportError:
        sys.path.insert(0, os.path.join(build, "python"))
        import sonine
    return sonine


def c_lines(build, order):
    """The medians (s) of sonine-bench's table line and paper-model point line."""
    exe = os.path.join(build, "tools", "sonine-bench")
    out = subprocess.run([exe, "21"], check=True, capture_output=True, text=True,
                         timeout=600).stdout
    want = {"table": "table N = 1..%d, plan reused" % order,
            "point": "paper model, one point, N = %d" % order}
    got = {}
    for line in out.splitlines():
        for k, head in want.items():
            if line.startswith(head):
                got[k] = 1e-3 * float(line.split("median")[1].split()[0])
    if set(got) != set(want):
        raise SystemExit("sonine-bench printed no %s line (order %d: it times N = 10)"
                         % (", ".join(sorted(set(want) - set(got))), order))
    return got


def median_time(f, repeat):
    ts = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        f()
        ts.append(time.perf_counter() - t0)
    return statistics.median(ts)


def python_side(sonine, kw, repeat):
    """Median over calls of converge's time outside sonine_py_converge (the foreign call)."""
    from sonine import _core
    real, inside = _core.lib, [0.0]

    class Timed:
        def __getattr__(self, name):
            if name != "sonine_py_converge":
                return getattr(real, name)

            def call(*a):
                t0 = time.perf_counter()
                try:
                    return real.sonine_py_converge(*a)
                finally:
                    inside[0] += time.perf_counter() - t0
            return call

    _core.lib = Timed()
    try:
        ts = []
        for _ in range(repeat):
            inside[0] = 0.0
            t0 = time.perf_counter()
            sonine.converge(**kw)
            ts.append(time.perf_counter() - t0 - inside[0])
        return statistics.median(ts)
    finally:
        _core.lib = real


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--order", type=int, default=10)
    ap.add_argument("--repeat", type=int, default=101)
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--build-dir", default=os.environ.get("SONINE_BUILD_DIR")
                    or os.path.join(SOURCE, "build"))
    args = ap.parse_args()
    build = os.path.abspath(args.build_dir)
    sonine = import_sonine(build)
    kw = dict(PAPER, order=args.order)
    sonine.converge(**kw)  # the workspace (plans) is made once, as in a session

    py, table, point = [], [], []
    for _ in range(args.rounds):
        py.append(median_time(lambda: sonine.converge(**kw), args.repeat))
        c = c_lines(build, args.order)
        table.append(c["table"])
        point.append(c["point"])
    py, table, point = (statistics.median(v) for v in (py, table, point))
    side = python_side(sonine, kw, args.repeat)

    def read_all():
        r = sonine.converge(**kw)
        for k, sec in r.items():
            if k == "eps0_best":
                sec["value"], sec["error"]  # the shifts are two more solves: not read
            elif hasattr(sec, "items"):
                dict(sec.items())
    t_read = median_time(read_all, args.repeat)

    full = sonine.converge(order=10)
    t_full = median_time(lambda: sonine.converge(order=10)["eps0_best"]["shift_grain_model"], 11)
    alpha = 0.1 + 0.9 * np.arange(100) / 99
    alpha[-1] = 1.0
    sonine.converge(alpha=alpha, order=10)
    t_sweep = median_time(lambda: sonine.converge(alpha=alpha, order=10), 3)

    print("paper-model point, d = 3 default case, Sonine orders 1..%d (medians, %d rounds)"
          % (args.order, args.rounds))
    print("C   engine table N = 1..%d, plan reused   %8.3f ms" % (args.order, 1e3 * table))
    print("C   the point through sonine_converge      %8.3f ms" % (1e3 * point))
    print("Py  sonine.converge                        %8.3f ms" % (1e3 * py))
    print("Py  of which outside the foreign call      %8.3f ms" % (1e3 * side))
    print("Py  sonine.converge, every section read    %8.3f ms" % (1e3 * t_read))
    print("ratio Python / C table line  %6.2f  (target <= %.1f)" % (py / table, TARGET))
    print("ratio Python / C point       %6.2f" % (py / point))
    print("full model (N = 10, P = 11): one point with its shifts %.2f ms; "
          "100-point alpha sweep %.3f s" % (1e3 * t_full, t_sweep))
    print("  (best eps0 = %.12f)" % full["eps0_best"]["value"])
    return 0 if py / table <= TARGET else 1


if __name__ == "__main__":
    sys.exit(main())
