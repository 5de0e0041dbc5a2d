/* sonine_state.h: the steady homogeneous state of grains and intruders (paper §2–3).
 *
 * Grains: T* and c from (2.19) with ζ* = (1−α²)(1 + 3c/16)/d (2.18) and c from (2.15), solved
 * jointly by bracketed root finding.  Intruders: τ0 = T0/T and c0 from (3.14)–(3.15) with the
 * collision moments (A1)–(A6), solved jointly.  Overrides in sonine_params replace any of
 * γ*, γ0*, c, τ0, c0. */
#ifndef SONINE_STATE_H
#define SONINE_STATE_H

#include "sonine_api.h"

#include "sonine_params.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
  /* grains */
  double T_star;      /* T/𝒯 */
  double c;           /* fourth cumulant of the grains (2.14) */
  double gamma_star;  /* γ/ν */
  double zeta_star;   /* ζ/ν (2.18) */
  double delta;       /* δ of (2.16.0) */
  /* intruders */
  double tau0;        /* T0/T */
  double T0_star;     /* T0/𝒯 */
  double c0;          /* fourth cumulant of the intruders (3.8) */
  double gamma0_star; /* γ0/ν (3.11) */
  double zeta0_star;  /* ζ0/ν (3.9) */
  double beta;        /* m0 T/(m T0) (3.7) */
  double mu;          /* m/(m+m0) */
  /* closures used */
  sonine_closure_values closures;
  /* diagnostics */
  int iterations;     /* root-finder iterations (grains + intruders) */
} sonine_state;

/* Solve the steady state for p.  Exceptions: the statuses of sonine_params_check();
 * SONINE_ENOSTEADY when α < 1 with γ* = 0 (a freely cooling gas has no steady state);
 * SONINE_ENOROOT / SONINE_EMAXITER when a root cannot be bracketed or refined;
 * SONINE_ESING when (3.14) is singular (Σ01 = γ0*), also when (3.15) changes sign only across
 * that pole.  Roots are refined to a relative 1e-15 in T* and in τ0. */
SONINE_API int sonine_state_solve(const sonine_params *p, sonine_state *s);

/* T* from the closed form (2.16.1)–(2.17.1) of the cubic (2.19) at c = 0.  It loses digits as
 * α → 1 (relative error ~1e-16/ε, ε the paper's auxiliary parameter): *err receives an estimate
 * of the absolute error (may be NULL).  Uses the default or supplied χ and R of p; ignores
 * the c override (the cubic is c = 0 by definition).  Exceptions: SONINE_EINVAL when
 * gamma_star is overridden (no cubic then); SONINE_ELOSS when fewer than 3 digits would
 * survive (in the default case 1 − α ≲ 2e-12). */
SONINE_API int sonine_grain_temperature_cubic(const sonine_params *p, double *T_star, double *err);

/* Coefficients of (A1)–(A6) at the given state variables.  sigma_ratio_pow = (σ̄/σ)^{d−1},
 * chi_ratio = χ0/χ, mu = m/(m+m0) in (0, 1], beta = m0 T/(m T0).
 * Output order: ζ00, ζ01, ζ02, Σ00, Σ01, Σ02. */
typedef struct {
  double zeta00, zeta01, zeta02;
  double Sigma00, Sigma01, Sigma02;
} sonine_intruder_moments;

SONINE_API int sonine_intruder_moments_eval(int d, double mu, double beta, double alpha0,
                                 double sigma_ratio_pow, double chi_ratio,
                                 sonine_intruder_moments *out);

#ifdef __cplusplus
}
#endif
#endif
