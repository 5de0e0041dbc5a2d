/* Consistent closures and derived quantities:
 * - closures that follow: a user χ (value or callback) carries χ0 with it, a user R carries
 *   R0; checked by the exact identity of mechanically equal intruders (m0 = m, σ0 = σ,
 *   α0 = α are grains: T0 = T, c0 = c, and b_p = a_p of the reference state to order P);
 * - α0 follows α through one public call;
 * - the derived cumulants c, c0 are range-checked like inputs, against bounds verified here
 *   from their definitions (the minimum of L_2, a distribution of one speed);
 * - a state solved for other parameters is refused by the engine and the closed forms;
 * - messages print enough digits to show a violated bound. */
#include <check.h>
#include <gsl/gsl_sf_laguerre.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check_run.h"
#include "sonine.h"
#include "test_params.h"

static void setup(void) { sonine_set_error_handler_off(); }

static double const_closure(const sonine_params *p, void *ctx) {
  (void)p;
  return *(const double *)ctx;
}

/* A φ-dependent user χ (not the default's form): 1/(1 − φ)². */
static double chi_callback(const sonine_params *p, void *ctx) {
  (void)ctx;
  return 1.0 / ((1.0 - p->phi) * (1.0 - p->phi));
}

/* Mechanically equal intruders: the intruders are grains, so the two temperature balances
 * and the two cumulant equations are the same equations.  The tolerance: T* and τ0 are
 * refined to 1e-15 relative by separate root finders (different brackets, different
 * iteration counts) on identical functions, so they agree to a few 1e-15. */
#define EQUAL_TOL 1e-13

/* The moment equations of the reference state at order P (Newton for the grains, a secant
 * in τ0 for the intruders, tolerances ~1e-14) solve identical systems for a_p and b_p. */
#define REF_TOL 1e-11

static void check_equal_intruders(const sonine_params *p, const char *what) {
  sonine_state s;
  ck_assert_msg(sonine_state_solve(p, &s) == SONINE_SUCCESS, "%s: %s", what, sonine_last_error());
  ck_assert_msg(s.closures.chi0 == s.closures.chi && s.closures.R0 == s.closures.R,
                "%s: chi0 = %.17g chi = %.17g R0 = %.17g R = %.17g", what, s.closures.chi0,
                s.closures.chi, s.closures.R0, s.closures.R);
  ck_assert_msg(fabs(s.tau0 - 1.0) < EQUAL_TOL, "%s: T0/T = %.17g", what, s.tau0);
  ck_assert_msg(fabs(s.c0 - s.c) < EQUAL_TOL, "%s: c0 = %.17g, c = %.17g", what, s.c0, s.c);
  ck_assert_msg(fabs(s.gamma0_star - s.gamma_star) < EQUAL_TOL * s.gamma_star,
                "%s: gamma0* = %.17g gamma* = %.17g", what, s.gamma0_star, s.gamma_star);
  for (int model = SONINE_REFERENCE_PAPER; model <= SONINE_REFERENCE_FULL; model++) {
    sonine_reference ref;
    const size_t P = 6;
    ck_assert_msg(sonine_reference_solve(p, SONINE_TEST_REF(model, P), &ref) == SONINE_SUCCESS, "%s: %s", what,
                  sonine_last_error());
    ck_assert_msg(fabs(ref.tau0 - 1.0) < REF_TOL, "%s, model %d: T0/T = %.17g", what, model,
                  ref.tau0);
    for (size_t k = 2; k <= P; k++)
      ck_assert_msg(fabs(ref.b[k] - ref.a[k]) < REF_TOL, "%s, model %d: b_%zu = %.17g, a_%zu = %.17g",
                    what, model, k, ref.b[k], k, ref.a[k]);
  }
}

START_TEST(test_equal_intruders_user_closures) {
  double chi = 1.5, R = 3.0;
  for (int d = 2; d <= 3; d++)
    for (int how = 0; how < 3; how++) {
      sonine_params p;
      sonine_params_default(&p);
      p.d = d;
      p.mass_ratio = 1.0;
      p.size_ratio = 1.0;
      p.alpha = 0.4;
      sonine_params_follow_alpha(&p);
      if (how == 0) { /* by value */
        p.chi = (sonine_closure){SONINE_CLOSURE_VALUE, chi, NULL, NULL};
        p.R = (sonine_closure){SONINE_CLOSURE_VALUE, R, NULL, NULL};
      } else if (how == 1) { /* by callback */
        p.chi = (sonine_closure){SONINE_CLOSURE_FUNCTION, 0.0, const_closure, &chi};
        p.R = (sonine_closure){SONINE_CLOSURE_FUNCTION, 0.0, const_closure, &R};
      } else { /* a φ-dependent callback χ, R by value */
        p.chi = (sonine_closure){SONINE_CLOSURE_FUNCTION, 0.0, chi_callback, NULL};
        p.R = (sonine_closure){SONINE_CLOSURE_VALUE, R, NULL, NULL};
      }
      char what[64];
      snprintf(what, sizeof what, "d = %d, closures %s", d,
               how == 0 ? "by value" : how == 1 ? "by callback" : "by a phi callback");
      check_equal_intruders(&p, what);
    }
  /* only χ replaced, R default (d = 3) */
  sonine_params p;
  sonine_params_default(&p);
  p.mass_ratio = 1.0;
  p.chi = (sonine_closure){SONINE_CLOSURE_VALUE, chi, NULL, NULL};
  check_equal_intruders(&p, "chi = 1.5 alone");
  /* the defaults themselves */
  sonine_params_default(&p);
  p.mass_ratio = 1.0;
  check_equal_intruders(&p, "default closures");
  /* the reproducer: chi = 1.5, mass_ratio = 1 gave T0/T = 1.0115 while χ0 kept its default */
}
END_TEST

