/* Order 1 and 2 of the engine against the paper's closed forms: ν1*…ν4* of (B14)–(B19) read
 * off the numerically integrated collision block, D*[2] (4.27), λ*[2] (4.29), ε0[2] (4.31),
 * the general ε[2], and D*[1], λ*[1], over a grid of mixtures in d = 2 and 3 with τ0 ≠ 1.
 * The engine's block comes from exact Gauss rules on the weak form of J0, by both the fast
 * and the angular route (no formula of
 * App. B enters), so agreement to roundoff checks (B14)–(B19) and every normalisation of the
 * engine (basis, FP block, right-hand sides, reduction D* = m0 ν D/(T n0)). */
#include <check.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check_run.h"
#include "test_params.h"
#include "sonine.h"

static void setup(void) { sonine_set_error_handler_off(); }

/* the d = 2 drag closures of these tests */
static void d2_drag(sonine_params *p) { sonine_test_set_drag(p, 1.8, 2.1); }


/* Roundoff bound.  The block elements are sums over ~10^2 nodes of O(1) terms and the closed
 * forms are sums of O(10) terms with cancellations (A_d of (B19) cancels by up to a factor
 * ~30 at the mass-ratio extremes): a few 1e-15 each way, so 1e-12 relative leaves a margin
 * of 100 while a wrong factor, sign or power of β anywhere shows at ≥ 1e-3. */
#define TOL 1e-12

START_TEST(test_second_order_grid) {
  const double mr[] = {0.1, 0.5, 1.0, 3.0, 10.0};
  const double sr[] = {0.5, 1.0, 2.0};
  const double a0[] = {0.2, 0.6, 1.0};
  const double t0[] = {0.8, 1.3};
  double worst = 0.0;
  int count = 0;
  for (int d = 2; d <= 3; d++) {
    sonine_engine *e = sonine_engine_alloc(d, 2, NULL);
    sonine_engine *e1 = sonine_engine_alloc(d, 1, NULL);
    sonine_engine_options oa;
    sonine_engine_options_default(&oa);
    oa.method = SONINE_ENGINE_ANGULAR; /* the second exact route must agree as well */
    sonine_engine *ea = sonine_engine_alloc(d, 2, &oa);
    ck_assert(ea != NULL);
    sonine_engine_result *r = sonine_engine_result_alloc(2), *r1 = sonine_engine_result_alloc(1);
    ck_assert(e && e1 && r && r1);
    for (int i = 0; i < 5; i++)
      for (int j = 0; j < 3; j++)
        for (int k = 0; k < 3; k++)
          for (int l = 0; l < 2; l++) {
            sonine_params p;
            sonine_params_default(&p);
            p.d = d;
            if (d == 2) d2_drag(&p);
            p.alpha = 0.7;
            p.alpha0 = a0[k];
            p.mass_ratio = mr[i];
            p.size_ratio = sr[j];
            p.tau0.set = 1;
            p.tau0.value = t0[l];
            sonine_state s;
            ck_assert_int_eq(sonine_state_solve(&p, &s), SONINE_SUCCESS);
            sonine_closed_form cf;
            ck_assert_int_eq(sonine_closed_form_eval(&p, &s, &cf), SONINE_SUCCESS);
            /* the state must carry the override and a nonzero c0 so that the c0 terms of
             * (4.27) and (4.31) are exercised */
            ck_assert(s.tau0 == t0[l]);
            ck_assert(fabs(s.c0) > 1e-6);

            double fp[4], K[4], rD[2], rL[2];
            ck_assert_int_eq(sonine_engine_matrix(e, &p, &s, NULL, fp, K, NULL, rD, rL),
                             SONINE_SUCCESS);
            const double a = 0.5 * d;
            double Ka[4];
            ck_assert_int_eq(sonine_engine_matrix(ea, &p, &s, NULL, NULL, Ka, NULL, NULL, NULL),
                             SONINE_SUCCESS);
            const double nu[8] = {K[0], -sqrt(a + 1.0) * K[1], -K[2] / sqrt(a + 1.0), K[3],
                                  Ka[0], -sqrt(a + 1.0) * Ka[1], -Ka[2] / sqrt(a + 1.0), Ka[3]};
            const double ref[8] = {cf.nu1, cf.nu2, cf.nu3, cf.nu4, cf.nu1, cf.nu2, cf.nu3, cf.nu4};
            for (int m = 0; m < 8; m++) {
              ck_assert_msg(sonine_test_rel(nu[m], ref[m]) < TOL, "d=%d m0/m=%g s0/s=%g a0=%g t0=%g: nu%d* "
                            "engine %.16g closed form %.16g", d, mr[i], sr[j], a0[k], t0[l],
                            m % 4 + 1, nu[m], ref[m]);
              worst = fmax(worst, sonine_test_rel(nu[m], ref[m]));
            }
            /* FP block: γ0* diagonal (1, 3) and 2γ0*(1 − T_b/T0) of (B11) below it */
            ck_assert(sonine_test_rel(fp[0], s.gamma0_star) < 1e-15 && sonine_test_rel(fp[3], 3 * s.gamma0_star) < 1e-15);
            ck_assert(fp[1] == 0.0);
            const double q = 2 * s.gamma0_star * (1 - p.Tb_star / (s.tau0 * s.T_star));
            ck_assert(fabs(-fp[2] / sqrt(a + 1.0) - q) <= 1e-14 * fabs(s.gamma0_star));

            ck_assert_int_eq(sonine_engine_solve(e, &p, &s, r), SONINE_SUCCESS);
            ck_assert_int_eq(sonine_engine_solve(e1, &p, &s, r1), SONINE_SUCCESS);
            const double got[] = {r->D_star[1], r->lambda_star[1], r->eps0[1], r->eps[1],
                                  r->D_star[0], r->lambda_star[0], r1->D_star[0],
                                  r1->lambda_star[0], r->eps0[0]};
            const double want[] = {cf.D2, cf.lambda2, cf.eps0_2, cf.eps_2, cf.D1, cf.lambda1,
                                   cf.D1, cf.lambda1, 1.0};
            const char *name[] = {"D*[2]", "lambda*[2]", "eps0[2]", "eps[2]", "D*[1]",
                                  "lambda*[1]", "D*[1] (N=1 plan)", "lambda*[1] (N=1 plan)",
                                  "eps0[1]"};
            for (int m = 0; m < 9; m++) {
              ck_assert_msg(sonine_test_rel(got[m], want[m]) < TOL, "d=%d m0/m=%g s0/s=%g a0=%g t0=%g: %s "
                            "engine %.16g closed form %.16g", d, mr[i], sr[j], a0[k], t0[l],
                            name[m], got[m], want[m]);
              worst = fmax(worst, sonine_test_rel(got[m], want[m]));
            }
            count++;
          }
    sonine_engine_free(e);
    sonine_engine_free(e1);
    sonine_engine_free(ea);
    sonine_engine_result_free(r);
    sonine_engine_result_free(r1);
  }
  printf("N = 1, 2 vs closed forms: %d points, worst relative difference %.2e\n", count, worst);
}
END_TEST

