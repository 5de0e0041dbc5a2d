/* sonine-bench: wall-clock timings of the Sonine engine (not a test).
 *
 * Prints the median, min and max over repeats of
 *   - plan creation for N = 10 and N = 20 (d = 3),
 *   - the full table N = 1…10 and N = 1…20 for the default case, with and without plan
 *     creation (one solve gives every order): the engine itself, the one component timed
 *     directly (docs/architecture.md, "Benchmarks"),
 *   - points through the library's pipeline (sonine_converge, one workspace): the paper's
 *     model (one solve), the full model (N = 10, P = 11) with and without its shifts, and
 *     100-point α = α0 sweeps of both (targets, one core: 5 ms for a full-model point with
 *     its shifts, 0.5 s for the full-model sweep).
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

  /* Points: one parameter point through the library's pipeline (sonine_converge), the
   * workspace made once and reused, as the tools and Python do.  The paper's model (its
   * reference at P = 2, Maxwellian grains) costs one solve at N = 10; the full model (the
   * reference series at P = 11, the grains' series in the collisions) a table column, and
   * its best estimate's shifts under the other reference and grain models two more. */
  const int sweep_reps = reps < 5 ? reps : 5;
  double *c = malloc(reps * sizeof *c);
  if (!c) return 1;
  static const struct {
    const char *what;
    int paper, shifts;
  } models[] = {
      {"paper model, one point, N = 10 (sonine_converge)", 1, 0},
      {"full model, one point, N = 10, P = 11, with the shifts (target 5 ms)", 0, 1},
      {"full model, one point, without the shifts", 0, 0},
  };
  for (size_t m = 0; m < sizeof models / sizeof models[0]; m++) {
    sonine_converge_options co;
    sonine_converge_options_default(&co);
    co.order = 10;
    co.shifts = models[m].shifts;
    if (models[m].paper) {
      co.reference_model = SONINE_REFERENCE_PAPER;
      co.ref_order = 2;
      co.grain_model = SONINE_GRAIN_MODEL_MAXWELLIAN;
    }
    sonine_converge *w = sonine_converge_alloc(&co);
    sonine_converge_result *r = w ? sonine_converge_result_alloc(w) : NULL;
    if (!r || sonine_converge_point(w, &p, r)) return 1; /* the first point makes the plans */
    for (int i = 0; i < reps; i++) {
      const double t0 = tool_bench_now(), c0 = tool_bench_cpu_now();
      if (sonine_converge_point(w, &p, r)) return 1;
      t[i] = tool_bench_now() - t0;
      c[i] = tool_bench_cpu_now() - c0;
    }
    tool_bench_report(models[m].what, t, reps);
    if (models[m].shifts) {
      tool_bench_report("  the same, CPU time", c, reps);
      printf("  (eps0 - 1 = %.9e +- %.1e, shifts: paper's reference %.2e, Maxwellian grains "
             "%.2e)\n", r->table->eps0_minus_1, r->table->eps0_error, r->table->shift_reference,
             r->table->shift_grain_model);
    }
    /* α sweep: 100 points α = α0 in [0.1, 1], one workspace */
    if (!models[m].shifts) {
      double eps0_min = 1, eps0_max = -1;
      for (int i = 0; i < sweep_reps; i++) {
        const double t0 = tool_bench_now(), c0 = tool_bench_cpu_now();
        for (int k = 0; k < 100; k++) {
          sonine_params q = p;
          q.alpha = q.alpha0 = k == 99 ? 1.0 : 0.1 + 0.9 * k / 99.0;
          const int st = sonine_converge_point(w, &q, r);
          if (st && st != SONINE_ENOCONV) return 1;
          if (r->eps0[9] < eps0_min) eps0_min = r->eps0[9];
          if (r->eps0[9] > eps0_max) eps0_max = r->eps0[9];
        }
        t[i] = tool_bench_now() - t0;
        c[i] = tool_bench_cpu_now() - c0;
      }
      char what[128];
      snprintf(what, sizeof what, "%s model, alpha sweep, 100 points, N = 10%s",
               models[m].paper ? "paper" : "full", models[m].paper ? "" : " (target 0.5 s)");
      tool_bench_report(what, t, sweep_reps);
      tool_bench_report("  the same, CPU time", c, sweep_reps);
      printf("  (eps0[10] over the sweep: %.8f .. %.8f)\n", eps0_min, eps0_max);
    }
    sonine_converge_result_free(r);
    sonine_converge_free(w);
  }
  free(c);
  free(t);
  return 0;
}
