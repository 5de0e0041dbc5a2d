/* The library must never reach GSL's error handler, which is process-global and aborts by
 * default (the library may not change it: that would be shared mutable state).  Each case
 * below once did, e.g. an SVD of a matrix with entries ~1e152 that overflowed; here GSL's
 * handler is left at its default, so a regression aborts this test. */
#include <check.h>
#include <math.h>

#include "check_run.h"
#include "sonine.h"
#include "test_params.h"

START_TEST(test_huge_closure_in_engine) {
  sonine_set_error_handler_off();
  sonine_params p;
  sonine_params_default(&p);
  p.chi0.kind = SONINE_CLOSURE_VALUE;
  p.chi0.value = 1e152;
  p.mass_ratio = 30;
  p.tau0.set = 1;
  p.tau0.value = 4.2;
  p.c0.set = 1; /* with τ0 forced, (3.14) would give a c0 outside its admissible range */
  p.c0.value = 0.0;
  sonine_state s;
  ck_assert_int_eq(sonine_state_solve(&p, &s), 0);
  sonine_engine *e = sonine_engine_alloc(3, 4, NULL);
  sonine_engine_result *r = sonine_engine_result_alloc(4);
  const int st = sonine_engine_solve(e, &p, &s, r);
  /* either a result or a status, but the process must still be here */
  ck_assert(st == SONINE_SUCCESS || st == SONINE_ELOSS || st == SONINE_ESING);
  if (st == SONINE_SUCCESS) ck_assert(isfinite(r->D_star[3]));
  sonine_engine_result_free(r);
  sonine_engine_free(e);
}
END_TEST

START_TEST(test_extreme_reference_states) {
  sonine_set_error_handler_off();
  const double gam[] = {1e-6, 1e6}, masses[] = {1e-4, 1e4};
  for (int i = 0; i < 2; i++)
    for (int k = 0; k < 2; k++) {
      sonine_params p;
      sonine_params_default(&p);
      p.alpha = p.alpha0 = 0.05;
      p.gamma_star.set = p.gamma0_star.set = 1;
      p.gamma_star.value = p.gamma0_star.value = gam[i];
      p.mass_ratio = masses[k];
      sonine_reference r;
      const int st = sonine_reference_solve(&p, SONINE_TEST_REF(SONINE_REFERENCE_FULL, 8), &r);
      ck_assert_msg(st == SONINE_SUCCESS || st == SONINE_ENOROOT || st == SONINE_EMAXITER ||
                        st == SONINE_ESING || st == SONINE_ELOSS,
                    "gamma* = %g, m0/m = %g: status %d", gam[i], masses[k], st);
      if (st == SONINE_SUCCESS) ck_assert(isfinite(r.T_star) && isfinite(r.tau0));
    }
}
END_TEST

int main(void) {
  Suite *s = suite_create("gsl_handler");
  TCase *tc = tcase_create("core");
  tcase_set_timeout(tc, 120);
  tcase_add_test(tc, test_huge_closure_in_engine);
  tcase_add_test(tc, test_extreme_reference_states);
  suite_add_tcase(s, tc);
  return sonine_check_run(s);
}
