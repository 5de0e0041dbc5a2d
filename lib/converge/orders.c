/* The orders stage: D*, λ*, ε, ε0 at orders 1…N on the reference state at P, from the table's
 * own column (the exact Gauss rules) or from the library's Monte Carlo estimator of the
 * collision integrals on the same reference state, with standard errors. */
#include <math.h>

#include "converge/converge_internal.h"
#include "sonine_errno.h"

/* The Monte Carlo plan of w for dimension d (built on first use). */
static sonine_engine *mc_plan(sonine_converge *w, int d) {
  sonine_engine **e = &w->mc[d == 2 ? 0 : 1];
  if (*e) return *e;
  sonine_engine_options o;
  sonine_engine_options_default(&o);
  o.method = SONINE_ENGINE_MC;
  o.self_check = 0;
  o.grain_order = w->opt.grain_model == SONINE_GRAIN_MODEL_SONINE ? w->opt.ref_order : 0;
  o.mc_samples = w->opt.samples;
  o.mc_replicas = w->opt.replicas;
  o.mc_seed = w->opt.seed;
  o.mc_sampler = w->opt.estimator == SONINE_CONVERGE_SOBOL ? SONINE_ENGINE_MC_SOBOL
                                                           : SONINE_ENGINE_MC_PRNG;
  *e = sonine_engine_alloc(d, w->opt.order, &o);
  return *e;
}

int sonine_converge_orders(sonine_converge *w, const sonine_params *p, const sonine_state *s,
                           const sonine_table *t, sonine_converge_result *r) {
  const size_t N = r->N, Pm = t->P_max;
  double *v[4] = {r->D_star, r->lambda_star, r->eps, r->eps0};
  double *e[4] = {r->D_star_err, r->lambda_star_err, r->eps_err, r->eps0_err};
  for (int q = 0; q < 4; q++)
    for (size_t n = 0; n < N; n++) v[q][n] = e[q][n] = NAN;
  for (size_t n = 0; n < N; n++) {
    r->cond[n] = t->cond[n];
    r->check[n] = t->check[n];
  }
  r->n_valid = t->n_valid[Pm - 2];
  if (w->opt.estimator == SONINE_CONVERGE_EXACT) {
    for (size_t n = 1; n <= r->n_valid; n++) {
      v[0][n - 1] = sonine_table_D_star(t, n, Pm);
      v[1][n - 1] = sonine_table_lambda_star(t, n, Pm);
      v[2][n - 1] = sonine_table_eps(t, n, Pm);
      v[3][n - 1] = sonine_table_eps0(t, n, Pm);
      for (int q = 0; q < 4; q++) e[q][n - 1] = 0.0;
    }
    if (r->n_valid == 0)
      return SONINE_ERROR(SONINE_ELOSS, "orders 1..%zu fail the engine's checks (at order 1: "
                          "condition number %.3g, self-check %.3g); no order is valid",
                          N, t->cond[0], t->check[0]);
    if (r->n_valid < N)
      return SONINE_ERROR(SONINE_ELOSS, "orders %zu..%zu fail the engine's checks (condition "
                          "number %.3g, self-check %.3g); orders 1..%zu are valid",
                          r->n_valid + 1, N, t->cond[r->n_valid], t->check[r->n_valid],
                          r->n_valid);
    return SONINE_SUCCESS;
  }
  if (r->n_valid == 0) return SONINE_ERROR(SONINE_ELOSS, "no order passes the engine's checks");
  sonine_engine *mc = mc_plan(w, p->d);
  if (!mc) return sonine_last_status_or(SONINE_ENOMEM);
  sonine_engine_result *res = w->mc_res;
  int st = sonine_engine_solve_reference(mc, p, s, &t->reference->order[Pm], res);
  if (st && st != SONINE_ELOSS) return st;
  if (res->n_valid < r->n_valid) r->n_valid = res->n_valid;
  const double *val[4] = {res->D_star, res->lambda_star, res->eps, res->eps0};
  const double *err[4] = {res->D_star_err, res->lambda_star_err, res->eps_err, res->eps0_err};
  for (int q = 0; q < 4; q++)
    for (size_t n = 0; n < r->n_valid; n++) {
      v[q][n] = val[q][n];
      e[q][n] = err[q][n];
    }
  if (r->n_valid < N && !st)
    st = r->n_valid == 0
             ? SONINE_ERROR(SONINE_ELOSS, "orders 1..%zu refused (exact checks or a singular "
                            "Monte Carlo replica); no order is valid", N)
             : SONINE_ERROR(SONINE_ELOSS, "orders %zu..%zu refused (exact checks or a singular "
                            "Monte Carlo replica); orders 1..%zu are valid", r->n_valid + 1, N,
                            r->n_valid);
  return st;
}
