/* Helpers of the DSMC tests. */
#include "dsmc_check.h"

#include <check.h>
#include <math.h>
#include <stdio.h>

void dsmc_short_options(sonine_dsmc_options *o, double msd_window, unsigned long seed) {
  sonine_dsmc_options_default(o);
  o->grains = 5000;
  o->intruders = 6000;
  o->time = 80.0;
  o->warmup = 5.0;
  o->msd_window = msd_window;
  o->vacf_time = 5.0;
  o->vacf_intruders = 500;
  o->field = 0.1;
  o->seed = seed;
}

void dsmc_run_ok(const sonine_params *p, const sonine_dsmc_options *o, sonine_dsmc_result *r) {
  sonine_dsmc *w = sonine_dsmc_alloc(p, o);
  ck_assert_msg(w != NULL, "alloc: %s", sonine_last_error());
  ck_assert_int_eq(sonine_dsmc_run(w, r), SONINE_SUCCESS);
  sonine_dsmc_free(w);
}

void dsmc_within(const char *what, sonine_dsmc_estimate e, double expect, double extra) {
  ck_assert_msg(e.n > 0, "%s not measured", what);
  ck_assert_msg(isfinite(e.value) && isfinite(e.err) && e.err > 0.0, "%s: bad estimate", what);
  const double tol = DSMC_Z_TOL * e.err + extra;
  fprintf(stderr, "  %-28s %.6g +- %.2g   expected %.6g   (|diff| = %.2g, tol %.2g)\n", what,
          e.value, e.err, expect, fabs(e.value - expect), tol);
  ck_assert_msg(fabs(e.value - expect) <= tol, "%s = %.6g +- %.2g, expected %.6g (tol %.2g)",
                what, e.value, e.err, expect, tol);
}

void dsmc_vs_theory(const sonine_params *p, const sonine_dsmc_result *r, double rel_T,
                    double abs_c, double rel_tau, double rel_tr) {
  sonine_state s;
  ck_assert_int_eq(sonine_state_solve(p, &s), SONINE_SUCCESS);
  sonine_closed_form cf;
  ck_assert_int_eq(sonine_closed_form_eval(p, &s, &cf), SONINE_SUCCESS);
  fprintf(stderr, "m0/m = %g, alpha = %g, alpha0 = %g, phi = %g:\n", p->mass_ratio, p->alpha,
          p->alpha0, p->phi);
  dsmc_within("T*", r->T_star, s.T_star, rel_T * s.T_star);
  dsmc_within("c", r->c, s.c, abs_c);
  dsmc_within("T0/T", r->T0_over_T, s.tau0, rel_tau * s.tau0);
  dsmc_within("c0", r->c0, s.c0, abs_c);
  dsmc_within("D* vs D*[2]", r->D_star, cf.D2, rel_tr * cf.D2);
  dsmc_within("lambda* vs lambda*[2]", r->lambda_star, cf.lambda2, rel_tr * cf.lambda2);
  dsmc_within("eps vs eps[2]", r->eps, cf.eps_2, rel_tr * cf.eps_2);
  dsmc_within("eps0 vs eps0[2]", r->eps0, cf.eps0_2, rel_tr);
}

void dsmc_engine_converged(const sonine_params *p, const sonine_state *s, size_t N, double *D,
                           double *L) {
  sonine_engine *e = sonine_engine_alloc(3, N, NULL);
  sonine_engine_result *er = sonine_engine_result_alloc(N);
  ck_assert_ptr_nonnull(e);
  ck_assert_ptr_nonnull(er);
  ck_assert_int_eq(sonine_engine_solve(e, p, s, er), 0);
  *D = er->D_star[N - 1];
  *L = er->lambda_star[N - 1];
  ck_assert(fabs(er->D_star[N - 1] - er->D_star[N - 2]) < 1e-8 * *D);
  sonine_engine_result_free(er);
  sonine_engine_free(e);
}
