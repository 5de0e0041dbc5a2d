/* The (N, P) table: the reference state at every P fed to engine plans that the table keeps
 * across calls, with the grains' collision tensor (it depends on d and α only). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "reference/reference_internal.h"
#include "table/table_internal.h"
#include "sonine_errno.h"
#include "sonine_state.h"
#include "sonine_table.h"
#include "state/state_internal.h"

void sonine_table_options_default(sonine_table_options *opt) {
  if (!opt) return;
  opt->reference_model = SONINE_REFERENCE_FULL;
  opt->grain_model = SONINE_GRAIN_MODEL_SONINE;
  opt->shifts = 1;
}

static int check_sizes(size_t N_max, size_t P_max) {
  if (N_max < 1 || N_max > SONINE_ENGINE_N_TESTED)
    return SONINE_ERROR(SONINE_EDOM, "table order N_max = %zu is outside its valid range [1, %d]",
                        N_max, SONINE_ENGINE_N_TESTED);
  if (P_max < 2 || P_max > SONINE_REFERENCE_PMAX)
    return SONINE_ERROR(SONINE_EDOM, "table reference order P_max = %zu is outside its valid "
                        "range [2, %d]", P_max, SONINE_REFERENCE_PMAX);
  return SONINE_SUCCESS;
}

sonine_table_work *sonine_table_work_alloc(size_t N_max, size_t P_max) {
  if (check_sizes(N_max, P_max)) return NULL;
  sonine_table_work *w = calloc(1, sizeof *w);
  if (w) {
    w->N_max = N_max;
    w->P_max = P_max;
    w->gK = malloc((P_max + 1) * (P_max + 1) * (P_max + 1) * sizeof *w->gK);
    w->res = sonine_engine_result_alloc(N_max);
  }
  if (!w || !w->gK || !w->res) {
    sonine_table_work_free(w);
    SONINE_ERROR(SONINE_ENOMEM, "cannot allocate the workspace of a %zu x %zu order table",
                 N_max, P_max);
    return NULL;
  }
  return w;
}

void sonine_table_work_free(sonine_table_work *w) {
  if (!w) return;
  for (int d = 0; d < 2; d++)
    for (int g = 0; g < 2; g++)
      for (int c = 0; c < 2; c++) sonine_engine_free(w->plan[d][g][c]);
  for (int d = 0; d < 2; d++)
    for (size_t P = 0; P <= SONINE_REFERENCE_PMAX; P++) sonine_engine_free(w->plan_P[d][P]);
  free(w->gK);
  sonine_engine_result_free(w->res);
  free(w);
}

sonine_engine *sonine_table_work_plan(sonine_table_work *w, int d, int grains, int check) {
  if (d != 2 && d != 3) {
    SONINE_ERROR(SONINE_EDIM, "d = %d is outside its valid range {2, 3}", d);
    return NULL;
  }
  sonine_engine **e = &w->plan[d - 2][grains != 0][check != 0];
  if (!*e) {
    sonine_engine_options eo;
    sonine_engine_options_default(&eo);
    eo.grain_order = grains ? w->P_max : 0;
    eo.self_check = check;
    *e = sonine_engine_alloc(d, w->N_max, &eo);
  }
  return *e;
}

/* The plan of the table's column at P: the grains' series at P < P_max (without the
 * self-check) by a plan of grain_order P, built on first use; the corner P = P_max (with the
 * self-check) and the Maxwellian grains by sonine_table_work_plan. */
static sonine_engine *column_plan(sonine_table_work *w, int d, int grains, size_t P) {
  if (!grains || P >= w->P_max || (d != 2 && d != 3))
    return sonine_table_work_plan(w, d, grains, P >= w->P_max);
  sonine_engine **e = &w->plan_P[d - 2][P];
  if (!*e) {
    sonine_engine_options eo;
    sonine_engine_options_default(&eo);
    eo.grain_order = P;
    eo.self_check = 0;
    *e = sonine_engine_alloc(d, w->N_max, &eo);
  }
  return *e;
}

