/* The public nested solve on a caller's matrix (sonine_engine_nested_solve), against values
 * worked out by hand, and the plan's own solve on the matrix that sonine_engine_matrix returns
 * (the same nested solves must give the same numbers from the blocks the engine exposes). */
#include <check.h>
#include <math.h>
#include <string.h>

#include "check_run.h"
#include "sonine.h"

START_TEST(test_by_hand) {
  /* K = [[2, 1], [1, 3]], r_D = (1, 1/2), r_λ = (1, 0) by hand (Cramer, det = 5):
   * order 1: x0 = y0 = 1/2; order 2: x0 = (3 - 1/2)/5 = 1/2, y0 = 3/5.  d = 3: √(d/2) = √1.5. */
  sonine_set_error_handler_off();
  const double K[4] = {2, 1, 1, 3}, rD[2] = {1, 0.5}, rL[2] = {1, 0};
  const double tau0 = 1.25, TT = 0.8, sa = sqrt(1.5);
  sonine_engine_result *r = sonine_engine_result_alloc(2);
  ck_assert_int_eq(sonine_engine_nested_solve(K, rD, rL, 3, tau0, TT, 1e12, r), 0);
  ck_assert_uint_eq(r->n_valid, 2);
  const double want[2][2] = {{0.5, 0.5}, {0.5, 0.6}}; /* (x0, y0) per order */
  for (int n = 0; n < 2; n++) {
    const double D = tau0 * want[n][0] / sa, L = want[n][1] / sa;
    /* 1e-15: a 2x2 LU with pivoting, a few roundings */
    ck_assert_double_eq_tol(r->D_star[n], D, 1e-15);
    ck_assert_double_eq_tol(r->lambda_star[n], L, 1e-15);
    ck_assert_double_eq_tol(r->eps[n], TT * D / L, 1e-15);
    ck_assert_double_eq_tol(r->eps0[n], D / (tau0 * L), 1e-15);
  }
  /* cond of [[2,1],[1,3]]: eigenvalues (5 ± √5)/2, symmetric, so their ratio */
  ck_assert_double_eq_tol(r->cond[1], (5 + sqrt(5.0)) / (5 - sqrt(5.0)), 1e-13);
  /* A singular second block stops the sequence after order 1: ELOSS, NaN beyond */
  const double S[4] = {1, 2, 2, 4};
  ck_assert_int_eq(sonine_engine_nested_solve(S, rD, rL, 3, tau0, TT, 1e12, r), SONINE_ELOSS);
  ck_assert_uint_eq(r->n_valid, 1);
  ck_assert(isnan(r->D_star[1]));
  /* singular at order 1; bad arguments name themselves */
  const double Z[4] = {0, 0, 0, 0};
  ck_assert_int_eq(sonine_engine_nested_solve(Z, rD, rL, 3, tau0, TT, 1e12, r), SONINE_ESING);
  ck_assert_int_eq(sonine_engine_nested_solve(K, rD, rL, 3, -1.0, TT, 1e12, r), SONINE_EDOM);
  ck_assert_ptr_nonnull(strstr(sonine_last_error(), "tau0"));
  ck_assert_int_eq(sonine_engine_nested_solve(K, rD, rL, 4, tau0, TT, 1e12, r), SONINE_EDIM);
  ck_assert_int_eq(sonine_engine_nested_solve(NULL, rD, rL, 3, tau0, TT, 1e12, r), SONINE_EINVAL);
  sonine_engine_result_free(r);
}
END_TEST

START_TEST(test_plan_matrix_round_trip) {
  /* The plan's solve and the public nested solve on the plan's own blocks agree to roundoff
   * (1e-14 relative: the same LU on the same numbers, summed in the same order). */
  sonine_params p;
  sonine_params_default(&p);
  sonine_state s;
  ck_assert_int_eq(sonine_state_solve(&p, &s), 0);
  const size_t N = 8;
  sonine_engine *e = sonine_engine_alloc(3, N, NULL);
  sonine_engine_result *a = sonine_engine_result_alloc(N), *b = sonine_engine_result_alloc(N);
  double fp[64], coll[64], rD[8], rL[8], K[64];
  ck_assert_int_eq(sonine_engine_matrix(e, &p, &s, NULL, fp, coll, NULL, rD, rL), 0);
  for (int i = 0; i < 64; i++) K[i] = fp[i] + coll[i];
  ck_assert_int_eq(sonine_engine_solve(e, &p, &s, a), 0);
  ck_assert_int_eq(sonine_engine_nested_solve(K, rD, rL, 3, s.tau0, s.T_star / p.Tb_star, 1e12, b), 0);
  for (size_t n = 0; n < N; n++) {
    ck_assert_double_eq_tol(b->D_star[n], a->D_star[n], 1e-14 * a->D_star[n]);
    ck_assert_double_eq_tol(b->eps0[n], a->eps0[n], 1e-14);
  }
  sonine_engine_free(e);
  sonine_engine_result_free(a);
  sonine_engine_result_free(b);
}
END_TEST

int main(void) {
  Suite *s = suite_create("engine_nested");
  TCase *tc = tcase_create("core");
  tcase_add_test(tc, test_by_hand);
  tcase_add_test(tc, test_plan_matrix_round_trip);
  suite_add_tcase(s, tc);
  return sonine_check_run(s);
}
