/* sonine_table.h: D*, λ*, ε, ε0 on the grid of transport order N and reference order P.
 *
 * ε0 − 1 is driven by the non-Gaussian part of the intruders' reference distribution, so at
 * transport order N it needs the reference state to order P ≥ N + 1 (its b_p enter the rows
 * j ≥ p − 1 of the right-hand sides).  This module solves the reference state for P = 2…P_max
 * (sonine_reference.h), feeds each to the Sonine engine (sonine_engine.h), and returns the whole
 * two-dimensional table with a best estimate of ε0 − 1 taken from its converged corner. */
#ifndef SONINE_TABLE_H
#define SONINE_TABLE_H

#include "sonine_api.h"

#include <stddef.h>

#include "sonine_engine.h"
#include "sonine_params.h"
#include "sonine_reference.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Options of the (N, P) table. */
typedef struct {
  int reference_model;      /* SONINE_REFERENCE_PAPER (linearised) or SONINE_REFERENCE_FULL */
  int grains_in_collisions; /* 0: Maxwellian grains inside the collision integrals (the paper);
                               1: the grains' Sonine series a_2…a_P there too */
} sonine_table_options;

/* The (N, P) table of D*, λ*, ε, ε0 and the best estimate of ε0 − 1 (sonine_table_compute). */
typedef struct {
  size_t N_max, P_max;      /* largest transport order N and reference order P */
  sonine_table_options opt; /* the options it was computed with */
  /* Entry (N, P), 1 ≤ N ≤ N_max, 2 ≤ P ≤ P_max, at index (P − 2) N_max + (N − 1); NaN where
   * the engine refused the order (see n_valid). */
  double *D_star, *lambda_star, *eps, *eps0;
  size_t *n_valid;          /* per P: orders 1…n_valid[P−2] passed the engine's checks */
  sonine_reference_series *reference; /* the reference state at every P (with its verdict) */
  int reference_status;     /* SONINE_SUCCESS or SONINE_ENOCONV from the reference series */
  /* Best estimate of ε0 − 1: the corner (N_max, P_max); error: the larger of the last change
   * along N and along P (each the max over the last two steps, so a step that happens to be
   * small at a sign change does not hide the tail), summed. */
  double eps0_minus_1, eps0_error;
  double eps0_change_N, eps0_change_P; /* the two tail changes entering eps0_error */
  int consistent;           /* 1 if P_max ≥ N_max + 1 (the reference is complete at N_max) */
} sonine_table;

/* Allocate a table for 1 ≤ N_max ≤ SONINE_ENGINE_N_TESTED, 2 ≤ P_max ≤ SONINE_REFERENCE_PMAX;
 * NULL (error reported) on bad sizes or no memory. */
SONINE_API sonine_table *sonine_table_alloc(size_t N_max, size_t P_max);

/* Release a table (NULL allowed). */
SONINE_API void sonine_table_free(sonine_table *t);

/* Fill t for the parameters p; opt may be NULL (paper reference, Maxwellian grains in the
 * collisions).  Exceptions: statuses of sonine_params_check, of the reference solver and of
 * the engine; SONINE_ENOCONV when the reference series does not converge (t is filled, and
 * t->reference_status says so); SONINE_ELOSS when an engine order fails its checks at P_max
 * (t is filled up to the last valid order, NaN beyond). */
SONINE_API int sonine_table_compute(const sonine_params *p, const sonine_table_options *opt, sonine_table *t);

/* Entry accessors (NaN outside the grid). */
SONINE_API double sonine_table_eps0(const sonine_table *t, size_t N, size_t P);
SONINE_API double sonine_table_D_star(const sonine_table *t, size_t N, size_t P);
SONINE_API double sonine_table_lambda_star(const sonine_table *t, size_t N, size_t P);
SONINE_API double sonine_table_eps(const sonine_table *t, size_t N, size_t P);

#ifdef __cplusplus
}
#endif
#endif
