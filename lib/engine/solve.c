/* Galerkin matrix, right-hand sides and the nested solves of every order 1…N. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>

#include "engine_internal.h"
#include "sonine_errno.h"

sonine_engine_result *sonine_engine_result_alloc(size_t N) {
  if (N < 1 || N > SONINE_ENGINE_N_MAX) {
    SONINE_ERROR(SONINE_EINVAL, "N = %zu is outside its valid range [1, %d]", N,
                 SONINE_ENGINE_N_MAX);
    return NULL;
  }
  sonine_engine_result *r = calloc(1, sizeof *r);
  double *buf = r ? calloc(10 * N, sizeof *buf) : NULL;
  if (!buf) {
    free(r);
    SONINE_ERROR(SONINE_ENOMEM, "cannot allocate an engine result for N = %zu", N);
    return NULL;
  }
  r->N = N;
  r->D_star = buf;
  r->lambda_star = buf + N;
  r->eps = buf + 2 * N;
  r->eps0 = buf + 3 * N;
  r->cond = buf + 4 * N;
  r->check = buf + 5 * N;
  r->coef_D = buf + 6 * N;
  r->coef_lambda = buf + 7 * N;
  return r;
}

void sonine_engine_result_free(sonine_engine_result *r) {
  if (!r) return;
  free(r->D_star);
  free(r);
}

/* Physical inputs of the collision block from the state; checks what the block needs. */
static int phys_from_state(const sonine_engine *e, const sonine_params *p, const sonine_state *s,
                           const sonine_engine_coeffs *co, engine_phys *ph, double **a_own) {
  *a_own = NULL;
  if (p->d != e->d)
    return SONINE_ERROR(SONINE_EINVAL, "params d = %d differs from the plan's d = %d", p->d, e->d);
  /* a state solved for other parameters (another α, ...) would mix two models */
  int cst = sonine_state_check(s, p);
  if (cst) return cst;
  if (!(isfinite(s->mu) && isfinite(s->beta) && isfinite(s->tau0) && isfinite(s->T_star) &&
        isfinite(s->gamma0_star) && isfinite(s->c0) && isfinite(s->c) &&
        isfinite(s->closures.chi) && isfinite(s->closures.chi0)))
    return SONINE_ERROR(SONINE_ENONFINITE, "state has a non-finite field (mu, beta, tau0, T*, "
                        "gamma0*, c, c0, chi or chi0)");
  if (!(s->mu > 0.0 && s->mu <= 1.0))
    return SONINE_ERROR(SONINE_EDOM, "state mu = %g is outside its valid range (0, 1]", s->mu);
  if (!(s->beta > 0.0))
    return SONINE_ERROR(SONINE_EDOM, "state beta = %g is outside its valid range (0, inf)", s->beta);
  if (!(s->tau0 > 0.0) || !(s->T_star > 0.0))
    return SONINE_ERROR(SONINE_EDOM, "state tau0 = %g and T* = %g must be > 0", s->tau0, s->T_star);
  if (!(s->gamma0_star >= 0.0))
    return SONINE_ERROR(SONINE_EDOM, "state gamma0* = %g is outside its valid range [0, inf)",
                        s->gamma0_star);
  if (!(s->closures.chi > 0.0 && s->closures.chi0 > 0.0))
    return SONINE_ERROR(SONINE_EDOM, "closures chi = %g, chi0 = %g must be > 0", s->closures.chi,
                        s->closures.chi0);
  if (!(p->alpha0 > 0.0 && p->alpha0 <= 1.0))
    return SONINE_ERROR(SONINE_EDOM, "alpha0 = %g is outside its valid range (0, 1]", p->alpha0);
  if (!(p->size_ratio > 0.0 && isfinite(p->size_ratio)))
    return SONINE_ERROR(SONINE_EDOM, "size_ratio = %g is outside its valid range (0, inf)",
                        p->size_ratio);
  ph->d = e->d;
  ph->kernel = e->opt.kernel;
  ph->mu = s->mu;
  ph->beta = s->beta;
  ph->alpha0 = p->alpha0;
  ph->pref = pow(0.5 * (1.0 + p->size_ratio), e->d - 1) * s->closures.chi0 / s->closures.chi;
  ph->na = 0;
  ph->a = NULL;
  const size_t P = e->opt.grain_order;
  if (P >= 2) {
    double *a = calloc(P + 1, sizeof *a);
    if (!a) return SONINE_ERROR(SONINE_ENOMEM, "cannot allocate grain coefficients");
    a[0] = 1.0;
    if (co && co->na > 0) {
      if (!co->a) { free(a); return SONINE_ERROR(SONINE_EINVAL, "coeffs->a is NULL with na = %zu", co->na); }
      if (co->na > P + 1) {
        free(a);
        return SONINE_ERROR(SONINE_EINVAL, "coeffs->na = %zu exceeds the plan's grain_order + 1 = %zu",
                            co->na, P + 1);
      }
      for (size_t i = 2; i < co->na; i++) {
        if (!isfinite(co->a[i])) { free(a); return SONINE_ERROR(SONINE_ENONFINITE, "grain a_%zu is not finite", i); }
        a[i] = co->a[i];
      }
    } else {
      a[2] = s->c;
    }
    ph->na = P + 1;
    ph->a = a;
    *a_own = a;
  }
  return SONINE_SUCCESS;
}

