/* sonine-bench-spectrum: wall-clock timings of the frequency-resolved Einstein relation (not a
 * test).
 *
 * Prints the median, min and max over repeats of, for the default case (d = 3) at N = 20:
 *   - building the spectrum plan on a reused engine plan (matrix and right-hand sides), with
 *     and without the engine's static checks,
 *   - a 1000-frequency spectrum, ω* log-spaced in [1e-2, 1e3], all orders 1…20 (one
 *     factorisation per frequency),
 *   - the same with the pivoted order-by-order fallback forced (growth_max = 1), for the ratio,
 *   - C(t) and R(t) at 1000 times from the eigen-decomposition of K_20,
 *   - the whole job: spectrum plan (no static checks) + 1000-frequency spectrum.
 * Usage: sonine-bench-spectrum [repeats (default 21)] */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "sonine.h"
#include "tool_bench.h"

int main(int argc, char **argv) {
  int reps = argc > 1 ? atoi(argv[1]) : 21;
  if (reps < 1 || reps > 10000) {
    fprintf(stderr, "sonine-bench-spectrum: repeats = %d is outside its valid range [1, 10000]\n",
            reps);
    return 2;
  }
  enum { NW = 1000, N = 20 };
  double *t = malloc(reps * sizeof *t), *om = malloc(NW * sizeof *om);
  double *tt = malloc(NW * sizeof *tt), *C = malloc(NW * sizeof *C), *R = malloc(NW * sizeof *R);
  sonine_params p;
  sonine_params_default(&p);
  sonine_state s;
  if (!t || !om || !tt || !C || !R || sonine_state_solve(&p, &s)) return 1;
  for (int k = 0; k < NW; k++) {
    om[k] = pow(10.0, -2.0 + 5.0 * k / (NW - 1));
    tt[k] = 10.0 * k / (NW - 1);
  }
  sonine_engine *e = sonine_engine_alloc(3, N, NULL);
  sonine_spectrum_result *r = sonine_spectrum_result_alloc(NW, N);
  if (!e || !r) return 1;
  printf("sonine-bench-spectrum: d = 3 default case, N = %d, %d frequencies, %d repeats\n", N, NW,
         reps);
  sonine_spectrum_options o;
  sonine_spectrum_options_default(&o);

  for (int check = 1; check >= 0; check--) {
    o.check = check;
    for (int i = 0; i < reps; i++) {
      const double t0 = tool_bench_now();
      sonine_spectrum *sp = sonine_spectrum_alloc(e, &p, &s, NULL, &o);
      t[i] = tool_bench_now() - t0;
      if (!sp) return 1;
      sonine_spectrum_free(sp);
    }
    tool_bench_report(check ? "spectrum plan, static checks on" : "spectrum plan, static checks off",
                      t, reps);
  }
  o.check = 0;
  sonine_spectrum *sp = sonine_spectrum_alloc(e, &p, &s, NULL, &o);
  if (!sp) return 1;
  for (int i = 0; i < reps; i++) {
    const double t0 = tool_bench_now();
    if (sonine_spectrum_eval(sp, NW, om, r)) return 1;
    t[i] = tool_bench_now() - t0;
  }
  tool_bench_report("1000 frequencies x orders 1..20 (plan reused)", t, reps);
  const double eps_hi = r->eps0[(NW - 1) * N + N - 1];
  o.growth_max = 1.0;
  sonine_spectrum *spp = sonine_spectrum_alloc(e, &p, &s, NULL, &o);
  if (!spp) return 1;
  const int preps = reps < 5 ? reps : 5;
  for (int i = 0; i < preps; i++) {
    const double t0 = tool_bench_now();
    if (sonine_spectrum_eval(spp, NW, om, r)) return 1;
    t[i] = tool_bench_now() - t0;
  }
  tool_bench_report("the same, pivoted LU order by order (fallback)", t, preps);
  sonine_spectrum_free(spp);
  for (int i = 0; i < reps; i++) {
    const double t0 = tool_bench_now();
    if (sonine_spectrum_time(sp, N, NW, tt, C, R, NULL, NULL)) return 1;
    t[i] = tool_bench_now() - t0;
  }
  tool_bench_report("C(t), R(t) at 1000 times, N = 20 (eigen)", t, reps);
  sonine_spectrum_free(sp);
  o.growth_max = 1e6;
  for (int i = 0; i < reps; i++) {
    const double t0 = tool_bench_now();
    sonine_spectrum *q = sonine_spectrum_alloc(e, &p, &s, NULL, &o);
    if (!q || sonine_spectrum_eval(q, NW, om, r)) return 1;
    sonine_spectrum_free(q);
    t[i] = tool_bench_now() - t0;
  }
  tool_bench_report("plan (checks off) + 1000 frequencies, N = 20", t, reps);
  printf("  (eps0(omega* = 1e3) - 1 at N = 20: %.6e)\n", eps_hi - 1.0);
  sonine_spectrum_result_free(r);
  sonine_engine_free(e);
  free(t); free(om); free(tt); free(C); free(R);
  return 0;
}
