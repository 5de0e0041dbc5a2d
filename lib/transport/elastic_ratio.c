/* D(α)/D(1), λ(α)/λ(1) of Figs. 5–6.  At fixed n, η_g and T_b the reduction by ν ∝ χ√T*
 * converts as D ∝ D*√T* and λ ∝ λ* ÷ √T* (χ is the same in both states). */
#include <math.h>

#include "sonine_closed_form.h"
#include "sonine_errno.h"

static int transport_at(const sonine_params *p, size_t order, double *D, double *lambda,
                        double *T) {
  sonine_state s;
  sonine_closed_form cf;
  int st = sonine_state_solve(p, &s);
  if (st) return st;
  if ((st = sonine_closed_form_eval(p, &s, &cf))) return st;
  *D = order == 1 ? cf.D1 : cf.D2;
  *lambda = order == 1 ? cf.lambda1 : cf.lambda2;
  *T = s.T_star;
  return SONINE_SUCCESS;
}

int sonine_closed_form_elastic_ratio(const sonine_params *p, size_t order, double *D_ratio,
                                   double *lambda_ratio) {
  if (!D_ratio || !lambda_ratio)
    return SONINE_ERROR(SONINE_EINVAL, "output pointer D_ratio or lambda_ratio is NULL");
  if (order != 1 && order != 2)
    return SONINE_ERROR(SONINE_EINVAL, "order = %zu is outside its valid range {1, 2}", order);
  int st = sonine_params_check(p);
  if (st) return st;
  double D, L, T, D1, L1, T1;
  if ((st = transport_at(p, order, &D, &L, &T))) return st;
  sonine_params el = *p;
  el.alpha = 1.0;
  el.alpha0 = 1.0;
  if ((st = transport_at(&el, order, &D1, &L1, &T1))) return st;
  const double rD = D * sqrt(T) / (D1 * sqrt(T1));
  const double rL = L * sqrt(T1) / (L1 * sqrt(T));
  if (!(isfinite(rD) && isfinite(rL)))
    return SONINE_ERROR(SONINE_ESANITY, "elastic ratios are not finite (D: %g, lambda: %g)", rD, rL);
  *D_ratio = rD;
  *lambda_ratio = rL;
  return SONINE_SUCCESS;
}