/* FP block and right-hand sides in the orthonormal basis (header comment). */
static int fp_and_rhs(const sonine_engine *e, const sonine_params *p, const sonine_state *s,
                      const sonine_engine_coeffs *co, double *fp, double *rD, double *rL) {
  const size_t N = e->N;
  const double a = e->a;
  const double T0 = s->tau0 * s->T_star;
  if (!(isfinite(p->Tb_star) && p->Tb_star > 0.0))
    return SONINE_ERROR(SONINE_EDOM, "Tb* = %g is outside its valid range (0, inf)", p->Tb_star);
  const double g0 = s->gamma0_star, q = 1.0 - p->Tb_star / T0;
  if (fp) {
    memset(fp, 0, N * N * sizeof *fp);
    for (size_t j = 0; j < N; j++) {
      fp[j * N + j] = g0 * (1.0 + 2.0 * j);
      if (j > 0) fp[j * N + j - 1] = -2.0 * g0 * q * sqrt(j * (j + a));
    }
  }
  /* b_p: default (1, 0, c0), or the caller's list. */
  double *b = calloc(N + 1, sizeof *b);
  if (!b) return SONINE_ERROR(SONINE_ENOMEM, "cannot allocate reference coefficients");
  if (co && co->nb > 0) {
    if (!co->b) { free(b); return SONINE_ERROR(SONINE_EINVAL, "coeffs->b is NULL with nb = %zu", co->nb); }
    if (co->b[0] != 1.0) {
      double b0 = co->b[0];
      free(b);
      return SONINE_ERROR(SONINE_EDOM, "b_0 = %g must be 1 (f0^(0) is normalised to n0)", b0);
    }
    for (size_t i = 0; i < co->nb && i <= N; i++) {
      if (!isfinite(co->b[i])) { free(b); return SONINE_ERROR(SONINE_ENONFINITE, "b_%zu is not finite", i); }
      b[i] = co->b[i];
    }
  } else {
    b[0] = 1.0;
    if (N >= 2) b[2] = s->c0;
  }
  for (size_t j = 0; j < N; j++) {
    const double sh = sqrt(e->h[j]);
    if (rD) rD[j] = sh * (b[j] - b[j + 1]);
    if (rL) rL[j] = sh * b[j];
  }
  free(b);
  return SONINE_SUCCESS;
}

static int coll_block(const sonine_engine *e, const engine_phys *ph, int check, double *K,
                      double *Kerr) {
  const size_t N = e->N;
  if (Kerr) memset(Kerr, 0, N * N * sizeof *Kerr);
  switch (e->opt.method) {
  case SONINE_ENGINE_FAST:
    return engine_coll_fast(e, check ? &e->fast_check : &e->fast, ph, K);
  case SONINE_ENGINE_ANGULAR:
    return engine_coll_angular(e, check ? &e->ang_check : &e->ang, ph, K);
  default:
    return engine_coll_mc(e, ph, K, Kerr);
  }
}

int sonine_engine_matrix(const sonine_engine *e, const sonine_params *p, const sonine_state *s,
                         const sonine_engine_coeffs *coeffs, double *fp, double *coll,
                         double *coll_err, double *rhs_D, double *rhs_lambda) {
  if (!e || !p || !s) return SONINE_ERROR(SONINE_EINVAL, "engine, params or state is NULL");
  engine_phys ph;
  double *a_own;
  int st = phys_from_state(e, p, s, coeffs, &ph, &a_own);
  if (st) return st;
  st = fp_and_rhs(e, p, s, coeffs, fp, rhs_D, rhs_lambda);
  if (!st && coll) st = coll_block(e, &ph, 0, coll, coll_err);
  free(a_own);
  return st;
}

