/* The default case with the default options at 1000 mean free times (the automatic step and
 * warm-up, the companion's bias estimate) against the converged theory, over four seeds:
 * D*, λ* (the arbitrary-order engine at N = 10, converged to 1e-10), ε0 (their ratio) and
 * T0/T (the full reference state at P = 10), each within 3 (stderr² + bias²)^½ of the run.
 * Before the automatic step the default Δt = 0.05 put D* 3.6 standard errors high at this
 * length (+0.27 %).  About 4 minutes per seed on two cores.  One seed is one Check loop
 * iteration: Check times a test in microseconds in an int, so a single test of the four seeds
 * overflowed (35.8 minutes) on a busy machine and the run ended in "too big to pack". */
#include <check.h>
#include <math.h>
#include <stdio.h>

#include "check_run.h"
#include "dsmc_check.h"
#include "test_params.h"

static void agree(const char *what, sonine_dsmc_estimate e, double theory, int *fails) {
  ck_assert_msg(e.n > 0 && isfinite(e.bias), "%s: no estimate or no bias", what);
  const double tol = 3.0 * hypot(e.err, e.bias);
  const int ok = fabs(e.value - theory) <= tol;
  fprintf(stderr, "  %-6s %.6f +- %.6f (bias %+.6f +- %.6f) theory %.6f: %+.2f sigma %s\n", what,
          e.value, e.err, e.bias, e.bias_err, theory, (e.value - theory) / hypot(e.err, e.bias),
          ok ? "" : "FAIL");
  *fails += !ok;
}

START_TEST(test_default_case_seed) {
  const unsigned seed = (unsigned)_i;
  sonine_params p;
  sonine_params_default(&p);
  sonine_state s;
  ck_assert_int_eq(sonine_state_solve(&p, &s), 0);
  double D, L;
  dsmc_engine_converged(&p, &s, 10, &D, &L);
  sonine_reference ref;
  ck_assert_int_eq(sonine_reference_solve(&p, SONINE_TEST_REF(SONINE_REFERENCE_FULL, 10), &ref), 0);
  /* ε0 = D* / (τ0 λ*) with the τ0 of the state the engine used (the engine own ε0) */
  const double eps0 = D / (s.tau0 * L);
  int fails = 0;
  {
    sonine_dsmc_options o;
    sonine_dsmc_options_default(&o);
    o.time = 1000.0;
    o.seed = 1000 + seed;
    sonine_dsmc_result r;
    dsmc_run_ok(&p, &o, &r);
    fprintf(stderr, "seed %u: dt = %g, warm-up %g, bias from %d dt%s\n", 1000 + seed, r.dt_mft,
            r.warmup_mft, r.bias_ratio, r.bias_dominates ? " (bias dominates)" : "");
    agree("D*", r.D_star, D, &fails);
    agree("lambda", r.lambda_star, L, &fails);
    agree("eps0", r.eps0, eps0, &fails);
    agree("T0/T", r.T0_over_T, ref.tau0, &fails);
    /* the rule of the defaults: the bias stays below a third of the error bar */
    ck_assert_msg(!r.bias_dominates, "seed %u: the bias dominates at the automatic step", seed);
  }
  ck_assert_msg(fails == 0, "seed %u: %d of 4 comparisons outside 3 (stderr^2 + bias^2)^1/2",
                1000 + seed, fails);
}
END_TEST

int main(void) {
  Suite *s = suite_create("dsmc_bias_long");
  TCase *tc = tcase_create("default");
  tcase_set_timeout(tc, 3600);
  tcase_add_loop_test(tc, test_default_case_seed, 1, 5);
  suite_add_tcase(s, tc);
  return sonine_check_run(s);
}
