/* Internal pieces of the Sonine engine: quadrature rule sets, the physical inputs of the
 * collision block and the block builders. */
#ifndef SONINE_ENGINE_INTERNAL_H
#define SONINE_ENGINE_INTERNAL_H

#include <stddef.h>

#include "sonine_engine.h"

/* A 1D rule: n nodes and weights. */
typedef struct {
  size_t n;
  double *x, *w;
} engine_rule;

/* The rules of the fast reduction (σ̂ = ẑ).  s: (d−1)-dimensional Gaussian radial variable
 * (Laguerre α = (d−3)/2, weights normalised to 1); s2: unused (the grains' v2⊥ is integrated
 * in closed form, coll_fast.c); G: Gauss–Hermite for the z-centre of mass; t: Laguerre α = 0 for
 * the part of the integrand even in g_z; w: Gauss–Hermite for the part odd in g_z. */
typedef struct {
  engine_rule s, s2, G, t, w;
} engine_fast_rules;

/* The rules of the second exact route (g = |g| ẑ): G: Hermite per Cartesian component; g:
 * Laguerre α = (d−1)/2 in t = κ g²; u: Gauss–Legendre in σ̂_z (d = 3, on (0,1)) or in σ̂_x
 * (d = 2, on (−1,1)); nphi: trapezoid points in the azimuth (d = 3). */
typedef struct {
  engine_rule G, g, u;
  size_t nphi;
} engine_angular_rules;

struct sonine_engine {
  int d;
  size_t N;
  sonine_engine_options opt;
  double a;                 /* d/2 */
  double *h;                /* h_k, k = 0…N+1 */
  double *lag_c1, *lag_c2;  /* orthonormal Laguerre recurrence coefficients, k = 0…N */
  engine_fast_rules fast, fast_check;
  engine_angular_rules ang, ang_check;
};

/* Physical inputs of the collision block, velocities in units of √(2T0/m0) (θ0 = 1). */
typedef struct {
  int d;
  int kernel;
  double mu;        /* m/(m+m0) */
  double beta;      /* m0 T/(m T0): θ = 1/β */
  double alpha0;
  double pref;      /* (σ̄/σ)^{d−1} χ0/χ */
  size_t na;        /* grain coefficients a_0…a_{na−1} (na ≤ 2: Maxwellian grains) */
  const double *a;
} engine_phys;

int engine_rule_make(engine_rule *r, int type, size_t n, double alpha);
void engine_rule_free(engine_rule *r);
enum { ENGINE_RULE_HERMITE, ENGINE_RULE_LAGUERRE, ENGINE_RULE_LEGENDRE01, ENGINE_RULE_LEGENDRE11 };

/* Orthonormal L̂_0…L̂_{n−1} at x into out. */
void engine_laguerre(const sonine_engine *e, size_t n, double x, double *out);
/* 1 + Σ_{p=2}^{na−1} a_p L_p^{(d/2−1)}(y): the grains' Sonine factor. */
double engine_grain_factor(int d, size_t na, const double *a, double y);
/* The same with L_p^{(al)}: al = −1/2 gives the factor averaged over the grain's velocity
 * transverse to σ̂ (coll_fast.c). */
double engine_grain_factor_alpha(double al, size_t na, const double *a, double y);

/* Collision block K_coll (N×N, row-major) by the fast reduction with rule set r. */
int engine_coll_fast(const sonine_engine *e, const engine_fast_rules *r, const engine_phys *ph,
                     double *K);
/* The same by the second exact rule (σ̂ by Gauss rules). */
int engine_coll_angular(const sonine_engine *e, const engine_angular_rules *r,
                        const engine_phys *ph, double *K);
/* Monte Carlo estimate ((σ̂, G) sampled, mc_replicas replicas of mc_samples) with standard
 * errors; Kreps (may be NULL) receives the mc_replicas replica means, N×N each. */
int engine_coll_mc(const sonine_engine *e, const engine_phys *ph, double *K, double *Kerr,
                   double *Kreps);

#endif