/* The grains' tensor for (d, α) at P_max, from the cache or computed once. */
static const double *table_grain_tensor(sonine_table_work *w, int d, double alpha, int *status) {
  *status = SONINE_SUCCESS;
  if (w->gK_d == d && w->gK_alpha == alpha) return w->gK;
  w->gK_d = 0;
  *status = sonine_reference_collision_tensor(d, 1.0, 0.5, alpha, 1.0, w->P_max, w->P_max,
                                              w->P_max, w->gK);
  if (*status) return NULL;
  w->gK_d = d;
  w->gK_alpha = alpha;
  return w->gK;
}

sonine_table *sonine_table_alloc_data(size_t N_max, size_t P_max) {
  if (check_sizes(N_max, P_max)) return NULL;
  sonine_table *t = calloc(1, sizeof *t);
  const size_t n = N_max * (P_max - 1);
  if (t) {
    t->N_max = N_max;
    t->P_max = P_max;
    t->D_star = malloc((4 * n + 2 * N_max) * sizeof *t->D_star);
    t->n_valid = calloc(P_max - 1, sizeof *t->n_valid);
    t->reference = malloc(sizeof *t->reference);
  }
  if (!t || !t->D_star || !t->n_valid || !t->reference) {
    sonine_table_free(t);
    SONINE_ERROR(SONINE_ENOMEM, "cannot allocate a %zu x %zu order table", N_max, P_max);
    return NULL;
  }
  t->lambda_star = t->D_star + n;
  t->eps = t->lambda_star + n;
  t->eps0 = t->eps + n;
  t->cond = t->eps0 + n;
  t->check = t->cond + N_max;
  return t;
}

sonine_table *sonine_table_alloc(size_t N_max, size_t P_max) {
  sonine_table *t = sonine_table_alloc_data(N_max, P_max);
  if (t && !(t->work = sonine_table_work_alloc(N_max, P_max))) {
    sonine_table_free(t);
    return NULL;
  }
  return t;
}

void sonine_table_free(sonine_table *t) {
  if (!t) return;
  free(t->D_star);
  free(t->n_valid);
  free(t->reference);
  sonine_table_work_free(t->work);
  free(t);
}

static double entry(const sonine_table *t, const double *v, size_t N, size_t P) {
  if (!t || N < 1 || N > t->N_max || P < 2 || P > t->P_max) return NAN;
  return v[(P - 2) * t->N_max + (N - 1)];
}

double sonine_table_eps0(const sonine_table *t, size_t N, size_t P) { return t ? entry(t, t->eps0, N, P) : NAN; }
double sonine_table_D_star(const sonine_table *t, size_t N, size_t P) { return t ? entry(t, t->D_star, N, P) : NAN; }
double sonine_table_lambda_star(const sonine_table *t, size_t N, size_t P) { return t ? entry(t, t->lambda_star, N, P) : NAN; }
double sonine_table_eps(const sonine_table *t, size_t N, size_t P) { return t ? entry(t, t->eps, N, P) : NAN; }

double sonine_table_tail_change(const double *re, const double *im, size_t n, size_t stride) {
  double m = 0.0;
  for (size_t k = n; k >= 2 && k + 2 > n; k--) {
    const size_t a = (k - 1) * stride, b = (k - 2) * stride;
    m = fmax(m, im ? hypot(re[a] - re[b], im[a] - im[b]) : fabs(re[a] - re[b]));
  }
  return m;
}

/* ε0 at order N on the reference ref with the given grain model; NaN if the engine does not
 * reach N there. */
static double corner_eps0(sonine_table_work *w, const sonine_params *p, const sonine_state *base,
                          const sonine_reference *ref, int grains, size_t N) {
  sonine_engine *e = sonine_table_work_plan(w, p->d, grains, 0);
  if (!e) return NAN;
  sonine_engine_result *res = w->res;
  int st = sonine_engine_solve_reference(e, p, base, ref, res);
  if ((st && st != SONINE_ELOSS) || res->n_valid < N) return NAN;
  return res->eps0[N - 1];
}

/* The shifts of the best estimate best = ε0 at order nv on the model's reference ref at P_max
 * (o's model and grains): ε0 at the corner under the other reference model (solved here) and
 * under the other grain model, minus best; NaN where the engine does not reach nv. */
