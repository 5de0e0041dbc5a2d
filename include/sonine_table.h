/* sonine_table.h: D*, λ*, ε, ε0 on the grid of transport order N and reference order P.
 *
 * ε0 − 1 is driven by the non-Gaussian part of the intruders' reference distribution, so at
 * transport order N it needs the reference state to order P ≥ N + 1 (its b_p enter the rows
 * j ≥ p − 1 of the right-hand sides).  This module solves the reference state for P = 2…P_max
 * (sonine_reference.h), feeds each to the Sonine engine (sonine_engine.h), and returns the whole
 * two-dimensional table with a best estimate of ε0 − 1 taken from its converged corner.
 *
 * The model.  The default options are the full model, the library's one meaning of
 * "converged": the full nonlinear reference state (SONINE_REFERENCE_FULL), the grains' own
 * non-Gaussian distribution inside the collision integrals (SONINE_GRAIN_MODEL_SONINE), and
 * P_max = N_max + 1 (SONINE_TABLE_P_DEFAULT).  The paper's approximations are options with one
 * name each, in C, in the tool (--reference paper, --grain-model maxwellian) and in Python
 * (reference="paper", grain_model="maxwellian").  The error of the best estimate covers truncation
 * in N and P only; beside it the table gives the shift that each approximation would cause
 * (shift_reference, shift_grain_model), so that a modelling choice is not read as noise.
 *
 * Workspace.  A table owns the engine plans and the grains' collision tensor it needs and keeps
 * them across calls (a plan depends on d only, the tensor on d and α), so a sweep over the
 * parameters plans once.  A table is therefore used by one thread at a time; use one per
 * thread. */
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

/* Grains inside the collision integrals of the intruders. */
enum {
  SONINE_GRAIN_MODEL_MAXWELLIAN = 0, /* Maxwellian grains there (the paper's approximation) */
  SONINE_GRAIN_MODEL_SONINE = 1      /* the grains' Sonine series a_2…a_P there too (default) */
};

/* The default reference order for transport order N: P = N + 1 (at most PMAX). */
#define SONINE_TABLE_P_DEFAULT(N) ((N) + 1 < SONINE_REFERENCE_PMAX ? (N) + 1 : SONINE_REFERENCE_PMAX)

/* Options of the (N, P) table. */
typedef struct {
  int reference_model;      /* SONINE_REFERENCE_FULL (default) or SONINE_REFERENCE_PAPER */
  int grain_model;          /* SONINE_GRAIN_MODEL_SONINE (default) or SONINE_GRAIN_MODEL_MAXWELLIAN */
  int shifts;               /* 1 (default): also the corner under the other reference model and
                               the other grain model (shift_reference, shift_grain_model); 0: not */
} sonine_table_options;

/* A table's workspace: the engine plans and collision tensor kept across calls. */
typedef struct sonine_table_work sonine_table_work;

/* The (N, P) table of D*, λ*, ε, ε0 and the best estimate of ε0 − 1 (sonine_table_compute). */
typedef struct {
  size_t N_max, P_max;      /* largest transport order N and reference order P */
  sonine_table_options opt; /* the options it was computed with */
  /* Entry (N, P), 1 ≤ N ≤ N_max, 2 ≤ P ≤ P_max, at index (P − 2) N_max + (N − 1); NaN where
   * the engine refused the order (see n_valid). */
  double *D_star, *lambda_star, *eps, *eps0;
  size_t *n_valid;          /* per P: orders 1…n_valid[P−2] passed the engine's checks */
  double *cond, *check;     /* at P = P_max, order N in [N − 1]: the engine's condition number
                               of K_N and its quadrature self-check (sonine_engine_result) */
  sonine_reference_series *reference; /* the reference state at every P (with its verdict) */
  int reference_status;     /* SONINE_SUCCESS or SONINE_ENOCONV from the reference series */
  /* Best estimate of ε0 − 1: the corner (N_max, P_max); error: the larger of the last change
   * along N and along P (each the max over the last two steps, so a step that happens to be
   * small at a sign change does not hide the tail), summed. */
  double eps0_minus_1, eps0_error;
  double eps0_change_N, eps0_change_P; /* the two tail changes entering eps0_error */
  int consistent;           /* 1 if P_max ≥ N_max + 1 (the reference is complete at N_max) */
  /* ε0 at the corner with one option switched, minus the best estimate: shift_reference with
   * the other reference model (for the default: what the paper's linearisation would cause),
   * shift_grain_model with the other grain model (for the default: Maxwellian grains).  NaN when
   * not asked for (opt.shifts = 0) or when that alternative fails at the corner. */
  double shift_reference, shift_grain_model;
  sonine_table_work *work;  /* plans and tensors kept across calls (private) */
} sonine_table;

