#include "spectrum_check.h"

#include <check.h>
#include <math.h>
#include <stdlib.h>
#include "test_params.h"

void spectrum_theory_ratios(const sonine_params *p, size_t N, const sonine_dsmc_spectrum_result *r,
                            double *D_ratio, double *lambda_ratio) {
  sonine_state s;
  ck_assert_int_eq(sonine_state_solve(p, &s), SONINE_SUCCESS);
  const size_t P = N + 1 < 2 ? 2 : N + 1;
  sonine_reference ref;
  ck_assert_int_eq(sonine_reference_solve(p, SONINE_TEST_REF(SONINE_REFERENCE_FULL, P), &ref), SONINE_SUCCESS);
  sonine_engine_options eo;
  sonine_engine_options_default(&eo);
  eo.grain_order = P;
  sonine_engine *e = sonine_engine_alloc(p->d, N, &eo);
  ck_assert_ptr_nonnull(e);
  sonine_spectrum *sp = sonine_spectrum_alloc(e, p, &s, &ref, NULL);
  ck_assert_msg(sp != NULL, "%s", sonine_last_error());
  const size_t nt = r->nt, nw = r->nomega;
  double *C = malloc(nt * sizeof *C), *R = malloc(nt * sizeof *R);
  double *cr = malloc(4 * nw * sizeof *cr), *ci = cr + nw, *lr = ci + nw, *li = lr + nw;
  ck_assert(C && R && cr);
  ck_assert_int_eq(sonine_spectrum_time(sp, N, nt, r->t_star, C, R, NULL, NULL), SONINE_SUCCESS);
  ck_assert_int_eq(sonine_dsmc_spectrum_estimate(C, nt, r->h_star, nw, r->omega, cr, ci), 0);
  ck_assert_int_eq(sonine_dsmc_spectrum_estimate(R, nt, r->h_star, nw, r->omega, lr, li), 0);
  for (size_t j = 0; j < nw; j++) {
    D_ratio[j] = cr[j] / cr[0];
    lambda_ratio[j] = lr[j] / lr[0];
  }
  free(C);
  free(R);
  free(cr);
  sonine_spectrum_free(sp);
  sonine_engine_free(e);
}

void spectrum_pick(const sonine_dsmc_spectrum_result *r, size_t nw, const double *omega,
                   size_t *idx) {
  for (size_t k = 0; k < nw; k++) {
    size_t best = 0;
    for (size_t j = 1; j < r->nomega; j++)
      if (fabs(r->omega[j] - omega[k]) < fabs(r->omega[best] - omega[k])) best = j;
    idx[k] = best;
  }
}
