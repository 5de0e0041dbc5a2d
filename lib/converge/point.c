/* One point through every stage: the paper's state and closed forms, the (N, P) table of the
 * model, the model's state at P, the orders at P, the spectra (sonine_converge.h). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "converge/converge_internal.h"
#include "sonine_errno.h"
#include "sonine_reference.h"

/* Record the outcome st of stage k (its message: the library's, or the status's text). */
static int record(sonine_converge_result *r, int k, int st) {
  sonine_converge_stage *s = &r->stage[k];
  s->status = st;
  if (st == SONINE_SUCCESS) return st;
  const char *why = sonine_last_error()[0] ? sonine_last_error() : sonine_strerror(st);
  snprintf(s->message, sizeof s->message, "%s", why);
  /* partial: the stage's values hold what is valid (NaN beyond): orders lost, a series not
   * converged, or frequencies of the spectrum refused (the others computed) */
  const int partial = st == SONINE_ELOSS || st == SONINE_ENOCONV ||
                      (k == SONINE_CONVERGE_STAGE_SPECTRUM && st == SONINE_EDOM);
  if (!partial) {
    r->stopped = 1;
    r->stopped_at = k;
  }
  if (r->status == SONINE_SUCCESS || !partial) {
    r->status = st;
    snprintf(r->message, sizeof r->message, "%s", s->message);
  }
  return st;
}

/* The result before the stages: nothing computed yet. */
static void reset(sonine_converge_result *r, const sonine_params *p) {
  r->params = *p;
  r->status = SONINE_SUCCESS;
  r->message[0] = '\0';
  r->stopped = 0;
  r->stopped_at = SONINE_CONVERGE_NSTAGES;
  for (int k = 0; k < SONINE_CONVERGE_NSTAGES; k++) {
    r->stage[k].status = SONINE_SUCCESS;
    r->stage[k].message[0] = '\0';
  }
  r->n_valid = 0;
  r->table_kept = 0;
}

/* The table stage of the point p into r (its status). */
static int table_of(sonine_converge *w, const sonine_params *p, sonine_converge_result *r) {
  sonine_table_options to;
  sonine_table_options_default(&to);
  to.reference_model = w->opt.reference_model;
  to.grain_model = w->opt.grain_model;
  to.shifts = w->opt.shifts;
  sonine_clear_error();
  return sonine_table_compute_with(p, &to, w->table, r->table);
}

/* The paper's stage stopped the point: with the options' keep_table the table still runs,
 * its status and message in its own stage, the point's status and stop unchanged. */
static int stopped_before_table(sonine_converge *w, const sonine_params *p,
                                sonine_converge_result *r) {
  if (!w->opt.keep_table) return r->status;
  const int st = table_of(w, p, r);
  sonine_converge_stage *s = &r->stage[SONINE_CONVERGE_STAGE_TABLE];
  s->status = st;
  if (st != SONINE_SUCCESS)
    snprintf(s->message, sizeof s->message, "%s",
             sonine_last_error()[0] ? sonine_last_error() : sonine_strerror(st));
  r->table_kept = st == SONINE_SUCCESS || st == SONINE_ELOSS || st == SONINE_ENOCONV;
  return r->status;
}

/* The spectra on the model's state at P (the table's plan with the self-check: the engine's
 * static checks cap the valid orders, sonine_spectrum.h). */
static int spectra(sonine_converge *w, const sonine_params *p, sonine_converge_result *r) {
  sonine_engine *e = sonine_table_work_plan(w->table, p->d, w->opt.grain_model, 1);
  if (!e) return sonine_last_status_or(SONINE_ENOMEM);
  sonine_spectrum *sp =
      sonine_spectrum_alloc(e, p, &r->paper_state, &r->table->reference->order[r->P], NULL);
  if (!sp) return sonine_last_status_or(SONINE_ENOMEM);
  const int st = sonine_spectrum_eval(sp, w->opt.nomega, w->opt.omega, r->spectrum);
  sonine_spectrum_free(sp);
  return st;
}

/* Finite values of the column of one frequency: the corner's reference order last. */
static size_t column(const double *const *v, size_t n, size_t i, double *out) {
  size_t m = 0;
  for (size_t q = 0; q < n; q++)
    if (isfinite(v[q][i])) out[m++] = v[q][i];
  return m;
}

