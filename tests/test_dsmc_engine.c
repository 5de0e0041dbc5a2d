/* Elastic DSMC against the converged arbitrary-order engine: D* and λ* of the same kinetic
 * equation by a route with no Sonine expansion at all, and by the engine at N = 12 (converged
 * to ~1e-10 here).  Elastic, so T = T0 = T_b exactly and the comparison tests the transport
 * alone.  Tolerance: 4 standard errors of the run plus 0.3 % for the time step (the measured
 * step error of D*, λ* at Δt = 0.05 is ≈ +0.1 %, docs/dsmc.md).  Heavier intruders are left out
 * here: their longer velocity correlation biases the short MSD window (12 mean free times) low
 * by ~1 %; the long test covers them. */
#include <check.h>
#include <math.h>

#include "check_run.h"
#include "dsmc_check.h"

START_TEST(test_elastic_transport_vs_engine) {
  const double masses[] = {0.5, 1.0};
  for (int i = 0; i < 2; i++) {
    sonine_params p;
    sonine_params_default(&p);
    p.alpha = p.alpha0 = 1.0;
    p.mass_ratio = masses[i];
    sonine_state s;
    ck_assert_int_eq(sonine_state_solve(&p, &s), 0);
    /* converged: the last order changes D* by far less than the DSMC error */
    double D, L;
    dsmc_engine_converged(&p, &s, 12, &D, &L);

    sonine_dsmc_options o;
    dsmc_short_options(&o, 12.0, 77 + i);
    sonine_dsmc_result r;
    dsmc_run_ok(&p, &o, &r);
    dsmc_within("D* (MSD) vs engine", r.D_star, D, 3e-3 * D);
    dsmc_within("lambda* vs engine", r.lambda_star, L, 3e-3 * L);
    /* the run must be precise enough to tell a wrong order of the expansion at N = 1 from
     * the converged value, otherwise the comparison proves little */
    ck_assert_msg(r.lambda_star.err < 0.01 * L, "lambda* error %.3g too large", r.lambda_star.err);
  }
}
END_TEST

int main(void) {
  Suite *s = suite_create("dsmc_engine");
  TCase *tc = tcase_create("elastic");
  tcase_set_timeout(tc, 300);
  tcase_add_test(tc, test_elastic_transport_vs_engine);
  suite_add_tcase(s, tc);
  return sonine_check_run(s);
}
