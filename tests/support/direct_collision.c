/* Brute-force quadrature of the weak form of J0^B; see direct_collision.h.
 *
 * Change of variables.  With v1 = G + a g, v2 = G − b g, a = θ/(θ0+θ), b = θ0/(θ0+θ) (Jacobian 1)
 *   θ0 v1² + θ v2² = (θ0+θ) G² + κ g²,  κ = θ0 θ/(θ0+θ),
 * so M0(v1) M(v2) dv1 dv2 = N_{θ0+θ}(G) dG · N_κ(g) dg with N_λ(x) = (λ/π)^{d/2} e^{−λx²}.
 * After the G and σ̂ integrations the integrand depends on g only through |g| (rotate G and σ̂
 * with g), so g is put on the last axis and ∫dg → S_d ∫_0^∞ g^{d−1} dg, S_d = 2π^{d/2}/Γ(d/2).
 *
 * Exactness.  Every h, f, ψ used below is a polynomial, so at fixed |g| the G integrand is a
 * polynomial times a Gaussian (Gauss–Hermite exact for degree ≤ 2n−1 per direction), the σ̂
 * integrand is a polynomial in the components of σ̂ (d = 3: trapezoid exact in the azimuth for
 * trigonometric degree < n, then Gauss–Legendre exact in cos ϑ; d = 2: Gauss–Legendre in ϑ,
 * not exact but converging geometrically for this entire integrand), and the radial integrand is
 * g^{d−1}·g·poly(g²)·e^{−κg²}: with t = κg² this is t^{(d−1)/2} e^{−t} poly(t), exact for the
 * generalised Gauss–Laguerre rule with α = (d−1)/2.  QAGIU is the non-polynomial alternative.
 * The Maxwell kernel (constant rate, whole sphere) lacks the factor g: α = d/2 − 1 there, and the
 * sphere is covered by Gauss–Legendre in cos ϑ ∈ [−1, 1] × trapezoid (d = 3) or by the
 * trapezoid rule over the circle (d = 2, exact for trigonometric polynomials). */
#include "direct_collision.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_math.h>
#include <gsl/gsl_sf_gamma.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

direct_rule direct_rule_default(int d) {
  /* Measured on the moments below (test_appendix_quadrature, test_rule_converged): results stop
   * changing beyond roundoff from 4 Hermite, 3 Laguerre, 4 × 4 hemisphere nodes in d = 3 and
   * 14 angle nodes in d = 2 (there the error falls ~×1e-3 per 2 nodes).  The defaults keep a
   * margin of at least one node (two for the angles, six for the d = 2 angle) on each. */
  direct_rule r = {5, d == 2 ? 20 : 6, 8, DIRECT_RADIAL_LAGUERRE, 6, 1e-13};
  return r;
}

typedef struct {
  const direct_problem *p;
  int nG;
  double Gx[64], Gw[64];     /* 1-D nodes already scaled to G, weights normalised to 1 */
  int ns;
  double *sig, *sw;          /* ns hemisphere nodes (d components each), weights */
  double a, b, kick;         /* kick = μ(1+α0) */
  double last_abs;           /* absolute-value sum of the last inner evaluation */
  int maxwell;               /* kernel is DIRECT_KERNEL_MAXWELL */
} inner_ws;

/* F(|g|) = ∫dG N(G) f(v2) ∫dσ̂ Θ (σ̂·g) h(v1)·[ψ(v1') − ψ(v1)]  with g = |g| e_d. */
static double inner(double gmod, inner_ws *w) {
  const direct_problem *p = w->p;
  const int d = p->d, nc = p->ncomp;
  double sum = 0.0, asum = 0.0;
  int nGd = 1;
  for (int i = 0; i < d; i++) nGd *= w->nG;
  for (int idx = 0; idx < nGd; idx++) {
    double G[3], wG = 1.0;
    int rem = idx;
    for (int i = 0; i < d; i++) {
      int k = rem % w->nG;
      rem /= w->nG;
      G[i] = w->Gx[k];
      wG *= w->Gw[k];
    }
    double v1[3], v2[3];
    for (int i = 0; i < d; i++) {
      v1[i] = G[i];
      v2[i] = G[i];
    }
    v1[d - 1] += w->a * gmod;
    v2[d - 1] -= w->b * gmod;
    double fv = p->f ? p->f(d, v2, p->ctx) : 1.0;
    double hv[3], p1[3], p2[3], v1p[3];
    p->h(d, v1, hv, p->ctx);
    p->psi(d, v1, p1, p->ctx);
    double loss = 0.0;
    for (int c = 0; c < nc; c++) loss += hv[c] * p1[c];
    double acc = 0.0, aacc = 0.0;
    for (int k = 0; k < w->ns; k++) {
      const double *s = w->sig + d * k;
      double sg = gmod * s[d - 1]; /* σ̂·g: > 0 on the hemisphere nodes of the hard kernel */
      double term;
      if (p->term == DIRECT_LOSS) {
        term = loss;
      } else {
        for (int i = 0; i < d; i++) v1p[i] = v1[i] - w->kick * sg * s[i];
        p->psi(d, v1p, p2, p->ctx);
        double gain = 0.0;
        for (int c = 0; c < nc; c++) gain += hv[c] * p2[c];
        term = (p->term == DIRECT_GAIN) ? gain : gain - loss;
      }
      double val = w->sw[k] * (w->maxwell ? 1.0 : sg) * term;
      acc += val;
      aacc += fabs(val);
    }
    sum += wG * fv * acc;
    asum += wG * fabs(fv) * aacc;
  }
  w->last_abs = asum;
  return sum;
}

