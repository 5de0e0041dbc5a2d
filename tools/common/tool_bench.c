#include "tool_bench.h"

#include <stdio.h>
#include <stdlib.h>
#include <time.h>

double tool_bench_now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

static int cmp(const void *a, const void *b) {
  const double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

void tool_bench_report(const char *what, double *t, size_t n) {
  if (n == 0) return;
  qsort(t, n, sizeof *t, cmp);
  printf("%-52s median %9.3f ms   min %9.3f   max %9.3f\n", what, 1e3 * t[n / 2], 1e3 * t[0],
         1e3 * t[n - 1]);
}

double tool_bench_cpu_now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}