/* Control: with χ0 held at the default while χ is replaced, the intruders are not grains, and
 * the identity fails (so the test above can fail). */
START_TEST(test_equal_intruders_control) {
  sonine_params p;
  sonine_params_default(&p);
  p.mass_ratio = 1.0;
  p.chi = (sonine_closure){SONINE_CLOSURE_VALUE, 1.5, NULL, NULL};
  sonine_closure_values v;
  sonine_params q;
  sonine_params_default(&q);
  ck_assert_int_eq(sonine_params_closures_eval(&q, &v), SONINE_SUCCESS);
  p.chi0 = (sonine_closure){SONINE_CLOSURE_VALUE, v.chi0, NULL, NULL}; /* the old behaviour */
  sonine_state s;
  ck_assert_int_eq(sonine_state_solve(&p, &s), SONINE_SUCCESS);
  ck_assert_msg(fabs(s.tau0 - 1.0) > 1e-3, "T0/T = %.17g", s.tau0);
}
END_TEST

/* σ0 ≠ σ: a user χ rescales the default mixture χ0 so that χ0/χ keeps its default value;
 * hand-evaluated (3.16) ÷ (2.18.1) and Jenkins–Mancini ÷ Henderson. */
START_TEST(test_chi0_follows_at_other_sizes) {
  const double phi = 0.2, sr = 2.0, q = 1.0 - phi;
  const double s3 = sr / (1.0 + sr), s2 = 2.0 * sr / (1.0 + sr);
  const double ratio3 = (1.0 / q + 3.0 * s3 * phi / (q * q) + 2.0 * s3 * s3 * phi * phi / (q * q * q)) /
                        ((1.0 - 0.5 * phi) / (q * q * q));
  const double ratio2 = (1.0 / q + (9.0 / 16.0) * s2 * phi / (q * q)) / ((1.0 - 7.0 * phi / 16.0) / (q * q));
  for (int d = 2; d <= 3; d++) {
    sonine_params p;
    sonine_params_default(&p);
    p.d = d;
    p.phi = phi;
    p.size_ratio = sr;
    p.chi = (sonine_closure){SONINE_CLOSURE_VALUE, 2.5, NULL, NULL};
    p.gamma0_star = (sonine_override){1, 1.0}; /* d = 2: no R0 needed */
    p.gamma_star = (sonine_override){1, 1.0};
    sonine_closure_values v;
    ck_assert_int_eq(sonine_params_closures_eval(&p, &v), SONINE_SUCCESS);
    const double want = 2.5 * (d == 3 ? ratio3 : ratio2);
    /* a dozen operations on each side: a few ulp */
    ck_assert_double_eq_tol(v.chi0, want, 1e-14 * want);
    /* an explicit χ0 never follows */
    p.chi0 = (sonine_closure){SONINE_CLOSURE_VALUE, 1.25, NULL, NULL};
    ck_assert_int_eq(sonine_params_closures_eval(&p, &v), SONINE_SUCCESS);
    ck_assert(v.chi0 == 1.25);
  }
}
END_TEST

START_TEST(test_follow_alpha) {
  sonine_params p;
  sonine_params_default(&p);
  p.alpha = 0.37;
  ck_assert(p.alpha0 == 0.5);
  sonine_params_follow_alpha(&p);
  ck_assert(p.alpha0 == 0.37);
  sonine_params_follow_alpha(NULL); /* must not crash */
}
END_TEST

