/* Batch evaluation for the Python extension: the loop over parameter points lives in C so that
 * a numpy sweep costs one foreign call, made with the GIL released. */
#include "sonine_py.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sonine.h"
#include "sonine_py_closures.h"
#include "sonine_py_internal.h"

static double field_at(const sonine_py_field *f, size_t i) { return f->values[i * f->stride]; }

static void point_params(const sonine_py_points *pts, size_t i, sonine_params *p) {
  sonine_params_default(p);
  for (size_t k = 0; k < SONINE_PARAMS_COUNT; k++)
    if (pts->f[k].values) sonine_params_set(p, k, field_at(&pts->f[k], i));
  /* alpha0 left out means "same as alpha", the paper's common case. */
  if (!pts->f[SONINE_PARAMS_ALPHA0].values) sonine_params_follow_alpha(p);
  sonine_closure *cl[4] = {&p->chi, &p->chi0, &p->R, &p->R0};
  for (int k = 0; k < 4; k++)
    if (pts->closure_ctx[k]) *cl[k] = (sonine_closure){SONINE_CLOSURE_FUNCTION, 0.0,
                                                        sonine_py_closure_call, pts->closure_ctx[k]};
}

sonine_error_handler_t *sonine_py_enter(sonine_py_error *err) {
  sonine_error_handler_t *previous = sonine_set_error_handler_off();
  char *const messages = err->messages;
  const size_t size = err->message_size;
  memset(err, 0, sizeof *err);
  err->messages = messages;
  err->message_size = size;
  sonine_clear_error();
  return previous;
}

/* Point i's message into the caller's per-point messages, where it asked for them. */
static void error_keep(sonine_py_error *err, size_t i, int st) {
  if (!err->messages || err->message_size == 0) return;
  const char *msg = sonine_last_error();
  snprintf(err->messages + i * err->message_size, err->message_size, "%s",
           msg[0] ? msg : sonine_strerror(st));
}

void sonine_py_error_set(sonine_py_error *err, size_t i, int st) {
  err->status = st;
  err->index = i;
  err->nfailed = 1;
  const char *msg = sonine_last_error();
  snprintf(err->message, sizeof err->message, "%s", msg[0] ? msg : sonine_strerror(st));
  error_keep(err, i, st);
}

void sonine_py_error_note(sonine_py_error *err, size_t i, int st) {
  const size_t nfailed = err->nfailed;
  if (nfailed == 0)
    sonine_py_error_set(err, i, st);
  else
    error_keep(err, i, st);
  err->nfailed = nfailed + 1;
  /* the next failure's message is its own, not this one's (a status without a message
     reads as the status's words) */
  sonine_clear_error();
}

size_t sonine_py_error_all(sonine_py_error *err, size_t n) {
  const int st = sonine_last_status_or(SONINE_ENOMEM);
  sonine_py_error_set(err, 0, st);
  for (size_t i = 1; i < n; i++) error_keep(err, i, st);
  err->nfailed = n;
  return n;
}

/* The table options of the batches: the defaults with the model and the grain model. */
static sonine_table_options table_options(int reference_model, int grain_model) {
  sonine_table_options o;
  sonine_table_options_default(&o);
  o.reference_model = reference_model;
  o.grain_model = grain_model;
  return o;
}

/* Orders above the engine's tested range always fail with SONINE_ELOSS: not offered. */
size_t sonine_py_max_order(void) { return SONINE_ENGINE_N_TESTED; }

static int eval_point(const sonine_params *p, size_t i, size_t n, sonine_py_out *out) {
  sonine_state s;
  int st = sonine_state_solve(p, &s);
  if (st) return st;
  if (out->state) {
    const double v[SONINE_PY_NSTATE] = {s.T_star, s.c, s.tau0, s.c0, s.gamma_star,
                                        s.gamma0_star, s.closures.chi, s.closures.chi0,
                                        s.closures.R, s.closures.R0};
    for (int k = 0; k < SONINE_PY_NSTATE; k++) out->state[k * n + i] = v[k];
  }
  if (out->closed) {
    sonine_closed_form cf;
    if ((st = sonine_closed_form_eval(p, &s, &cf))) return st;
    const double v[SONINE_PY_NCLOSED] = {cf.nu1, cf.nu2, cf.nu3, cf.nu4, cf.D1, cf.D2,
                                         cf.lambda1, cf.lambda2, cf.eps_2, cf.eps0_2,
                                         cf.eps_1, cf.eps0_1};
    for (int k = 0; k < SONINE_PY_NCLOSED; k++) out->closed[k * n + i] = v[k];
  }
  if (out->ratio) {
    double v[SONINE_PY_NRATIO];
    if ((st = sonine_closed_form_elastic_ratio(p, out->ratio_order, &v[0], &v[1]))) return st;
    for (int k = 0; k < SONINE_PY_NRATIO; k++) out->ratio[k * n + i] = v[k];
  }
  return SONINE_SUCCESS;
}

