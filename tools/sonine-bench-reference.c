/* Benchmark of the reference state: median wall time of the full solution at P = 10 (d = 3,
 * default case), of the convergence series P = 2…10, and of one collision-tensor pass.
 * Not a test: the machine may be noisy, so medians over repeats are printed. */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "sonine.h"
#include "sonine_reference.h"
#include "tool_bench.h"

#define REPEATS 21

int main(void) {
  sonine_params p;
  sonine_params_default(&p);
  double t[REPEATS];
  static double K[11 * 11 * 11];
  sonine_reference r;
  sonine_reference_series *s = malloc(sizeof *s);
  if (!s) return 1;
  sonine_reference_options ro;
  sonine_reference_options_default(&ro);
  ro.P = 10;
  for (int i = 0; i < REPEATS; i++) {
    const double t0 = tool_bench_now();
    if (sonine_reference_collision_tensor(3, 0.5, 2.0 / 3.0, 0.5, 1.0, 10, 10, 10, K)) return 1;
    t[i] = tool_bench_now() - t0;
  }
  tool_bench_report("collision tensor, P = Q = R = 10", t, REPEATS);
  for (int i = 0; i < REPEATS; i++) {
    const double t0 = tool_bench_now();
    if (sonine_reference_solve(&p, &ro, &r)) return 1;
    t[i] = tool_bench_now() - t0;
  }
  tool_bench_report("full reference state, P = 10 (target 100 ms)", t, REPEATS);
  for (int i = 0; i < REPEATS; i++) {
    const double t0 = tool_bench_now();
    if (sonine_reference_series_solve(&p, &ro, s)) return 1;
    t[i] = tool_bench_now() - t0;
  }
  tool_bench_report("convergence series, P = 2..10", t, REPEATS);
  printf("default case, P = 10: T* = %.12f  T0/T = %.12f  c = %.6e  c0 = %.6e\n", r.T_star, r.tau0,
         r.a[2], r.b[2]);
  free(s);
  return 0;
}
