/* D(α)/D(1), λ(α)/λ(1) of Figs. 5–6 at any transport order and on any reference model: the
 * corner of the (N, P) table at the point and at its elastic twin.  At fixed n, η_g and T_b
 * the reduction by ν ∝ χ√T* converts as D ∝ D*√T* and λ ∝ λ* ÷ √T* (χ is the same in both
 * states), T* the model's own (the reference state's). */
#include <math.h>

#include "sonine_errno.h"
#include "sonine_table.h"

static int corner(const sonine_params *p, const sonine_table_options *opt, sonine_table *t,
                  double *D, double *L, double *T) {
  sonine_table_options o;
  if (opt) o = *opt;
  else sonine_table_options_default(&o);
  o.shifts = 0;
  int st = sonine_table_compute(p, &o, t);
  if (st) return st;
  const size_t N = t->N_max, P = t->P_max;
  *D = sonine_table_D_star(t, N, P);
  *L = sonine_table_lambda_star(t, N, P);
  *T = t->reference->order[P].T_star;
  return SONINE_SUCCESS;
}

int sonine_table_elastic_ratio(const sonine_params *p, const sonine_table_options *opt,
                               sonine_table *t, double *D_ratio, double *lambda_ratio) {
  if (!p || !t || !D_ratio || !lambda_ratio)
    return SONINE_ERROR(SONINE_EINVAL, "elastic ratio: NULL argument");
  double D, L, T, D1, L1, T1;
  int st = corner(p, opt, t, &D, &L, &T);
  if (st) return st;
  sonine_params el = *p;
  el.alpha = 1.0;
  el.alpha0 = 1.0;
  if ((st = corner(&el, opt, t, &D1, &L1, &T1))) return st;
  const double rD = D * sqrt(T) / (D1 * sqrt(T1));
  const double rL = L * sqrt(T1) / (L1 * sqrt(T));
  if (!(isfinite(rD) && isfinite(rL)))
    return SONINE_ERROR(SONINE_ESANITY, "elastic ratios are not finite (D: %g, lambda: %g)", rD, rL);
  *D_ratio = rD;
  *lambda_ratio = rL;
  return SONINE_SUCCESS;
}