int sonine_engine_solve(const sonine_engine *e, const sonine_params *p, const sonine_state *s,
                        sonine_engine_result *r) {
  return sonine_engine_solve_coeffs(e, p, s, NULL, r);
}

/* 2-norm condition number of the leading n×n block of K (N×N). */
static double cond_leading(const double *K, size_t N, size_t n, gsl_matrix *U, gsl_matrix *V,
                           gsl_vector *S, gsl_vector *work) {
  gsl_matrix_view u = gsl_matrix_submatrix(U, 0, 0, n, n);
  gsl_matrix_view v = gsl_matrix_submatrix(V, 0, 0, n, n);
  gsl_vector_view sv = gsl_vector_subvector(S, 0, n);
  gsl_vector_view wv = gsl_vector_subvector(work, 0, n);
  /* GSL's SVD reports non-convergence through the process-global handler (abort by default):
   * feed it only finite entries scaled to max |K| = 1, which removes the overflow that makes
   * it fail on huge closures; the condition number does not depend on the scale. */
  double kmax = 0.0;
  for (size_t j = 0; j < n; j++)
    for (size_t k = 0; k < n; k++) {
      if (!isfinite(K[j * N + k])) return INFINITY;
      kmax = fmax(kmax, fabs(K[j * N + k]));
    }
  if (!(kmax > 0.0)) return INFINITY;
  for (size_t j = 0; j < n; j++)
    for (size_t k = 0; k < n; k++) gsl_matrix_set(&u.matrix, j, k, K[j * N + k] / kmax);
  if (gsl_linalg_SV_decomp(&u.matrix, &v.matrix, &sv.vector, &wv.vector)) return INFINITY;
  const double smax = gsl_vector_get(&sv.vector, 0), smin = gsl_vector_get(&sv.vector, n - 1);
  return smin > 0.0 ? smax / smin : INFINITY;
}