static void fill_nan(size_t i, size_t n, sonine_py_out *out) {
  if (out->state)
    for (int k = 0; k < SONINE_PY_NSTATE; k++) out->state[k * n + i] = NAN;
  if (out->closed)
    for (int k = 0; k < SONINE_PY_NCLOSED; k++) out->closed[k * n + i] = NAN;
  if (out->ratio)
    for (int k = 0; k < SONINE_PY_NRATIO; k++) out->ratio[k * n + i] = NAN;
}

size_t sonine_py_eval(const sonine_py_points *pts, sonine_py_out *out, int stop_on_error,
                      sonine_py_error *err) {
  sonine_error_handler_t *previous = sonine_py_enter(err);
  for (size_t i = 0; i < pts->n; i++) {
    sonine_params p;
    point_params(pts, i, &p);
    sonine_clear_error();
    int st = eval_point(&p, i, pts->n, out);
    if (out->status) out->status[i] = st;
    if (st == SONINE_SUCCESS) continue;
    sonine_py_error_note(err, i, st);
    if (stop_on_error) break;
    fill_nan(i, pts->n, out);
  }
  sonine_set_error_handler(previous);
  return err->nfailed;
}

/* ---- the one-point pipeline (sonine_converge.h) over a batch ---- */

struct sonine_py_converge_ws {
  sonine_converge *w;
  sonine_converge_result *r;
};

sonine_py_converge_ws *sonine_py_converge_alloc(const sonine_converge_options *o,
                                                sonine_py_error *err) {
  sonine_error_handler_t *previous = sonine_py_enter(err);
  sonine_py_converge_ws *ws = calloc(1, sizeof *ws);
  if (ws && (ws->w = sonine_converge_alloc(o))) ws->r = sonine_converge_result_alloc(ws->w);
  if (!ws || !ws->r) {
    if (!ws) SONINE_ERROR(SONINE_ENOMEM, "cannot allocate a converge workspace");
    sonine_py_error_set(err, 0, sonine_last_status_or(SONINE_ENOMEM));
    sonine_py_converge_free(ws);
    ws = NULL;
  }
  sonine_set_error_handler(previous);
  return ws;
}

void sonine_py_converge_free(sonine_py_converge_ws *ws) {
  if (!ws) return;
  sonine_converge_result_free(ws->r);
  sonine_converge_free(ws->w);
  free(ws);
}

size_t sonine_py_converge_field_size(const sonine_py_converge_ws *ws, size_t field) {
  return ws ? sonine_converge_field_size(ws->r, field) : 0;
}

size_t sonine_py_converge(const sonine_py_points *pts, sonine_py_converge_ws *ws,
                          const int *fields, size_t nfields, double *values, int *status,
                          void *corners, int stop_on_error, sonine_py_error *err) {
  sonine_error_handler_t *previous = sonine_py_enter(err);
  size_t stride = 0;
  for (size_t f = 0; f < nfields; f++) stride += sonine_converge_field_size(ws->r, (size_t)fields[f]);
  for (size_t i = 0; i < pts->n; i++) {
    sonine_params p;
    point_params(pts, i, &p);
    int st = sonine_converge_point(ws->w, &p, ws->r);
    if (status) status[i] = st;
    if (corners) sonine_converge_corner_of(ws->r, (sonine_converge_corner *)corners + i);
    double *v = values + i * stride;
    if (st == SONINE_SUCCESS) {
      for (size_t f = 0; f < nfields; f++) v += sonine_converge_field_get(ws->r, (size_t)fields[f], v);
      continue;
    }
    /* a point whose result is not a success is a failure here (ELOSS, ENOCONV included); a
     * partial result (no stage stopped) keeps its valid values, NaN beyond (the fields'
     * rule: orders past n_valid, refused frequencies), as the tools print it */
    SONINE_ERROR(st, "%s", ws->r->message);
    sonine_py_error_note(err, i, st);
    if (stop_on_error) break;
    if (!ws->r->stopped) {
      for (size_t f = 0; f < nfields; f++) v += sonine_converge_field_get(ws->r, (size_t)fields[f], v);
      continue;
    }
    for (size_t k = 0; k < stride; k++) v[k] = NAN;
  }
  sonine_set_error_handler(previous);
  return err->nfailed;
}

size_t sonine_py_corner_size(void) { return sizeof(sonine_converge_corner); }