static void shifts_on(sonine_table_work *w, const sonine_params *p, const sonine_table_options *o,
                      const double *gK, const sonine_state *base, const sonine_reference *ref,
                      size_t nv, double best, double *shift_reference, double *shift_grain_model) {
  sonine_reference alt;
  sonine_reference_options other;
  sonine_reference_options_default(&other);
  other.P = w->P_max;
  other.model = o->reference_model == SONINE_REFERENCE_FULL ? SONINE_REFERENCE_PAPER
                                                            : SONINE_REFERENCE_FULL;
  *shift_reference = *shift_grain_model = NAN;
  if (!ref_solve_tensor(p, &other, gK, &alt))
    *shift_reference = corner_eps0(w, p, base, &alt, o->grain_model, nv) - best;
  *shift_grain_model = corner_eps0(w, p, base, ref, !o->grain_model, nv) - best;
  sonine_clear_error();
}

/* The paper-level state of the engine's closures and μ, or its shell where the paper-level
 * state fails (sonine_table_compute_with). */
static int engine_base(const sonine_params *p, sonine_state *base) {
  int st = sonine_state_solve(p, base);
  if (st) {
    sonine_clear_error();
    st = sonine_internal_state_shell(p, base);
  }
  return st;
}

int sonine_table_shifts_with(const sonine_params *p, const sonine_table_options *opt,
                             sonine_table_work *w, const sonine_reference *ref, size_t nv,
                             double best, double *shift_reference, double *shift_grain_model) {
  if (!p || !opt || !w || !ref || !shift_reference || !shift_grain_model)
    return SONINE_ERROR(SONINE_EINVAL, "table shifts: NULL argument");
  *shift_reference = *shift_grain_model = NAN;
  if (nv < 1 || nv > w->N_max || ref->P != w->P_max)
    return SONINE_ERROR(SONINE_EINVAL, "table shifts: the corner (N = %zu, P = %zu) is not one "
                        "of this workspace (N in [1, %zu], P = %zu)", nv, ref->P, w->N_max,
                        w->P_max);
  int st = sonine_params_check(p);
  if (st) return st;
  const double *gK = table_grain_tensor(w, p->d, p->alpha, &st);
  if (st) return st;
  sonine_state base;
  if ((st = engine_base(p, &base))) return st;
  shifts_on(w, p, opt, gK, &base, ref, nv, best, shift_reference, shift_grain_model);
  return SONINE_SUCCESS;
}

int sonine_table_compute(const sonine_params *p, const sonine_table_options *opt, sonine_table *t) {
  if (!p || !t) return SONINE_ERROR(SONINE_EINVAL, "order table: NULL argument");
  if (!t->work) return SONINE_ERROR(SONINE_EINVAL, "order table: not from sonine_table_alloc");
  return sonine_table_compute_with(p, opt, t->work, t);
}