/* The default options (full model, shifts on).
 * \param opt receives the defaults */
SONINE_API void sonine_table_options_default(sonine_table_options *opt);

/* Allocate a table for 1 ≤ N_max ≤ SONINE_ENGINE_N_TESTED, 2 ≤ P_max ≤ SONINE_REFERENCE_PMAX;
 * NULL (error reported) on bad sizes or no memory.
 * \param N_max largest transport order N
 * \param P_max largest reference order P
 * \return the table, or NULL */
SONINE_API sonine_table *sonine_table_alloc(size_t N_max, size_t P_max);

/* Release a table (NULL allowed).
 * \param t the table (may be NULL) */
SONINE_API void sonine_table_free(sonine_table *t);

/* Fill t for the parameters p; opt may be NULL (the defaults).  The entry (N, P_max) is computed
 * with the engine's quadrature self-check; the columns P < P_max use the same rules (exact for
 * the larger degree of P_max) without it.  Exceptions: statuses of sonine_params_check, of the reference solver and of
 * the engine; SONINE_ENOCONV when the reference series does not converge (t is filled, and
 * t->reference_status says so); SONINE_ELOSS when an engine order fails its checks at P_max
 * (t is filled up to the last valid order, NaN beyond).
 * \param p the parameters of the point
 * \param opt the options (NULL: the defaults)
 * \param t the table to fill (sonine_table_alloc)
 * \return SONINE_SUCCESS, a partial SONINE_ENOCONV or SONINE_ELOSS (t filled as said above), or the
 *         status of the failure, with its message in sonine_last_error() */
SONINE_API int sonine_table_compute(const sonine_params *p, const sonine_table_options *opt, sonine_table *t);

/* D(α)/D(1) and λ(α)/λ(1) as in the paper's Figs. 5–6 at transport order N = t->N_max on the
 * model of opt (NULL: the defaults) with its reference to P = t->P_max: the corner of the table
 * at p and at the elastic twin (α = α0 = 1, every other parameter kept: m, m0, σ, σ0, n, n0,
 * η_g and T_b), D ∝ D* √T*, λ ∝ λ* ÷ √T* with the model's T*.  t is the workspace (its contents
 * are those of the elastic point afterwards).  On the paper's model at N ≤ 2 this equals
 * sonine_closed_form_elastic_ratio.  Exceptions: those of sonine_table_compute (SONINE_ENOCONV,
 * SONINE_ELOSS included: a ratio needs both corners).
 * \param p the parameters of the point
 * \param opt the options (NULL: the defaults)
 * \param t the workspace table (sonine_table_alloc)
 * \param D_ratio receives D(α)/D(1)
 * \param lambda_ratio receives λ(α)/λ(1)
 * \return SONINE_SUCCESS or the status of the failure (the exceptions above), with its message in
 *         sonine_last_error() */
SONINE_API int sonine_table_elastic_ratio(const sonine_params *p, const sonine_table_options *opt,
                                          sonine_table *t, double *D_ratio, double *lambda_ratio);

/* Entry accessors (NaN outside the grid).
 * \param t a computed table
 * \param N transport order, 1…t->N_max
 * \param P reference order, 2…t->P_max
 * \return the entry (N, P), NaN outside the grid or for t NULL */
SONINE_API double sonine_table_eps0(const sonine_table *t, size_t N, size_t P);
SONINE_API double sonine_table_D_star(const sonine_table *t, size_t N, size_t P);
SONINE_API double sonine_table_lambda_star(const sonine_table *t, size_t N, size_t P);
SONINE_API double sonine_table_eps(const sonine_table *t, size_t N, size_t P);

#ifdef __cplusplus
}
#endif
#endif
