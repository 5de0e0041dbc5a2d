/* Generalised Laguerre polynomials by their three-term recurrence (never monomial sums, which
 * cancel catastrophically at high order), and their norms. */
#ifndef SONINE_REFERENCE_LAGUERRE_H
#define SONINE_REFERENCE_LAGUERRE_H

#include <stddef.h>

/* out[n] = L_n^{(alpha)}(x) for n = 0…nmax. */
static inline void ref_laguerre_all(size_t nmax, double alpha, double x, double *out) {
  out[0] = 1.0;
  if (nmax == 0) return;
  out[1] = 1.0 + alpha - x;
  for (size_t n = 1; n < nmax; n++)
    out[n + 1] = ((2.0 * n + 1.0 + alpha - x) * out[n] - (n + alpha) * out[n - 1]) / (n + 1.0);
}

/* h_n = ∫ x^α e^{-x} L_n² dx / Γ(α+1) = Γ(n+α+1)/(n! Γ(α+1)), by the product recurrence. */
static inline double ref_laguerre_norm(size_t n, double alpha) {
  double h = 1.0;
  for (size_t k = 1; k <= n; k++) h *= (k + alpha) / k;
  return h;
}

#endif
