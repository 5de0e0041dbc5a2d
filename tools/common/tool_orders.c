/* Orders 1…N for the tools: exact engine, or Monte Carlo replicas of its collision block
 * (the error propagation is described in tool_orders.h). */
#include "tool_orders.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

struct tool_engines {
  size_t N;
  tool_estimator est;
  sonine_engine *exact[2];   /* d = 2, 3 */
  sonine_engine **mc[2];     /* est.replicas plans per dimension (mc, sobol) */
  sonine_engine_result *res;
};

tool_engines *tool_engines_alloc(size_t N, const tool_estimator *est) {
  tool_engines *te = calloc(1, sizeof *te);
  if (te == NULL) return NULL;
  te->N = N;
  te->est = *est;
  te->res = sonine_engine_result_alloc(N);
  if (te->res == NULL) {
    free(te);
    return NULL;
  }
  return te;
}

void tool_engines_free(tool_engines *te) {
  if (te == NULL) return;
  for (int k = 0; k < 2; k++) {
    sonine_engine_free(te->exact[k]);
    if (te->mc[k])
      for (size_t r = 0; r < te->est.replicas; r++) sonine_engine_free(te->mc[k][r]);
    free(te->mc[k]);
  }
  sonine_engine_result_free(te->res);
  free(te);
}

tool_orders *tool_orders_alloc(size_t N) {
  tool_orders *o = calloc(1, sizeof *o);
  double *buf = o ? malloc((2 * TOOL_Q_COUNT + 2) * N * sizeof *buf) : NULL;
  if (buf == NULL) {
    free(o);
    return NULL;
  }
  o->N = N;
  for (int q = 0; q < TOOL_Q_COUNT; q++) {
    o->v[q] = buf + q * N;
    o->err[q] = buf + (TOOL_Q_COUNT + q) * N;
  }
  o->cond = buf + 2 * TOOL_Q_COUNT * N;
  o->check = o->cond + N;
  return o;
}

void tool_orders_free(tool_orders *o) {
  if (o == NULL) return;
  free(o->v[0]);
  free(o);
}

/* Solve the n×n leading block of K (leading dimension N) for two right-hand sides by Gaussian
 * elimination with partial pivoting; only the first component of each solution is needed but
 * the full back substitution is cheap at these sizes.  Returns -1 if the block is singular. */
static int solve_block(const double *K, size_t N, size_t n, const double *b1, const double *b2,
                       double *A, double *x1, double *x2) {
  const size_t w = n + 2;
  for (size_t j = 0; j < n; j++) {
    for (size_t k = 0; k < n; k++) A[j * w + k] = K[j * N + k];
    A[j * w + n] = b1[j];
    A[j * w + n + 1] = b2[j];
  }
  for (size_t c = 0; c < n; c++) {
    size_t piv = c;
    for (size_t j = c + 1; j < n; j++)
      if (fabs(A[j * w + c]) > fabs(A[piv * w + c])) piv = j;
    if (!(fabs(A[piv * w + c]) > 0.0)) return -1;
    if (piv != c)
      for (size_t k = 0; k < w; k++) {
        double t = A[c * w + k];
        A[c * w + k] = A[piv * w + k];
        A[piv * w + k] = t;
      }
    for (size_t j = c + 1; j < n; j++) {
      const double f = A[j * w + c] / A[c * w + c];
      for (size_t k = c; k < w; k++) A[j * w + k] -= f * A[c * w + k];
    }
  }
  for (size_t jj = n; jj-- > 0;) {
    double s1 = A[jj * w + n], s2 = A[jj * w + n + 1];
    for (size_t k = jj + 1; k < n; k++) {
      s1 -= A[jj * w + k] * x1[k];
      s2 -= A[jj * w + k] * x2[k];
    }
    x1[jj] = s1 / A[jj * w + jj];
    x2[jj] = s2 / A[jj * w + jj];
  }
  return 0;
}

size_t tool_nested_solve(const double *K, size_t N, size_t n_max, const double *rD,
                         const double *rL, int d, double tau0, double T_over_Tb,
                         double *v[TOOL_Q_COUNT]) {
  double *A = malloc(N * (N + 2) * sizeof *A), *x = malloc(2 * N * sizeof *x);
  size_t done = 0;
  if (A && x) {
    const double sa = sqrt(0.5 * d);
    for (size_t n = 1; n <= n_max; n++) {
      if (solve_block(K, N, n, rD, rL, A, x, x + N) != 0) break;
      const double D = tau0 * x[0] / sa, L = x[N] / sa;
      if (!isfinite(D) || !isfinite(L) || L == 0.0) break;
      v[TOOL_Q_D][n - 1] = D;
      v[TOOL_Q_LAMBDA][n - 1] = L;
      v[TOOL_Q_EPS][n - 1] = T_over_Tb * D / L;
      v[TOOL_Q_EPS0][n - 1] = D / (tau0 * L);
      done = n;
    }
  }
  free(A);
  free(x);
  return done;
}

static sonine_engine *exact_plan(tool_engines *te, int d) {
  sonine_engine **e = &te->exact[d == 2 ? 0 : 1];
  if (*e == NULL) *e = sonine_engine_alloc(d, te->N, NULL);
  return *e;
}

