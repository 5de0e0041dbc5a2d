/* The full reference state (Sonine order P = 10, nonlinear) against DSMC: T*, c, T0/T and c0
 * of the same kinetic equations by a route that never expands in Sonine polynomials.  Long:
 * the cumulants are ~5e-3 and need ~1e-3 errors, i.e. a few hundred mean free times of 10^5
 * grains; run with `ctest -L long`. */
#include <check.h>
#include <math.h>

#include "check_run.h"
#include "dsmc_check.h"
#include "test_params.h"

/* Tolerance: 4 standard errors of the run (dsmc_within) plus the time-step error at
 * Δt = 0.025, O(Δt²): a quarter of what docs/dsmc.md measures at Δt = 0.05, i.e. 3e-5 in T*
 * and 5e-5 in T0/T; none for c, c0, whose step error is below their statistical error.  The
 * reference series itself is converged far beyond this (T* changes by 2e-13 past P = 9). */

START_TEST(test_reference_vs_dsmc) {
  const double masses[] = {0.5, 2.0};
  for (int i = 0; i < 2; i++) {
    sonine_params p;
    sonine_params_default(&p);
    p.mass_ratio = masses[i];
    p.alpha = p.alpha0 = 0.3; /* strong inelasticity: c ≈ 8e-3, c0 ≈ 9e-3 / 6e-3 */
    sonine_reference r;
    ck_assert_int_eq(sonine_reference_solve(&p, SONINE_TEST_REF(SONINE_REFERENCE_FULL, 10), &r), 0);
    sonine_dsmc_options o;
    sonine_dsmc_options_default(&o);
    o.time = 400;
    o.field = 0.0;
    o.seed = 20261213 + i;
    o.dt = 0.025;
    sonine_dsmc_result d;
    dsmc_run_ok(&p, &o, &d);
    dsmc_within("T* vs full reference", d.T_star, r.T_star, 3e-5);
    dsmc_within("c vs full reference", d.c, r.a[2], 0.0);
    dsmc_within("T0/T vs full reference", d.T0_over_T, r.tau0, 5e-5);
    dsmc_within("c0 vs full reference", d.c0, r.b[2], 0.0);
  }
}
END_TEST

int main(void) {
  Suite *s = suite_create("reference_dsmc");
  TCase *tc = tcase_create("long");
  tcase_set_timeout(tc, 3600);
  tcase_add_test(tc, test_reference_vs_dsmc);
  suite_add_tcase(s, tc);
  return sonine_check_run(s);
}
