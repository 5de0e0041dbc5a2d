/* Collision moments of Sonine basis functions, exact by Gauss product rules.
 *
 * Reduction (why only four one-dimensional rules are needed):
 *  1. Both species are isotropic and the bracket ψ(v1') − ψ(v1) is rotation invariant, so the
 *     σ̂ integral is S_d times its value at σ̂ = ẑ.
 *  2. With σ̂ = ẑ a collision changes only z components: v1' ⊥ = v1 ⊥.  The integrand depends
 *     on the transverse velocities only through s1 = β|v1⊥|² and s2 = |v2⊥|², each a radial
 *     Gauss–Laguerre variable with α = (d−3)/2 (exact: polynomial in s).
 *  3. (v1z, v2z) → centre of mass G and relative g in one dimension (Jacobian 1): the Gaussian
 *     factorises into exp(−(1+β)G²) exp(−κ g²), κ = β/(1+β).  G: Gauss–Hermite.  The integrand
 *     depends on v1z², v1z'², v2z², all invariant under (G, g) → (−G, −g), so after the
 *     (symmetric) G rule it is even in g: against the flux g e^{−κg²} on (0,∞) it is a polynomial
 *     in t = κg², exact with Gauss–Laguerre (α = 0).
 * Velocities are in units of the field species' thermal speed √(2T2/m2); x1 = β v1², x2 = v2².
 * The normalisation N_d S_d = √(2π) combines S_d with the reduction by ν of (2.17). */
#include <gsl/gsl_integration.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "laguerre.h"
#include "sonine_errno.h"
#include "sonine_reference.h"

typedef struct {
  size_t n;
  double *x, *w;
  gsl_integration_fixed_workspace *ws;
} rule;

static int rule_make(rule *r, const gsl_integration_fixed_type *T, size_t n, double alpha) {
  r->n = n;
  r->ws = gsl_integration_fixed_alloc(T, n, 0.0, 1.0, alpha, 0.0);
  if (!r->ws) return SONINE_ERROR(SONINE_ENOMEM, "cannot allocate a %zu-node Gauss rule", n);
  r->x = gsl_integration_fixed_nodes(r->ws);
  r->w = gsl_integration_fixed_weights(r->ws);
  for (size_t i = 0; i < n; i++)
    if (!isfinite(r->x[i]) || !(r->w[i] >= 0.0) || !isfinite(r->w[i]))
      return SONINE_ERROR(SONINE_ELOSS, "Gauss rule with %zu nodes has a non-finite node or weight", n);
  return SONINE_SUCCESS;
}

static void rule_free(rule *r) {
  if (r->ws) gsl_integration_fixed_free(r->ws);
  r->ws = NULL;
}

typedef struct {
  int d;
  double beta, a, b, kick; /* kick = μ(1+α): v1z' = v1z − kick·g */
  size_t P, Q, R;
  rule s1, s2;             /* transverse radial rules, weights normalised to 1 */
  double *Lq, *Lp0, *Lp1, *Lr, *T, *M;
  const double *avec;      /* if set, contract r with avec: out = (Σ_r a_r K_pqr, K_pq0) */
} tensor_ctx;

/* Adds weight × T_pq(G, g) M_r(G, g) to K. */
static void accumulate(tensor_ctx *c, double G, double g, double weight, double *K) {
  const double alpha = 0.5 * c->d - 1.0;
  const double v1z = G + c->a * g, v2z = G - c->b * g, v1zp = v1z - c->kick * g;
  const size_t P = c->P, Q = c->Q, R = c->R;
  memset(c->T, 0, (P + 1) * (Q + 1) * sizeof *c->T);
  for (size_t i = 0; i < c->s1.n; i++) {
    const double s = c->s1.x[i], w = c->s1.w[i];
    ref_laguerre_all(Q, alpha, s + c->beta * v1z * v1z, c->Lq);
    ref_laguerre_all(P, alpha, s + c->beta * v1z * v1z, c->Lp0);
    ref_laguerre_all(P, alpha, s + c->beta * v1zp * v1zp, c->Lp1);
    for (size_t p = 0; p <= P; p++) {
      const double dpsi = w * (c->Lp1[p] - c->Lp0[p]);
      for (size_t q = 0; q <= Q; q++) c->T[p * (Q + 1) + q] += dpsi * c->Lq[q];
    }
  }
  memset(c->M, 0, (R + 1) * sizeof *c->M);
  for (size_t i = 0; i < c->s2.n; i++) {
    ref_laguerre_all(R, alpha, c->s2.x[i] + v2z * v2z, c->Lr);
    for (size_t r = 0; r <= R; r++) c->M[r] += c->s2.w[i] * c->Lr[r];
  }
  if (c->avec) {
    double Ma = 0.0;
    for (size_t r = 0; r <= R; r++) Ma += c->avec[r] * c->M[r];
    const size_t npq = (P + 1) * (Q + 1);
    for (size_t pq = 0; pq < npq; pq++) {
      const double t = weight * c->T[pq];
      K[pq] += t * Ma;
      K[npq + pq] += t * c->M[0];
    }
    return;
  }
  for (size_t pq = 0; pq < (P + 1) * (Q + 1); pq++) {
    const double t = weight * c->T[pq];
    double *Kpq = K + pq * (R + 1);
    for (size_t r = 0; r <= R; r++) Kpq[r] += t * c->M[r];
  }
}

