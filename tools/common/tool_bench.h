/* Timing for the benchmark programs: a monotonic clock and a median/min/max report, since the
 * machines are noisy and single timings mean little. */
#ifndef SONINE_TOOL_BENCH_H
#define SONINE_TOOL_BENCH_H

#include <stddef.h>

/* Seconds on a monotonic clock. */
double tool_bench_now(void);

/* CPU seconds of this process (on a shared machine the wall clock also counts the time other
 * processes hold the core; a single-threaded job's CPU time does not). */
double tool_bench_cpu_now(void);

/* Sort t[0..n) and print "what  median … ms  min …  max …" on stdout. */
void tool_bench_report(const char *what, double *t, size_t n);

#endif
