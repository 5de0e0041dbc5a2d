/* tool_orders.h: D*, λ*, ε, ε0 at Sonine orders 1…N for the tools, from the exact engine or
 * from Monte Carlo estimates of its collision block with standard errors.
 *
 * Exact (default): sonine_engine_solve with the FAST rule.
 * mc / sobol: the collision block K_coll is estimated by sonine_engine_matrix with σ̂ sampled
 * (pseudo-random or randomly shifted Sobol points).  R independent replicas are drawn: replica
 * r is one call of an MC plan with the engine's minimum of 2 internal replicas of K samples
 * each, seeded with seed·65536 + r + 1 (distinct for distinct (seed, r), never 0, which the
 * generator would replace by its default seed, and below 2³², the bits mt19937 uses).  Each replica's matrix is solved at every order (the same
 * nested solves as the engine); the reported value solves the pooled matrix (the mean of the
 * replicas, i.e. all 2RK samples), and its standard error is the spread of the R replica
 * solutions divided by √R.  This propagates the sampling errors of all matrix elements
 * together, with their correlations (the elements of one replica share its σ̂ samples), and
 * needs no linearisation; it is accurate while the relative errors are small (the bias of
 * solving a noisy matrix is second order in them).  The exact plan is run as well: its
 * conditioning and quadrature self-check decide which orders are valid. */
#ifndef SONINE_TOOL_ORDERS_H
#define SONINE_TOOL_ORDERS_H

#include <stddef.h>

#include "sonine.h"

enum { TOOL_EST_EXACT = 0, TOOL_EST_MC = 1, TOOL_EST_SOBOL = 2 };

/* Largest number of Monte Carlo replicas (seeds seed·65536 + r + 1 stay distinct). */
#define TOOL_ORDERS_REPLICAS_MAX 65535
/* Largest σ̂ sample count per engine replica. */
#define TOOL_ORDERS_SAMPLES_MAX 100000000
/* Largest seed (seed·65536 + r + 1 < 2³²). */
#define TOOL_ORDERS_SEED_MAX 65535UL

typedef struct {
  int estimator;        /* TOOL_EST_EXACT, _MC or _SOBOL */
  size_t samples;       /* σ̂ samples per engine replica (mc, sobol) */
  size_t replicas;      /* independent replicas for the standard errors (mc, sobol) */
  unsigned long seed;   /* base seed (mc, sobol) */
} tool_estimator;

/* The quantities, in this order in v[] and err[]. */
enum { TOOL_Q_D, TOOL_Q_LAMBDA, TOOL_Q_EPS, TOOL_Q_EPS0, TOOL_Q_COUNT };

typedef struct {
  size_t N;                 /* requested largest order */
  size_t n_valid;           /* orders 1…n_valid hold numbers; the rest are NaN */
  int has_err;              /* 1 for mc / sobol */
  double *v[TOOL_Q_COUNT];  /* value at order n in v[q][n-1] */
  double *err[TOOL_Q_COUNT];/* standard error (has_err) */
  double *cond, *check;     /* the exact engine's diagnostics per order */
} tool_orders;

typedef struct tool_engines tool_engines;

/* Plans for largest order N with the given estimator (NULL: out of memory or bad sizes,
 * message in sonine_last_error()).  Plans are built lazily per dimension. */
tool_engines *tool_engines_alloc(size_t N, const tool_estimator *est);
void tool_engines_free(tool_engines *te);

/* Result arrays for orders 1…N (NULL when out of memory). */
tool_orders *tool_orders_alloc(size_t N);
void tool_orders_free(tool_orders *o);

/* Every order 1…N at the state s of p.  Returns SONINE_SUCCESS; SONINE_ELOSS when orders
 * above o->n_valid were refused (message in sonine_last_error(), numbers up to n_valid);
 * any other status is a failure of the point. */
int tool_engines_solve(tool_engines *te, const sonine_params *p, const sonine_state *s,
                       tool_orders *o);

/* Solve the nested systems of orders 1…n_max (n_max ≤ N) of the N×N row-major matrix K with
 * the right-hand sides of sonine_engine.h, as the engine does: D*[n] = τ0 (K_n⁻¹ r_D)_0/√(d/2),
 * λ*[n] = (K_n⁻¹ r_λ)_0/√(d/2), ε = (T* / T_b*) D* / λ*, ε0 = D* / (τ0 λ*).  Returns the number of
 * orders solved (a singular block stops the sequence).  v[q] receive the values. */
size_t tool_nested_solve(const double *K, size_t N, size_t n_max, const double *rD,
                         const double *rL, int d, double tau0, double T_over_Tb,
                         double *v[TOOL_Q_COUNT]);

#endif
