/* Closed-form transport: (4.27) and (4.29) against a direct solution of the 2×2 systems
 * (B11)–(B12); the Einstein ratios against (4.31) and the general form of (4.30); exact
 * anchors of the collision frequencies (self-diffusion 59/58, Lorentz 13/12, Rayleigh 1);
 * the elastic limit; the inelastic Maxwell model; the paper's qualitative statements about
 * Figs. 5–7; and the default case's numbers, printed for the record. */
#include <check.h>
#include <float.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_sf_gamma.h>
#include <gsl/gsl_math.h> /* M_PI, M_LN2 outside POSIX modes */
#include <math.h>
#include <stdio.h>

#include "sonine.h"

static void setup(void) { sonine_set_error_handler_off(); }

static void d2_drag(sonine_params *p) {
  p->R.kind = SONINE_CLOSURE_VALUE;
  p->R.value = 1.9;
  p->R0.kind = SONINE_CLOSURE_VALUE;
  p->R0.value = 2.3;
}

static void solve_all(const sonine_params *p, sonine_state *s, sonine_closed_form *cf) {
  ck_assert_int_eq(sonine_state_solve(p, s), SONINE_SUCCESS);
  ck_assert_int_eq(sonine_closed_form_eval(p, s, cf), SONINE_SUCCESS);
}

/* A spread of mixtures, both dimensions, T_b* ≠ 1 included. */
static void mixture(int i, sonine_params *p) {
  static const double alpha[] = {0.2, 0.5, 0.8, 0.95}, mr[] = {0.3, 0.5, 2.0, 8.0};
  static const double sr[] = {0.5, 1.0, 1.5, 3.0}, Tb[] = {1.0, 2.5, 0.4, 1.0};
  sonine_params_default(p);
  p->d = i % 2 ? 2 : 3;
  if (p->d == 2) d2_drag(p);
  p->alpha = alpha[i % 4];
  p->alpha0 = alpha[(i / 4) % 4];
  p->mass_ratio = mr[(i / 2) % 4];
  p->size_ratio = sr[(i / 3) % 4];
  p->Tb_star = Tb[(i / 5) % 4];
}

/* (B11) and (B12) solved by LU: an independent route to (4.27) and (4.29). */
START_TEST(test_second_sonine_systems) {
  for (int i = 0; i < 32; i++) {
    sonine_params p;
    mixture(i, &p);
    sonine_state s;
    sonine_closed_form cf;
    solve_all(&p, &s, &cf);
    const double g0 = s.gamma0_star, t = s.tau0, T0 = s.T0_star, Tb = p.Tb_star;
    const double b21 = cf.nu3 + 2 * g0 * (1 - Tb / T0);
    double A[4] = {g0 + cf.nu1, t * t * cf.nu2, b21 / (t * t), 3 * g0 + cf.nu4};
    double rhs[2] = {t, s.c0 / t}, x[2];
    gsl_matrix_view Am = gsl_matrix_view_array(A, 2, 2);
    gsl_vector_view bv = gsl_vector_view_array(rhs, 2), xv = gsl_vector_view_array(x, 2);
    gsl_permutation *perm = gsl_permutation_alloc(2);
    int sg;
    gsl_linalg_LU_decomp(&Am.matrix, perm, &sg);
    gsl_linalg_LU_solve(&Am.matrix, perm, &bv.vector, &xv.vector);
    /* 2×2 with O(1) entries and determinant ≈ ν1ν4 (ν2ν3 ≪ ν1ν4): a few ulp; 1e-13 */
    ck_assert_double_eq_tol(cf.D2, x[0], 1e-13 * fabs(x[0]));
    double B[4] = {g0 + cf.nu1, -t * t * cf.nu2, b21, -t * t * (3 * g0 + cf.nu4)};
    double rhs2[2] = {1, 0};
    gsl_matrix_view Bm = gsl_matrix_view_array(B, 2, 2);
    bv = gsl_vector_view_array(rhs2, 2);
    gsl_linalg_LU_decomp(&Bm.matrix, perm, &sg);
    gsl_linalg_LU_solve(&Bm.matrix, perm, &bv.vector, &xv.vector);
    ck_assert_double_eq_tol(cf.lambda2, x[0], 1e-13 * fabs(x[0]));
    gsl_permutation_free(perm);
  }
}
END_TEST

