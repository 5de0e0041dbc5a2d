/* ν1*…ν4* of (B14)–(B19) for Maxwellian grains, with the undefined α12 of (B18) read as α0
 * (the only intruder–grain restitution of the model). */
#include <math.h>

#include "sonine_closed_form.h"
#include "sonine_errno.h"
#include "core/mixture_args.h"

int sonine_closed_form_frequencies(int d, double mu, double beta, double alpha0, double tau0,
                                 double sigma_ratio_pow, double chi_ratio, double nu[4]) {
  if (!nu) return SONINE_ERROR(SONINE_EINVAL, "output pointer nu is NULL");
  int st = sonine_internal_check_mixture("collision-frequency", d, mu, beta, alpha0,
                                         sigma_ratio_pow, chi_ratio);
  if (st) return st;
  if (!isfinite(tau0))
    return SONINE_ERROR(SONINE_ENONFINITE, "collision-frequency argument tau0 = %g is not finite", tau0);
  if (!(tau0 > 0.0))
    return SONINE_ERROR(SONINE_EDOM, "tau0 = %g is outside its valid range (0, inf)", tau0);

  const double a = alpha0, b = beta, b1 = 1.0 + beta;
  const double mu0 = 1.0 - mu;
  const double w = mu0 * (1.0 - 1.0 / tau0); /* ϖ = μ0 (T0 − T)/T0 */
  const double K = sigma_ratio_pow * chi_ratio * mu * (1.0 + a);
  const double r2 = sqrt(2.0);
  const double A = 2.0 * a * a - 0.5 * (d + 3.0) * a + d + 1.0;
  const double Bc = (11.0 + d) * a - 5.0 * d - 7.0;
  const double e5 = d + 5.0 + (d + 2.0) * b;

  const double Ac = (d + 2.0) * (1.0 + 2.0 * w) +
                    mu * b1 * ((d + 2.0) * (1.0 - a) - Bc * w / b) + 3.0 * (d + 3.0) * w * w / b +
                    2.0 * mu * mu * A * b1 * b1 / b - (d + 2.0) * b1 / b;
  const double Ad =
      2.0 * mu * mu * (b1 / b) * (b1 / b) * A * e5 -
      mu * b1 * (w / (b * b) * e5 * Bc - (20.0 + d * (15.0 - 7.0 * a) + d * d * (1.0 - a) - 28.0 * a) / b -
                 (d + 2.0) * (d + 2.0) * (1.0 - a)) +
      3.0 * (d + 3.0) * w * w / (b * b) * e5 + 2.0 * w / b * (24.0 + 11.0 * d + d * d + (d + 2.0) * (d + 2.0) * b) +
      (d + 2.0) / b * (d + 3.0 + (d + 8.0) * b) - (d + 2.0) * b1 / (b * b) * (d + 3.0 + (d + 2.0) * b);

  nu[0] = r2 / d * K * sqrt(b1 / b);
  nu[1] = K / (r2 * d) / sqrt(b * b1);
  nu[2] = r2 / (d * (d + 2.0)) * K * sqrt(b / b1) * Ac;
  nu[3] = K / (r2 * d * (d + 2.0)) * pow(b / b1, 1.5) * (Ad - (d + 2.0) * b1 / b * Ac);
  for (int i = 0; i < 4; i++)
    if (!isfinite(nu[i]))
      return SONINE_ERROR(SONINE_ESANITY, "nu%d* of (B14)-(B19) is not finite at mu = %g, beta = %g",
                          i + 1, mu, beta);
  return SONINE_SUCCESS;
}
