/* The collision block by independent routes: the fast σ̂ = ẑ reduction against the second
 * exact rule (σ̂ integrated by Gauss rules around g = |g| ẑ), both with Maxwellian and with
 * Sonine-corrected grains; exactness of the rule sizes; and the Monte Carlo estimator (σ̂
 * sampled) against the exact block within its standard errors, with its error law. */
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

static void make_state(int d, double mr, double sr, double alpha, sonine_params *p,
                       sonine_state *s) {
  sonine_params_default(p);
  p->d = d;
  if (d == 2) d2_drag(p);
  p->alpha = alpha;
  p->alpha0 = 0.8 * alpha;
  p->mass_ratio = mr;
  p->size_ratio = sr;
  ck_assert_int_eq(sonine_state_solve(p, s), SONINE_SUCCESS);
}

static double block_diag_max(const double *K, size_t N) {
  double m = 0;
  for (size_t j = 0; j < N; j++) m = fmax(m, fabs(K[j * N + j]));
  return m;
}

/* Largest |A − B| over the leading n×n blocks (A is N×N, B is n×n), relative to max|B_jj|. */
static double block_diff(const double *A, size_t N, const double *B, size_t n) {
  double m = 0;
  for (size_t j = 0; j < n; j++)
    for (size_t k = 0; k < n; k++) m = fmax(m, fabs(A[j * N + k] - B[j * n + k]));
  return m / block_diag_max(B, n);
}

static void coll(int d, size_t N, const sonine_engine_options *o, const sonine_params *p,
                 const sonine_state *s, const sonine_engine_coeffs *co, double *K, double *Ke) {
  sonine_engine *e = sonine_engine_alloc(d, N, o);
  ck_assert(e != NULL);
  ck_assert_msg(sonine_engine_matrix(e, p, s, co, NULL, K, Ke, NULL, NULL) == SONINE_SUCCESS,
                "%s", sonine_last_error());
  sonine_engine_free(e);
}

/* Fast reduction vs second exact rule.  Both are exact; the differences are roundoff.  The
 * fast route sums ~10^3 terms (its +4-node self-check changes elements by ~1e-16); the angular
 * route sums ~10^6 terms of both signs over a 3D product G rule whose corner nodes carry
 * Laguerre values ~10^4 against weights ~10^-6, and its own +4-node self-check moves elements
 * by up to 1.5e-13 (Maxwellian grains) and 8.5e-13 (grains to a_4), d = 3.  Tolerance:
 * 1e-12 of the diagonal, 3e-12 with the a_4 grain series (about 3× the measured roundoff). */
START_TEST(test_fast_vs_angular) {
  const size_t N = 4;
  const double mr[] = {0.3, 1.0, 4.0};
  double worst = 0;
  for (int d = 2; d <= 3; d++)
    for (int i = 0; i < 3; i++)
      for (int grains = 0; grains < 3; grains++) {
        sonine_params p;
        sonine_state s;
        make_state(d, mr[i], 1.4, 0.5, &p, &s);
        sonine_engine_options of, oa;
        sonine_engine_options_default(&of);
        sonine_engine_options_default(&oa);
        oa.method = SONINE_ENGINE_ANGULAR;
        /* grains: 0 Maxwellian; 1 a_2 = c of the state; 2 a_2…a_4 given */
        const double a[5] = {1, 0, 0.05, -0.02, 0.01};
        sonine_engine_coeffs co = {0, NULL, grains == 2 ? 5 : 0, grains == 2 ? a : NULL};
        of.grain_order = oa.grain_order = grains == 0 ? 0 : (grains == 1 ? 2 : 4);
        double Kf[16], Ka[16];
        coll(d, N, &of, &p, &s, &co, Kf, NULL);
        coll(d, N, &oa, &p, &s, &co, Ka, NULL);
        const double diff = block_diff(Kf, N, Ka, N);
        worst = fmax(worst, diff);
        printf("  d=%d m0/m=%g grains=%d: %.2e\n", d, mr[i], grains, diff);
        ck_assert_msg(diff < (grains == 2 ? 3e-12 : 1e-12), "d=%d m0/m=%g grains=%d: fast vs angular %.3e", d, mr[i],
                      grains, diff);
        if (grains == 1) {
          double K0[16];
          of.grain_order = 0;
          coll(d, N, &of, &p, &s, NULL, K0, NULL);
          /* the option must matter: a_2 = c changes the block at O(c) with a small coefficient
           * (measured ~c/60), far above roundoff */
          ck_assert(block_diff(Kf, N, K0, N) > 1e-3 * fabs(s.c));
        }
      }
  printf("fast vs angular exact rules, N = %zu: worst difference %.2e (relative to max|K_jj|)\n",
         N, worst);
}
END_TEST

/* Rule sizes.  (i) The plan's self-check (+4 nodes per rule) at N = 20 and N = 30 changes no
 * element by more than 1e-13 of the diagonal: the rules are exact, so only roundoff remains
 * (measured ~5e-15).  (ii) Each plan of order n is exactly sized: its block must equal the
 * leading block of an over-resolved order-20 plan; a rule one degree short would differ at
 * 1e-3 or more. */
