/* The (N, P) table: reference state fed to the engine.  Checked against the closed forms (a
 * different route: printed algebra vs two quadratures), exact identities, and the honesty of
 * its own error estimate against a larger table. */
#include <check.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check_run.h"
#include "sonine.h"
#include "test_params.h"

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
      sonine_table_options o = {SONINE_REFERENCE_PAPER, SONINE_GRAIN_MODEL_MAXWELLIAN, 0};
      ck_assert_int_eq(sonine_table_compute(&p, &o, t), 0);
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
  sonine_table_options o;
  sonine_table_options_default(&o);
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
    sonine_table_options o = {SONINE_REFERENCE_FULL, SONINE_GRAIN_MODEL_MAXWELLIAN, 0};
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

START_TEST(test_default_is_the_full_model) {
  /* NULL options and sonine_table_options_default() are the same full model: the full
   * reference, the grains' series inside the collisions, shifts on.  The default corner
   * (N, P) = (10, 11) then equals the same engine call written out by hand (the reference
   * state at P = 11 with sonine_reference_solve, a plan with grain_order = 11, the self-check
   * on): a different route through the public calls, equal to roundoff (5e-15 on ε0 ~ 1). */
  sonine_set_error_handler_off();
  sonine_params p;
  sonine_params_default(&p);
  p.alpha = p.alpha0 = 0.3;
  sonine_table_options o;
  sonine_table_options_default(&o);
  ck_assert_int_eq(o.reference_model, SONINE_REFERENCE_FULL);
  ck_assert_int_eq(o.grain_model, SONINE_GRAIN_MODEL_SONINE);
  ck_assert_int_eq(o.shifts, 1);
  ck_assert_int_eq(SONINE_TABLE_P_DEFAULT(10), 11);
  sonine_table *t = sonine_table_alloc(10, SONINE_TABLE_P_DEFAULT(10));
  ck_assert_int_eq(sonine_table_compute(&p, NULL, t), 0);
  ck_assert_int_eq(t->opt.reference_model, SONINE_REFERENCE_FULL);
  ck_assert_int_eq(t->opt.grain_model, SONINE_GRAIN_MODEL_SONINE);

  sonine_reference ref;
  sonine_state s;
  ck_assert_int_eq(sonine_reference_solve(&p, SONINE_TEST_REF(SONINE_REFERENCE_FULL, 11), &ref), 0);
  ck_assert_int_eq(sonine_state_solve(&p, &s), 0);
  sonine_engine_options eo;
  sonine_engine_options_default(&eo);
  eo.grain_order = 11;
  sonine_engine *e = sonine_engine_alloc(3, 10, &eo);
  sonine_engine_result *r = sonine_engine_result_alloc(10);
  ck_assert_int_eq(sonine_engine_solve_reference(e, &p, &s, &ref, r), 0);
  ck_assert_double_eq_tol(t->eps0_minus_1, r->eps0[9] - 1.0, 5e-15);
  /* the measured headline value, -2.50525e-4 at this point (README table) */
  ck_assert_double_eq_tol(t->eps0_minus_1, -2.50525e-4, 1e-9);

  /* shifts: the paper's linearised reference and Maxwellian grains, each alone, by hand */
  sonine_reference lin;
  ck_assert_int_eq(sonine_reference_solve(&p, SONINE_TEST_REF(SONINE_REFERENCE_PAPER, 11), &lin), 0);
  ck_assert_int_eq(sonine_engine_solve_reference(e, &p, &s, &lin, r), 0);
  ck_assert_double_eq_tol(t->shift_reference, r->eps0[9] - 1.0 - t->eps0_minus_1, 5e-15);
  sonine_engine *em = sonine_engine_alloc(3, 10, NULL);
  ck_assert_int_eq(sonine_engine_solve_reference(em, &p, &s, &ref, r), 0);
  ck_assert_double_eq_tol(t->shift_grain_model, r->eps0[9] - 1.0 - t->eps0_minus_1, 5e-15);
  /* the measurement: Maxwellian grains give -2.50434e-4, 9e-8 above the full model;
   * the shift is far outside the truncation error (which must not be read as covering it) */
  ck_assert_double_eq_tol(t->eps0_minus_1 + t->shift_grain_model, -2.50434e-4, 1e-9);
  ck_assert(fabs(t->shift_grain_model) > 100 * t->eps0_error);
  printf("default model at alpha = 0.3: eps0 - 1 = %.9e +- %.1e, shift (paper reference) %.3e, "
         "shift (Maxwellian grains) %.3e\n", t->eps0_minus_1, t->eps0_error, t->shift_reference,
         t->shift_grain_model);
  sonine_engine_free(e);
  sonine_engine_free(em);
  sonine_engine_result_free(r);
  sonine_table_free(t);
}
END_TEST

