/* The one-point pipeline's workspace and the stages its files share. */
#ifndef SONINE_CONVERGE_INTERNAL_H
#define SONINE_CONVERGE_INTERNAL_H

#include "sonine_converge.h"
#include "sonine_engine.h"
#include "table/table_internal.h"

struct sonine_converge {
  sonine_converge_options opt; /* validated; ref_order resolved; omega points to omega below */
  double *omega;               /* the frequencies (copied) */
  sonine_table_work *table;    /* the table's plans (per d, grains, self-check) and tensor; the
                                  spectra use its plan with the self-check, as their own */
  sonine_engine *mc[2];        /* Monte Carlo plans for d = 2, 3 (built on first use) */
  sonine_engine_result *mc_res;
  sonine_spectrum_result *spec_tail, *spec_tail2; /* the spectra at the two lower reference
                                        orders of the spectra's tail along P (nomega > 0) */
};

/* The arrays of a sonine_converge_spectrum_best: one block, eps0 first, in the order of the
 * field table's group spectrum_best (workspace.c allocates it, fields.c reads it). */
#define SBEST_NARRAYS 14

/* Validate o into *out with ref_order resolved (options.c). */
int sonine_converge_options_check(const sonine_converge_options *o, sonine_converge_options *out);

/* The orders stage: orders 1…N at P from the table t (exact) or the Monte Carlo plan of w on
 * its reference state (s: the point's paper state, for the closures) into r.  Returns
 * SONINE_SUCCESS, SONINE_ELOSS (orders above r->n_valid refused, with the message), or a
 * failure of the point. */
int sonine_converge_orders(sonine_converge *w, const sonine_params *p, const sonine_state *s,
                           const sonine_table *t, sonine_converge_result *r);

#endif
