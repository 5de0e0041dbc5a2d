/* Collision block by a second, independent route: the relative velocity on the z axis,
 * g = |g| ẑ (rotation invariance), the centre of mass G over R^d by a product Gauss–Hermite
 * rule, |g| by Gauss–Laguerre (α = (d−1)/2) in t = κg², and σ̂ over the hemisphere σ̂·ẑ > 0
 * either by Gauss rules (exact: Legendre in σ̂_z and trapezoid in the azimuth for d = 3,
 * Legendre in σ̂_x for d = 2) or, jointly with G, sampled (Monte Carlo: pseudo-random or Sobol
 * points with random shifts; the cost is proportional to the samples).  It shares no variable change with coll_fast.c beyond the weak form. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_qrng.h>
#include <gsl/gsl_rng.h>

#include "engine_internal.h"
#include "sonine_errno.h"

typedef struct {
  const sonine_engine *e;
  const engine_phys *ph;
  const engine_angular_rules *r;
  double theta, kappa, ca, cb, c, sG, gnorm;
  double *A, *B, *Lp;
  size_t nGd; /* number of G nodes in R^d */
} ang_ctx;

/* One node's rank-one update of the collision block: F[j][k] += (dot L_j(x1') − x1 L_j(x1))
 * × W L_k(x1), with L the engine's Laguerre polynomials of orders 0…N−1. */
static void add_node(ang_ctx *cx, double x1, double x1p, double dot, double W, double *F) {
  const sonine_engine *e = cx->e;
  const size_t N = e->N;
  engine_laguerre(e, N, x1, cx->A);
  engine_laguerre(e, N, x1p, cx->Lp);
  for (size_t j = 0; j < N; j++) cx->B[j] = dot * cx->Lp[j] - x1 * cx->A[j];
  for (size_t k = 0; k < N; k++) cx->A[k] *= W;
  for (size_t j = 0; j < N; j++) {
    const double bj = cx->B[j];
    double *Fj = F + j * N;
    for (size_t k = 0; k < N; k++) Fj[k] += bj * cx->A[k];
  }
}

/* F += Σ_{G,g} weight × integrand at fixed σ̂ (times wsig). */
static void accumulate_sigma(ang_ctx *cx, const double sig[3], double wsig, double *F) {
  const sonine_engine *e = cx->e;
  const size_t nG = cx->r->G.n;
  const int d = e->d;
  const int grains = cx->ph->na > 2;
  for (size_t iG = 0; iG < cx->nGd; iG++) {
    double G[3] = {0, 0, 0}, wG = wsig;
    size_t q = iG;
    for (int c = 0; c < d; c++) {
      const size_t ic = q % nG;
      q /= nG;
      G[c] = cx->r->G.x[ic] * cx->sG;
      wG *= cx->r->G.w[ic] * cx->sG;
    }
    for (size_t it = 0; it < cx->r->g.n; it++) {
      const double g = sqrt(cx->r->g.x[it] / cx->kappa);
      const double wg = wG * cx->r->g.w[it] * cx->gnorm;
      const double sg = g * sig[d - 1]; /* σ̂·g, g along the last axis */
      double v1[3], v1p[3];
      double x1 = 0, x1p = 0, dot = 0;
      for (int c = 0; c < d; c++) {
        v1[c] = G[c] + (c == d - 1 ? cx->ca * g : 0.0);
        v1p[c] = v1[c] - cx->c * sg * sig[c];
        x1 += v1[c] * v1[c];
        x1p += v1p[c] * v1p[c];
        dot += v1[c] * v1p[c];
      }
      double W = wg;
      if (grains) {
        /* v2 = G − cb g ẑ is the full vector here: the G rule (sized for the extra degree
         * 2P) integrates the grains' Sonine factor exactly, no extra variable needed */
        double v2sq = 0;
        for (int c = 0; c < d; c++) {
          const double v2 = G[c] - (c == d - 1 ? cx->cb * g : 0.0);
          v2sq += v2 * v2;
        }
        W *= engine_grain_factor(d, cx->ph->na, cx->ph->a, cx->theta * v2sq);
      }
      add_node(cx, x1, x1p, dot, W, F);
    }
  }
}