START_TEST(test_einstein_ratios) {
  for (int i = 0; i < 32; i++) {
    sonine_params p;
    mixture(i, &p);
    sonine_state s;
    sonine_closed_form cf;
    solve_all(&p, &s, &cf);
    /* first Sonine: D*[1] = τ0 λ*[1] exactly up to one rounding each */
    ck_assert_double_eq_tol(cf.eps0_1, 1.0, 4 * DBL_EPSILON);
    /* (4.31) */
    const double r = 1 - cf.nu2 * s.c0 / (cf.nu4 + 3 * s.gamma0_star);
    ck_assert_double_eq_tol(cf.eps0_2, r, 1e-14);
    /* the general form of (4.30): (T0* ÷ T_b*)(1 − ν2 c0/(ν4 + 3γ0*)) */
    ck_assert_double_eq_tol(cf.eps_2, s.T0_star / p.Tb_star * r, 1e-14);
    ck_assert_double_eq_tol(cf.eps_1, s.T0_star / p.Tb_star, 1e-14);
    /* the printed (4.30), T0*(1 − …), is off by the factor T_b* when T_b* ≠ 1 */
    const double printed = s.T0_star * r;
    ck_assert_double_eq_tol(printed / cf.eps_2, p.Tb_star, 1e-14 * p.Tb_star);
  }
}
END_TEST

START_TEST(test_elastic_limit) {
  const double mr[] = {0.2, 1.0, 4.0}, sr[] = {0.5, 1.0, 2.0}, Tb[] = {1.0, 3.0};
  for (int d = 2; d <= 3; d++)
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++)
        for (int k = 0; k < 2; k++) {
          sonine_params p;
          sonine_params_default(&p);
          p.d = d;
          if (d == 2) d2_drag(&p);
          p.alpha = p.alpha0 = 1.0;
          p.mass_ratio = mr[i];
          p.size_ratio = sr[j];
          p.Tb_star = Tb[k];
          sonine_state s;
          sonine_closed_form cf;
          solve_all(&p, &s, &cf);
          /* τ0 = 1 and c0 = 0 to ~1e-16 (test_state); ε, ε0 inherit that: 1e-13 */
          ck_assert_double_eq_tol(cf.eps_1, 1.0, 1e-13);
          ck_assert_double_eq_tol(cf.eps0_1, 1.0, 1e-13);
          ck_assert_double_eq_tol(cf.eps_2, 1.0, 1e-13);
          ck_assert_double_eq_tol(cf.eps0_2, 1.0, 1e-13);
          double rD, rL;
          ck_assert_int_eq(sonine_transport_elastic_ratio(&p, 2, &rD, &rL), SONINE_SUCCESS);
          ck_assert(rD == 1.0 && rL == 1.0); /* the same computation twice */
        }
}
END_TEST

/* Known second-Sonine ratios of elastic gases without bath (γ0* = 0, c0 = 0), d = 3. */
START_TEST(test_frequency_anchors) {
  sonine_params p;
  sonine_params_default(&p);
  p.alpha = p.alpha0 = 1.0;
  p.gamma0_star.set = 1;
  p.gamma0_star.value = 0.0;
  sonine_state s;
  sonine_closed_form cf;
  /* self-diffusion (m0 = m, σ0 = σ): D[2]/D[1] = 59/58 (Chapman–Cowling); roundoff only */
  p.mass_ratio = 1.0;
  solve_all(&p, &s, &cf);
  ck_assert_double_eq_tol(cf.D2 / cf.D1, 59.0 / 58.0, 1e-13);
  /* Lorentz limit m0/m → 0: 13/12; the deviation is O(m0/m) (≈ 0.11 m0/m), so 1e-6 at
   * m0/m = 1e-6 */
  double nu[4];
  ck_assert_int_eq(sonine_collision_frequencies(3, 1 / (1 + 1e-6), 1e-6, 1.0, 1.0, 1.0, 1.0, nu),
                   SONINE_SUCCESS);
  ck_assert_double_eq_tol(nu[0] * nu[3] / (nu[0] * nu[3] - nu[1] * nu[2]), 13.0 / 12.0, 1e-6);
  /* Rayleigh limit m0/m → ∞: 1; the deviation is O(m/m0)² (3e-10 at 1e4), so 1e-8 */
  ck_assert_int_eq(sonine_collision_frequencies(3, 1 / (1 + 1e4), 1e4, 1.0, 1.0, 1.0, 1.0, nu),
                   SONINE_SUCCESS);
  ck_assert_double_eq_tol(nu[0] * nu[3] / (nu[0] * nu[3] - nu[1] * nu[2]), 1.0, 1e-8);
  /* ν1* of (B14) by hand at m0 = m, β = 1, α0 = 1: (√2/3)(1/2)(2)√2 = 2/3 */
  ck_assert_int_eq(sonine_collision_frequencies(3, 0.5, 1.0, 1.0, 1.0, 1.0, 1.0, nu), SONINE_SUCCESS);
  ck_assert_double_eq_tol(nu[0], 2.0 / 3.0, 1e-15);
}
END_TEST