START_TEST(test_workspace_reuse_is_transparent) {
  /* A table keeps its plans and the grains' tensor across calls: a sweep that revisits a point
   * (and changes d and α in between) must reproduce the first result bit for bit. */
  sonine_set_error_handler_off();
  sonine_table *t = sonine_table_alloc(6, 7);
  sonine_params p;
  sonine_params_default(&p);
  ck_assert_int_eq(sonine_table_compute(&p, NULL, t), 0);
  const double first = t->eps0_minus_1, first_shift = t->shift_grain_model;
  sonine_params q = p;
  q.alpha = q.alpha0 = 0.8;
  q.mass_ratio = 2.0;
  ck_assert_int_eq(sonine_table_compute(&q, NULL, t), 0);
  ck_assert(t->eps0_minus_1 != first);
  ck_assert_int_eq(sonine_table_compute(&p, NULL, t), 0);
  ck_assert(t->eps0_minus_1 == first);
  ck_assert(t->shift_grain_model == first_shift);
  sonine_table_free(t);
}
END_TEST

START_TEST(test_verdict_alpha_03_04) {
  /* Issue: at the default mixture the reference coefficients b_p cross zero near p = 8 for
   * α ≈ 0.35 and decay again; the verdict must not call that a divergence, for any P_max of
   * the default table or beyond, with either reference model.  The table's error must stay
   * small there (T*, T0/T are converged to ~1e-11). */
  sonine_set_error_handler_off();
  sonine_reference_series *s = malloc(sizeof *s);
  for (int m = 0; m < 2; m++)
    for (int k = 0; k <= 10; k++) {
      sonine_params p;
      sonine_params_default(&p);
      p.alpha = p.alpha0 = 0.3 + 0.01 * k;
      for (size_t P = 5; P <= SONINE_REFERENCE_PMAX; P++) {
        const int st = sonine_reference_series_solve(&p, SONINE_TEST_REF(m, P), s);
        ck_assert_msg(st == 0, "model %d alpha %.2f P %zu: %s", m, p.alpha, P, sonine_last_error());
      }
    }
  free(s);
  sonine_params p;
  sonine_params_default(&p);
  p.alpha = p.alpha0 = 0.35;
  sonine_table *t = sonine_table_alloc(10, 11);
  ck_assert_int_eq(sonine_table_compute(&p, NULL, t), 0);
  /* the tail of the table: measured 1e-10 (README); 1e-9 leaves room for a noisier mixture */
  ck_assert(t->eps0_error < 1e-9);
  sonine_table_free(t);
}
END_TEST

START_TEST(test_verdict_true_divergence) {
  /* γ* = 0.001, α = 0.1: T/T_b ≈ 0.006, the coefficients stop decaying; the table at the
   * default P_max = N + 1 = 11 is judged with the look-ahead to P = 13, and P = 15, 16 (no
   * look-ahead possible) by the change of T*, T0/T (1e-7 per order there). */
  sonine_set_error_handler_off();
  sonine_params p;
  sonine_params_default(&p);
  p.alpha = p.alpha0 = 0.1;
  p.gamma_star.set = p.gamma0_star.set = 1;
  p.gamma_star.value = p.gamma0_star.value = 0.001;
  sonine_reference_series *s = malloc(sizeof *s);
  for (size_t P = 12; P <= SONINE_REFERENCE_PMAX; P++) {
    ck_assert_int_eq(sonine_reference_series_solve(&p, SONINE_TEST_REF(SONINE_REFERENCE_FULL, P), s), SONINE_ENOCONV);
    ck_assert_int_eq(s->decaying, 0);
    ck_assert(s->observable_change > SONINE_REFERENCE_SETTLED);
  }
  free(s);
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
  sonine_table_options o = {5, 0, 0};
  ck_assert_int_eq(sonine_table_compute(&p, &o, t), SONINE_EINVAL);
  o.reference_model = SONINE_REFERENCE_FULL;
  o.grain_model = 2;
  ck_assert_int_eq(sonine_table_compute(&p, &o, t), SONINE_EINVAL);
  ck_assert_ptr_nonnull(strstr(sonine_last_error(), "grain_model = 2"));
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
  tcase_add_test(tc, test_default_is_the_full_model);
  tcase_add_test(tc, test_workspace_reuse_is_transparent);
  tcase_add_test(tc, test_verdict_alpha_03_04);
  tcase_add_test(tc, test_verdict_true_divergence);
  tcase_add_test(tc, test_bad_sizes);
  suite_add_tcase(s, tc);
  return sonine_check_run(s);
}