static sonine_engine **mc_plans(tool_engines *te, int d) {
  sonine_engine ***pl = &te->mc[d == 2 ? 0 : 1];
  if (*pl) return *pl;
  sonine_engine **p = calloc(te->est.replicas, sizeof *p);
  if (p == NULL) {
    SONINE_ERROR(SONINE_ENOMEM, "cannot allocate %zu Monte Carlo plans", te->est.replicas);
    return NULL;
  }
  sonine_engine_options o;
  sonine_engine_options_default(&o);
  o.method = SONINE_ENGINE_MC;
  o.self_check = 0;
  o.mc_samples = te->est.samples;
  o.mc_replicas = 2; /* the engine's minimum; the replicas of this file are separate plans */
  o.mc_sampler = te->est.estimator == TOOL_EST_SOBOL ? SONINE_ENGINE_MC_SOBOL : SONINE_ENGINE_MC_PRNG;
  for (size_t r = 0; r < te->est.replicas; r++) {
    o.mc_seed = te->est.seed * 65536UL + r + 1;
    if ((p[r] = sonine_engine_alloc(d, te->N, &o)) == NULL) {
      for (size_t k = 0; k < r; k++) sonine_engine_free(p[k]);
      free(p);
      return NULL;
    }
  }
  *pl = p;
  return p;
}

/* Monte Carlo values and errors for orders 1…o->n_valid; may lower n_valid when a replica's
 * block is singular (reported as SONINE_ELOSS). */
static int solve_mc(tool_engines *te, const sonine_params *p, const sonine_state *s,
                    tool_orders *o) {
  const size_t N = te->N, NN = N * N, R = te->est.replicas, nv = o->n_valid;
  sonine_engine **plans = mc_plans(te, p->d);
  if (plans == NULL) return sonine_last_status() ? sonine_last_status() : SONINE_ENOMEM;
  double *fp = malloc(NN * sizeof *fp), *coll = malloc(NN * sizeof *coll);
  double *sum = calloc(NN, sizeof *sum), *K = malloc(NN * sizeof *K);
  double *rD = malloc(N * sizeof *rD), *rL = malloc(N * sizeof *rL);
  double *rep = malloc(R * TOOL_Q_COUNT * N * sizeof *rep);
  int st = SONINE_SUCCESS;
  if (!fp || !coll || !sum || !K || !rD || !rL || !rep) {
    st = SONINE_ERROR(SONINE_ENOMEM, "cannot allocate Monte Carlo scratch for N = %zu", N);
    goto done;
  }
  const double TT = s->T_star / p->Tb_star;
  size_t ok = nv;
  for (size_t r = 0; r < R && !st; r++) {
    if ((st = sonine_engine_matrix(plans[r], p, s, NULL, fp, coll, NULL, rD, rL))) break;
    for (size_t i = 0; i < NN; i++) {
      sum[i] += coll[i];
      K[i] = fp[i] + coll[i];
    }
    double *v[TOOL_Q_COUNT];
    for (int q = 0; q < TOOL_Q_COUNT; q++) v[q] = rep + (r * TOOL_Q_COUNT + q) * N;
    size_t got = tool_nested_solve(K, N, nv, rD, rL, p->d, s->tau0, TT, v);
    if (got < ok) ok = got;
  }
  if (st) goto done;
  for (size_t i = 0; i < NN; i++) K[i] = fp[i] + sum[i] / R;
  size_t got = tool_nested_solve(K, N, ok, rD, rL, p->d, s->tau0, TT, o->v);
  if (got < ok) ok = got;
  for (int q = 0; q < TOOL_Q_COUNT; q++)
    for (size_t n = 0; n < ok; n++) {
      double m = 0.0, ss = 0.0;
      for (size_t r = 0; r < R; r++) m += rep[(r * TOOL_Q_COUNT + q) * N + n];
      m /= R;
      for (size_t r = 0; r < R; r++) {
        const double dv = rep[(r * TOOL_Q_COUNT + q) * N + n] - m;
        ss += dv * dv;
      }
      o->err[q][n] = sqrt(ss / (R - 1.0) / R);
    }
  if (ok < nv) {
    o->n_valid = ok;
    st = SONINE_ERROR(SONINE_ELOSS, "order %zu: a Monte Carlo estimate of the matrix is singular; "
                      "orders 1..%zu are valid", ok + 1, ok);
  }
done:
  free(fp); free(coll); free(sum); free(K); free(rD); free(rL); free(rep);
  return st;
}

int tool_engines_solve(tool_engines *te, const sonine_params *p, const sonine_state *s,
                       tool_orders *o) {
  const size_t N = te->N;
  for (int q = 0; q < TOOL_Q_COUNT; q++)
    for (size_t n = 0; n < N; n++) o->v[q][n] = o->err[q][n] = NAN;
  for (size_t n = 0; n < N; n++) o->cond[n] = o->check[n] = NAN;
  o->n_valid = 0;
  o->has_err = te->est.estimator != TOOL_EST_EXACT;
  sonine_engine *e = exact_plan(te, p->d);
  if (e == NULL) return sonine_last_status() ? sonine_last_status() : SONINE_ENOMEM;
  sonine_engine_result *r = te->res;
  int st = sonine_engine_solve(e, p, s, r);
  if (st && st != SONINE_ELOSS) return st;
  o->n_valid = r->n_valid;
  for (size_t n = 0; n < N; n++) {
    o->cond[n] = r->cond[n];
    o->check[n] = r->check[n];
  }
  if (!o->has_err) {
    const double *src[TOOL_Q_COUNT] = {r->D_star, r->lambda_star, r->eps, r->eps0};
    for (int q = 0; q < TOOL_Q_COUNT; q++)
      for (size_t n = 0; n < r->n_valid; n++) o->v[q][n] = src[q][n];
    return st;
  }
  if (o->n_valid == 0) return st;
  /* keep the exact engine's refusal message unless the Monte Carlo part fails itself */
  int mst = solve_mc(te, p, s, o);
  return mst ? mst : st;
}
