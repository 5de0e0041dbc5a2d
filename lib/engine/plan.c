/* Plans of the Sonine engine: everything that depends only on (d, N, options) — the
 * orthonormal Laguerre recurrence and the Gauss rules sized so that every collision integral
 * of order N is exact (degree count in docs/engine.md). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_sf_gamma.h>

#include "engine_internal.h"
#include "sonine_errno.h"

void sonine_engine_options_default(sonine_engine_options *opt) {
  memset(opt, 0, sizeof *opt);
  opt->kernel = SONINE_ENGINE_HARD_SPHERES;
  opt->method = SONINE_ENGINE_FAST;
  opt->grain_order = 0;
  opt->self_check = 1;
  opt->extra_nodes = 4;
  /* 1e-11: the rules are exact, so the change is roundoff of sums of O(1) terms over
   * ~1e5 nodes (a few 1e-13 at N = 30); a missing polynomial degree changes elements at the
   * 1e-3…1e-6 level, far above this. */
  opt->check_tol = 1e-11;
  /* 1e12 leaves four digits of D* in double precision (roundoff ×cond). */
  opt->cond_max = 1e12;
  opt->mc_samples = 1024;
  opt->mc_replicas = 8;
  opt->mc_sampler = SONINE_ENGINE_MC_PRNG;
  opt->mc_seed = 1;
}

void engine_rule_free(engine_rule *r) {
  free(r->x);
  free(r->w);
  r->x = r->w = NULL;
  r->n = 0;
}

/* Nodes of a standard rule; the weights are checked finite and positive. */
int engine_rule_make(engine_rule *r, int type, size_t n, double alpha) {
  r->n = 0;
  r->x = r->w = NULL;
  if (n == 0) return SONINE_SUCCESS;
  const gsl_integration_fixed_type *T = NULL;
  double a = 0.0, b = 1.0;
  switch (type) {
  case ENGINE_RULE_HERMITE: T = gsl_integration_fixed_hermite; break;
  case ENGINE_RULE_LAGUERRE: T = gsl_integration_fixed_laguerre; break;
  case ENGINE_RULE_LEGENDRE01: T = gsl_integration_fixed_legendre; break;
  case ENGINE_RULE_LEGENDRE11: T = gsl_integration_fixed_legendre; a = -1.0; break;
  default: return SONINE_ERROR(SONINE_EINVAL, "unknown rule type %d", type);
  }
  /* valid arguments by construction (n ≥ 1, α > −1, b > 0), so GSL reports nothing through
   * its process-global handler, which the library never touches */
  gsl_integration_fixed_workspace *ws = gsl_integration_fixed_alloc(T, n, a, b, alpha, 0.0);
  if (!ws) return SONINE_ERROR(SONINE_ENOMEM, "cannot build a %zu-node Gauss rule", n);
  r->x = malloc(n * sizeof *r->x);
  r->w = malloc(n * sizeof *r->w);
  if (!r->x || !r->w) {
    gsl_integration_fixed_free(ws);
    engine_rule_free(r);
    return SONINE_ERROR(SONINE_ENOMEM, "cannot allocate a %zu-node rule", n);
  }
  memcpy(r->x, gsl_integration_fixed_nodes(ws), n * sizeof *r->x);
  memcpy(r->w, gsl_integration_fixed_weights(ws), n * sizeof *r->w);
  gsl_integration_fixed_free(ws);
  r->n = n;
  for (size_t i = 0; i < n; i++) {
    if (!(isfinite(r->x[i]) && isfinite(r->w[i]) && r->w[i] > 0.0)) {
      int bad_i = (int)i;
      double bw = r->w[i];
      engine_rule_free(r);
      return SONINE_ERROR(SONINE_ELOSS,
                          "Gauss rule of %zu nodes has weight %d = %g (must be finite and > 0)",
                          n, bad_i, bw);
    }
  }
  return SONINE_SUCCESS;
}

/* Rules with weights normalised to total mass 1 (Gaussian radial variables). */
static int rule_normalised_laguerre(engine_rule *r, size_t n, double alpha) {
  int st = engine_rule_make(r, ENGINE_RULE_LAGUERRE, n, alpha);
  if (st) return st;
  const double g = tgamma(alpha + 1.0);
  for (size_t i = 0; i < r->n; i++) r->w[i] /= g;
  return SONINE_SUCCESS;
}

static void fast_free(engine_fast_rules *f) {
  engine_rule_free(&f->s);
  engine_rule_free(&f->s2);
  engine_rule_free(&f->G);
  engine_rule_free(&f->t);
  engine_rule_free(&f->w);
}