/* Radial integrand for QAGIU: g^{d−1} N_κ-part e^{−κg²} F(g) (constant prefactors outside). */
typedef struct {
  inner_ws *w;
  double kappa;
  int want_abs;
} radial_ctx;

static double radial_fn(double g, void *vp) {
  radial_ctx *rc = vp;
  double F = inner(g, rc->w);
  if (rc->want_abs) F = rc->w->last_abs;
  return pow(g, rc->w->p->d - 1) * exp(-rc->kappa * g * g) * F;
}

static int fill_fixed(const gsl_integration_fixed_type *T, int n, double a, double b,
                      double alpha, double *x, double *wt) {
  gsl_integration_fixed_workspace *fw = gsl_integration_fixed_alloc(T, (size_t)n, a, b, alpha, 0.0);
  if (!fw) return 1;
  memcpy(x, gsl_integration_fixed_nodes(fw), (size_t)n * sizeof(double));
  memcpy(wt, gsl_integration_fixed_weights(fw), (size_t)n * sizeof(double));
  gsl_integration_fixed_free(fw);
  for (int i = 0; i < n; i++)
    if (!(isfinite(x[i]) && isfinite(wt[i]) && wt[i] > 0.0)) return 1;
  return 0;
}

int direct_collision_integral(const direct_problem *p, const direct_rule *r, double *result,
                              double *abs_scale) {
  if (!p || !r || !result || (p->d != 2 && p->d != 3) || !(p->theta0 > 0) || !(p->theta > 0) ||
      (p->ncomp != 1 && p->ncomp != p->d) || !p->h || !p->psi ||
      (p->kernel != DIRECT_KERNEL_HARD && p->kernel != DIRECT_KERNEL_MAXWELL) || r->n_hermite < 1 ||
      r->n_hermite > 64 || r->n_polar < 1 || r->n_polar > 64 || r->n_laguerre < 1 ||
      r->n_laguerre > 64 || (p->d == 3 && r->n_azimuth < 1))
    return 1;
  const int d = p->d;
  inner_ws w;
  memset(&w, 0, sizeof w);
  w.p = p;
  const double lamG = p->theta0 + p->theta, kappa = p->theta0 * p->theta / lamG;
  w.a = p->theta / lamG;
  w.b = p->theta0 / lamG;
  w.kick = p->mu * (1.0 + p->alpha0);
  w.maxwell = p->kernel == DIRECT_KERNEL_MAXWELL;

  /* G: weight e^{−x²} with G = x/√λ; normalising each direction by √π gives N_λ. */
  w.nG = r->n_hermite;
  if (fill_fixed(gsl_integration_fixed_hermite, w.nG, 0.0, 1.0, 0.0, w.Gx, w.Gw)) return 1;
  for (int i = 0; i < w.nG; i++) {
    w.Gx[i] /= sqrt(lamG);
    w.Gw[i] /= sqrt(M_PI);
  }

  /* σ̂ on the hemisphere around e_d (hard spheres) or on the whole sphere (Maxwell). */
  double px[64], pw[64];
  int status = 1;
  if (d == 3) {
    if (fill_fixed(gsl_integration_fixed_legendre, r->n_polar, w.maxwell ? -1.0 : 0.0, 1.0, 0.0,
                   px, pw))
      return 1;
    w.ns = r->n_polar * r->n_azimuth;
    w.sig = malloc((size_t)w.ns * 3 * sizeof(double));
    w.sw = malloc((size_t)w.ns * sizeof(double));
    if (!w.sig || !w.sw) goto done;
    for (int i = 0; i < r->n_polar; i++)
      for (int j = 0; j < r->n_azimuth; j++) {
        int k = i * r->n_azimuth + j;
        double u = px[i], sn = sqrt(1.0 - u * u), ph = 2.0 * M_PI * j / r->n_azimuth;
        w.sig[3 * k] = sn * cos(ph);
        w.sig[3 * k + 1] = sn * sin(ph);
        w.sig[3 * k + 2] = u;
        w.sw[k] = pw[i] * 2.0 * M_PI / r->n_azimuth;
      }
  } else if (w.maxwell) {
    for (int i = 0; i < r->n_polar; i++) {
      px[i] = 2.0 * M_PI * i / r->n_polar;
      pw[i] = 2.0 * M_PI / r->n_polar;
    }
  } else {
    if (fill_fixed(gsl_integration_fixed_legendre, r->n_polar, -M_PI / 2, M_PI / 2, 0.0, px, pw))
      return 1;
  }
  if (d == 2) {
    w.ns = r->n_polar;
    w.sig = malloc((size_t)w.ns * 2 * sizeof(double));
    w.sw = malloc((size_t)w.ns * sizeof(double));
    if (!w.sig || !w.sw) goto done;
    for (int i = 0; i < w.ns; i++) {
      w.sig[2 * i] = sin(px[i]);
      w.sig[2 * i + 1] = cos(px[i]);
      w.sw[i] = pw[i];
    }
  }

  const double Sd = 2.0 * pow(M_PI, 0.5 * d) / gsl_sf_gamma(0.5 * d);
  const double normg = Sd * pow(kappa / M_PI, 0.5 * d);

  /* Laguerre pass: gives the result (LAGUERRE) and, in either mode, the roundoff scale. */
  double lx[64], lw[64];
  /* hard: g^{d−1}dg · F = ½κ^{−(d+1)/2} t^{(d−1)/2} (F/g) dt;  Maxwell: ½κ^{−d/2} t^{d/2−1} F dt */
  const double lag_alpha = w.maxwell ? 0.5 * d - 1.0 : 0.5 * (d - 1);
  if (fill_fixed(gsl_integration_fixed_laguerre, r->n_laguerre, 0.0, 1.0, lag_alpha, lx, lw))
    goto done;
  double lag = 0.0, lag_abs = 0.0;
  const double lagpre = normg * 0.5 * pow(kappa, -0.5 * d - (w.maxwell ? 0.0 : 0.5));
  for (int i = 0; i < r->n_laguerre; i++) {
    double g = sqrt(lx[i] / kappa), div = w.maxwell ? 1.0 : g;
    double F = inner(g, &w);
    lag += lw[i] * F / div;
    lag_abs += lw[i] * w.last_abs / div;
  }
  lag *= lagpre;
  lag_abs *= lagpre;

  if (r->radial == DIRECT_RADIAL_QAGIU) {
    gsl_integration_workspace *qw = gsl_integration_workspace_alloc(200);
    if (!qw) goto done;
    radial_ctx rc = {&w, kappa, 0};
    gsl_function fn = {radial_fn, &rc};
    double val, err;
    gsl_error_handler_t *old = gsl_set_error_handler_off();
    int st = gsl_integration_qagiu(&fn, 0.0, 0.0, r->epsrel, 200, qw, &val, &err);
    gsl_set_error_handler(old);
    gsl_integration_workspace_free(qw);
    if (st) goto done;
    *result = normg * val;
  } else {
    *result = lag;
  }
  if (abs_scale) *abs_scale = lag_abs;
  status = 0;
done:
  free(w.sig);
  free(w.sw);
  return status;
}

