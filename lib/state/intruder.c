/* Steady state of the intruders: τ0 from the temperature balance (3.15) with c0 from (3.14),
 * solved by Brent's method in ln τ0.  The bracket is grown outward from τ0 = 1.  For the
 * Maxwellian part (c = c0 = 0) the balance is positive as τ0 → 0 (β → ∞: −τ0 ζ00 tends to
 * (√2/d)(σ̄/σ)^{d−1}(χ0/χ)(μ(1+α0))² m0/m > 0) and negative as τ0 → ∞ (β → 0: τ0 ζ00 grows
 * like √τ0 since 1 − μ(1+α0)/2 > 0).  The c0 of (3.14) is not bounded in either limit, so the
 * signs are checked numerically, not assumed. */
#include <gsl/gsl_math.h> /* M_PI, M_LN2 outside POSIX modes */
#include <math.h>

#include "sonine_errno.h"
#include "sonine_state.h"
#include "state/state_internal.h"

double sonine_internal_sigma_ratio_pow(int d, double size_ratio) {
  return pow(0.5 * (1.0 + size_ratio), d - 1);
}

typedef struct {
  int d;
  double mass_ratio, mu, alpha0, spow, chir, gamma0, Tb_over_T, c;
  int c0_set;
  double c0_fixed;
  int singular; /* set when (3.14) was evaluated at a vanishing denominator */
  int bad;      /* set when the moments could not be evaluated */
} intr_ctx;

/* c0 of (3.14) and ζ0* of (3.9) at τ0.  Returns the denominator Σ01 − γ0* through *den and
 * |ζ00| + |ζ01 c0| + |ζ02 c| (the size of ζ0*'s terms, for residual tests) through *zscale. */
static void c0_zeta0(intr_ctx *g, double tau0, double *c0, double *zeta0, double *den,
                     double *zscale) {
  sonine_intruder_moments M;
  if (sonine_state_intruder_moments_eval(g->d, g->mu, g->mass_ratio / tau0, g->alpha0, g->spow, g->chir,
                                   &M)) {
    g->bad = 1;
    *c0 = *zeta0 = *den = *zscale = 0.0;
    return;
  }
  *den = M.Sigma01 - g->gamma0;
  if (g->c0_set) {
    *c0 = g->c0_fixed;
  } else {
    const double num = g->gamma0 * (1.0 - g->Tb_over_T / tau0) - M.Sigma00 - M.Sigma02 * g->c;
    if (fabs(*den) <= 1e-13 * (fabs(M.Sigma01) + g->gamma0)) {
      g->singular = 1;
      *c0 = 0.0;
    } else {
      *c0 = num / *den;
    }
  }
  *zeta0 = M.zeta00 + M.zeta01 * (*c0) + M.zeta02 * g->c;
  *zscale = fabs(M.zeta00) + fabs(M.zeta01 * (*c0)) + fabs(M.zeta02 * g->c);
}

/* (3.15) divided by T*, in u = ln τ0: positive for small τ0, negative for large. */
static double intruder_balance(double u, void *vctx) {
  intr_ctx *g = vctx;
  const double tau0 = exp(u);
  double c0, zeta0, den, zs;
  c0_zeta0(g, tau0, &c0, &zeta0, &den, &zs);
  const double F = 2.0 * g->gamma0 * (g->Tb_over_T - tau0) - tau0 * zeta0;
  /* Brent needs finite values; a pole of (3.14) is flagged and caught after convergence. */
  if (!isfinite(F)) { g->singular = 1; return tau0 < 1.0 ? 1e300 : -1e300; }
  return F;
}

