/* Collision block by the σ̂ = ẑ reduction (docs/engine.md §4).
 *
 * Rotation invariance of the weak form puts σ̂ on the z axis, so a collision changes only the
 * z components; the intruder's transverse velocity enters through s = θ0 v1⊥², the grain's
 * through s2 = θ v2⊥² (only with the grains' Sonine series), and (v1z, v2z) become the
 * centre of mass G and relative velocity g with weight exp(−(θ0+θ)G² − κg²) g Θ(g).  The
 * half-line g integral is split into the part of the integrand even in g (Gauss–Laguerre in
 * t = κg², α = 0) and the odd part, which cancels exactly against the mirror nodes (G, g) →
 * (−G, −g) (see gpoints_make).  All rules are exact for the polynomial degree of order N, so
 * the block is exact up to roundoff. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "engine_internal.h"
#include "sonine_errno.h"

typedef struct {
  size_t n;
  double *g, *w;
} gpoints;

/* The g nodes with their weights for the kernel: ∫0^∞ e^{−κg²} g F(g) dg (hard spheres) or
 * ∫_R e^{−κg²} F(g) dg (Maxwell model; σ̂ over the whole sphere ↔ g over the whole line).
 * The integrand is invariant under (G, g) → (−G, −g) (v1z, v1z' and v2z change sign), and the
 * G rule is symmetric, so after the G sum only the part even in g survives: the hard-sphere
 * integral is (1/2κ) ∫0^∞ e^{−t} F(√(t/κ)) dt (Laguerre α = 0, exact), the part odd in g
 * cancels node by node, and the Maxwell-model line integral is twice its half-line part. */
static int gpoints_make(gpoints *gp, const engine_fast_rules *r, int kernel, double kappa) {
  const size_t n = kernel == SONINE_ENGINE_MAXWELL ? (r->w.n + 1) / 2 : r->t.n;
  gp->n = n;
  gp->g = malloc(n * sizeof *gp->g);
  gp->w = malloc(n * sizeof *gp->w);
  if (!gp->g || !gp->w) {
    free(gp->g);
    free(gp->w);
    return SONINE_ERROR(SONINE_ENOMEM, "cannot allocate %zu g nodes", n);
  }
  size_t m = 0;
  if (kernel == SONINE_ENGINE_MAXWELL) {
    /* Hermite nodes ≥ 0; a node at 0 (odd rule sizes) is its own mirror image */
    const double sk = sqrt(kappa);
    for (size_t i = 0; i < r->w.n; i++) {
      if (r->w.x[i] < 0.0) continue;
      gp->g[m] = r->w.x[i] / sk;
      gp->w[m++] = (r->w.x[i] == 0.0 ? 1.0 : 2.0) * r->w.w[i] / sk;
    }
    gp->n = m;
    return SONINE_SUCCESS;
  }
  for (size_t i = 0; i < r->t.n; i++, m++) {
    gp->g[m] = sqrt(r->t.x[i] / kappa);
    gp->w[m] = r->t.w[i] / (2.0 * kappa);
  }
  return SONINE_SUCCESS;
}

int engine_coll_fast(const sonine_engine *e, const engine_fast_rules *r, const engine_phys *ph,
                     double *K) {
  const size_t N = e->N;
  const double theta = 1.0 / ph->beta;
  const double kappa = theta / (1.0 + theta);
  const double ca = theta / (1.0 + theta); /* v1z = G + ca g */
  const double cb = 1.0 / (1.0 + theta);   /* v2z = G − cb g */
  const double c = ph->mu * (1.0 + ph->alpha0);
  const double sG = 1.0 / sqrt(1.0 + theta);
  const int grains = ph->na > 2 && r->s2.n > 0;
  double C0;
  if (ph->kernel == SONINE_ENGINE_MAXWELL)
    C0 = ph->pref * M_SQRT2 * sqrt((1.0 + ph->beta) / ph->beta) * sqrt(theta) / M_PI;
  else
    C0 = ph->pref * sqrt(2.0 / M_PI) * theta;

  gpoints gp;
  int st = gpoints_make(&gp, r, ph->kernel, kappa);
  if (st) return st;
  double *A = malloc(N * sizeof *A), *B = malloc(N * sizeof *B), *Lp = malloc(N * sizeof *Lp);
  if (!A || !B || !Lp) {
    free(A); free(B); free(Lp); free(gp.g); free(gp.w);
    return SONINE_ERROR(SONINE_ENOMEM, "cannot allocate collision scratch for N = %zu", N);
  }
  memset(K, 0, N * N * sizeof *K);
  const size_t ns2 = grains ? r->s2.n : 1;
  for (size_t is = 0; is < r->s.n; is++) {
    const double s = r->s.x[is], ws = r->s.w[is];
    for (size_t i2 = 0; i2 < ns2; i2++) {
      const double s2 = grains ? r->s2.x[i2] : 0.0, w2 = grains ? r->s2.w[i2] : 1.0;
      for (size_t iG = 0; iG < r->G.n; iG++) {
        const double G = r->G.x[iG] * sG, wG = ws * w2 * r->G.w[iG] * sG;
        for (size_t ig = 0; ig < gp.n; ig++) {
          const double g = gp.g[ig];
          double W = wG * gp.w[ig];
          if (grains) {
            const double v2z = G - cb * g;
            W *= engine_grain_factor(e->d, ph->na, ph->a, s2 + theta * v2z * v2z);
          }
          const double v1z = G + ca * g, v1zp = v1z - c * g;
          const double x1 = s + v1z * v1z, x1p = s + v1zp * v1zp, dot = s + v1z * v1zp;
          engine_laguerre(e, N, x1, A);
          engine_laguerre(e, N, x1p, Lp);
          for (size_t j = 0; j < N; j++) B[j] = dot * Lp[j] - x1 * A[j];
          for (size_t k = 0; k < N; k++) A[k] *= W;
          /* rank-1 update K += B Aᵀ (row j: test function at v1', column k: expansion) */
          for (size_t j = 0; j < N; j++) {
            const double bj = B[j];
            double *Kj = K + j * N;
            for (size_t k = 0; k < N; k++) Kj[k] += bj * A[k];
          }
        }
      }
    }
  }
  for (size_t i = 0; i < N * N; i++) K[i] *= -C0;
  free(A); free(B); free(Lp); free(gp.g); free(gp.w);
  for (size_t i = 0; i < N * N; i++)
    if (!isfinite(K[i]))
      return SONINE_ERROR(SONINE_ENONFINITE, "collision element (%zu, %zu) is not finite",
                          i / N, i % N);
  return SONINE_SUCCESS;
}
