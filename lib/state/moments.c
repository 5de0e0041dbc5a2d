/* The intruders' partial cooling rate (A1)–(A3) and fourth-degree collisional moment
 * (A4)–(A6), linear in c and c0.  In (A4) the printed (d²+5d+6)/(d+3) is just d+2. */
#include <math.h>

#include "sonine_errno.h"
#include "sonine_state.h"
#include "core/mixture_args.h"

int sonine_state_intruder_moments_eval(int d, double mu, double beta, double alpha0,
                                 double sigma_ratio_pow, double chi_ratio,
                                 sonine_intruder_moments *out) {
  if (!out) return SONINE_ERROR(SONINE_EINVAL, "output pointer out is NULL");
  int st = sonine_internal_check_mixture("moment", d, mu, beta, alpha0, sigma_ratio_pow,
                                         chi_ratio);
  if (st) return st;

  const double K = sigma_ratio_pow * chi_ratio * mu * (1.0 + alpha0);
  const double b = beta, b1 = 1.0 + beta;
  const double m = mu * (1.0 + alpha0) * b1; /* μ(1+α0)(1+β), recurring everywhere */
  const double r2 = sqrt(2.0);

  out->zeta00 = 2.0 * r2 / d * K * sqrt(b1 / b) * (1.0 - 0.5 * m);
  out->zeta01 = K / (2.0 * r2 * d) * pow(b1, -1.5) / sqrt(b) * (3.0 + 4.0 * b - 1.5 * m);
  out->zeta02 = -K / (2.0 * r2 * d) * pow(b1 / b, -1.5) * (1.0 + 1.5 * m);

  const double pre = K / (r2 * d * (d + 2.0)) / sqrt(b * b1);
  out->Sigma00 = pre * (-2.0 * (d + 3.0 + (d + 2.0) * b) + m * (11.0 + d + (d + 2.0) * b) -
                        8.0 * m * m + 2.0 * m * m * m);

  const double pre8 = K / (8.0 * r2 * d * (d + 2.0));
  out->Sigma01 =
      pre8 / sqrt(b) * pow(b1, -2.5) *
      (-2.0 * (45.0 + 15.0 * d + (114.0 + 39.0 * d) * b + (88.0 + 32.0 * d) * b * b +
               (16.0 + 8.0 * d) * b * b * b) +
       3.0 * m * (55.0 + 5.0 * d + 9.0 * (10.0 + d) * b + 4.0 * (8.0 + d) * b * b) -
       24.0 * m * m * (5.0 + 4.0 * b) + 30.0 * m * m * m);
  const double q = d - 1.0 + (d + 2.0) * b;
  out->Sigma02 = pre8 * pow(b, 1.5) * pow(b1, -2.5) *
                 (2.0 * q + 3.0 * m * q - 24.0 * m * m + 30.0 * m * m * m);

  const double *v = &out->zeta00;
  for (int i = 0; i < 6; i++)
    if (!isfinite(v[i]))
      return SONINE_ERROR(SONINE_ESANITY, "collision moment %d of (A1)-(A6) is not finite at "
                                          "mu = %g, beta = %g", i, mu, beta);
  return SONINE_SUCCESS;
}