int sonine_table_compute_with(const sonine_params *p, const sonine_table_options *opt,
                              sonine_table_work *w, sonine_table *t) {
  if (!p || !t || !w) return SONINE_ERROR(SONINE_EINVAL, "order table: NULL argument");
  if (w->N_max != t->N_max || w->P_max != t->P_max)
    return SONINE_ERROR(SONINE_EINVAL, "order table: a workspace of %zu x %zu for a table of "
                        "%zu x %zu", w->N_max, w->P_max, t->N_max, t->P_max);
  sonine_table_options o;
  sonine_table_options_default(&o);
  if (opt) o = *opt;
  if (o.reference_model != SONINE_REFERENCE_PAPER && o.reference_model != SONINE_REFERENCE_FULL)
    return SONINE_ERROR(SONINE_EINVAL, "reference_model = %d is neither SONINE_REFERENCE_PAPER nor SONINE_REFERENCE_FULL",
                        o.reference_model);
  if (o.grain_model != SONINE_GRAIN_MODEL_MAXWELLIAN && o.grain_model != SONINE_GRAIN_MODEL_SONINE)
    return SONINE_ERROR(SONINE_EINVAL, "grain_model = %d is neither SONINE_GRAIN_MODEL_MAXWELLIAN nor SONINE_GRAIN_MODEL_SONINE",
                        o.grain_model);
  t->opt = o;
  const size_t N = t->N_max, Pm = t->P_max, n = N * (Pm - 1);
  for (size_t i = 0; i < 4 * n + 2 * N; i++) t->D_star[i] = NAN;
  memset(t->n_valid, 0, (Pm - 1) * sizeof *t->n_valid);
  t->eps0_minus_1 = t->eps0_error = t->eps0_change_N = t->eps0_change_P = NAN;
  t->shift_reference = t->shift_grain_model = NAN;
  t->consistent = Pm >= N + 1;
  t->reference_status = SONINE_SUCCESS;

  int st = sonine_params_check(p);
  if (st) return st;
  const double *gK = table_grain_tensor(w, p->d, p->alpha, &st);
  if (st) return st;
  sonine_reference_options ro;
  sonine_reference_options_default(&ro);
  ro.model = o.reference_model;
  ro.P = Pm;
  st = ref_series_solve_tensor(p, &ro, gK, t->reference);
  if (st && st != SONINE_ENOCONV) return st;
  t->reference_status = st;
  /* keep the series' own reason (which coefficients stopped decaying) for the final report */
  char reason[512] = "";
  if (st) snprintf(reason, sizeof reason, "%s", sonine_last_error());

  /* closures and μ for the engine; everything else comes from the reference at each P (so
   * that a failure of the paper-level state, e.g. the pole of its linearised c0 for heavy
   * intruders in the cooling system, does not refuse a reference that converged) */
  sonine_state base;
  int engine_status = engine_base(p, &base);
  sonine_engine_result *res = w->res;
  for (size_t P = 2; P <= Pm && !engine_status; P++) {
    if (t->reference->order[P].P != P) break; /* not solved (a diverging cooling series) */
    sonine_engine *e = column_plan(w, p->d, o.grain_model, P);
    if (!e) { engine_status = sonine_last_status_or(SONINE_ENOMEM); break; }
    st = sonine_engine_solve_reference(e, p, &base, &t->reference->order[P], res);
    if (st && st != SONINE_ELOSS) { engine_status = st; break; }
    if (st == SONINE_ELOSS && P == Pm) engine_status = st;
    t->n_valid[P - 2] = res->n_valid;
    if (P == Pm)
      for (size_t k = 0; k < N; k++) {
        t->cond[k] = res->cond[k];
        t->check[k] = res->check[k];
      }
    for (size_t k = 0; k < res->n_valid; k++) {
      const size_t i = (P - 2) * N + k;
      t->D_star[i] = res->D_star[k];
      t->lambda_star[i] = res->lambda_star[k];
      t->eps[i] = res->eps[k];
      t->eps0[i] = res->eps0[k];
    }
  }
  if (engine_status && engine_status != SONINE_ELOSS) return engine_status;
  char loss[512] = "";
  if (engine_status) snprintf(loss, sizeof loss, "%s", sonine_last_error());

  /* best estimate from the last valid corner */
  const size_t nv = t->n_valid[Pm - 2];
  if (nv >= 1) {
    const double *row = t->eps0 + (Pm - 2) * N; /* fixed P = P_max, along N */
    t->eps0_minus_1 = row[nv - 1] - 1.0;
    t->eps0_change_N = sonine_table_tail_change(row, NULL, nv, 1);
    /* along P at N = nv: only the P whose engine run reached nv */
    double colv[SONINE_REFERENCE_PMAX + 1];
    size_t m = 0;
    for (size_t P = 2; P <= Pm; P++)
      if (t->n_valid[P - 2] >= nv) colv[m++] = t->eps0[(P - 2) * N + nv - 1];
    t->eps0_change_P = sonine_table_tail_change(colv, NULL, m, 1);
    t->eps0_error = t->eps0_change_N + t->eps0_change_P;
    if (o.shifts)
      shifts_on(w, p, &o, gK, &base, &t->reference->order[Pm], nv, row[nv - 1],
                &t->shift_reference, &t->shift_grain_model);
  }
  if (engine_status == SONINE_ELOSS && nv == 0)
    return SONINE_ERROR(SONINE_ELOSS, "order table: no engine order is reliable at P = %zu (%s)", Pm, loss);
  if (engine_status == SONINE_ELOSS)
    return SONINE_ERROR(SONINE_ELOSS, "order table: the engine is reliable only to N = %zu at P = %zu (%s)",
                        nv, Pm, loss);
  if (t->reference_status)
    return SONINE_ERROR(SONINE_ENOCONV, "order table: %s", reason);
  return SONINE_SUCCESS;
}
