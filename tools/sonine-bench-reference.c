/* Benchmark of the reference state: median wall time of the full solution at P = 10 (d = 3,
 * default case), of the convergence series P = 2…10, and of one collision-tensor pass.
 * Not a test: the machine may be noisy, so medians over repeats are printed. */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "sonine.h"
#include "sonine_reference.h"

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

static int cmp(const void *a, const void *b) {
  const double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

#define REPEATS 21

static void report(const char *what, double *t) {
  qsort(t, REPEATS, sizeof *t, cmp);
  printf("%-44s median %8.2f ms   min %8.2f   max %8.2f\n", what, 1e3 * t[REPEATS / 2], 1e3 * t[0],
         1e3 * t[REPEATS - 1]);
}

int main(void) {
  sonine_params p;
  sonine_params_default(&p);
  double t[REPEATS];
  static double K[11 * 11 * 11];
  sonine_reference r;
  sonine_reference_series *s = malloc(sizeof *s);
  if (!s) return 1;
  for (int i = 0; i < REPEATS; i++) {
    const double t0 = now();
    if (sonine_reference_collision_tensor(3, 0.5, 2.0 / 3.0, 0.5, 1.0, 10, 10, 10, K)) return 1;
    t[i] = now() - t0;
  }
  report("collision tensor, P = Q = R = 10", t);
  for (int i = 0; i < REPEATS; i++) {
    const double t0 = now();
    if (sonine_reference_solve(&p, 10, SONINE_REFERENCE_FULL, &r)) return 1;
    t[i] = now() - t0;
  }
  report("full reference state, P = 10 (target 100)", t);
  for (int i = 0; i < REPEATS; i++) {
    const double t0 = now();
    if (sonine_reference_series_solve(&p, 10, SONINE_REFERENCE_FULL, s)) return 1;
    t[i] = now() - t0;
  }
  report("convergence series, P = 2..10", t);
  printf("default case, P = 10: T* = %.12f  T0/T = %.12f  c = %.6e  c0 = %.6e\n", r.T_star, r.tau0,
         r.a[2], r.b[2]);
  free(s);
  return 0;
}