int sonine_internal_intruder_solve(const sonine_params *p, const sonine_closure_values *cv,
                                   sonine_state *s) {
  intr_ctx g;
  g.d = p->d;
  g.mass_ratio = p->mass_ratio;
  g.mu = 1.0 / (1.0 + p->mass_ratio);
  g.alpha0 = p->alpha0;
  g.spow = sonine_internal_sigma_ratio_pow(p->d, p->size_ratio);
  g.chir = cv->chi0 / cv->chi;
  /* (3.11) with (2.27): γ0,St/γSt = (σ0/σ)(m/m0). */
  g.gamma0 = p->gamma0_star.set ? p->gamma0_star.value
                                : p->size_ratio / p->mass_ratio * (cv->R0 / cv->R) * s->gamma_star;
  g.Tb_over_T = p->Tb_star / s->T_star;
  g.c = s->c;
  g.c0_set = p->c0.set;
  g.c0_fixed = p->c0.value;
  g.singular = g.bad = 0;

  double tau0;
  int iters = 0;
  if (p->tau0.set) {
    tau0 = p->tau0.value;
  } else {
    double u0 = 0.0, f0 = intruder_balance(u0, &g);
    double u1 = u0, f1 = f0;
    const double dir = f0 > 0.0 ? 1.0 : -1.0; /* F decreases with τ0: walk toward the root */
    int k = 0;
    while (f0 != 0.0 && (f1 > 0.0) == (f0 > 0.0) && k < 200 && !g.bad) {
      u0 = u1;
      f0 = f1;
      u1 = u0 + dir * M_LN2;
      f1 = intruder_balance(u1, &g);
      k++;
    }
    if (g.bad)
      return SONINE_ERROR(SONINE_ESANITY, "collision moments failed while bracketing (3.15)");
    if (f0 != 0.0 && (f1 > 0.0) == (f0 > 0.0))
      return SONINE_ERROR(SONINE_ENOROOT,
                          "no root of (3.15) bracketed for tau0 in [%g, %g] at mass_ratio = %g, "
                          "alpha0 = %g, gamma0_star = %g",
                          exp(fmin(u0, u1)), exp(fmax(u0, u1)), p->mass_ratio, p->alpha0, g.gamma0);
    double lo = u0, hi = u1, flo = f0, fhi = f1;
    if (lo > hi) { lo = u1; hi = u0; flo = f1; fhi = f0; }
    g.singular = 0; /* only the refinement's evaluations matter */
    /* u = ln τ0, so an absolute width in u is a relative width in τ0. */
    double u;
    int st = f0 == 0.0 ? (u = u0, SONINE_SUCCESS)
                       : sonine_internal_brent(intruder_balance, &g, lo, hi, flo, fhi,
                                                     SONINE_ROOT_EPSREL, 0.0, &u, &iters);
    if (st == SONINE_ENOMEM) return SONINE_ERROR(st, "root solver allocation failed");
    if (g.bad) return SONINE_ERROR(SONINE_ESANITY, "collision moments failed while refining (3.15)");
    if (st)
      return SONINE_ERROR(st,
                          "root of (3.15) not converged to relative %g in %d iterations at "
                          "mass_ratio = %g, alpha0 = %g",
                          SONINE_ROOT_EPSREL, SONINE_ROOT_MAXITER, p->mass_ratio, p->alpha0);
    tau0 = exp(u);
  }

  g.singular = 0;
  double c0, zeta0, den, zscale;
  c0_zeta0(&g, tau0, &c0, &zeta0, &den, &zscale);
  if (g.bad) return SONINE_ERROR(SONINE_ESANITY, "collision moments failed at tau0 = %g", tau0);
  if (g.singular)
    return SONINE_ERROR(SONINE_ESING,
                        "(3.14) is singular at tau0 = %g: Sigma01 - gamma0_star = %g vanishes",
                        tau0, den);
  if (!p->tau0.set) {
    /* A sign change across a pole of c0 is not a root: demand a small residual. */
    const double F = 2.0 * g.gamma0 * (g.Tb_over_T - tau0) - tau0 * zeta0;
    const double scale = 2.0 * g.gamma0 * (g.Tb_over_T + tau0) + tau0 * zscale + 1e-300;
    if (!(fabs(F) <= 1e-8 * scale))
      return SONINE_ERROR(SONINE_ESING,
                          "(3.15) changes sign across a pole of c0 (3.14) near tau0 = %g "
                          "(Sigma01 - gamma0_star = %g); no steady state found",
                          tau0, den);
  }

  s->tau0 = tau0;
  s->T0_star = tau0 * s->T_star;
  s->c0 = c0;
  s->gamma0_star = g.gamma0;
  s->zeta0_star = zeta0;
  s->beta = p->mass_ratio / tau0;
  s->mu = g.mu;
  s->iterations += iters;
  if (!(isfinite(s->tau0) && s->tau0 > 0.0 && isfinite(s->T0_star) && isfinite(s->c0) &&
        isfinite(s->gamma0_star) && isfinite(s->zeta0_star) && isfinite(s->beta)))
    return SONINE_ERROR(SONINE_ESANITY, "intruder state is not finite (tau0 = %g, c0 = %g)",
                        s->tau0, s->c0);
  return SONINE_SUCCESS;
}
