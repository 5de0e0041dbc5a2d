/* The engine on the reference state to arbitrary order (sonine_reference.h).  Anchors: the
 * paper's model at P = 2 is the linearised state of sonine_state_solve (same b2 = c0, τ0), so
 * the engine must give the same table; elastic reference (all b_p = 0) keeps ε0 = 1; and ε0
 * converges jointly in the engine order N and the reference order P. */
#include <check.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check_run.h"
#include "test_params.h"
#include "sonine.h"

static void setup(void) { sonine_set_error_handler_off(); }

START_TEST(test_paper_model_p2) {
  sonine_params p;
  sonine_params_default(&p);
  sonine_state s;
  ck_assert_int_eq(sonine_state_solve(&p, &s), SONINE_SUCCESS);
  sonine_reference ref;
  ck_assert_int_eq(sonine_reference_solve(&p, SONINE_TEST_REF(SONINE_REFERENCE_PAPER, 2), &ref), SONINE_SUCCESS);
  sonine_engine *e = sonine_engine_alloc(3, 8, NULL);
  sonine_engine_result *r0 = sonine_engine_result_alloc(8), *r1 = sonine_engine_result_alloc(8);
  ck_assert_int_eq(sonine_engine_solve(e, &p, &s, r0), SONINE_SUCCESS);
  ck_assert_int_eq(sonine_engine_solve_reference(e, &p, &s, &ref, r1), SONINE_SUCCESS);
  /* two independent solvers of the same equations ((3.14)–(3.15) vs the p = 1, 2 moments):
   * their τ0, c0 agree to the root tolerances (~1e-12), which the engine passes on with
   * O(1) factors; ε0 − 1 ~ 1e-4 is a difference, so compare it absolutely */
  for (int i = 0; i < 8; i++) {
    ck_assert_msg(sonine_test_rel(r1->D_star[i], r0->D_star[i]) < 1e-10, "N=%d D* %.15g vs %.15g", i + 1,
                  r1->D_star[i], r0->D_star[i]);
    ck_assert(fabs(r1->eps0[i] - r0->eps0[i]) < 1e-11);
  }
  sonine_engine_free(e);
  sonine_engine_result_free(r0);
  sonine_engine_result_free(r1);
}
END_TEST

START_TEST(test_joint_convergence) {
  sonine_params p;
  sonine_params_default(&p);
  sonine_state s;
  ck_assert_int_eq(sonine_state_solve(&p, &s), SONINE_SUCCESS);
  const size_t N = 12;
  sonine_engine_options o;
  sonine_engine_options_default(&o);
  sonine_engine *e = sonine_engine_alloc(3, N, &o);
  o.grain_order = 10; /* the grains' own Sonine series inside the collision integrals */
  sonine_engine *eg = sonine_engine_alloc(3, N, &o);
  sonine_engine_result *r = sonine_engine_result_alloc(N), *rg = sonine_engine_result_alloc(N);
  double last = 0, lastg = 0, prev = 0, prevg = 0;
  printf("default case, full reference model: P, b_3, eps0[N=12]-1 (Maxwellian grains in the "
         "collision block), eps0[N=12]-1 (grains to a_10)\n");
  for (size_t P = 2; P <= 10; P++) {
    sonine_reference ref;
    ck_assert_int_eq(sonine_reference_solve(&p, SONINE_TEST_REF(SONINE_REFERENCE_FULL, P), &ref), SONINE_SUCCESS);
    ck_assert_int_eq(sonine_engine_solve_reference(e, &p, &s, &ref, r), SONINE_SUCCESS);
    ck_assert_int_eq(sonine_engine_solve_reference(eg, &p, &s, &ref, rg), SONINE_SUCCESS);
    printf("  %2zu %+.4e %+.8e %+.8e\n", P, P >= 3 ? ref.b[3] : 0.0, r->eps0[N - 1] - 1,
           rg->eps0[N - 1] - 1);
    prev = last;
    prevg = lastg;
    last = r->eps0[N - 1] - 1;
    lastg = rg->eps0[N - 1] - 1;
  }
  /* converged in P to 1e-3 of the deviation itself (measured: successive changes fall ~3×
   * per order, 4.5e-11 = 3e-7 of the deviation at P = 10) */
  ck_assert(fabs(last - prev) < 1e-3 * fabs(last));
  ck_assert(fabs(lastg - prevg) < 1e-3 * fabs(lastg));
  /* the higher b_p matter: with b_2 alone ε0 − 1 differs by more than 0.5 % */
  ck_assert_int_eq(sonine_engine_solve(e, &p, &s, r), SONINE_SUCCESS);
  ck_assert(fabs((r->eps0[N - 1] - 1) - last) > 5e-3 * fabs(last));
  sonine_engine_free(e);
  sonine_engine_free(eg);
  sonine_engine_result_free(r);
  sonine_engine_result_free(rg);
}
END_TEST

/* Elastic reference: every b_p, a_p vanishes, so ε0 = 1 at every N with any grain order. */
START_TEST(test_elastic_reference) {
  sonine_params p;
  sonine_params_default(&p);
  p.alpha = p.alpha0 = 1.0;
  sonine_state s;
  ck_assert_int_eq(sonine_state_solve(&p, &s), SONINE_SUCCESS);
  sonine_reference ref;
  ck_assert_int_eq(sonine_reference_solve(&p, SONINE_TEST_REF(SONINE_REFERENCE_FULL, 6), &ref), SONINE_SUCCESS);
  sonine_engine_options o;
  sonine_engine_options_default(&o);
  o.grain_order = 6;
  sonine_engine *e = sonine_engine_alloc(3, 10, &o);
  sonine_engine_result *r = sonine_engine_result_alloc(10);
  ck_assert_int_eq(sonine_engine_solve_reference(e, &p, &s, &ref, r), SONINE_SUCCESS);
  /* the reference solver's coefficients are roundoff (~1e-14) here; cond ≤ 20 */
  for (int i = 0; i < 10; i++) ck_assert(fabs(r->eps0[i] - 1) < 1e-12);
  sonine_reference bad = ref;
  bad.d = 2;
  ck_assert_int_eq(sonine_engine_solve_reference(e, &p, &s, &bad, r), SONINE_EINVAL);
  sonine_engine_free(e);
  sonine_engine_result_free(r);
}
END_TEST

int main(void) {
  Suite *su = suite_create("engine_reference");
  TCase *tc = tcase_create("reference");
  tcase_add_checked_fixture(tc, setup, NULL);
  tcase_set_timeout(tc, 120);
  tcase_add_test(tc, test_paper_model_p2);
  tcase_add_test(tc, test_joint_convergence);
  tcase_add_test(tc, test_elastic_reference);
  suite_add_tcase(su, tc);
  return sonine_check_run(su);
}
