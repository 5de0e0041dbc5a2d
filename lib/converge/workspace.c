/* The one-point pipeline's workspace (the plans and tensors a sweep reuses) and its results. */
#include <stdlib.h>
#include <string.h>

#include "converge/converge_internal.h"
#include "sonine_errno.h"

sonine_converge *sonine_converge_alloc(const sonine_converge_options *opt) {
  sonine_converge_options def;
  sonine_converge_options_default(&def);
  sonine_converge_options o;
  if (sonine_converge_options_check(opt ? opt : &def, &o)) return NULL;
  sonine_converge *w = calloc(1, sizeof *w);
  if (!w) goto nomem;
  w->opt = o;
  if (o.nomega) {
    if (!(w->omega = malloc(o.nomega * sizeof *w->omega))) goto nomem;
    memcpy(w->omega, o.omega, o.nomega * sizeof *w->omega);
  }
  w->opt.omega = w->omega;
  if (!(w->table = sonine_table_work_alloc(o.order, o.ref_order))) {
    sonine_converge_free(w);
    return NULL;
  }
  if (o.nomega && (!(w->spec_tail = sonine_spectrum_result_alloc(o.nomega, o.order)) ||
                   !(w->spec_tail2 = sonine_spectrum_result_alloc(o.nomega, o.order))))
    goto nomem;
  if (o.estimator != SONINE_CONVERGE_EXACT && !(w->mc_res = sonine_engine_result_alloc(o.order)))
    goto nomem;
  return w;
nomem:
  sonine_converge_free(w);
  SONINE_ERROR(SONINE_ENOMEM, "cannot allocate a converge workspace for N = %zu",
               opt ? opt->order : def.order);
  return NULL;
}

void sonine_converge_free(sonine_converge *w) {
  if (!w) return;
  sonine_table_work_free(w->table);
  for (int k = 0; k < 2; k++) sonine_engine_free(w->mc[k]);
  sonine_engine_result_free(w->mc_res);
  sonine_spectrum_result_free(w->spec_tail);
  sonine_spectrum_result_free(w->spec_tail2);
  free(w->omega);
  free(w);
}

const sonine_converge_options *sonine_converge_options_of(const sonine_converge *w) {
  return w ? &w->opt : NULL;
}

/* The spectra's best estimates for nomega frequencies: one block of SBEST_NARRAYS arrays, in
 * the order of the field table's group spectrum_best (lib/converge/fields.c reads it so). */
static sonine_converge_spectrum_best *spectrum_best_alloc(size_t nomega) {
  sonine_converge_spectrum_best *b = calloc(1, sizeof *b);
  if (!b) return NULL;
  if (!(b->eps0 = malloc(SBEST_NARRAYS * nomega * sizeof *b->eps0))) {
    free(b);
    return NULL;
  }
  b->nomega = nomega;
  double **arr[SBEST_NARRAYS] = {&b->eps0, &b->eps0_error, &b->eps0_change_N, &b->eps0_change_P,
                                 &b->eps,  &b->eps_error,  &b->eps_change_N,  &b->eps_change_P,
                                 &b->D_re, &b->D_im,       &b->D_error,       &b->lambda_re,
                                 &b->lambda_im, &b->lambda_error};
  for (int k = 1; k < SBEST_NARRAYS; k++) *arr[k] = b->eps0 + (size_t)k * nomega;
  return b;
}

sonine_converge_result *sonine_converge_result_alloc(const sonine_converge *w) {
  if (!w) {
    SONINE_ERROR(SONINE_EINVAL, "converge workspace w is NULL");
    return NULL;
  }
  const size_t N = w->opt.order, P = w->opt.ref_order;
  sonine_converge_result *r = calloc(1, sizeof *r);
  if (r) {
    r->N = N;
    r->P = P;
    r->estimator = w->opt.estimator;
    r->table = sonine_table_alloc_data(N, P);
    r->D_star = malloc(10 * N * sizeof *r->D_star);
    if (w->opt.nomega) {
      r->spectrum = sonine_spectrum_result_alloc(w->opt.nomega, N);
      r->spectrum_best = spectrum_best_alloc(w->opt.nomega);
    }
  }
  if (!r || !r->table || !r->D_star ||
      (w->opt.nomega && (!r->spectrum || !r->spectrum_best))) {
    sonine_converge_result_free(r);
    SONINE_ERROR(SONINE_ENOMEM, "cannot allocate a converge result for N = %zu, P = %zu", N, P);
    return NULL;
  }
  double **arr[10] = {&r->D_star,     &r->lambda_star,     &r->eps,     &r->eps0,
                      &r->D_star_err, &r->lambda_star_err, &r->eps_err, &r->eps0_err,
                      &r->cond,       &r->check};
  for (int k = 1; k < 10; k++) *arr[k] = r->D_star + (size_t)k * N;
  return r;
}

void sonine_converge_result_free(sonine_converge_result *r) {
  if (!r) return;
  sonine_table_free(r->table);
  free(r->D_star);
  sonine_spectrum_result_free(r->spectrum);
  if (r->spectrum_best) free(r->spectrum_best->eps0);
  free(r->spectrum_best);
  free(r);
}