/* The bounds of SONINE_CUMULANT_MIN/MAX from their definitions. */
START_TEST(test_cumulant_bounds_from_definitions) {
  for (int d = 2; d <= 3; d++) {
    const double a = 0.5 * d - 1.0;
    /* f_M (1 + c L_2) ≥ 0 for all x iff 1 + c min L_2 ≥ 0: minimum on a fine grid; the grid
     * step 1e-4 puts the parabola's minimum within 1e-8 of the grid's. */
    double lmin = INFINITY;
    for (double x = 0.0; x < 10.0; x += 1e-4) lmin = fmin(lmin, gsl_sf_laguerre_2(a, x));
    ck_assert_double_eq_tol(-1.0 / lmin, SONINE_CUMULANT_MAX(d), 1e-7);
    /* all particles at one speed v: ⟨v⁴⟩ = ⟨v²⟩², the smallest possible ⟨v⁴⟩; with
     * ⟨v⁴⟩_M = d(d+2)(T/m)², ⟨v²⟩ = d T/m: c = d/(d+2) − 1 exactly in binary for d = 2 */
    const double c_shell = (double)(d * d) / (d * (d + 2.0)) - 1.0;
    ck_assert_double_eq_tol(c_shell, SONINE_CUMULANT_MIN(d), 1e-15);
  }
}
END_TEST

/* Derived c0 from the τ0 override (issue reproducers): refused with EDOM naming τ0. */
START_TEST(test_derived_c0_range) {
  const double bad[] = {1e-4, 0.1, 2.0, 100.0};
  const char *needle[] = {"c0 = 898005", "c0 = 10.39", "c0 = -0.459", "c0 = -0.688"};
  for (int i = 0; i < 4; i++) {
    sonine_params p;
    sonine_params_default(&p);
    p.tau0 = (sonine_override){1, bad[i]};
    sonine_state s;
    EXPECT_FAIL(sonine_state_solve(&p, &s), SONINE_EDOM, needle[i]);
    ck_assert_msg(strncmp(sonine_last_error(), "tau0 = ", 7) == 0, "%s", sonine_last_error());
    ck_assert_msg(strstr(sonine_last_error(), "(-0.4, 0.8)") != NULL, "%s", sonine_last_error());
    /* with c0 given as well, the state is the user's choice and is accepted */
    p.c0 = (sonine_override){1, 0.0};
    ck_assert_int_eq(sonine_state_solve(&p, &s), SONINE_SUCCESS);
  }
  /* inside the range: accepted (τ0 = 1 gives c0 = 0.019) */
  sonine_params p;
  sonine_params_default(&p);
  p.tau0 = (sonine_override){1, 1.0};
  sonine_state s;
  ck_assert_int_eq(sonine_state_solve(&p, &s), SONINE_SUCCESS);
  ck_assert(s.c0 > -0.4 && s.c0 < 0.8);
  /* two overrides together (a strong bath pins c0 near T_b/T0 − 1 = 1.19): both named */
  sonine_params_default(&p);
  p.gamma0_star = (sonine_override){1, 100.0};
  p.tau0 = (sonine_override){1, 0.5};
  EXPECT_FAIL(sonine_state_solve(&p, &s), SONINE_EDOM, "tau0 = 0.5, gamma0_star = 100 give c0 = ");
  /* a user's c0 override keeps its documented range (−1, 1), not the derived one */
  sonine_params_default(&p);
  p.c0 = (sonine_override){1, -0.9};
  ck_assert_int_eq(sonine_state_solve(&p, &s), SONINE_SUCCESS);
  p.c0 = (sonine_override){1, 1.0};
  EXPECT_FAIL(sonine_state_solve(&p, &s), SONINE_EDOM, "override c0 = 1 is outside its valid range (-1, 1)");
}
END_TEST

/* Every natural state of a wide scan (no override, default closures) has admissible c, c0:
 * the range refuses only forced states.  The scan bounds are those stated in the header. */
START_TEST(test_natural_states_admissible) {
  const double mr[] = {1e-6, 1e-3, 0.1, 1.0, 10.0, 1e3, 1e6}, al[] = {0.01, 0.3, 0.7, 1.0};
  const double ph[] = {1e-4, 0.1, 0.5}, sr[] = {0.01, 1.0, 100.0}, tb[] = {1e-3, 1.0, 1e3};
  int solved = 0;
  for (int d = 2; d <= 3; d++)
    for (int a = 0; a < 4; a++)
      for (int a0 = 0; a0 < 4; a0++)
        for (int m = 0; m < 7; m++)
          for (int f = 0; f < 3; f++)
            for (int s = 0; s < 3; s++)
              for (int t = 0; t < 3; t++) {
                sonine_params p;
                sonine_params_default(&p);
                p.d = d;
                if (d == 2) p.R = (sonine_closure){SONINE_CLOSURE_VALUE, 2.0, NULL, NULL};
                if (d == 2) p.R0 = p.R;
                p.alpha = al[a];
                p.alpha0 = al[a0];
                p.mass_ratio = mr[m];
                p.phi = ph[f];
                p.size_ratio = sr[s];
                p.Tb_star = tb[t];
                sonine_state st;
                int status = sonine_state_solve(&p, &st);
                ck_assert_msg(status != SONINE_EDOM && status != SONINE_ENOCONV, "%s",
                              sonine_last_error());
                solved += status == SONINE_SUCCESS;
              }
  ck_assert_int_gt(solved, 3000); /* most of the 4536 points have a state */
}
END_TEST