START_TEST(test_imm) {
  for (int i = 0; i < 32; i++) {
    sonine_params p;
    mixture(i, &p);
    sonine_state s;
    sonine_closed_form cf;
    solve_all(&p, &s, &cf);
    double D, L;
    ck_assert_int_eq(sonine_imm_transport(&p, &s, &D, &L), SONINE_SUCCESS);
    /* D* = τ0/(ν1*+γ0*), λ* = 1/(ν1*+γ0*): ε0 = 1 up to the two roundings */
    ck_assert_double_eq_tol(D / (s.tau0 * L), 1.0, 4 * DBL_EPSILON);
    ck_assert_double_eq_tol(D / L, s.tau0, 4 * DBL_EPSILON * s.tau0);
    /* App. C: the IMM coincides with the first Sonine approximation of hard spheres */
    ck_assert_double_eq_tol(D, cf.D1, 1e-14 * cf.D1);
    ck_assert_double_eq_tol(L, cf.lambda1, 1e-14 * cf.lambda1);
  }
}
END_TEST

/* D(α)/D(1) through dimensional quantities: D = D* T n0/(m0 ν) with ν of (2.17) in units
 * m = σ = γ_St = 1, λ = λ* n0/(m0 ν). */
START_TEST(test_elastic_ratio_dimensional) {
  for (int order = 1; order <= 2; order++)
    for (int i = 0; i < 8; i++) {
      sonine_params p;
      mixture(i, &p);
      double rD, rL;
      ck_assert_int_eq(sonine_transport_elastic_ratio(&p, order, &rD, &rL), SONINE_SUCCESS);
      double D[2], L[2];
      for (int e = 0; e < 2; e++) {
        sonine_params q = p;
        if (e) q.alpha = q.alpha0 = 1.0;
        sonine_state s;
        sonine_closed_form cf;
        solve_all(&q, &s, &cf);
        const int d = q.d;
        const double n = q.phi * pow(2, d - 1) * d * gsl_sf_gamma(d / 2.0) / pow(M_PI, d / 2.0);
        const double T = s.T_star;
        const double nu = sqrt(2.0) * pow(M_PI, (d - 1) / 2.0) / gsl_sf_gamma(d / 2.0) * n *
                          s.closures.chi * sqrt(2 * T);
        const double m0 = q.mass_ratio;
        D[e] = (order == 1 ? cf.D1 : cf.D2) * T / (m0 * nu);
        L[e] = (order == 1 ? cf.lambda1 : cf.lambda2) / (m0 * nu);
      }
      /* a handful of operations on solved values: 1e-13 */
      ck_assert_double_eq_tol(rD, D[0] / D[1], 1e-13 * rD);
      ck_assert_double_eq_tol(rL, L[0] / L[1], 1e-13 * rL);
    }
  sonine_params p;
  sonine_params_default(&p);
  double a, b;
  ck_assert_int_eq(sonine_transport_elastic_ratio(&p, 3, &a, &b), SONINE_EINVAL);
  ck_assert_int_eq(sonine_transport_elastic_ratio(&p, 1, NULL, &b), SONINE_EINVAL);
}
END_TEST

/* The paper's statements about Figs. 5–7 (d = 3, φ = 0.1, T_b* = 1, σ0 = σ, α = α0):
 * λ(α)/λ(1) increases as α decreases; D(α)/D(1) is not monotonic; |ε0 − 1| < 1 %;
 * the mass ratio matters more for λ than for D. */
START_TEST(test_paper_figures_qualitative) {
  const double mr[] = {0.5, 2.0};
  for (int m = 0; m < 2; m++) {
    double prevL = 1.0, minD = 1e300, maxD = -1e300, lastD = 0;
    int Ddown = 0, Dup = 0;
    for (int k = 19; k >= 1; k--) {
      sonine_params p;
      sonine_params_default(&p);
      p.mass_ratio = mr[m];
      p.alpha = p.alpha0 = 0.05 * k;
      double rD, rL;
      ck_assert_int_eq(sonine_transport_elastic_ratio(&p, 2, &rD, &rL), SONINE_SUCCESS);
      ck_assert_double_gt(rL, prevL);
      prevL = rL;
      if (k < 19) { if (rD < lastD) Ddown = 1; else Dup = 1; }
      lastD = rD;
      if (rD < minD) minD = rD;
      if (rD > maxD) maxD = rD;
      sonine_state s;
      sonine_closed_form cf;
      solve_all(&p, &s, &cf);
      ck_assert_double_lt(fabs(cf.eps0_2 - 1.0), 0.01);
    }
    ck_assert(Ddown && Dup);
  }
  /* α = 0.3: λ ratios of m0/m = 0.5 and 2 differ more than the D ratios */
  double rD[2], rL[2];
  for (int m = 0; m < 2; m++) {
    sonine_params p;
    sonine_params_default(&p);
    p.mass_ratio = mr[m];
    p.alpha = p.alpha0 = 0.3;
    ck_assert_int_eq(sonine_transport_elastic_ratio(&p, 2, &rD[m], &rL[m]), SONINE_SUCCESS);
  }
  ck_assert_double_gt(fabs(rL[1] - rL[0]), fabs(rD[1] - rD[0]));
}
END_TEST