size_t sonine_py_converge_shifts(const sonine_py_points *pts, sonine_py_converge_ws *ws,
                                 const void *corners, double *shifts, int *status,
                                 int stop_on_error, sonine_py_error *err) {
  sonine_error_handler_t *previous = sonine_py_enter(err);
  const sonine_converge_corner *c = corners;
  for (size_t i = 0; i < pts->n; i++) {
    sonine_params p;
    point_params(pts, i, &p);
    const int st = sonine_converge_shifts(ws->w, &p, &c[i], &shifts[2 * i], &shifts[2 * i + 1]);
    if (status) status[i] = st;
    if (st == SONINE_SUCCESS) continue;
    sonine_py_error_note(err, i, st);
    if (stop_on_error) break;
  }
  sonine_set_error_handler(previous);
  return err->nfailed;
}

sonine_dsmc *sonine_py_dsmc_open(const sonine_py_points *pts, size_t i,
                                 const sonine_dsmc_options *o, sonine_dsmc **keep, int *phase,
                                 int *st) {
  sonine_params p;
  point_params(pts, i, &p);
  if (keep) *keep = NULL;
  if (phase) *phase = 0;
  sonine_dsmc *w = sonine_dsmc_alloc(&p, o);
  *st = w ? SONINE_SUCCESS : sonine_last_status_or(SONINE_ENOMEM);
  return w;
}

void sonine_py_dsmc_close(sonine_dsmc *w, int st, sonine_dsmc **keep) {
  if (keep && w && (st == SONINE_SUCCESS || st == SONINE_EINTR))
    *keep = w;
  else
    sonine_dsmc_free(w);
}

int sonine_py_dsmc_run(const sonine_py_points *pts, size_t i, const sonine_dsmc_options *o,
                       sonine_dsmc_result *r, sonine_py_error *err, sonine_dsmc **keep,
                       int *phase) {
  sonine_error_handler_t *previous = sonine_py_enter(err);
  int st;
  sonine_dsmc *w = sonine_py_dsmc_open(pts, i, o, keep, phase, &st);
  if (w) {
    if (phase) *phase = 1;
    st = sonine_dsmc_run(w, r);
  }
  if (st) sonine_py_error_set(err, i, st);
  sonine_py_dsmc_close(w, st, keep);
  sonine_set_error_handler(previous);
  return st;
}

size_t sonine_py_ratio(const sonine_py_points *pts, sonine_py_ratio_out *out, int stop_on_error,
                       sonine_py_error *err) {
  sonine_error_handler_t *previous = sonine_py_enter(err);
  sonine_table *t = sonine_table_alloc(out->order, out->ref_order);
  if (!t) {
    sonine_set_error_handler(previous);
    return sonine_py_error_all(err, pts->n);
  }
  const sonine_table_options opt = table_options(out->reference_model, out->grain_model);
  const size_t n = pts->n;
  for (size_t i = 0; i < n; i++) {
    sonine_params p;
    point_params(pts, i, &p);
    sonine_clear_error();
    double v[SONINE_PY_NRATIO];
    int st = sonine_table_elastic_ratio(&p, &opt, t, &v[0], &v[1]);
    if (out->status) out->status[i] = st;
    for (int k = 0; k < SONINE_PY_NRATIO; k++) out->ratio[k * n + i] = st ? NAN : v[k];
    if (st == SONINE_SUCCESS) continue;
    sonine_py_error_note(err, i, st);
    if (stop_on_error) break;
  }
  sonine_table_free(t);
  sonine_set_error_handler(previous);
  return err->nfailed;
}

void sonine_py_point_values(const sonine_py_points *pts, double *out) {
  const size_t n = pts->n;
  for (size_t i = 0; i < n; i++) {
    sonine_params p;
    point_params(pts, i, &p);
    for (size_t k = 0; k < SONINE_PARAMS_COUNT; k++) sonine_params_get(&p, k, &out[k * n + i]);
  }
}

int sonine_py_params_check(const double *values, sonine_py_error *err) {
  sonine_error_handler_t *previous = sonine_py_enter(err);
  sonine_params p;
  sonine_params_default(&p);
  int st = SONINE_SUCCESS;
  for (size_t k = 0; k < SONINE_PARAMS_COUNT && !st; k++)
    if (!isnan(values[k])) st = sonine_params_set(&p, k, values[k]);
  if (isnan(values[SONINE_PARAMS_ALPHA0])) sonine_params_follow_alpha(&p);
  sonine_closure_values cv;
  if (!st) st = sonine_params_check(&p);
  if (!st) st = sonine_params_closures_eval(&p, &cv);
  if (st) sonine_py_error_set(err, 0, st);
  sonine_set_error_handler(previous);
  return st;
}

/* For the other batch entry points (pycffi/csrc/sonine_py_spectrum.c). */
void sonine_py_point_params(const sonine_py_points *pts, size_t i, sonine_params *p) {
  point_params(pts, i, p);
}