/* The engine and the closed forms refuse a state solved for other parameters. */
START_TEST(test_state_consistency) {
  sonine_params p;
  sonine_params_default(&p);
  p.alpha = p.alpha0 = 0.3;
  sonine_state s;
  ck_assert_int_eq(sonine_state_solve(&p, &s), SONINE_SUCCESS);
  ck_assert_int_eq(sonine_state_check(&s, &p), SONINE_SUCCESS);
  sonine_engine *e = sonine_engine_alloc(3, 4, NULL);
  sonine_engine_result *r = sonine_engine_result_alloc(4);
  ck_assert_int_eq(sonine_engine_solve(e, &p, &s, r), SONINE_SUCCESS);
  sonine_params q = p;
  q.alpha = 0.35;
  EXPECT_FAIL(sonine_engine_solve(e, &q, &s, r), SONINE_EINVAL,
              "state was solved for alpha = 0.3, not for alpha = 0.35");
  sonine_closed_form cf;
  EXPECT_FAIL(sonine_closed_form_eval(&q, &s, &cf), SONINE_EINVAL, "alpha = 0.35");
  double D, L;
  EXPECT_FAIL(sonine_closed_form_imm(&q, &s, &D, &L), SONINE_EINVAL, "alpha = 0.35");
  q = p;
  q.tau0 = (sonine_override){1, 1.0};
  EXPECT_FAIL(sonine_engine_solve(e, &q, &s, r), SONINE_EINVAL, "tau0");
  q = p;
  double chi = 1.4;
  q.chi = (sonine_closure){SONINE_CLOSURE_FUNCTION, 0.0, const_closure, &chi};
  EXPECT_FAIL(sonine_state_check(&s, &q), SONINE_EINVAL, "closure chi");
  /* a state that sonine_state_solve() never filled */
  sonine_state z;
  memset(&z, 0, sizeof z);
  EXPECT_FAIL(sonine_engine_solve(e, &p, &z, r), SONINE_EINVAL, "not filled by sonine_state_solve");
  /* the reference route passes through the same check */
  sonine_reference ref;
  ck_assert_int_eq(sonine_reference_solve(&p, SONINE_TEST_REF(SONINE_REFERENCE_FULL, 3), &ref), SONINE_SUCCESS);
  q = p;
  q.phi = 0.2;
  EXPECT_FAIL(sonine_engine_solve_reference(e, &q, &s, &ref, r), SONINE_EINVAL, "phi = 0.1");
  EXPECT_FAIL(sonine_state_check(NULL, &p), SONINE_EINVAL, "NULL");
  sonine_engine_result_free(r);
  sonine_engine_free(e);
}
END_TEST

/* Values in messages carry the digits that show the violation. */
START_TEST(test_message_digits) {
  sonine_params p;
  sonine_params_default(&p);
  p.phi = 0.5000001;
  EXPECT_FAIL(sonine_params_check(&p), SONINE_EDOM, "phi = 0.5000001 is outside");
  sonine_params_default(&p);
  p.alpha = 1.0000000000000002; /* one ulp above 1 */
  EXPECT_FAIL(sonine_params_check(&p), SONINE_EDOM, "alpha = 1.0000000000000002 is outside");
  sonine_params_default(&p);
  p.c0 = (sonine_override){1, -1.0 - 1e-12};
  EXPECT_FAIL(sonine_params_check(&p), SONINE_EDOM, "c0 = -1.000000000001 is");
  /* round numbers stay short */
  p.c0.value = 2.0;
  EXPECT_FAIL(sonine_params_check(&p), SONINE_EDOM, "c0 = 2 is");
}
END_TEST

int main(void) {
  Suite *s = suite_create("closures");
  TCase *tc = tcase_create("core");
  tcase_set_timeout(tc, 60);
  tcase_add_checked_fixture(tc, setup, NULL);
  tcase_add_test(tc, test_equal_intruders_user_closures);
  tcase_add_test(tc, test_equal_intruders_control);
  tcase_add_test(tc, test_chi0_follows_at_other_sizes);
  tcase_add_test(tc, test_follow_alpha);
  tcase_add_test(tc, test_cumulant_bounds_from_definitions);
  tcase_add_test(tc, test_derived_c0_range);
  tcase_add_test(tc, test_natural_states_admissible);
  tcase_add_test(tc, test_state_consistency);
  tcase_add_test(tc, test_message_digits);
  suite_add_tcase(s, tc);
  return sonine_check_run(s);
}
