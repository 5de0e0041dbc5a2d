/* direct_collision.h: brute-force quadrature of the weak form of the Boltzmann–Lorentz
 * operator J0^B (3.1.1), written independently of the library as a second route for tests.
 *
 *   I[h, f; ψ] = ∫dv1 dv2 M0(v1) M(v2) f(v2) ∫dσ̂ Θ(σ̂·g)(σ̂·g) h(v1)·[ψ(v1') − ψ(v1)],
 *   v1' = v1 − μ(1+α0)(σ̂·g)σ̂,  g = v1 − v2,
 *
 * with unit-normalised Maxwellians M0 ∝ exp(−θ0 v²), M ∝ exp(−θ v²).  h and ψ are scalars or
 * d-vectors (contracted); f is a scalar factor of the grain distribution.  Nodes: Gauss–Hermite
 * product in the centre-of-mass velocity G, Gauss–Legendre × trapezoid (d = 3) or Gauss–Legendre
 * in the angle (d = 2) over the hemisphere σ̂·g > 0, and either an adaptive QAGIU or a
 * generalised Gauss–Laguerre rule in |g|.  The paper's moments (A1)–(A6), (B5), (B9) are built on
 * top of it with their normalisations derived in direct_collision.c. */
#ifndef DIRECT_COLLISION_H
#define DIRECT_COLLISION_H

enum { DIRECT_FULL = 0, DIRECT_GAIN = 1, DIRECT_LOSS = 2 };
enum { DIRECT_RADIAL_LAGUERRE = 0, DIRECT_RADIAL_QAGIU = 1 };
/* Collision kernel: hard spheres Θ(σ̂·g)(σ̂·g) over the hemisphere, as in (3.1.1), or the
 * inelastic Maxwell model's constant rate over the whole sphere, as in (C2) (then I carries no
 * factor ν_{M,0}/(n S_d)). */
enum { DIRECT_KERNEL_HARD = 0, DIRECT_KERNEL_MAXWELL = 1 };

typedef struct {
  int d;          /* 2 or 3 */
  double theta0;  /* m0/(2T0) in the chosen velocity unit */
  double theta;   /* m/(2T) */
  double mu;      /* m/(m+m0): the intruder's share of the momentum transfer */
  double alpha0;  /* restitution coefficient */
  int ncomp;      /* 1 (scalar h, ψ) or d (vector h, ψ, contracted) */
  void (*h)(int d, const double *v, double *out, void *ctx);   /* out[ncomp] */
  double (*f)(int d, const double *v, void *ctx);              /* NULL means 1 */
  void (*psi)(int d, const double *v, double *out, void *ctx); /* out[ncomp] */
  void *ctx;
  int term;       /* DIRECT_FULL (ψ(v1') − ψ(v1)), DIRECT_GAIN (ψ(v1')), DIRECT_LOSS (ψ(v1)) */
  int kernel;     /* DIRECT_KERNEL_HARD (0, the default) or DIRECT_KERNEL_MAXWELL */
} direct_problem;

typedef struct {
  int n_hermite;  /* nodes per Cartesian direction of G */
  int n_polar;    /* Gauss–Legendre nodes in cos ϑ (d = 3) or in ϑ (d = 2; trapezoid over the
                     whole circle for the Maxwell kernel) */
  int n_azimuth;  /* trapezoid nodes in the azimuth (d = 3 only) */
  int radial;     /* DIRECT_RADIAL_LAGUERRE or DIRECT_RADIAL_QAGIU */
  int n_laguerre; /* nodes of the Laguerre rule */
  double epsrel;  /* QAGIU relative tolerance */
} direct_rule;

/* A rule converged to roundoff for the polynomial moments used here, in dimension d. */
direct_rule direct_rule_default(int d);

/* I[h, f; ψ] into *result; *abs_scale (may be NULL) receives the same sum taken over absolute
 * values, the size against which the roundoff of *result is measured.  Returns 0 on success,
 * nonzero on a bad argument or a QAGIU failure. */
int direct_collision_integral(const direct_problem *p, const direct_rule *r, double *result,
                              double *abs_scale);

/* (A1)–(A6) by quadrature of (3.3) and (3.12) with f0 from (3.6) and f from (2.14), as
 * derivatives in c0 and c at c = c0 = 0 (the c·c0 cross term is dropped as in the paper).
 * P = (σ̄/σ)^{d−1} χ0/χ.  out = {ζ00, ζ01, ζ02, Σ00, Σ01, Σ02}; scale[6] (may be NULL) the
 * matching roundoff scales. */
int direct_intruder_moments(int d, double mu, double beta, double alpha0, double P,
                            const direct_rule *r, double out[6], double scale[6]);

/* ν1*…ν4* by quadrature of (B5), (B9) with Maxwellian f (B13); scale as above. */
int direct_collision_frequencies(int d, double mu, double beta, double alpha0, double P,
                                 const direct_rule *r, double nu[4], double scale[4]);

#endif