/* ---- the paper's moments ----------------------------------------------------------------
 *
 * Reduced units: ξ = v/v_th with the GRAIN thermal speed v_th = √(2T/m), so θ = 1 and
 * θ0 = m0 v_th²/(2T0) = β of (3.7).  Distributions: f0(v)dv = n0 M0(ξ)[1 + c0 S0(ξ)]dξ with
 * S0(ξ) = ½[β²ξ⁴ − (d+2)βξ² + d(d+2)/4] from (3.6), f(v)dv = n M(ξ)[1 + c S(ξ)]dξ with
 * S(ξ) = ½[ξ⁴ − (d+2)ξ² + d(d+2)/4] from (2.14).  Since σ̂·g = v_th σ̂·g_ξ,
 *   ∫dv ψ(v) J0^B[h, f] = σ̄^{d−1} n_h n v_th · (units of h and ψ) · K[h; ψ],
 * K being direct_collision_integral in ξ.  The collision frequency (2.17) is
 *   ν = √2 π^{(d−1)/2}/Γ(d/2) n σ^{d−1} χ v_th    (grain T, grain σ, grain χ),
 * so every ratio carries P N_d with P = (σ̄/σ)^{d−1} χ0/χ and N_d = Γ(d/2)/(√2 π^{(d−1)/2}).
 *  (3.3) ψ = m0 v² = m0 v_th² ξ², m0 v_th²/T0 = 2β:
 *        ζ0* = ζ0/ν = −(2β/d) P N_d K[1+c0S0, 1+cS; ξ²]
 *  (3.12) ψ = v⁴ = v_th⁴ ξ⁴, m0² v_th⁴/T0² = 4β²:
 *        Σ0 = β²/(d(d+2)) P N_d K[1+c0S0, 1+cS; ξ⁴]
 *  (4.22) S0(v) = T0 v_th s(ξ), s(ξ) = (βξ² − (d+2)/2) ξ; f0M v = n0 v_th M0 ξ.
 *  (B5)  ν1* = −(2β/d) P N_d K[ξ; ξ],   ν2* = −(2β/d) P N_d K[s; ξ]
 *  (B9)  ν3* = −4β/(d(d+2)) P N_d K[ξ; s],  ν4* = −4β/(d(d+2)) P N_d K[s; s]
 * (the powers of T0 in (B5), (B9) cancel those of S0 exactly).  ζ01, Σ01 are the c0
 * coefficients: K with h = S0 and f = 1; ζ02, Σ02 the c coefficients: h = 1, f = S.  K is
 * bilinear in (1 + c0 S0) and (1 + c S), so these are exact derivatives at c = c0 = 0; the c·c0
 * term is dropped, as in the paper. */