static int ctx_init(ang_ctx *cx, const sonine_engine *e, const engine_angular_rules *r,
                    const engine_phys *ph) {
  cx->e = e;
  cx->ph = ph;
  cx->r = r;
  cx->theta = 1.0 / ph->beta;
  cx->kappa = cx->theta / (1.0 + cx->theta);
  cx->ca = cx->theta / (1.0 + cx->theta);
  cx->cb = 1.0 / (1.0 + cx->theta);
  cx->c = ph->mu * (1.0 + ph->alpha0);
  cx->sG = 1.0 / sqrt(1.0 + cx->theta);
  cx->gnorm = 1.0 / (2.0 * pow(cx->kappa, 0.5 * (e->d + 1))); /* g^d dg = t^{(d−1)/2} dt × this */
  cx->nGd = 1;
  for (int c = 0; c < e->d; c++) cx->nGd *= r->G.n;
  const size_t N = e->N;
  cx->A = malloc(N * sizeof *cx->A);
  cx->B = malloc(N * sizeof *cx->B);
  cx->Lp = malloc(N * sizeof *cx->Lp);
  if (!cx->A || !cx->B || !cx->Lp) {
    free(cx->A); free(cx->B); free(cx->Lp);
    return SONINE_ERROR(SONINE_ENOMEM, "cannot allocate collision scratch for N = %zu", N);
  }
  return SONINE_SUCCESS;
}

static void ctx_free(ang_ctx *cx) {
  free(cx->A); free(cx->B); free(cx->Lp);
}

/* −θ0 χ0 σ̄^{d−1} n S_d/ν × (θ0θ)^{d/2}/π^d, θ0 = 1. */
static double prefactor(const sonine_engine *e, const ang_ctx *cx) {
  return -cx->ph->pref * sqrt(2.0 * M_PI) * sqrt(cx->theta) * pow(cx->theta, 0.5 * e->d) /
         pow(M_PI, e->d);
}

/* σ̂ from two numbers in [0,1): d = 3 cosine-weighted hemisphere (density σ̂_z/π); d = 2
 * uniform in σ̂_x ∈ (−1, 1) (density cos ϑ dϑ/2). */
static void sigma_from_unit(int d, const double xi[2], double sig[3], double *w) {
  if (d == 3) {
    const double u = sqrt(xi[0]), phi = 2.0 * M_PI * xi[1], st = sqrt(1.0 - u * u);
    sig[0] = st * cos(phi);
    sig[1] = st * sin(phi);
    sig[2] = u;
    *w = M_PI;
  } else {
    const double y = 2.0 * xi[0] - 1.0;
    sig[0] = y;
    sig[1] = sqrt(1.0 - y * y);
    sig[2] = 0.0;
    *w = 2.0;
  }
}

int engine_coll_angular(const sonine_engine *e, const engine_angular_rules *r,
                        const engine_phys *ph, double *K) {
  const size_t N = e->N;
  ang_ctx cx;
  int st = ctx_init(&cx, e, r, ph);
  if (st) return st;
  memset(K, 0, N * N * sizeof *K);
  if (e->d == 3) {
    for (size_t iu = 0; iu < r->u.n; iu++) {
      const double u = r->u.x[iu], stt = sqrt(1.0 - u * u);
      for (size_t m = 0; m < r->nphi; m++) {
        const double phi = 2.0 * M_PI * (m + 0.5) / r->nphi;
        const double sig[3] = {stt * cos(phi), stt * sin(phi), u};
        accumulate_sigma(&cx, sig, r->u.w[iu] * u * 2.0 * M_PI / r->nphi, K);
      }
    }
  } else {
    for (size_t iu = 0; iu < r->u.n; iu++) {
      const double y = r->u.x[iu];
      const double sig[3] = {y, sqrt(1.0 - y * y), 0.0};
      accumulate_sigma(&cx, sig, r->u.w[iu], K);
    }
  }
  const double C = prefactor(e, &cx);
  for (size_t i = 0; i < N * N; i++) K[i] *= C;
  ctx_free(&cx);
  for (size_t i = 0; i < N * N; i++)
    if (!isfinite(K[i]))
      return SONINE_ERROR(SONINE_ENONFINITE, "collision element (%zu, %zu) is not finite",
                          i / N, i % N);
  return SONINE_SUCCESS;
}