static int tensor_eval(int d, double beta, double mu, double alpha, double scale, size_t P, size_t Q,
                       size_t R, const double *avec, double *K) {
  if (d != 2 && d != 3) return SONINE_ERROR(SONINE_EDIM, "d = %d is not 2 or 3", d);
  if (!K) return SONINE_ERROR(SONINE_EINVAL, "collision tensor: output array is NULL");
  if (!(beta > 0.0) || !isfinite(beta))
    return SONINE_ERROR(SONINE_EDOM, "beta = %g is outside its valid range (0, inf)", beta);
  if (!(mu > 0.0 && mu < 1.0))
    return SONINE_ERROR(SONINE_EDOM, "mu = %g is outside its valid range (0, 1)", mu);
  if (!(alpha > 0.0 && alpha <= 1.0))
    return SONINE_ERROR(SONINE_EDOM, "alpha = %g is outside its valid range (0, 1]", alpha);
  if (P > 4 * SONINE_REFERENCE_PMAX || Q > 4 * SONINE_REFERENCE_PMAX || R > 4 * SONINE_REFERENCE_PMAX)
    return SONINE_ERROR(SONINE_EDOM, "collision tensor: orders (%zu, %zu, %zu) exceed %d", P, Q, R,
                        4 * SONINE_REFERENCE_PMAX);

  const size_t deg = P + Q + R; /* half the total polynomial degree in (G, g) */
  const double alpha_s = 0.5 * (d - 3);
  tensor_ctx c = {.d = d, .beta = beta, .a = 1.0 / (1.0 + beta), .b = beta / (1.0 + beta),
                  .kick = mu * (1.0 + alpha), .P = P, .Q = Q, .R = R, .avec = avec};
  rule hG = {0}, lg = {0};
  int status = SONINE_SUCCESS;
  size_t nmax = (P > Q ? P : Q) > R ? (P > Q ? P : Q) : R;
  double *buf = calloc(4 * (nmax + 1) + (P + 1) * (Q + 1) + (R + 1), sizeof *buf);
  if (!buf) return SONINE_ERROR(SONINE_ENOMEM, "collision tensor: out of memory");
  c.Lq = buf;
  c.Lp0 = c.Lq + nmax + 1;
  c.Lp1 = c.Lp0 + nmax + 1;
  c.Lr = c.Lp1 + nmax + 1;
  c.T = c.Lr + nmax + 1;
  c.M = c.T + (P + 1) * (Q + 1);

  /* Node counts from the degrees: s1 carries degree p+q, s2 degree r, (G, g) degree 2·deg. */
  if ((status = rule_make(&c.s1, gsl_integration_fixed_laguerre, (P + Q) / 2 + 1, alpha_s)) ||
      (status = rule_make(&c.s2, gsl_integration_fixed_laguerre, R / 2 + 1, alpha_s)) ||
      (status = rule_make(&hG, gsl_integration_fixed_hermite, deg + 1, 0.0)) ||
      (status = rule_make(&lg, gsl_integration_fixed_laguerre, deg / 2 + 1, 0.0)))
    goto done;
  const double g_alpha = tgamma(alpha_s + 1.0);
  for (size_t i = 0; i < c.s1.n; i++) c.s1.w[i] /= g_alpha;
  for (size_t i = 0; i < c.s2.n; i++) c.s2.w[i] /= g_alpha;

  const size_t ntot = avec ? 2 * (P + 1) * (Q + 1) : (P + 1) * (Q + 1) * (R + 1);
  memset(K, 0, ntot * sizeof *K);
  const double kappa = beta / (1.0 + beta), sG = 1.0 / sqrt(1.0 + beta), sk = 1.0 / sqrt(kappa);
  for (size_t i = 0; i < hG.n; i++) {
    const double G = hG.x[i] * sG, wG = hG.w[i];
    for (size_t j = 0; j < lg.n; j++) accumulate(&c, G, sqrt(lg.x[j]) * sk, wG * lg.w[j], K);
  }
  const double pref = scale * sqrt(2.0 * M_PI) * sqrt(beta) / M_PI * sG / (2.0 * kappa);
  for (size_t i = 0; i < ntot; i++) K[i] *= pref;
  for (size_t i = 0; i < ntot; i++)
    if (!isfinite(K[i])) {
      status = SONINE_ERROR(SONINE_ELOSS, "collision tensor has non-finite elements at order %zu", nmax);
      break;
    }
done:
  rule_free(&c.s1);
  rule_free(&c.s2);
  rule_free(&hG);
  rule_free(&lg);
  free(buf);
  return status;
}

int sonine_reference_collision_tensor(int d, double beta, double mu, double alpha, double scale,
                                      size_t P, size_t Q, size_t R, double *K) {
  return tensor_eval(d, beta, mu, alpha, scale, P, Q, R, NULL, K);
}

int ref_collision_contracted(int d, double beta, double mu, double alpha, double scale, size_t P,
                             size_t R, const double *a, double *out) {
  return tensor_eval(d, beta, mu, alpha, scale, P, P, R, a, out);
}