static void angular_free(engine_angular_rules *f) {
  engine_rule_free(&f->G);
  engine_rule_free(&f->g);
  engine_rule_free(&f->u);
}

/* Degree count (docs/engine.md): at order N the integrand has total velocity degree
 * ≤ 4N − 2 + 2P (P the grains' Sonine order), degree ≤ 2N − 1 in s and ≤ P in s2. */
static int fast_make(engine_fast_rules *f, int d, size_t N, size_t P, size_t extra) {
  memset(f, 0, sizeof *f);
  int st;
  if ((st = rule_normalised_laguerre(&f->s, N + extra, 0.5 * (d - 3)))) goto fail;
  if ((st = engine_rule_make(&f->G, ENGINE_RULE_HERMITE, 2 * N + P + extra, 0.0))) goto fail;
  if ((st = engine_rule_make(&f->t, ENGINE_RULE_LAGUERRE, N + P + extra, 0.0))) goto fail;
  if ((st = engine_rule_make(&f->w, ENGINE_RULE_HERMITE, 2 * N + P + extra, 0.0))) goto fail;
  return SONINE_SUCCESS;
fail:
  fast_free(f);
  return st;
}

static int angular_make(engine_angular_rules *f, int d, size_t N, size_t P, size_t extra) {
  memset(f, 0, sizeof *f);
  int st;
  if ((st = engine_rule_make(&f->G, ENGINE_RULE_HERMITE, 2 * N + P + extra, 0.0))) goto fail;
  if ((st = engine_rule_make(&f->g, ENGINE_RULE_LAGUERRE, N + P + extra, 0.5 * (d - 1)))) goto fail;
  if ((st = engine_rule_make(&f->u, d == 3 ? ENGINE_RULE_LEGENDRE01 : ENGINE_RULE_LEGENDRE11,
                             2 * N + P + extra, 0.0)))
    goto fail;
  f->nphi = d == 3 ? 4 * N + 2 * P + 2 * extra : 0;
  return SONINE_SUCCESS;
fail:
  angular_free(f);
  return st;
}

void sonine_engine_free(sonine_engine *e) {
  if (!e) return;
  free(e->h);
  free(e->lag_c1);
  free(e->lag_c2);
  fast_free(&e->fast);
  fast_free(&e->fast_check);
  angular_free(&e->ang);
  angular_free(&e->ang_check);
  free(e);
}

size_t sonine_engine_order(const sonine_engine *e) { return e ? e->N : 0; }
int sonine_engine_dim(const sonine_engine *e) { return e ? e->d : 0; }

