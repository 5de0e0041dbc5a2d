/* Orders 1…N for the tools: the exact table's column at P_max, or the library's Monte Carlo
 * estimate on the same reference state. */
#include "tool_orders.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

struct tool_engines {
  size_t N, grain_order;
  tool_estimator est;
  sonine_engine *mc[2];      /* d = 2, 3 */
  sonine_engine_result *res;
};

tool_engines *tool_engines_alloc(size_t N, size_t grain_order, const tool_estimator *est) {
  tool_engines *te = calloc(1, sizeof *te);
  if (te == NULL) return NULL;
  te->N = N;
  te->grain_order = grain_order;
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
  for (int k = 0; k < 2; k++) sonine_engine_free(te->mc[k]);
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

static sonine_engine *mc_plan(tool_engines *te, int d) {
  sonine_engine **e = &te->mc[d == 2 ? 0 : 1];
  if (*e) return *e;
  sonine_engine_options o;
  sonine_engine_options_default(&o);
  o.method = SONINE_ENGINE_MC;
  o.self_check = 0;
  o.grain_order = te->grain_order;
  o.mc_samples = te->est.samples;
  o.mc_replicas = te->est.replicas;
  o.mc_seed = te->est.seed;
  o.mc_sampler = te->est.estimator == TOOL_EST_SOBOL ? SONINE_ENGINE_MC_SOBOL : SONINE_ENGINE_MC_PRNG;
  *e = sonine_engine_alloc(d, te->N, &o);
  return *e;
}

int tool_engines_solve(tool_engines *te, const sonine_params *p, const sonine_state *s,
                       const sonine_table *tab, tool_orders *o) {
  const size_t N = te->N, Pm = tab->P_max;
  for (int q = 0; q < TOOL_Q_COUNT; q++)
    for (size_t n = 0; n < N; n++) o->v[q][n] = o->err[q][n] = NAN;
  for (size_t n = 0; n < N; n++) {
    o->cond[n] = tab->cond[n];
    o->check[n] = tab->check[n];
  }
  o->has_err = te->est.estimator != TOOL_EST_EXACT;
  o->n_valid = tab->n_valid[Pm - 2];
  if (!o->has_err) {
    for (size_t n = 1; n <= o->n_valid; n++) {
      o->v[TOOL_Q_D][n - 1] = sonine_table_D_star(tab, n, Pm);
      o->v[TOOL_Q_LAMBDA][n - 1] = sonine_table_lambda_star(tab, n, Pm);
      o->v[TOOL_Q_EPS][n - 1] = sonine_table_eps(tab, n, Pm);
      o->v[TOOL_Q_EPS0][n - 1] = sonine_table_eps0(tab, n, Pm);
    }
    if (o->n_valid == 0)
      return SONINE_ERROR(SONINE_ELOSS, "orders 1..%zu fail the engine's checks (at order 1: "
                          "condition number %.3g, self-check %.3g); no order is valid",
                          N, tab->cond[0], tab->check[0]);
    if (o->n_valid < N)
      return SONINE_ERROR(SONINE_ELOSS, "orders %zu..%zu fail the engine's checks (condition "
                          "number %.3g, self-check %.3g); orders 1..%zu are valid",
                          o->n_valid + 1, N, tab->cond[o->n_valid], tab->check[o->n_valid],
                          o->n_valid);
    return SONINE_SUCCESS;
  }
  if (o->n_valid == 0) return SONINE_ERROR(SONINE_ELOSS, "no order passes the engine's checks");
  sonine_engine *e = mc_plan(te, p->d);
  if (e == NULL) return sonine_last_status() ? sonine_last_status() : SONINE_ENOMEM;
  sonine_engine_result *r = te->res;
  int st = sonine_engine_solve_reference(e, p, s, &tab->reference->order[Pm], r);
  if (st && st != SONINE_ELOSS) return st;
  if (r->n_valid < o->n_valid) o->n_valid = r->n_valid;
  const double *val[TOOL_Q_COUNT] = {r->D_star, r->lambda_star, r->eps, r->eps0};
  const double *err[TOOL_Q_COUNT] = {r->D_star_err, r->lambda_star_err, r->eps_err, r->eps0_err};
  for (int q = 0; q < TOOL_Q_COUNT; q++)
    for (size_t n = 0; n < o->n_valid; n++) {
      o->v[q][n] = val[q][n];
      o->err[q][n] = err[q][n];
    }
  if (o->n_valid < N && !st)
    st = SONINE_ERROR(SONINE_ELOSS, "orders %zu..%zu refused (exact checks or a singular Monte "
                      "Carlo replica); orders 1..%zu are valid", o->n_valid + 1, N, o->n_valid);
  return st;
}