/* The paper's c0 term enters D*[2] only through row 2 of the right-hand side: with c0 forced
 * to 0 the order-2 result must equal (4.27) with c0 = 0, i.e. τ0 λ*[2]. */
START_TEST(test_c0_enters_rhs_only) {
  sonine_params p;
  sonine_params_default(&p);
  p.c0.set = 1;
  p.c0.value = 0.0;
  sonine_state s;
  ck_assert_int_eq(sonine_state_solve(&p, &s), SONINE_SUCCESS);
  sonine_engine *e = sonine_engine_alloc(3, 2, NULL);
  sonine_engine_result *r = sonine_engine_result_alloc(2);
  ck_assert_int_eq(sonine_engine_solve(e, &p, &s, r), SONINE_SUCCESS);
  /* exact identity of two solves of the same matrix: roundoff of a 2×2 LU, 1e-15 */
  ck_assert(sonine_test_rel(r->D_star[1], s.tau0 * r->lambda_star[1]) < 1e-14);
  sonine_engine_free(e);
  sonine_engine_result_free(r);
}
END_TEST

int main(void) {
  Suite *su = suite_create("engine_closed");
  TCase *tc = tcase_create("closed");
  tcase_add_checked_fixture(tc, setup, NULL);
  tcase_set_timeout(tc, 120);
  tcase_add_test(tc, test_second_order_grid);
  tcase_add_test(tc, test_c0_enters_rhs_only);
  suite_add_tcase(su, tc);
  return sonine_check_run(su);
}