sonine_engine *sonine_engine_alloc(int d, size_t N, const sonine_engine_options *opt) {
  if (d != 2 && d != 3) {
    SONINE_ERROR(SONINE_EDIM, "d = %d is outside its valid range {2, 3}", d);
    return NULL;
  }
  if (N < 1 || N > SONINE_ENGINE_N_MAX) {
    SONINE_ERROR(SONINE_EINVAL, "N = %zu is outside its valid range [1, %d]", N,
                 SONINE_ENGINE_N_MAX);
    return NULL;
  }
  sonine_engine_options o;
  if (opt) o = *opt;
  else sonine_engine_options_default(&o);
  if (o.kernel != SONINE_ENGINE_HARD_SPHERES && o.kernel != SONINE_ENGINE_MAXWELL) {
    SONINE_ERROR(SONINE_EINVAL, "kernel = %d is outside its valid set {HARD_SPHERES, MAXWELL}",
                 o.kernel);
    return NULL;
  }
  if (o.method != SONINE_ENGINE_FAST && o.method != SONINE_ENGINE_ANGULAR &&
      o.method != SONINE_ENGINE_MC) {
    SONINE_ERROR(SONINE_EINVAL, "method = %d is outside its valid set {FAST, ANGULAR, MC}",
                 o.method);
    return NULL;
  }
  if (o.kernel == SONINE_ENGINE_MAXWELL && o.method != SONINE_ENGINE_FAST) {
    SONINE_ERROR(SONINE_EINVAL, "the Maxwell kernel is available with method FAST only");
    return NULL;
  }
  if (o.grain_order == 1 || o.grain_order > 16) {
    SONINE_ERROR(SONINE_EINVAL, "grain_order = %zu is outside its valid range {0} or [2, 16]",
                 o.grain_order);
    return NULL;
  }
  if (o.extra_nodes < 1 || o.extra_nodes > 64) {
    SONINE_ERROR(SONINE_EINVAL, "extra_nodes = %zu is outside its valid range [1, 64]",
                 o.extra_nodes);
    return NULL;
  }
  if (!(o.check_tol > 0.0) || !(o.cond_max > 1.0)) {
    SONINE_ERROR(SONINE_EDOM, "check_tol = %g must be > 0 and cond_max = %g must be > 1",
                 o.check_tol, o.cond_max);
    return NULL;
  }
  if (o.method == SONINE_ENGINE_MC &&
      (o.mc_samples < 2 || o.mc_replicas < 2 || o.mc_samples > SONINE_ENGINE_MC_SAMPLES_MAX ||
       o.mc_replicas > SONINE_ENGINE_MC_REPLICAS_MAX || o.mc_seed > SONINE_ENGINE_MC_SEED_MAX ||
       (o.mc_sampler != SONINE_ENGINE_MC_PRNG && o.mc_sampler != SONINE_ENGINE_MC_SOBOL))) {
    SONINE_ERROR(SONINE_EINVAL,
                 "MC needs 2 <= mc_samples <= %d (got %zu), 2 <= mc_replicas <= %d (got %zu), "
                 "mc_seed <= %lu (got %lu) and a known sampler (got %d)",
                 SONINE_ENGINE_MC_SAMPLES_MAX, o.mc_samples, SONINE_ENGINE_MC_REPLICAS_MAX,
                 o.mc_replicas, SONINE_ENGINE_MC_SEED_MAX, o.mc_seed, o.mc_sampler);
    return NULL;
  }

  sonine_engine *e = calloc(1, sizeof *e);
  if (!e) {
    SONINE_ERROR(SONINE_ENOMEM, "cannot allocate an engine plan");
    return NULL;
  }
  e->d = d;
  e->N = N;
  e->opt = o;
  e->a = 0.5 * d;
  e->h = malloc((N + 2) * sizeof *e->h);
  e->lag_c1 = malloc((N + 1) * sizeof *e->lag_c1);
  e->lag_c2 = malloc((N + 1) * sizeof *e->lag_c2);
  if (!e->h || !e->lag_c1 || !e->lag_c2) {
    sonine_engine_free(e);
    SONINE_ERROR(SONINE_ENOMEM, "cannot allocate the Laguerre tables");
    return NULL;
  }
  /* h_k = Γ(k+a+1)/(k! Γ(a)) by its ratio h_{k+1}/h_k = (k+a+1)/(k+1). */
  e->h[0] = e->a;
  for (size_t k = 0; k + 1 < N + 2; k++) e->h[k + 1] = e->h[k] * (k + e->a + 1.0) / (k + 1.0);
  /* L̂_{k+1} = [(2k+1+a−x) L̂_k − √(k(k+a)) L̂_{k−1}] / √((k+1)(k+a+1)). */
  for (size_t k = 0; k <= N; k++) {
    e->lag_c1[k] = 1.0 / sqrt((k + 1.0) * (k + e->a + 1.0));
    e->lag_c2[k] = sqrt(k * (k + e->a));
  }
  const size_t P = o.grain_order;
  int st = SONINE_SUCCESS;
  if (o.method == SONINE_ENGINE_FAST) {
    st = fast_make(&e->fast, d, N, P, 0);
    if (!st && o.self_check) st = fast_make(&e->fast_check, d, N, P, o.extra_nodes);
  } else {
    st = angular_make(&e->ang, d, N, P, 0);
    if (!st && o.self_check && o.method == SONINE_ENGINE_ANGULAR)
      st = angular_make(&e->ang_check, d, N, P, o.extra_nodes);
  }
  if (st) {
    sonine_engine_free(e);
    return NULL;
  }
  return e;
}

void engine_laguerre(const sonine_engine *e, size_t n, double x, double *out) {
  if (n == 0) return;
  const double a = e->a;
  double pm = 0.0, p = 1.0 / sqrt(a);
  out[0] = p;
  for (size_t k = 0; k + 1 < n; k++) {
    const double pn = ((2.0 * k + 1.0 + a - x) * p - e->lag_c2[k] * pm) * e->lag_c1[k];
    pm = p;
    p = pn;
    out[k + 1] = p;
  }
}

double engine_grain_factor_alpha(double al, size_t na, const double *a, double y) {
  if (na <= 2) return 1.0;
  /* Standard (unnormalised) L_p^{(al)} by its three-term recurrence. */
  double lm = 1.0, l = 1.0 + al - y, sum = 1.0;
  for (size_t p = 1; p + 1 < na; p++) {
    const double ln = ((2.0 * p + 1.0 + al - y) * l - (p + al) * lm) / (p + 1.0);
    lm = l;
    l = ln;
    sum += a[p + 1] * l;
  }
  return sum;
}

double engine_grain_factor(int d, size_t na, const double *a, double y) {
  return engine_grain_factor_alpha(0.5 * d - 1.0, na, a, y);
}