/* F += the integrand at (σ̂, G) summed over the g rule, times w (one Monte Carlo sample). */
static void accumulate_point(ang_ctx *cx, const double sig[3], const double G[3], double w,
                             double *F) {
  const sonine_engine *e = cx->e;
  const int d = e->d;
  const int grains = cx->ph->na > 2;
  for (size_t it = 0; it < cx->r->g.n; it++) {
    const double g = sqrt(cx->r->g.x[it] / cx->kappa);
    const double sg = g * sig[d - 1];
    double x1 = 0, x1p = 0, dot = 0, v2sq = 0;
    for (int c = 0; c < d; c++) {
      const double v1 = G[c] + (c == d - 1 ? cx->ca * g : 0.0);
      const double v1p = v1 - cx->c * sg * sig[c];
      x1 += v1 * v1;
      x1p += v1p * v1p;
      dot += v1 * v1p;
      const double v2 = G[c] - (c == d - 1 ? cx->cb * g : 0.0);
      v2sq += v2 * v2;
    }
    double W = w * cx->r->g.w[it] * cx->gnorm;
    if (grains) W *= engine_grain_factor(d, cx->ph->na, cx->ph->a, cx->theta * v2sq);
    add_node(cx, x1, x1p, dot, W, F);
  }
}

/* One replica of the Monte Carlo estimate: n joint samples of the collision direction σ̂ and
 * the centre of mass G (importance-sampled, below), the relative speed
 * by its exact Gauss rule; Kmean receives the sample mean (before the prefactor) and, if S2
 * is set, S2 += Σ samples² per element.  Cost: n × (g nodes) × N², proportional to n.
 * Seeds: replica r draws from mt19937 seeded with mc_seed·65536 + r + 1 (distinct for
 * distinct (seed, r) within the documented ranges, never 0, below 2³²); Sobol replicas use
 * that generator only for their random shift. */
static int mc_replica(ang_ctx *cx, size_t rep, double *Kmean, double *S2, double *F) {
  const sonine_engine *e = cx->e;
  const size_t N = e->N, NN = N * N, n = e->opt.mc_samples;
  const int d = e->d, sobol = e->opt.mc_sampler == SONINE_ENGINE_MC_SOBOL;
  const unsigned dims = (d == 3 ? 2 : 1) + d;
  gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_qrng *q = sobol ? gsl_qrng_alloc(gsl_qrng_sobol, dims) : NULL;
  if (!rng || (sobol && !q)) {
    gsl_rng_free(rng);
    if (q) gsl_qrng_free(q);
    return SONINE_ERROR(SONINE_ENOMEM, "cannot allocate Monte Carlo generators");
  }
  gsl_rng_set(rng, e->opt.mc_seed * 65536UL + rep + 1);
  double shift[5];
  for (unsigned c = 0; c < dims; c++) shift[c] = gsl_rng_uniform(rng);
  /* G_c = sG x_c with the Hermite weight e^{−x²} (mass √π per component) sampled by importance
   * from the wider x_c ~ N(0, 1): weight √π √2 e^{−x²/2} per component, which keeps the
   * polynomial integrand times the weight bounded (x_c ~ N(0, 1/2) exactly would leave heavy
   * polynomial tails, and the Sobol points would lose their advantage). */
  const double wG = pow(sqrt(2.0 * M_PI) * cx->sG, d);
  memset(Kmean, 0, NN * sizeof *Kmean);
  for (size_t i = 0; i < n; i++) {
    double xi[5], G[3] = {0, 0, 0};
    if (sobol) {
      gsl_qrng_get(q, xi);
      for (unsigned c = 0; c < dims; c++) { /* Cranley–Patterson rotation */
        xi[c] += shift[c];
        if (xi[c] >= 1.0) xi[c] -= 1.0;
      }
    } else {
      for (unsigned c = 0; c < dims; c++) xi[c] = gsl_rng_uniform_pos(rng);
    }
    const unsigned ns = d == 3 ? 2 : 1;
    double x2 = 0.0;
    for (int c = 0; c < d; c++) {
      const double u = xi[ns + c] > 0.0 ? xi[ns + c] : 0.5 / 4294967296.0;
      const double x = gsl_cdf_ugaussian_Pinv(u);
      G[c] = cx->sG * x;
      x2 += x * x;
    }
    double sig[3], w;
    sigma_from_unit(d, xi, sig, &w);
    memset(F, 0, NN * sizeof *F);
    accumulate_point(cx, sig, G, w * wG * exp(-0.5 * x2), F);
    for (size_t k = 0; k < NN; k++) {
      Kmean[k] += F[k];
      if (S2) S2[k] += F[k] * F[k];
    }
  }
  for (size_t k = 0; k < NN; k++) Kmean[k] /= n;
  gsl_rng_free(rng);
  if (q) gsl_qrng_free(q);
  return SONINE_SUCCESS;
}