START_TEST(test_rule_sizes) {
  for (int d = 2; d <= 3; d++) {
    sonine_params p;
    sonine_state s;
    make_state(d, 0.5, 1.0, 0.5, &p, &s);
    for (size_t N = 20; N <= 30; N += 10) {
      sonine_engine *e = sonine_engine_alloc(d, N, NULL);
      sonine_engine_result *r = sonine_engine_result_alloc(N);
      ck_assert_int_eq(sonine_engine_solve(e, &p, &s, r), SONINE_SUCCESS);
      printf("d = %d N = %zu: self-check (+4 nodes) %.2e, cond %.2f\n", d, N, r->check[N - 1],
             r->cond[N - 1]);
      ck_assert(r->check[N - 1] < 1e-13);
      sonine_engine_free(e);
      sonine_engine_result_free(r);
    }
    static double K20[400], Kn[64];
    coll(d, 20, NULL, &p, &s, NULL, K20, NULL);
    for (size_t n = 1; n <= 8; n++) {
      coll(d, n, NULL, &p, &s, NULL, Kn, NULL);
      const double diff = block_diff(K20, 20, Kn, n);
      ck_assert_msg(diff < 1e-13, "d=%d: order-%zu plan differs from the order-20 block by %.3e",
                    d, n, diff);
    }
  }
}
END_TEST

/* Monte Carlo ((σ̂, G) sampled jointly, the cost proportional to the samples): every element
 * within 4 standard errors of the exact block (for ~50 elements, a Gaussian deviation beyond
 * 4σ has probability 3e-3 in all; the seeds are fixed, so the test is deterministic), and the
 * standard error falls as samples^{−1/2} for pseudo-random points.  Slope tolerance: the error
 * estimate is itself a sample standard deviation from 4 × 4096…4 × 262144 samples, relative
 * precision ≤ 2 %, so the fitted slope over a factor 64 is −0.5 ± 0.01; ±0.06 leaves room for
 * the heavier tails of the sampled integrand. */
static void mc_run(int d, size_t N, int sampler, size_t n, unsigned long seed, const sonine_params *p,
                   const sonine_state *s, double *K, double *Ke) {
  sonine_engine_options o;
  sonine_engine_options_default(&o);
  o.method = SONINE_ENGINE_MC;
  o.mc_sampler = sampler;
  o.mc_samples = n;
  o.mc_replicas = sampler == SONINE_ENGINE_MC_SOBOL ? 8 : 4;
  o.mc_seed = seed;
  coll(d, N, &o, p, s, NULL, K, Ke);
}

START_TEST(test_monte_carlo) {
  const size_t N = 3, NN = 9;
  const size_t sizes[3] = {4096, 32768, 262144};
  for (int d = 2; d <= 3; d++) {
    sonine_params p;
    sonine_state s;
    make_state(d, 0.5, 1.0, 0.5, &p, &s);
    double Kx[9];
    coll(d, N, NULL, &p, &s, NULL, Kx, NULL);
    for (int sampler = 0; sampler < 2; sampler++) {
      double se[3], err[3];
      for (int i = 0; i < 3; i++) {
        double K[9], Ke[9];
        mc_run(d, N, sampler, sizes[i], 12345 + i, &p, &s, K, Ke);
        se[i] = err[i] = 0;
        for (size_t k = 0; k < NN; k++) {
          ck_assert_msg(Ke[k] > 0.0, "standard error of element %zu is %g", k, Ke[k]);
          ck_assert_msg(fabs(K[k] - Kx[k]) < 4.0 * Ke[k],
                        "d=%d sampler=%d n=%zu element %zu: MC %.8f exact %.8f se %.2e", d,
                        sampler, sizes[i], k, K[k], Kx[k], Ke[k]);
          se[i] += Ke[k] * Ke[k];
          err[i] += (K[k] - Kx[k]) * (K[k] - Kx[k]);
        }
        se[i] = sqrt(se[i] / NN);
        err[i] = sqrt(err[i] / NN);
      }
      const double slope = log(se[2] / se[0]) / log((double)sizes[2] / sizes[0]);
      printf("MC d = %d %s: rms standard error %.2e %.2e %.2e, rms actual error %.2e %.2e %.2e "
             "at %zu/%zu/%zu samples; slope %.3f\n", d, sampler ? "Sobol" : "PRNG", se[0],
             se[1], se[2], err[0], err[1], err[2], sizes[0], sizes[1], sizes[2], slope);
      if (sampler == SONINE_ENGINE_MC_PRNG)
        ck_assert(fabs(slope + 0.5) < 0.06);
      else
        /* randomly shifted Sobol points on a smooth, bounded 5D (3D for d = 2) integrand
         * (G importance-sampled so that the weighted integrand stays bounded): error ~ n^{−1}
         * up to logarithms (measured −0.99 in d = 3, −1.08 in d = 2); the 8-replica
         * estimate is good to ~25 %, i.e. ±0.07 in the slope over a factor 64, so the slope
         * must be below −0.8, clearly beyond the random −0.5 */
        ck_assert(slope < -0.8);
    }
  }
}
END_TEST

int main(void) {
  Suite *su = suite_create("engine_routes");
  const char *names[3] = {"angular", "sizes", "mc"};
  const TTest *tests[3] = {test_fast_vs_angular, test_rule_sizes, test_monte_carlo};
  for (int i = 0; i < 3; i++) {
    TCase *tc = tcase_create(names[i]);
    tcase_add_checked_fixture(tc, setup, NULL);
    tcase_set_timeout(tc, 300);
    tcase_add_test(tc, tests[i]);
    suite_add_tcase(su, tc);
  }
  return sonine_check_run(su);
}