START_TEST(test_default_case_numbers) {
  sonine_params p;
  sonine_params_default(&p);
  sonine_state s;
  sonine_closed_form cf;
  solve_all(&p, &s, &cf);
  double rD1, rL1, rD2, rL2;
  ck_assert_int_eq(sonine_transport_elastic_ratio(&p, 1, &rD1, &rL1), SONINE_SUCCESS);
  ck_assert_int_eq(sonine_transport_elastic_ratio(&p, 2, &rD2, &rL2), SONINE_SUCCESS);
  fprintf(stderr,
          "default case (d=3, phi=0.1, Tb*=1, m0/m=0.5, s0/s=1, alpha=alpha0=0.5):\n"
          "  T* = %.12f  c = %.6e  gamma* = %.8f  zeta* = %.8f  delta = %.8f\n"
          "  tau0 = %.12f  c0 = %.6e  gamma0* = %.8f  zeta0* = %.8f\n"
          "  nu1..4 = %.10f %.10f %.10f %.10f\n"
          "  D1 = %.10f  D2 = %.10f  lambda1 = %.10f  lambda2 = %.10f\n"
          "  eps[1] = %.10f  eps[2] = %.10f  eps0[2] = %.12f\n"
          "  D/D(1): %.6f [1] %.6f [2]   lambda/lambda(1): %.6f [1] %.6f [2]\n",
          s.T_star, s.c, s.gamma_star, s.zeta_star, s.delta, s.tau0, s.c0, s.gamma0_star,
          s.zeta0_star, cf.nu1, cf.nu2, cf.nu3, cf.nu4, cf.D1, cf.D2, cf.lambda1, cf.lambda2,
          cf.eps_1, cf.eps_2, cf.eps0_2, rD1, rD2, rL1, rL2);
  /* physical sanity that can fail: cooling below the bath, small cumulants, T0 near T */
  ck_assert(s.T_star < p.Tb_star && s.T_star > 0.5);
  ck_assert(fabs(s.c) < 0.05 && fabs(s.c0) < 0.05 && fabs(s.tau0 - 1) < 0.1);
}
END_TEST

START_TEST(test_bad_arguments) {
  sonine_params p;
  sonine_params_default(&p);
  sonine_state s = {0};
  sonine_closed_form cf;
  double D, L, nu[4];
  ck_assert_int_eq(sonine_closed_form_eval(&p, &s, &cf), SONINE_EINVAL); /* unsolved state */
  ck_assert_int_eq(sonine_closed_form_eval(&p, NULL, &cf), SONINE_EINVAL);
  ck_assert_int_eq(sonine_closed_form_eval(&p, &s, NULL), SONINE_EINVAL);
  ck_assert_int_eq(sonine_closed_form_eval(NULL, &s, &cf), SONINE_EINVAL);
  ck_assert_int_eq(sonine_imm_transport(&p, &s, &D, &L), SONINE_EINVAL);
  ck_assert_int_eq(sonine_imm_transport(&p, &s, NULL, &L), SONINE_EINVAL);
  ck_assert_int_eq(sonine_collision_frequencies(3, 0.5, 1, 0.5, 1, 1, 1, NULL), SONINE_EINVAL);
  ck_assert_int_eq(sonine_collision_frequencies(5, 0.5, 1, 0.5, 1, 1, 1, nu), SONINE_EDIM);
  ck_assert_int_eq(sonine_collision_frequencies(3, 0.5, 1, 0.5, 0, 1, 1, nu), SONINE_EDOM);
  ck_assert_int_eq(sonine_collision_frequencies(3, 0.5, INFINITY, 0.5, 1, 1, 1, nu),
                   SONINE_ENONFINITE);
}
END_TEST

int main(void) {
  Suite *s = suite_create("closed_form");
  TCase *tc = tcase_create("core");
  tcase_add_checked_fixture(tc, setup, NULL);
  tcase_add_test(tc, test_second_sonine_systems);
  tcase_add_test(tc, test_einstein_ratios);
  tcase_add_test(tc, test_elastic_limit);
  tcase_add_test(tc, test_frequency_anchors);
  tcase_add_test(tc, test_imm);
  tcase_add_test(tc, test_elastic_ratio_dimensional);
  tcase_add_test(tc, test_paper_figures_qualitative);
  tcase_add_test(tc, test_default_case_numbers);
  tcase_add_test(tc, test_bad_arguments);
  suite_add_tcase(s, tc);
  SRunner *sr = srunner_create(s);
  srunner_run_all(sr, CK_NORMAL);
  int failed = srunner_ntests_failed(sr);
  srunner_free(sr);
  return failed ? 1 : 0;
}