int engine_coll_mc(const sonine_engine *e, const engine_phys *ph, double *K, double *Kerr,
                   double *Kreps) {
  const size_t N = e->N, NN = N * N;
  const size_t R = e->opt.mc_replicas, n = e->opt.mc_samples;
  const int sobol = e->opt.mc_sampler == SONINE_ENGINE_MC_SOBOL;
  ang_ctx cx;
  int st = ctx_init(&cx, e, &e->ang, ph);
  if (st) return st;
  double *F = malloc(NN * sizeof *F), *S1 = calloc(NN, sizeof *S1), *S2 = calloc(NN, sizeof *S2);
  double *Rm = calloc(NN, sizeof *Rm), *Q2 = calloc(NN, sizeof *Q2);
  if (!F || !S1 || !S2 || !Rm || !Q2) {
    st = SONINE_ERROR(SONINE_ENOMEM, "cannot allocate Monte Carlo scratch");
    goto done;
  }
  const double C = prefactor(e, &cx);
  for (size_t rep = 0; rep < R && !st; rep++) {
    if ((st = mc_replica(&cx, rep, Rm, sobol ? NULL : S2, F))) break;
    for (size_t k = 0; k < NN; k++) {
      S1[k] += Rm[k];
      Q2[k] += Rm[k] * Rm[k];
      if (Kreps) Kreps[rep * NN + k] = C * Rm[k];
    }
  }
  if (st) goto done;
  /* PRNG: all R n samples are independent, error from the per-sample variance.  Sobol: the
   * replicas are independent, error from the spread of their means. */
  for (size_t k = 0; k < NN; k++) {
    const double mean = S1[k] / R;
    double var;
    if (sobol) var = (Q2[k] / R - mean * mean) * R / (R - 1.0) / R;
    else {
      const double M = (double)(R * n);
      var = (S2[k] / M - mean * mean) * M / (M - 1.0) / M;
    }
    if (!(var > 0.0)) var = 0.0;
    K[k] = C * mean;
    if (Kerr) Kerr[k] = fabs(C) * sqrt(var);
  }
  for (size_t k = 0; k < NN; k++)
    if (!isfinite(K[k]) || (Kerr && !isfinite(Kerr[k]))) {
      st = SONINE_ERROR(SONINE_ENONFINITE, "Monte Carlo collision element (%zu, %zu) is not finite "
                        "(the sampled integrand overflows at order N = %zu)", k / N, k % N, N);
      break;
    }
done:
  free(F); free(S1); free(S2); free(Rm); free(Q2);
  ctx_free(&cx);
  return st;
}
