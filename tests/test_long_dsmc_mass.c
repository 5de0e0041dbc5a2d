/* Long DSMC runs (label "long"): the default case and m0/m = 1, 2 at α = α0 = 0.5, φ = 0.1,
 * N = 10^5 grains, against sonine_state_solve and the second-Sonine closed forms.  Allowances
 * for the theory's truncation as in test_dsmc_theory.c, tightened for the transport
 * coefficients to 0.5 % (the measured deviations from D*[2], λ*[2] are ≤ 0.3 %, of which
 * ~0.15 % is the O(Δt²) step error at Δt = 0.05), and the open
 * question of the paper's §3: with γ0 from (2.27), T0/T < 1 for m0/m = 2 (and > 1 for 0.5). */
#include <check.h>
#include <stdlib.h>

#include "dsmc_check.h"

static void options(sonine_dsmc_options *o) {
  sonine_dsmc_options_default(o);
  o->time = 400.0;
}

START_TEST(test_mass_ratio) {
  static const double m0[] = {0.5, 1.0, 2.0};
  sonine_params p;
  sonine_params_default(&p);
  p.mass_ratio = m0[_i];
  sonine_dsmc_options o;
  options(&o);
  o.seed = 99 + (uint64_t)_i; /* independent points */
  sonine_dsmc_result r;
  dsmc_run_ok(&p, &o, &r);
  dsmc_vs_theory(&p, &r, 1e-3, 5e-4, 1e-3, 0.005);
  dsmc_within("lambda(2E)/lambda(E) - 1", r.linearity, 0.0, 0.0);
  if (p.mass_ratio == 2.0)
    ck_assert_msg(r.T0_over_T.value + 4.0 * r.T0_over_T.err < 1.0, "T0/T = %g +- %g not < 1",
                  r.T0_over_T.value, r.T0_over_T.err);
  if (p.mass_ratio == 0.5)
    ck_assert_msg(r.T0_over_T.value - 4.0 * r.T0_over_T.err > 1.0, "T0/T = %g +- %g not > 1",
                  r.T0_over_T.value, r.T0_over_T.err);
}
END_TEST

int main(void) {
  Suite *s = suite_create("dsmc_long");
  TCase *tc = tcase_create("mass");
  tcase_set_timeout(tc, 3600);
  tcase_add_loop_test(tc, test_mass_ratio, 0, 3);
  suite_add_tcase(s, tc);
  SRunner *sr = srunner_create(s);
  srunner_run_all(sr, CK_NORMAL);
  const int failed = srunner_ntests_failed(sr);
  srunner_free(sr);
  return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}
