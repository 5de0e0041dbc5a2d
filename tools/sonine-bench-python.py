#!/usr/bin/env python3
"""Python overhead of the bindings: a 100-point alpha sweep at Sonine order N = 10 through
sonine.converge, against the same sweep written in C (the same library calls in a plain loop,
one engine plan built outside the timing), compiled here against the build tree's static
library.  Prints both times, per point, and the ratio Python/C (target <= 1.5); with the
defaults it also runs the engine's benchmark tools/sonine-bench, which times the same sweep.

    tools/sonine-bench-python.py [--points 100] [--order 10] [--repeat 7] [--build-dir DIR]

Each side is timed as the best of --repeat interleaved runs (the machine is shared; the
minimum is the least disturbed estimate).  The Python side reuses its cached plan, as a session doing
several sweeps does; the time of its first call (plan built) is shown too.
"""
import argparse
import os
import shlex
import subprocess
import sys
import tempfile
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.abspath(os.path.join(HERE, ".."))

C_LOOP = r"""
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include "sonine.h"

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

/* argv: points order repeat.  What sonine.converge does per point: the state, the engine's
 * orders 1..N and the closed forms; prints the best wall time of the sweep in seconds. */
int main(int argc, char **argv) {
  const int n = atoi(argv[1]), N = atoi(argv[2]), repeat = atoi(argv[3]);
  sonine_engine *plan = sonine_engine_alloc(3, (size_t)N, NULL);
  sonine_engine_result *res = sonine_engine_result_alloc((size_t)N);
  if (!plan || !res) return 1;
  double best = 1e300, check = 0;
  for (int r = 0; r < repeat; r++) {
    const double t0 = now();
    for (int i = 0; i < n; i++) {
      sonine_params p;
      sonine_state s;
      sonine_closed_form cf;
      sonine_params_default(&p);
      p.alpha = p.alpha0 = i == n - 1 ? 1.0 : 0.1 + 0.9 * i / (n - 1);
      if (sonine_state_solve(&p, &s) || sonine_engine_solve(plan, &p, &s, res) ||
          sonine_closed_form_eval(&p, &s, &cf))
        return 2;
      check += res->D_star[N - 1];
    }
    const double t = now() - t0;
    if (t < best) best = t;
  }
  printf("%.9g %.17g\n", best, check / repeat);
  sonine_engine_result_free(res);
  sonine_engine_free(plan);
  return 0;
}
"""


def import_sonine(build):
    try:
        import sonine
    except ImportError:
        sys.path.insert(0, os.path.join(build, "python"))
        import sonine
    return sonine


def build_c(build, tmp):
    os.environ.setdefault("SONINE_BUILD_DIR", build)
    sys.path.insert(0, os.path.join(SOURCE, "pycffi"))
    import sonine_build  # the extension's own link line: same flags, same static library
    src = os.path.join(tmp, "loop.c")
    exe = os.path.join(tmp, "loop")
    with open(src, "w") as fh:
        fh.write(C_LOOP)
    cmd = (["cc", "-O2", "-std=c11", src, "-o", exe, "-I" + os.path.join(SOURCE, "include"),
            "-I" + os.path.join(build, "include"), sonine_build.STATIC_LIB]
           + sonine_build._private_libs())
    subprocess.run(cmd, check=True)
    return exe


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--points", type=int, default=100)
    ap.add_argument("--order", type=int, default=10)
    ap.add_argument("--repeat", type=int, default=7)
    ap.add_argument("--build-dir", default=os.environ.get("SONINE_BUILD_DIR")
                    or os.path.join(SOURCE, "build"))
    args = ap.parse_args()
    build = os.path.abspath(args.build_dir)
    sonine = import_sonine(build)
    # The sweep of tools/sonine-bench: alpha = alpha0 = 0.1 + 0.9 k/(n-1), the last exactly 1.
    alpha = 0.1 + 0.9 * np.arange(args.points) / (args.points - 1)
    alpha[-1] = 1.0

    t0 = time.perf_counter()
    r = sonine.converge(alpha=alpha, order=args.order)
    first = time.perf_counter() - t0
    # Interleaved rounds, so that both sides see the same load of the shared machine.
    best_py = best_c = float("inf")
    with tempfile.TemporaryDirectory() as tmp:
        exe = build_c(build, tmp)
        for _ in range(args.repeat):
            best_py = min(best_py, _timed(lambda: sonine.converge(alpha=alpha, order=args.order)))
            out = subprocess.run([exe, str(args.points), str(args.order), "1"],
                                 check=True, capture_output=True, text=True).stdout.split()
            best_c, check = min(best_c, float(out[0])), float(out[1])
    # The two sides must have computed the same numbers (same library, same doubles).
    py_check = float(np.sum(r["orders"]["D_star"][:, -1]))
    assert abs(py_check - check) <= 1e-12 * abs(check), (py_check, check)

    overhead = python_overhead(sonine, alpha, args.order, args.repeat)
    n = args.points
    print("sweep: %d points of alpha in [0.1, 1], d = 3, default case, Sonine orders 1..%d"
          % (n, args.order))
    print("C loop          %9.3f ms  (%7.1f us/point)" % (1e3 * best_c, 1e6 * best_c / n))
    print("Python converge %9.3f ms  (%7.1f us/point)" % (1e3 * best_py, 1e6 * best_py / n))
    print("Python first call (builds the plan) %.3f ms" % (1e3 * first))
    print("Python-side overhead (outside the foreign call) %.3f ms" % (1e3 * overhead))
    bench = engine_bench(build) if args.points == 100 and args.order == 10 else None
    if bench:
        print("tools/sonine-bench, same sweep (state + engine), min %.3f ms" % bench)
    print("ratio Python/C  %9.3f  (target <= 1.5)" % (best_py / best_c))
    return 0 if best_py / best_c <= 1.5 else 1


def engine_bench(build):
    """The minimum reported by the engine's own benchmark for this sweep, if it is built."""
    exe = os.path.join(build, "tools", "sonine-bench")
    if not os.access(exe, os.X_OK):
        return None
    try:
        out = subprocess.run([exe, "5"], check=True, capture_output=True, text=True,
                             timeout=600).stdout
    except (OSError, subprocess.SubprocessError):
        return None
    for line in out.splitlines():
        if line.startswith("alpha sweep, 100 points, N = 10"):
            return float(line.split("min")[1].split()[0])
    return None


def python_overhead(sonine, alpha, order, repeat):
    """Wall time of converge minus the time spent inside its foreign calls (best of repeat):
    what the bindings themselves cost, free of the machine's noise in the C part."""
    from sonine import _core
    real, inside = _core.lib, [0.0]

    class Timed:
        def __getattr__(self, name):
            if name != "sonine_py_eval":
                return getattr(real, name)

            def call(*a):
                t0 = time.perf_counter()
                try:
                    return real.sonine_py_eval(*a)
                finally:
                    inside[0] += time.perf_counter() - t0
            return call

    _core.lib = Timed()
    try:
        best = float("inf")
        for _ in range(repeat):
            inside[0] = 0.0
            total = _timed(lambda: sonine.converge(alpha=alpha, order=order))
            best = min(best, total - inside[0])
        return best
    finally:
        _core.lib = real


def _timed(f):
    t0 = time.perf_counter()
    f()
    return time.perf_counter() - t0


if __name__ == "__main__":
    sys.exit(main())