/* The spectra's best estimate and its truncation error (sonine_converge_spectrum_best): the
 * tail along N from the spectra at P, the tail along P from the spectra at the two highest
 * P' < P whose table column reached the corner's N (sonine_table_tail_change, the table's
 * rule).  The spectra at P' are a means only: their messages are not the point's. */
static void spectra_best(sonine_converge *w, const sonine_params *p, sonine_converge_result *r) {
  sonine_converge_spectrum_best *b = r->spectrum_best;
  const sonine_spectrum_result *s = r->spectrum;
  const sonine_table *t = r->table;
  const size_t nw = b->nomega, N = r->N, nv = s->n_valid, Pm = r->P;
  for (size_t k = 0; k < SBEST_NARRAYS * nw; k++) b->eps0[k] = NAN;
  b->N = nv;
  b->P[0] = Pm;
  b->P[1] = b->P[2] = 0;
  if (nv < 1) return;
  sonine_spectrum_result *low[2] = {w->spec_tail, w->spec_tail2};
  sonine_engine *e = sonine_table_work_plan(w->table, p->d, w->opt.grain_model, 1);
  sonine_spectrum_options so;
  sonine_spectrum_options_default(&so);
  so.check = 0; /* the table's n_valid at P' is the valid range there */
  size_t got = 0;
  for (size_t P = Pm - 1; e && P >= 2 && got < 2; P--) {
    if (t->n_valid[P - 2] < nv || t->reference->order[P].P != P) continue;
    sonine_spectrum *sp = sonine_spectrum_alloc(e, p, &r->paper_state, &t->reference->order[P], &so);
    if (!sp) continue;
    const int st = sonine_spectrum_eval(sp, nw, w->opt.omega, low[got]);
    sonine_spectrum_free(sp);
    if ((st && st != SONINE_ELOSS && st != SONINE_EDOM) || low[got]->n_valid < nv) continue;
    b->P[1 + got++] = P;
  }
  /* the column along P in increasing P: P'' (if any), P', P */
  const double *eps0[3], *eps[3], *re[3], *im[3], *lre[3], *lim[3];
  size_t nc = 0;
  for (size_t q = got; q-- > 0;) {
    eps0[nc] = low[q]->eps0;
    eps[nc] = low[q]->eps;
    re[nc] = low[q]->D_re;
    im[nc] = low[q]->D_im;
    lre[nc] = low[q]->lambda_re;
    lim[nc++] = low[q]->lambda_im;
  }
  eps0[nc] = s->eps0;
  eps[nc] = s->eps;
  re[nc] = s->D_re;
  im[nc] = s->D_im;
  lre[nc] = s->lambda_re;
  lim[nc++] = s->lambda_im;
  for (size_t k = 0; k < nw; k++) {
    const size_t i = k * N + nv - 1, row = k * N;
    if (!isfinite(s->eps0[i])) continue; /* a refused frequency */
    b->eps0[k] = s->eps0[i];
    b->D_re[k] = s->D_re[i];
    b->D_im[k] = s->D_im[i];
    b->lambda_re[k] = s->lambda_re[i];
    b->lambda_im[k] = s->lambda_im[i];
    double c[3], ci[3];
    b->eps0_change_N[k] = sonine_table_tail_change(&s->eps0[row], NULL, nv, 1);
    b->eps0_change_P[k] = sonine_table_tail_change(c, NULL, column(eps0, nc, i, c), 1);
    b->eps0_error[k] = b->eps0_change_N[k] + b->eps0_change_P[k];
    b->eps[k] = s->eps[i];
    b->eps_change_N[k] = sonine_table_tail_change(&s->eps[row], NULL, nv, 1);
    b->eps_change_P[k] = sonine_table_tail_change(c, NULL, column(eps, nc, i, c), 1);
    b->eps_error[k] = b->eps_change_N[k] + b->eps_change_P[k];
    size_t m = column(re, nc, i, c);
    if (column(im, nc, i, ci) != m) m = 1;
    b->D_error[k] = sonine_table_tail_change(&s->D_re[row], &s->D_im[row], nv, 1) +
                    sonine_table_tail_change(c, ci, m, 1);
    m = column(lre, nc, i, c);
    if (column(lim, nc, i, ci) != m) m = 1;
    b->lambda_error[k] = sonine_table_tail_change(&s->lambda_re[row], &s->lambda_im[row], nv, 1) +
                         sonine_table_tail_change(c, ci, m, 1);
  }
}