typedef struct {
  double beta;
  int which; /* for h: 0 → 1, 1 → S0;  for vectors: 0 → ξ, 1 → s */
  int psi_which;
} mom_ctx;

static double sq(int d, const double *v) {
  double s = 0.0;
  for (int i = 0; i < d; i++) s += v[i] * v[i];
  return s;
}

static void h_scalar(int d, const double *v, double *out, void *vp) {
  mom_ctx *c = vp;
  if (c->which == 0) {
    out[0] = 1.0;
  } else {
    double x = c->beta * sq(d, v);
    out[0] = 0.5 * (x * x - (d + 2) * x + 0.25 * d * (d + 2));
  }
}

static double f_sonine(int d, const double *v, void *vp) {
  (void)vp;
  double x = sq(d, v);
  return 0.5 * (x * x - (d + 2) * x + 0.25 * d * (d + 2));
}

static void psi_scalar(int d, const double *v, double *out, void *vp) {
  mom_ctx *c = vp;
  double x = sq(d, v);
  out[0] = c->psi_which == 0 ? x : x * x;
}

static void vec_of(int d, const double *v, double beta, int which, double *out) {
  double fac = which == 0 ? 1.0 : beta * sq(d, v) - 0.5 * (d + 2);
  for (int i = 0; i < d; i++) out[i] = fac * v[i];
}

static void h_vector(int d, const double *v, double *out, void *vp) {
  mom_ctx *c = vp;
  vec_of(d, v, c->beta, c->which, out);
}

static void psi_vector(int d, const double *v, double *out, void *vp) {
  mom_ctx *c = vp;
  vec_of(d, v, c->beta, c->psi_which, out);
}

static double Nd(int d) { return gsl_sf_gamma(0.5 * d) / (M_SQRT2 * pow(M_PI, 0.5 * (d - 1))); }

int direct_intruder_moments(int d, double mu, double beta, double alpha0, double P,
                            const direct_rule *r, double out[6], double scale[6]) {
  for (int k = 0; k < 6; k++) {
    int is_sigma = k >= 3, part = k % 3;
    mom_ctx c = {beta, part == 1, is_sigma};
    direct_problem p = {d, beta, 1.0, mu, alpha0, 1, h_scalar, part == 2 ? f_sonine : NULL,
                        psi_scalar, &c, DIRECT_FULL, DIRECT_KERNEL_HARD};
    double K, Ks;
    if (direct_collision_integral(&p, r, &K, &Ks)) return 1;
    double pre = is_sigma ? beta * beta / (d * (d + 2.0)) * P * Nd(d) : -2.0 * beta / d * P * Nd(d);
    out[k] = pre * K;
    if (scale) scale[k] = fabs(pre) * Ks;
  }
  return 0;
}

int direct_collision_frequencies(int d, double mu, double beta, double alpha0, double P,
                                 const direct_rule *r, double nu[4], double scale[4]) {
  /* (h, ψ) = (ξ, ξ), (s, ξ), (ξ, s), (s, s) */
  static const int hw[4] = {0, 1, 0, 1}, pw[4] = {0, 0, 1, 1};
  for (int k = 0; k < 4; k++) {
    mom_ctx c = {beta, hw[k], pw[k]};
    direct_problem p = {d, beta, 1.0, mu, alpha0, d, h_vector, NULL, psi_vector, &c,
                        DIRECT_FULL, DIRECT_KERNEL_HARD};
    double K, Ks;
    if (direct_collision_integral(&p, r, &K, &Ks)) return 1;
    double pre = (k < 2 ? -2.0 * beta / d : -4.0 * beta / (d * (d + 2.0))) * P * Nd(d);
    nu[k] = pre * K;
    if (scale) scale[k] = fabs(pre) * Ks;
  }
  return 0;
}
