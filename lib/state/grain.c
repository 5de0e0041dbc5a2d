/* Steady state of the grains: the temperature balance (2.19) with ζ* of (2.18) and c of
 * (2.15) evaluated at the current γ* = δ/√T*, solved by Brent's method; and the closed form
 * (2.16.1)–(2.17.1) of the c = 0 cubic. */
#include <float.h>
#include <gsl/gsl_math.h> /* M_PI, M_LN2 outside POSIX modes */
#include <math.h>

#include "sonine_errno.h"
#include "sonine_state.h"
#include "core/closures_internal.h"
#include "state/state_internal.h"

double sonine_internal_c_of_gamma(int d, double alpha, double gamma_star) {
  const double den = 73.0 + 56.0 * d - 3.0 * alpha * (35.0 + 8.0 * d) +
                     30.0 * (1.0 - alpha) * alpha * alpha +
                     64.0 * d * (d + 2.0) / (1.0 + alpha) * gamma_star;
  return 16.0 * (1.0 - alpha) * (1.0 - 2.0 * alpha * alpha) / den;
}

/* δ of (2.16.0). */
static double delta_of(int d, double phi, double chi, double R) {
  return sqrt(M_PI) * R / (ldexp(1.0, d) * d * phi * chi);
}

typedef struct {
  int d;
  double alpha, delta, Tb, c_fixed;
  int c_set;
} grain_ctx;

static double zeta_of(const grain_ctx *g, double c) {
  return (1.0 - g->alpha * g->alpha) * (1.0 + 3.0 * c / 16.0) / g->d;
}

static double c_at(const grain_ctx *g, double T) {
  return g->c_set ? g->c_fixed : sonine_internal_c_of_gamma(g->d, g->alpha, g->delta / sqrt(T));
}

/* (2.19) divided by T_b*: positive below the root, negative above. */
static double grain_balance(double T, void *vctx) {
  const grain_ctx *g = vctx;
  const double zeta = zeta_of(g, c_at(g, T));
  return 2.0 * g->delta * (1.0 - T / g->Tb) - zeta * T * sqrt(T) / g->Tb;
}

static int finish(const grain_ctx *g, double T, double gamma_star, sonine_state *s) {
  s->T_star = T;
  s->c = c_at(g, T);
  if (g->c_set) s->c = g->c_fixed;
  s->gamma_star = gamma_star;
  s->zeta_star = zeta_of(g, s->c);
  s->delta = g->delta;
  if (!(isfinite(s->T_star) && s->T_star > 0.0 && isfinite(s->c) && isfinite(s->gamma_star) &&
        isfinite(s->zeta_star) && isfinite(s->delta)))
    return SONINE_ERROR(SONINE_ESANITY,
                        "grain state is not finite (T* = %g, c = %g, gamma* = %g) at alpha = %g",
                        s->T_star, s->c, s->gamma_star, g->alpha);
  return SONINE_SUCCESS;
}

int sonine_internal_grain_solve(const sonine_params *p, const sonine_closure_values *cv,
                                sonine_state *s) {
  grain_ctx g = {p->d, p->alpha, 0.0, p->Tb_star, p->c.value, p->c.set};
  s->iterations = 0;

  if (p->gamma_star.set) {
    /* γ* given: (2.19) is linear in T* once c no longer depends on T*. */
    const double gs = p->gamma_star.value;
    const double c = p->c.set ? p->c.value : sonine_internal_c_of_gamma(p->d, p->alpha, gs);
    g.c_set = 1;
    g.c_fixed = c;
    const double zeta = zeta_of(&g, c);
    double T;
    if (gs == 0.0) {
      if (zeta > 0.0)
        return SONINE_ERROR(SONINE_ENOSTEADY,
                            "gamma_star = 0 with alpha = %g < 1: a freely cooling gas has no "
                            "steady state; use alpha = 1 or gamma_star > 0",
                            p->alpha);
      T = p->Tb_star;
    } else {
      T = 2.0 * gs * p->Tb_star / (2.0 * gs + zeta);
    }
    g.delta = gs * sqrt(T);
    return finish(&g, T, gs, s);
  }

  g.delta = delta_of(p->d, p->phi, cv->chi, cv->R);
  if (p->alpha == 1.0) {
    /* ζ* = 0: T* = T_b* exactly (the bracket end is the root). */
    return finish(&g, p->Tb_star, g.delta / sqrt(p->Tb_star), s);
  }

  /* F(T_b*) = −ζ* T_b*^{1/2} < 0; F → 2δ > 0 as T* → 0 because ζ* stays bounded (c → 0). */
  double hi = p->Tb_star, fhi = grain_balance(hi, &g);
  double lo = 0.5 * hi, flo = grain_balance(lo, &g);
  for (int k = 0; flo <= 0.0 && k < 2000 && lo > DBL_MIN; k++) {
    hi = lo;
    fhi = flo;
    lo *= 0.5;
    flo = grain_balance(lo, &g);
  }
  if (!(flo > 0.0) || !(fhi <= 0.0))
    return SONINE_ERROR(SONINE_ENOROOT,
                        "no root of (2.19) bracketed in (0, Tb_star = %g] at alpha = %g, "
                        "phi = %g, delta = %g",
                        p->Tb_star, p->alpha, p->phi, g.delta);
  double T;
  int st = sonine_internal_brent(grain_balance, &g, lo, hi, flo, fhi, 0.0,
                                 SONINE_ROOT_EPSREL, &T, &s->iterations);
  if (st == SONINE_ENOMEM) return SONINE_ERROR(st, "root solver allocation failed");
  if (st)
    return SONINE_ERROR(st,
                        "root of (2.19) not converged to relative %g in %d iterations at "
                        "alpha = %g, phi = %g",
                        SONINE_ROOT_EPSREL, SONINE_ROOT_MAXITER, p->alpha, p->phi);
  return finish(&g, T, g.delta / sqrt(T), s);
}