int sonine_converge_point(sonine_converge *w, const sonine_params *p, sonine_converge_result *r) {
  if (!w || !p || !r) return SONINE_ERROR(SONINE_EINVAL, "sonine_converge_point: NULL argument");
  if (r->N != w->opt.order || r->P != w->opt.ref_order || !r->spectrum != !w->opt.nomega ||
      (r->spectrum && r->spectrum->nomega != w->opt.nomega))
    return SONINE_ERROR(SONINE_EINVAL, "the result was allocated for another workspace "
                        "(N = %zu, P = %zu; the workspace's %zu, %zu)", r->N, r->P,
                        w->opt.order, w->opt.ref_order);
  reset(r, p);
  sonine_clear_error();
  if (record(r, SONINE_CONVERGE_STAGE_STATE, sonine_state_solve(p, &r->paper_state)))
    return stopped_before_table(w, p, r);
  sonine_clear_error();
  if (record(r, SONINE_CONVERGE_STAGE_CLOSED_FORM,
             sonine_closed_form_eval(p, &r->paper_state, &r->closed_form)))
    return stopped_before_table(w, p, r);
  record(r, SONINE_CONVERGE_STAGE_TABLE, table_of(w, p, r));
  if (r->stopped) return r->status;
  sonine_clear_error();
  if (record(r, SONINE_CONVERGE_STAGE_MODEL_STATE,
             sonine_reference_state(&r->table->reference->order[r->P], &r->paper_state,
                                    &r->state)))
    return r->status;
  sonine_clear_error();
  record(r, SONINE_CONVERGE_STAGE_ORDERS,
         sonine_converge_orders(w, p, &r->paper_state, r->table, r));
  if (r->stopped || !w->opt.nomega) return r->status;
  sonine_clear_error();
  const int st = record(r, SONINE_CONVERGE_STAGE_SPECTRUM, spectra(w, p, r));
  if (r->stopped) return r->status;
  /* the tail's own refusals are not the point's: silent, and the stage's error kept */
  sonine_error_handler_t *h = sonine_set_error_handler_off();
  spectra_best(w, p, r);
  sonine_clear_error();
  if (st) SONINE_ERROR(st, "%s", r->stage[SONINE_CONVERGE_STAGE_SPECTRUM].message);
  sonine_set_error_handler(h);
  return r->status;
}

int sonine_converge_corner_of(const sonine_converge_result *r, sonine_converge_corner *c) {
  if (!r || !c) return SONINE_ERROR(SONINE_EINVAL, "sonine_converge_corner_of: NULL argument");
  memset(c, 0, sizeof *c);
  c->eps0 = NAN;
  const sonine_table *t = r->table;
  const int table_ran =
      !r->stopped || r->stopped_at > SONINE_CONVERGE_STAGE_TABLE || r->table_kept;
  if (!table_ran || !t || !isfinite(t->eps0_minus_1)) return SONINE_SUCCESS;
  const size_t P = t->P_max, nv = t->n_valid[P - 2];
  if (nv < 1 || t->reference->order[P].P != P) return SONINE_SUCCESS;
  c->reference = t->reference->order[P];
  c->n_valid = nv;
  c->eps0 = t->eps0[(P - 2) * t->N_max + nv - 1];
  return SONINE_SUCCESS;
}

int sonine_converge_shifts(sonine_converge *w, const sonine_params *p,
                           const sonine_converge_corner *c, double *shift_reference,
                           double *shift_grain_model) {
  if (!w || !p || !c || !shift_reference || !shift_grain_model)
    return SONINE_ERROR(SONINE_EINVAL, "sonine_converge_shifts: NULL argument");
  *shift_reference = *shift_grain_model = NAN;
  if (c->n_valid == 0) return SONINE_SUCCESS;
  sonine_table_options to;
  sonine_table_options_default(&to);
  to.reference_model = w->opt.reference_model;
  to.grain_model = w->opt.grain_model;
  to.shifts = 1;
  return sonine_table_shifts_with(p, &to, w->table, &c->reference, c->n_valid, c->eps0,
                                  shift_reference, shift_grain_model);
}
