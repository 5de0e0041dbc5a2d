/* The (N, P) table: reference state fed to the engine.  Checked against the closed forms (a
 * different route: printed algebra vs two quadratures), exact identities, and the honesty of
 * its own error estimate against a larger table. */
#include <check.h>
#include <math.h>
#include <string.h>

#include "check_run.h"
#include "sonine.h"

START_TEST(test_corner_2_2_is_the_paper) {
  /* At N = 2 with the paper's linearised reference at P = 2 the table must be (4.27), (4.29),
   * (4.31): both sides are exact, the engine's rules and the reference tensor are quadratures
   * and the closed forms are printed algebra; they share only the parameters. */
  const double masses[] = {0.5, 1.0, 2.0}, alphas[] = {0.3, 0.7};
  for (int i = 0; i < 3; i++)
    for (int k = 0; k < 2; k++) {
      sonine_params p;
      sonine_params_default(&p);
      p.mass_ratio = masses[i];
      p.alpha = p.alpha0 = alphas[k];
      sonine_state s;
      sonine_closed_form cf;
      ck_assert_int_eq(sonine_state_solve(&p, &s), 0);
      ck_assert_int_eq(sonine_closed_form_eval(&p, &s, &cf), 0);
      sonine_table *t = sonine_table_alloc(2, 2);
      ck_assert_int_eq(sonine_table_compute(&p, NULL, t), 0);
      /* 1e-12: relative roundoff of D*, λ* (O(1) numbers from 2×2 solves) */
      ck_assert_double_eq_tol(sonine_table_D_star(t, 2, 2), cf.D2, 1e-12 * cf.D2);
      ck_assert_double_eq_tol(sonine_table_lambda_star(t, 2, 2), cf.lambda2, 1e-12 * cf.lambda2);
      ck_assert_double_eq_tol(sonine_table_D_star(t, 1, 2), cf.D1, 1e-12 * cf.D1);
      /* ε0 − 1 ~ 1e-4 is a difference of O(1) numbers: compare on the scale of 1 */
      ck_assert_double_eq_tol(sonine_table_eps0(t, 2, 2), cf.eps0_2, 1e-13);
      ck_assert_double_eq_tol(sonine_table_eps(t, 2, 2), cf.eps_2, 1e-12);
      ck_assert_double_eq_tol(sonine_table_eps0(t, 1, 2), 1.0, 1e-14);
      sonine_table_free(t);
    }
}
END_TEST

START_TEST(test_elastic_every_entry) {
  /* Elastic with a bath: Maxwellian reference at T_b, so ε = ε0 = 1 at every (N, P). */
  sonine_params p;
  sonine_params_default(&p);
  p.alpha = p.alpha0 = 1.0;
  p.mass_ratio = 3.0;
  sonine_table *t = sonine_table_alloc(8, 6);
  sonine_table_options o = {SONINE_REFERENCE_FULL, 1};
  ck_assert_int_eq(sonine_table_compute(&p, &o, t), 0);
  for (size_t P = 2; P <= 6; P++)
    for (size_t N = 1; N <= 8; N++) {
      /* the right-hand sides are exactly proportional: only the solve's roundoff, ~cond·1e-16 */
      ck_assert_double_eq_tol(sonine_table_eps0(t, N, P), 1.0, 1e-13);
      ck_assert_double_eq_tol(sonine_table_eps(t, N, P), 1.0, 1e-13);
    }
  sonine_table_free(t);
}
END_TEST

START_TEST(test_error_estimate_covers_a_larger_table) {
  /* The tail estimate at (8, 9) must cover the distance to (14, 15), where the table has
   * converged much further; a dishonest (too small) error bar fails here. */
  const double masses[] = {0.5, 2.0};
  for (int i = 0; i < 2; i++) {
    sonine_params p;
    sonine_params_default(&p);
    p.mass_ratio = masses[i];
    p.alpha = p.alpha0 = 0.3;
    sonine_table_options o = {SONINE_REFERENCE_FULL, 0};
    sonine_table *small = sonine_table_alloc(8, 9), *big = sonine_table_alloc(14, 15);
    ck_assert_int_eq(sonine_table_compute(&p, &o, small), 0);
    ck_assert_int_eq(sonine_table_compute(&p, &o, big), 0);
    ck_assert_int_eq(small->consistent, 1);
    const double diff = fabs(small->eps0_minus_1 - big->eps0_minus_1);
    ck_assert_msg(diff <= small->eps0_error, "m0/m = %g: |e(8,9) - e(14,15)| = %.3g > error %.3g",
                  masses[i], diff, small->eps0_error);
    /* and the estimate is useful: far below the value itself */
    ck_assert(small->eps0_error < 1e-2 * fabs(small->eps0_minus_1));
    sonine_table_free(small);
    sonine_table_free(big);
  }
}
END_TEST

START_TEST(test_diverging_reference_is_reported) {
  /* T/T_b ≈ 0.006: the reference series stops decaying by P = 12 (tests/test_reference_state.c);
   * the table is still filled, but the status and message say why it is not a result. */
  sonine_set_error_handler_off();
  sonine_params p;
  sonine_params_default(&p);
  p.alpha = p.alpha0 = 0.1;
  p.gamma_star.set = p.gamma0_star.set = 1;
  p.gamma_star.value = p.gamma0_star.value = 0.001;
  sonine_table *t = sonine_table_alloc(4, 12);
  ck_assert_int_eq(sonine_table_compute(&p, NULL, t), SONINE_ENOCONV);
  ck_assert_int_eq(t->reference_status, SONINE_ENOCONV);
  ck_assert_ptr_nonnull(strstr(sonine_last_error(), "does not converge at P = 12"));
  ck_assert(isfinite(sonine_table_eps0(t, 4, 12)));
  sonine_table_free(t);
}
END_TEST

START_TEST(test_bad_sizes) {
  sonine_set_error_handler_off();
  ck_assert_ptr_null(sonine_table_alloc(0, 4));
  ck_assert_int_eq(sonine_last_status(), SONINE_EDOM);
  ck_assert_ptr_null(sonine_table_alloc(4, 1));
  ck_assert_ptr_null(sonine_table_alloc(4, SONINE_REFERENCE_PMAX + 1));
  sonine_table *t = sonine_table_alloc(2, 3);
  sonine_params p;
  sonine_params_default(&p);
  sonine_table_options o = {5, 0};
  ck_assert_int_eq(sonine_table_compute(&p, &o, t), SONINE_EINVAL);
  p.phi = -1;
  ck_assert_int_eq(sonine_table_compute(&p, NULL, t), SONINE_EDOM);
  ck_assert(isnan(sonine_table_eps0(t, 9, 2)));
  sonine_table_free(t);
}
END_TEST

int main(void) {
  Suite *s = suite_create("table");
  TCase *tc = tcase_create("core");
  tcase_set_timeout(tc, 120);
  tcase_add_test(tc, test_corner_2_2_is_the_paper);
  tcase_add_test(tc, test_elastic_every_entry);
  tcase_add_test(tc, test_error_estimate_covers_a_larger_table);
  tcase_add_test(tc, test_diverging_reference_is_reported);
  tcase_add_test(tc, test_bad_sizes);
  suite_add_tcase(s, tc);
  return sonine_check_run(s);
}
