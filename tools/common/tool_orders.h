/* tool_orders.h: D*, λ*, ε, ε0 at Sonine orders 1…N for the tools, as the library gives them:
 * from the exact (N, P) table (sonine_table.h) or from the library's Monte Carlo estimator of
 * the collision block (SONINE_ENGINE_MC, sonine_engine.h) on the same reference state, with
 * standard errors.  No physics here: the error propagation is the library's. */
#ifndef SONINE_TOOL_ORDERS_H
#define SONINE_TOOL_ORDERS_H

#include <stddef.h>

#include "sonine.h"

enum { TOOL_EST_EXACT = 0, TOOL_EST_MC = 1, TOOL_EST_SOBOL = 2 };

/* The library's ranges of the Monte Carlo options. */
#define TOOL_ORDERS_REPLICAS_MAX SONINE_ENGINE_MC_REPLICAS_MAX
#define TOOL_ORDERS_SAMPLES_MAX SONINE_ENGINE_MC_SAMPLES_MAX
#define TOOL_ORDERS_SEED_MAX SONINE_ENGINE_MC_SEED_MAX

typedef struct {
  int estimator;        /* TOOL_EST_EXACT, _MC or _SOBOL */
  size_t samples;       /* samples per replica (mc, sobol) */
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

/* Monte Carlo plans for largest order N and grains' order grain_order (0: Maxwellian grains)
 * with the given estimator (NULL: out of memory or bad sizes, message in sonine_last_error()).
 * Plans are built lazily per dimension. */
tool_engines *tool_engines_alloc(size_t N, size_t grain_order, const tool_estimator *est);
void tool_engines_free(tool_engines *te);

/* Result arrays for orders 1…N (NULL when out of memory). */
tool_orders *tool_orders_alloc(size_t N);
void tool_orders_free(tool_orders *o);

/* Every order 1…N at the table's largest reference order: the table's own column (exact) or
 * the Monte Carlo estimate on its reference state (s: the state of p, for the closures).
 * Returns SONINE_SUCCESS; SONINE_ELOSS when orders above o->n_valid were refused (message in
 * sonine_last_error(), numbers up to n_valid); any other status is a failure of the point. */
int tool_engines_solve(tool_engines *te, const sonine_params *p, const sonine_state *s,
                       const sonine_table *tab, tool_orders *o);

#endif
