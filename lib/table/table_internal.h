/* The table's workspace, for the modules of the library that own one apart from a table (the
 * one-point pipeline, lib/converge): the engine plans and the grains' collision tensor that a
 * sweep reuses, and the data of a table without them. */
#ifndef SONINE_TABLE_INTERNAL_H
#define SONINE_TABLE_INTERNAL_H

#include <stddef.h>

#include "sonine_engine.h"
#include "sonine_reference.h"
#include "sonine_table.h"

/* Plans per dimension d = 2, 3 for [grains][self-check] (grains 0 Maxwellian, 1 the Sonine
 * series to P_max), built on first use; the plans of the grains' series at the orders
 * P < P_max of the table's column, [d][P] (grain_order P: their Gauss rules are sized for the
 * degree of the series at P, no larger, so the engine runs below the corner cost what their
 * order needs); the grains' collision tensor of the reference solver for the last (d, α); one
 * engine result reused per solve. */
struct sonine_table_work {
  size_t N_max, P_max;
  sonine_engine *plan[2][2][2];
  sonine_engine *plan_P[2][SONINE_REFERENCE_PMAX + 1];
  double *gK;
  int gK_d;
  double gK_alpha;
  sonine_engine_result *res;
};

/* A workspace for tables of N_max, P_max (NULL on no memory, error reported). */
sonine_table_work *sonine_table_work_alloc(size_t N_max, size_t P_max);
void sonine_table_work_free(sonine_table_work *w);

/* The engine plan of w for d, grains (SONINE_GRAIN_MODEL_*) and the self-check (0, 1): order
 * N_max, grain_order P_max with the grains' series, the engine's defaults otherwise.  NULL
 * with the error reported. */
sonine_engine *sonine_table_work_plan(sonine_table_work *w, int d, int grains, int check);

/* A table of N_max, P_max without a workspace of its own (t->work is NULL), to be filled by
 * sonine_table_compute_with. */
sonine_table *sonine_table_alloc_data(size_t N_max, size_t P_max);

/* sonine_table_compute with the plans and tensor of w (of the same N_max, P_max as t). */
int sonine_table_compute_with(const sonine_params *p, const sonine_table_options *opt,
                              sonine_table_work *w, sonine_table *t);

/* The shifts of a best estimate computed without them: best = ε0 at the corner (nv, P_max)
 * of a table of w computed for p with the options opt (shifts off), ref its reference state at
 * P_max.  The same numbers as sonine_table_compute_with with opt->shifts = 1 (NaN where not
 * available); SONINE_EINVAL for a corner that is not of w. */
int sonine_table_shifts_with(const sonine_params *p, const sonine_table_options *opt,
                             sonine_table_work *w, const sonine_reference *ref, size_t nv,
                             double best, double *shift_reference, double *shift_grain_model);

/* The truncation rule of every best estimate (the table's eps0_error, the spectra's errors
 * of sonine_converge_spectrum_best): the tail change of a sequence x_1…x_n read with the
 * given stride, the larger |x_k − x_{k−1}| over its last two steps (one step for n = 2, 0 for
 * n ≤ 1; taking two steps keeps a change that is small at a sign change from hiding the
 * tail).  im NULL: a real sequence re; otherwise the complex re + i im, the change its
 * modulus.  An error is the tail change along N plus the tail change along P. */
double sonine_table_tail_change(const double *re, const double *im, size_t n, size_t stride);

#endif
