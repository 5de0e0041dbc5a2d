/* Collision block by the σ̂ = ẑ reduction (docs/engine.md §4).
 *
 * Rotation invariance of the weak form puts σ̂ on the z axis, so a collision changes only the
 * z components; the intruder's transverse velocity enters through s = θ0 v1⊥², the grain's
 * only through its Sonine factor, whose v2⊥ average is closed (see below), and (v1z, v2z) become the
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

/* A_q = W_q L̂(x1_q), B_q = dot_q L̂(x1'_q) − x1_q L̂(x1_q) for a batch of points; the
 * recurrences of the batch run in lock-step (independent chains, so they pipeline). */
static void batch_points(const sonine_engine *e, size_t N, size_t nb, const double *x1,
                         const double *x1p, const double *dot, const double *W, double *A,
                         double *B, double *Lp) {
  const double a = e->a, l0 = 1.0 / sqrt(a);
  for (size_t q = 0; q < nb; q++) {
    A[q * N] = l0;
    Lp[q * N] = l0;
  }
  if (N > 1)
    for (size_t q = 0; q < nb; q++) {
      A[q * N + 1] = (1.0 + a - x1[q]) * l0 * e->lag_c1[0];
      Lp[q * N + 1] = (1.0 + a - x1p[q]) * l0 * e->lag_c1[0];
    }
  for (size_t k = 1; k + 1 < N; k++) {
    const double c1 = e->lag_c1[k], c2 = e->lag_c2[k], t = 2.0 * k + 1.0 + a;
    for (size_t q = 0; q < nb; q++) {
      double *Aq = A + q * N, *Pq = Lp + q * N;
      Aq[k + 1] = ((t - x1[q]) * Aq[k] - c2 * Aq[k - 1]) * c1;
      Pq[k + 1] = ((t - x1p[q]) * Pq[k] - c2 * Pq[k - 1]) * c1;
    }
  }
  for (size_t q = 0; q < nb; q++) {
    double *Aq = A + q * N, *Bq = B + q * N;
    const double *Pq = Lp + q * N;
    for (size_t j = 0; j < N; j++) Bq[j] = dot[q] * Pq[j] - x1[q] * Aq[j];
    for (size_t k = 0; k < N; k++) Aq[k] *= W[q];
  }
}

/* K += Σ_{q<nb} B_q A_qᵀ (row j: test function at v1', column k: expansion function). */
static void batch_update(double *K, size_t N, const double *A, const double *B, size_t nb) {
  if (nb == 8) {
    const double *A0 = A, *A1 = A + N, *A2 = A + 2 * N, *A3 = A + 3 * N, *A4 = A + 4 * N,
                 *A5 = A + 5 * N, *A6 = A + 6 * N, *A7 = A + 7 * N;
    for (size_t j = 0; j < N; j++) {
      const double b0 = B[j], b1 = B[N + j], b2 = B[2 * N + j], b3 = B[3 * N + j],
                   b4 = B[4 * N + j], b5 = B[5 * N + j], b6 = B[6 * N + j], b7 = B[7 * N + j];
      double *Kj = K + j * N;
      for (size_t k = 0; k < N; k++)
        Kj[k] += ((b0 * A0[k] + b1 * A1[k]) + (b2 * A2[k] + b3 * A3[k])) +
                 ((b4 * A4[k] + b5 * A5[k]) + (b6 * A6[k] + b7 * A7[k]));
    }
    return;
  }
  for (size_t q = 0; q < nb; q++)
    for (size_t j = 0; j < N; j++) {
      const double bj = B[q * N + j];
      double *Kj = K + j * N;
      const double *Aq = A + q * N;
      for (size_t k = 0; k < N; k++) Kj[k] += bj * Aq[k];
    }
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
  const int grains = ph->na > 2;
  double C0;
  if (ph->kernel == SONINE_ENGINE_MAXWELL)
    C0 = ph->pref * M_SQRT2 * sqrt((1.0 + ph->beta) / ph->beta) * sqrt(theta) / M_PI;
  else
    C0 = ph->pref * sqrt(2.0 / M_PI) * theta;

  gpoints gp;
  int st = gpoints_make(&gp, r, ph->kernel, kappa);
  if (st) return st;
  /* Points are processed in batches of BATCH: K += Σ_q B_q A_qᵀ as one pass over K per batch
   * (the inner loop over k vectorises and K is loaded once per BATCH points). */
  enum { BATCH = 8 };
  double *A = malloc(BATCH * N * sizeof *A), *B = malloc(BATCH * N * sizeof *B);
  double *Lp = malloc(BATCH * N * sizeof *Lp);
  double bx1[BATCH], bx1p[BATCH], bdot[BATCH], bW[BATCH];
  if (!A || !B || !Lp) {
    free(A); free(B); free(Lp); free(gp.g); free(gp.w);
    return SONINE_ERROR(SONINE_ENOMEM, "cannot allocate collision scratch for N = %zu", N);
  }
  memset(K, 0, N * N * sizeof *K);
  /* v2⊥ enters only through the grains' Sonine factor (a collision with σ̂ = ẑ leaves it
   * unchanged), so its integral is done in closed form: with s2 = θ v2⊥² distributed as
   * s^{(d−3)/2} e^{−s}/Γ((d−1)/2), the addition formula
   *   L_p^{(α+β+1)}(s + y) = Σ_i L_i^{(α)}(s) L_{p−i}^{(β)}(y),  α = (d−3)/2, β = −1/2,
   * and ⟨L_i^{(α)}(s)⟩ = δ_i0 give ⟨L_p^{(d/2−1)}(s2 + y)⟩ = L_p^{(−1/2)}(y), y = θ v2z²:
   * one factor per (G, g) node, and no s2 variable at all (docs/engine.md §4). */
  size_t nb = 0;
  for (size_t iG = 0; iG < r->G.n; iG++) {
    const double G = r->G.x[iG] * sG, wG = r->G.w[iG] * sG;
    for (size_t ig = 0; ig < gp.n; ig++) {
      const double g = gp.g[ig];
      double Wg = wG * gp.w[ig];
      if (grains) {
        const double v2z = G - cb * g;
        Wg *= engine_grain_factor_alpha(-0.5, ph->na, ph->a, theta * v2z * v2z);
      }
      const double v1z = G + ca * g, v1zp = v1z - c * g;
      const double z1 = v1z * v1z, z1p = v1zp * v1zp, zd = v1z * v1zp;
      for (size_t is = 0; is < r->s.n; is++) {
        const double s = r->s.x[is];
        bx1[nb] = s + z1;
        bx1p[nb] = s + z1p;
        bdot[nb] = s + zd;
        bW[nb] = Wg * r->s.w[is];
        if (++nb == BATCH) {
          batch_points(e, N, nb, bx1, bx1p, bdot, bW, A, B, Lp);
          batch_update(K, N, A, B, nb);
          nb = 0;
        }
      }
    }
  }
  if (nb) {
    batch_points(e, N, nb, bx1, bx1p, bdot, bW, A, B, Lp);
    batch_update(K, N, A, B, nb);
  }
  for (size_t i = 0; i < N * N; i++) K[i] *= -C0;
  free(A); free(B); free(Lp); free(gp.g); free(gp.w);
  for (size_t i = 0; i < N * N; i++)
    if (!isfinite(K[i]))
      return SONINE_ERROR(SONINE_ENONFINITE, "collision element (%zu, %zu) is not finite",
                          i / N, i % N);
  return SONINE_SUCCESS;
}
