#include "core/mixture_args.h"

#include <math.h>

#include "sonine_errno.h"

int sonine_internal_check_mixture(const char *what, int d, double mu, double beta, double alpha0,
                                  double sigma_ratio_pow, double chi_ratio) {
  if (d != 2 && d != 3) return SONINE_ERROR(SONINE_EDIM, "d = %d is outside its valid range {2, 3}", d);
  if (!(isfinite(mu) && isfinite(beta) && isfinite(alpha0) && isfinite(sigma_ratio_pow) &&
        isfinite(chi_ratio)))
    return SONINE_ERROR(SONINE_ENONFINITE,
                        "%s arguments not finite: mu = %g, beta = %g, alpha0 = %g, "
                        "sigma_ratio_pow = %g, chi_ratio = %g",
                        what, mu, beta, alpha0, sigma_ratio_pow, chi_ratio);
  if (!(mu > 0.0 && mu <= 1.0))
    return SONINE_ERROR(SONINE_EDOM, "mu = %g is outside its valid range (0, 1]", mu);
  if (!(beta > 0.0))
    return SONINE_ERROR(SONINE_EDOM, "beta = %g is outside its valid range (0, inf)", beta);
  if (!(alpha0 > 0.0 && alpha0 <= 1.0))
    return SONINE_ERROR(SONINE_EDOM, "alpha0 = %g is outside its valid range (0, 1]", alpha0);
  if (!(sigma_ratio_pow > 0.0))
    return SONINE_ERROR(SONINE_EDOM, "sigma_ratio_pow = %g is outside its valid range (0, inf)",
                        sigma_ratio_pow);
  if (!(chi_ratio > 0.0))
    return SONINE_ERROR(SONINE_EDOM, "chi_ratio = %g is outside its valid range (0, inf)", chi_ratio);
  return SONINE_SUCCESS;
}
