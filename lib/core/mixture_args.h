/* Validation of the mixture arguments shared by the closed-form collision moments. */
#ifndef SONINE_MIXTURE_ARGS_H
#define SONINE_MIXTURE_ARGS_H

/* d ∈ {2, 3}; all finite; 0 < μ ≤ 1; β > 0; 0 < α0 ≤ 1; (σ̄/σ)^{d−1} > 0; χ0/χ > 0.  Returns the
 * status with a message naming the first bad argument (what = the caller, for the message). */
int sonine_internal_check_mixture(const char *what, int d, double mu, double beta, double alpha0,
                                  double sigma_ratio_pow, double chi_ratio);

#endif