int sonine_engine_solve_coeffs(const sonine_engine *e, const sonine_params *p,
                               const sonine_state *s, const sonine_engine_coeffs *coeffs,
                               sonine_engine_result *r) {
  if (!e || !p || !s || !r) return SONINE_ERROR(SONINE_EINVAL, "engine, params, state or result is NULL");
  const size_t N = e->N;
  if (r->N != N)
    return SONINE_ERROR(SONINE_EINVAL, "result is for N = %zu but the plan has N = %zu", r->N, N);
  if (e->opt.method == SONINE_ENGINE_MC)
    return SONINE_ERROR(SONINE_EINVAL, "method MC gives matrix estimates only: use "
                        "sonine_engine_matrix (solve needs an exact method)");
  engine_phys ph;
  double *a_own;
  int st = phys_from_state(e, p, s, coeffs, &ph, &a_own);
  if (st) return st;

  const size_t NN = N * N;
  double *K = malloc(NN * sizeof *K), *Kc = malloc(NN * sizeof *Kc);
  double *K2 = e->opt.self_check ? malloc(NN * sizeof *K2) : NULL;
  double *rD = malloc(N * sizeof *rD), *rL = malloc(N * sizeof *rL);
  gsl_matrix *U = gsl_matrix_alloc(N, N), *V = gsl_matrix_alloc(N, N);
  gsl_vector *S = gsl_vector_alloc(N), *work = gsl_vector_alloc(N);
  gsl_vector *x = gsl_vector_alloc(N), *y = gsl_vector_alloc(N);
  gsl_permutation *perm = gsl_permutation_alloc(N);
  if (!K || !Kc || (e->opt.self_check && !K2) || !rD || !rL || !U || !V || !S || !work || !x ||
      !y || !perm) {
    st = SONINE_ERROR(SONINE_ENOMEM, "cannot allocate solver scratch for N = %zu", N);
    goto done;
  }
  if ((st = fp_and_rhs(e, p, s, coeffs, K, rD, rL))) goto done;
  if ((st = coll_block(e, &ph, 0, Kc, NULL))) goto done;
  if (K2 && (st = coll_block(e, &ph, 1, K2, NULL))) goto done;
  for (size_t i = 0; i < NN; i++) K[i] += Kc[i];

  const double sa = sqrt(e->a), tau0 = s->tau0, TT = s->T_star / p->Tb_star;
  r->n_valid = 0;
  r->D1_closed = tau0 / K[0];
  int ok = 1;
  double diag = 0.0, change = 0.0;
  for (size_t n = 1; n <= N; n++) {
    const size_t i = n - 1;
    /* self-check of the new row and column of the leading block */
    if (fabs(K[i * N + i]) > diag) diag = fabs(K[i * N + i]);
    if (K2) {
      for (size_t j = 0; j < n; j++) {
        double dj = fabs(K2[i * N + j] - Kc[i * N + j]), dk = fabs(K2[j * N + i] - Kc[j * N + i]);
        if (dj > change) change = dj;
        if (dk > change) change = dk;
      }
      r->check[i] = change / diag;
    } else {
      r->check[i] = NAN;
    }
    r->cond[i] = cond_leading(K, N, n, U, V, S, work);
    gsl_matrix_view m = gsl_matrix_submatrix(U, 0, 0, n, n);
    gsl_vector_view xv = gsl_vector_subvector(x, 0, n), yv = gsl_vector_subvector(y, 0, n);
    gsl_permutation pv = {n, perm->data};
    for (size_t j = 0; j < n; j++)
      for (size_t k = 0; k < n; k++) gsl_matrix_set(&m.matrix, j, k, K[j * N + k]);
    int sg;
    /* GSL's error handler is process-global: never touch it here.  LU_decomp itself does
     * not fail on a square matrix; a zero pivot (what LU_solve would report through the
     * handler) is checked first. */
    int lu = gsl_linalg_LU_decomp(&m.matrix, &pv, &sg);
    for (size_t j = 0; !lu && j < n; j++)
      if (!(gsl_matrix_get(&m.matrix, j, j) != 0.0)) lu = GSL_ESING;
    gsl_vector_const_view bD = gsl_vector_const_view_array(rD, n), bL = gsl_vector_const_view_array(rL, n);
    if (!lu) lu = gsl_linalg_LU_solve(&m.matrix, &pv, &bD.vector, &xv.vector);
    if (!lu) lu = gsl_linalg_LU_solve(&m.matrix, &pv, &bL.vector, &yv.vector);
    double D = tau0 * gsl_vector_get(x, 0) / sa, L = gsl_vector_get(y, 0) / sa;
    if (lu || !isfinite(D) || !isfinite(L) || L == 0.0) {
      if (n == 1) {
        st = SONINE_ERROR(SONINE_ESING, "the order-1 matrix K[0][0] = %g is singular", K[0]);
        goto done;
      }
      ok = 0;
    }
    r->D_star[i] = D;
    r->lambda_star[i] = L;
    r->eps[i] = TT * D / L;
    r->eps0[i] = D / (tau0 * L);
    if (n == N)
      for (size_t k = 0; k < N; k++) {
        r->coef_D[k] = gsl_vector_get(x, k);
        r->coef_lambda[k] = gsl_vector_get(y, k);
      }
    if (ok && n <= SONINE_ENGINE_N_TESTED && r->cond[i] <= e->opt.cond_max &&
        (!K2 || r->check[i] <= e->opt.check_tol))
      r->n_valid = n;
    else
      ok = 0;
  }
  if (r->n_valid < N) {
    const size_t i = r->n_valid; /* first failing order is i + 1 */
    for (size_t j = i; j < N; j++) r->D_star[j] = r->lambda_star[j] = r->eps[j] = r->eps0[j] = NAN;
    for (size_t k = 0; k < N; k++) r->coef_D[k] = r->coef_lambda[k] = NAN;
    if (i + 1 > SONINE_ENGINE_N_TESTED)
      st = SONINE_ERROR(SONINE_ELOSS, "order %zu is beyond the tested range N <= %d", i + 1,
                        SONINE_ENGINE_N_TESTED);
    else
      st = SONINE_ERROR(SONINE_ELOSS,
                        "order %zu loses precision: condition number %.3g (limit %.3g), "
                        "quadrature self-check %.3g (limit %.3g); orders 1..%zu are valid",
                        i + 1, r->cond[i], e->opt.cond_max, r->check[i], e->opt.check_tol, i);
  }
done:
  free(K); free(Kc); free(K2); free(rD); free(rL); free(a_own);
  gsl_matrix_free(U); gsl_matrix_free(V);
  gsl_vector_free(S); gsl_vector_free(work); gsl_vector_free(x); gsl_vector_free(y);
  gsl_permutation_free(perm);
  return st;
}
