/* sonine-bench: wall-clock timings of the Sonine engine (not a test).
 *
 * Prints the median, min and max over repeats of
 *   - plan creation for N = 10 and N = 20 (d = 3),
 *   - the full table N = 1…10 and N = 1…20 for the default case, with and without plan
 *     creation (one solve gives every order),
 *   - a 100-point α = α0 sweep at N = 10: state solve + engine solve per point, plan reused,
 *   - the full model (sonine_table_compute with its defaults: full reference state, the
 *     grains' series in the collisions, N = 10, P = 11, shifts included): one point, and a
 *     100-point α sweep with one table (plans kept across the sweep; targets 10 ms a point
 *     and 1 s for the sweep, one core).
 * Usage: sonine-bench [repeats (default 21)] [--no-check] */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "sonine.h"
#include "tool_bench.h"

static int table(size_t N, const sonine_engine_options *o, int with_plan, const sonine_engine *e,
                 const sonine_params *p, const sonine_state *s, double *dt) {
  const double t0 = tool_bench_now();
  sonine_engine *own = with_plan ? sonine_engine_alloc(3, N, o) : NULL;
  const sonine_engine *use = with_plan ? own : e;
  sonine_engine_result *r = sonine_engine_result_alloc(N);
  int st = (use && r) ? sonine_engine_solve(use, p, s, r) : SONINE_ENOMEM;
  sonine_engine_result_free(r);
  sonine_engine_free(own);
  *dt = tool_bench_now() - t0;
  return st;
}

int main(int argc, char **argv) {
  int reps = 21;
  sonine_engine_options o;
  sonine_engine_options_default(&o);
  for (int i = 1; i < argc; i++) {
    if (!strcmp(argv[i], "--no-check")) o.self_check = 0;
    else reps = atoi(argv[i]);
  }
  if (reps < 1 || reps > 10000) {
    fprintf(stderr, "sonine-bench: repeats = %d is outside its valid range [1, 10000]\n", reps);
    return 2;
  }
  double *t = malloc(reps * sizeof *t);
  sonine_params p;
  sonine_params_default(&p);
  sonine_state s;
  if (!t || sonine_state_solve(&p, &s)) return 1;
  printf("sonine-bench: d = 3 default case, %d repeats, self-check %s\n", reps,
         o.self_check ? "on (+4 nodes)" : "off");

  const size_t Ns[2] = {10, 20};
  for (int k = 0; k < 2; k++) {
    const size_t N = Ns[k];
    char what[96];
    for (int i = 0; i < reps; i++) {
      const double t0 = tool_bench_now();
      sonine_engine *e = sonine_engine_alloc(3, N, &o);
      t[i] = tool_bench_now() - t0;
      sonine_engine_free(e);
    }
    snprintf(what, sizeof what, "plan creation, N = %zu", N);
    tool_bench_report(what, t, reps);
    for (int i = 0; i < reps; i++)
      if (table(N, &o, 1, NULL, &p, &s, &t[i])) return 1;
    snprintf(what, sizeof what, "table N = 1..%zu including plan creation", N);
    tool_bench_report(what, t, reps);
    sonine_engine *e = sonine_engine_alloc(3, N, &o);
    for (int i = 0; i < reps; i++)
      if (table(N, &o, 0, e, &p, &s, &t[i])) return 1;
    snprintf(what, sizeof what, "table N = 1..%zu, plan reused", N);
    tool_bench_report(what, t, reps);
    sonine_engine_free(e);
  }

  /* α sweep: 100 points α = α0 in [0.1, 1], state + engine per point */
  sonine_engine *e = sonine_engine_alloc(3, 10, &o);
  sonine_engine_result *r = sonine_engine_result_alloc(10);
  const int sweep_reps = reps < 5 ? reps : 5;
  double eps0_min = 1, eps0_max = -1;
  for (int i = 0; i < sweep_reps; i++) {
    const double t0 = tool_bench_now();
    for (int k = 0; k < 100; k++) {
      sonine_params q = p;
      q.alpha = q.alpha0 = k == 99 ? 1.0 : 0.1 + 0.9 * k / 99.0;
      sonine_state sq;
      if (sonine_state_solve(&q, &sq) || sonine_engine_solve(e, &q, &sq, r)) return 1;
      if (r->eps0[9] < eps0_min) eps0_min = r->eps0[9];
      if (r->eps0[9] > eps0_max) eps0_max = r->eps0[9];
    }
    t[i] = tool_bench_now() - t0;
  }
  tool_bench_report("alpha sweep, 100 points, N = 10 (state + engine)", t, sweep_reps);
  printf("  (eps0[10] over the sweep: %.8f .. %.8f)\n", eps0_min, eps0_max);
  sonine_engine_free(e);
  sonine_engine_result_free(r);

  /* the full model: the (N, P) table with its defaults */
  sonine_table *tab = sonine_table_alloc(10, SONINE_TABLE_P_DEFAULT(10));
  if (!tab) return 1;
  double *c = malloc(reps * sizeof *c);
  if (!c) return 1;
  for (int i = 0; i < reps; i++) {
    const double t0 = tool_bench_now(), c0 = tool_bench_cpu_now();
    if (sonine_table_compute(&p, NULL, tab)) return 1;
    t[i] = tool_bench_now() - t0;
    c[i] = tool_bench_cpu_now() - c0;
  }
  tool_bench_report("full model, one point, N = 10, P = 11 (target 10 ms)", t, reps);
  tool_bench_report("  the same, CPU time", c, reps);
  printf("  (eps0 - 1 = %.9e +- %.1e, shifts: paper's reference %.2e, Maxwellian grains %.2e)\n",
         tab->eps0_minus_1, tab->eps0_error, tab->shift_reference, tab->shift_grains);
  sonine_table_options no_shift;
  sonine_table_options_default(&no_shift);
  no_shift.shifts = 0;
  for (int i = 0; i < reps; i++) {
    const double t0 = tool_bench_now();
    if (sonine_table_compute(&p, &no_shift, tab)) return 1;
    t[i] = tool_bench_now() - t0;
  }
  tool_bench_report("full model, one point, without the shifts", t, reps);
  for (int i = 0; i < sweep_reps; i++) {
    const double t0 = tool_bench_now(), c0 = tool_bench_cpu_now();
    for (int k = 0; k < 100; k++) {
      sonine_params q = p;
      q.alpha = q.alpha0 = k == 99 ? 1.0 : 0.1 + 0.9 * k / 99.0;
      const int st = sonine_table_compute(&q, NULL, tab);
      if (st && st != SONINE_ENOCONV) return 1;
    }
    t[i] = tool_bench_now() - t0;
    c[i] = tool_bench_cpu_now() - c0;
  }
  tool_bench_report("full model, alpha sweep, 100 points (target 1 s)", t, sweep_reps);
  tool_bench_report("  the same, CPU time", c, sweep_reps);
  free(c);
  sonine_table_free(tab);
  free(t);
  return 0;
}