int sonine_state_grain_temperature_cubic(const sonine_params *p, double *T_star, double *err) {
  if (!T_star) return SONINE_ERROR(SONINE_EINVAL, "output pointer T_star is NULL");
  int st = sonine_params_check(p);
  if (st) return st;
  double delta;
  if (p->gamma_star.set) {
    /* With γ* fixed the c = 0 balance is linear; there is no cubic to solve. */
    return SONINE_ERROR(SONINE_EINVAL,
                        "override gamma_star is set: the cubic (2.16.1) applies only with "
                        "gamma_star = delta/sqrt(T*) from the closures");
  } else {
    sonine_closure_values cv;
    sonine_params q = *p;
    q.gamma0_star.set = 1; /* only χ and R are needed here */
    q.gamma0_star.value = 0.0;
    if ((st = sonine_internal_closures_eval(&q, &cv))) return st;
    delta = delta_of(p->d, p->phi, cv.chi, cv.R);
  }
  const double Tb = p->Tb_star;
  const double zeta = (1.0 - p->alpha * p->alpha) / p->d;
  const double eps = zeta * sqrt(Tb) / (2.0 * delta);
  if (eps == 0.0) {
    *T_star = Tb;
    if (err) *err = 0.0;
    return SONINE_SUCCESS;
  }
  /* x = √(T* ÷ T_b*) solves ε x³ + x² − 1 = 0; x = (s − 1)/(3ε) with s = Ξ^{1/3} + Ξ^{−1/3},
   * the real root of s³ − 3s + 2 − 27ε² = 0 that tends to 1 as ε → 0.  For ε < 2/√27 the
   * discriminant 27ε⁴ − 4ε² is negative and Ξ = e^{iθ} lies on the unit circle, so
   * s = 2cos(θ/3); θ comes from atan2 of the exact imaginary and real parts, which keeps it
   * accurate near θ = π (ε → 0), where acos of the real part alone would lose half the
   * digits.  The remaining loss is the cancellation s − 1 = O(ε). */
  const double e2 = eps * eps;
  double s_val;
  if (27.0 * e2 < 4.0) {
    const double re = (27.0 * e2 - 2.0) / 2.0;
    const double im = 1.5 * sqrt(3.0) * eps * sqrt(4.0 - 27.0 * e2);
    const double theta = atan2(im, re);
    s_val = 2.0 * cos(theta / 3.0);
  } else {
    const double xi = (3.0 * sqrt(3.0) * sqrt(27.0 * e2 * e2 - 4.0 * e2) + 27.0 * e2 - 2.0) / 2.0;
    const double w = cbrt(xi);
    s_val = w + 1.0 / w;
  }
  const double x = (s_val - 1.0) / (3.0 * eps);
  const double T = x * x * Tb;
  if (!(isfinite(T) && T > 0.0))
    return SONINE_ERROR(SONINE_ESANITY, "cubic (2.16.1) gave T* = %g at epsilon = %g", T, eps);
  /* s carries a few ulp of absolute error; dividing s − 1 by 3ε amplifies it. */
  const double ds = 4.0 * DBL_EPSILON * fabs(s_val);
  const double dx = ds / (3.0 * eps) + 4.0 * DBL_EPSILON * x;
  const double e_T = 2.0 * x * dx * Tb;
  if (!(e_T < 1e-3 * T))
    return SONINE_ERROR(SONINE_ELOSS,
                        "cubic (2.16.1) keeps fewer than 3 digits at epsilon = %g (alpha = %g): "
                        "estimated error %g of T* = %g; use sonine_state_solve()",
                        eps, p->alpha, e_T, T);
  *T_star = T;
  if (err) *err = e_T;
  return SONINE_SUCCESS;
}
