/* sonine-converge: the steady state and the Sonine-order transport of intruders for one
 * parameter point or a sweep: closed forms (orders 1, 2), the arbitrary-order engine's
 * convergence table in N, and optionally the (N, P) table over the reference-state order. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sonine.h"
#include "sonine_engine.h"
#include "sonine_reference.h"
#include "sonine_table.h"
#include "tool_buf.h"
#include "tool_number.h"
#include "tool_opts.h"
#include "tool_phys.h"
#include "tool_mpi.h"
#include "tool_progress.h"
#include "tool_spectrum.h"
#include "tool_table.h"

#define PROG "sonine-converge"

enum { EXIT_NUMERIC = TOOL_EXIT_NUMERIC };
enum {
  OPT_ORDER = 256, OPT_ESTIMATOR, OPT_SAMPLES, OPT_REPLICAS, OPT_SEED, OPT_REFERENCE,
  OPT_REF_ORDER, OPT_GRAIN_MODEL, OPT_GRAINS_FORMER, OPT_GRAINS_OLD, OPT_TABLE, OPT_OMEGA
};

typedef struct {
  sonine_converge_options lo; /* the library's options (--order, --reference, --ref-order,
                                 --grain-model, --estimator, --samples, --replicas, --seed) */
  tool_format fmt;
  int mc_option_given;     /* --samples, --replicas or --seed seen (name in mc_option) */
  const char *mc_option;
  int show_table;          /* --table: print the (N, P) grid of ε0 - 1 */
  tool_sweep omega;        /* --omega: frequencies of the spectra (n = 0: none) */
} converge_opts;

/* One parameter point and everything computed for it: the library's result. */
typedef sonine_converge_result converge_point;

/* The quantities of the orders, in the order of the text tables' columns. */
enum { Q_D, Q_LAMBDA, Q_EPS, Q_EPS0 };

static const double *q_value(const converge_point *pt, int q) {
  const double *v[4] = {pt->D_star, pt->lambda_star, pt->eps, pt->eps0};
  return v[q];
}

static const double *q_error(const converge_point *pt, int q) {
  const double *v[4] = {pt->D_star_err, pt->lambda_star_err, pt->eps_err, pt->eps0_err};
  return v[q];
}

#define ST(pt, k) ((pt)->stage[SONINE_CONVERGE_STAGE_##k])

static void help_json_shape(FILE *out);
static void help_fields(FILE *out);

static void usage(FILE *out) {
  sonine_converge_options def;
  sonine_converge_options_default(&def);
  fputs("Usage: " PROG " [OPTION]...\n"
        "Steady homogeneous state of grains and intruders in a granular suspension, and the\n"
        "intruders' diffusion D* and mobility λ* with the Einstein ratios ε = D/(T_b λ) and\n"
        "ε0 = D/(T0 λ): closed forms at Sonine orders 1, 2 (§4 and App. B of the paper) and the\n"
        "Sonine engine at every order 1..N.  Without options: the paper's default case (d = 3,\n"
        "φ = 0.1, T_b* = 1, σ0 = σ, m0/m = 0.5, α = α0 = 0.5) at N = 10.\n\n",
        out);
  tool_phys_help(out);
  fprintf(out,
          "  The overrides (--gamma-star, --gamma0-star, --tau0, --c0, --c) enter the state,\n"
          "  hence the closed forms, the engine and the reference table alike.\n\n"
          "Sonine engine:\n"
          "  --order N          largest Sonine order of D and λ, 1 <= N <= %d (default %zu).  Orders the\n"
          "                     engine refuses (ill-conditioned or failing its quadrature\n"
          "                     self-check) are reported on stderr and in JSON notes, never\n"
          "                     printed as numbers, and give exit status 1\n"
          "  --estimator E      exact (default: exact Gauss rules), mc (collision integrals with\n"
          "                     the collision direction and the pair's centre of mass sampled by\n"
          "                     pseudo-random numbers) or sobol (randomly shifted Sobol points);\n"
          "                     mc and sobol give every value a standard error from independent\n"
          "                     replicas, and cost in proportion to samples x replicas.  The best\n"
          "                     estimate of ε0 - 1 below always uses the exact rules\n"
          "  --samples K        mc/sobol: samples per replica, 2 <= K <= %d (default %zu)\n"
          "  --replicas R       mc/sobol: independent replicas, 2 <= R <= %d (default %zu); the\n"
          "                     error is the spread of the R replica solutions over √R\n"
          "  --seed S           mc/sobol: base seed, 0 <= S <= %lu (default %lu)\n\n"
          "Model (the full model is the default; each option names one of the paper's\n"
          "approximations):\n"
          "  --reference M      full (default: the reference distributions of grains and\n"
          "                     intruders solved to Sonine order P with every nonlinear term) or\n"
          "                     paper (the moment equations linearised in the coefficients, as\n"
          "                     the paper; at P = 2 it is the paper's state)\n"
          "  --ref-order P      Sonine order of the reference state, 2 <= P <= %d (default\n"
          "                     N + 1, at most %d: order N needs b_p up to p = N + 1)\n"
          "  --grain-model G    sonine (default: the grains' Sonine series a_2..a_P inside the\n"
          "                     collision integrals too) or maxwellian (Maxwellian grains there,\n"
          "                     as the paper)\n"
          "  --table            print the (N, P) table of ε0 - 1 (P = 2..P) instead of the\n"
          "                     order table (text), add it as \"table\" (JSON) or as rows with\n"
          "                     P < P_max (CSV)\n"
          "  --omega LIST       reduced frequencies ω* = ω/ν >= 0 (a list or a sweep, as the\n"
          "                     parameters): the frequency-resolved Einstein relation on the same\n"
          "                     model and state as the orders, D*(ω), λ*(ω) (transforms of the\n"
          "                     velocity autocorrelation and of the response to a force impulse,\n"
          "                     reduced as D*, λ*) and ε0(ω) = Re D*/(τ0 Re λ*) = T_eff(ω)/T0,\n"
          "                     ε(ω) = T_eff(ω)/T_b at every order: JSON key \"spectrum\", a list\n"
          "                     of {omega, N, D_re, D_im, lambda_re, lambda_im, eps0, eps}, and\n"
          "                     \"spectrum_best\", per frequency the corner (N, P) with the\n"
          "                     truncation errors of ε0(ω), ε(ω), D*(ω), λ*(ω); CSV: one row per\n"
          "                     (point, ω) of spectrum_best (instead of the rows per order); text\n"
          "                     (one point): a table at the largest order (docs/spectrum.md);\n"
          "                     with the exact estimator only (the spectra solve its matrix)\n"
          "  Every point solves the (N, P) table of the model: the best estimate of ε0 - 1 is\n"
          "  its corner (N, P), the error its tail (truncation in N and P only), and beside it\n"
          "  the shift that switching --reference or --grain-model would cause.\n\n",
          SONINE_ENGINE_N_TESTED, def.order, SONINE_ENGINE_MC_SAMPLES_MAX, def.samples,
          SONINE_ENGINE_MC_REPLICAS_MAX, def.replicas, SONINE_ENGINE_MC_SEED_MAX, def.seed,
          SONINE_REFERENCE_PMAX, SONINE_REFERENCE_PMAX);
  fputs("Output:\n"
        "  --format F         text (default), csv or json:\n"
        "                     text, one point: a header block with the model, its state, the\n"
        "                       paper's state and closed forms, then one row per order N with\n"
        "                       D*, λ*, ε, ε0 - 1 and the change Δ of each from order N - 1\n"
        "                       (with --table: the table of ε0 - 1, rows N, columns P), then the\n"
        "                       best estimate with its error, the shifts, the reference verdict;\n"
        "                     text, a sweep: one row per point with the state, the order-N\n"
        "                       values and their change from order N - 1, the best ε0 - 1, its\n"
        "                       error and the two shifts;\n"
        "                     csv: one row per (point, N), and with --table also one per\n"
        "                       (point, N, P < P_max); params, state, paper_state and\n"
        "                       closed_form repeated (the columns: Fields below); with\n"
        "                       --omega instead one row per (point, ω): the params, then\n"
        "                       spectrum_best.* (the JSON's keys), note, error.*;\n"
        "                     json: a list, one object per point, its keys in this order:\n",
        out);
  help_json_shape(out);
  fputs("  Ctrl-C during a sweep stops it after the point in progress and prints the points\n"
        "  done (text: a note \"INTERRUPTED: the first k of n points\"; CSV and JSON: their\n"
        "  rows), says so on stderr and exits 1.\n", out);
  tool_opts_help_common(out);
  help_fields(out);
  fputs("\nUnits: T* = T/(m σ² γ_St²); D* = m0 ν D/(T n0), λ* = m0 ν λ/n0 as in (4.26).\n"
        "A progress line is shown on stderr during long sweeps when stderr is a terminal.\n"
        "Under mpirun (or srun) the points of a sweep are shared out over the ranks as they\n"
        "finish, and rank 0 prints the same bytes as one process (docs/mpi.md).\n\n"
        "Exit status: 0 success; 1 a point failed numerically, the engine refused some of\n"
        "the requested orders, or the reference series does not converge (reported on\n"
        "stderr and, in JSON, as an error object or notes; the other points are still\n"
        "computed); 2 bad option or value (nothing is computed).\n",
        out);
}

#define COUNT(a) (sizeof(a) / sizeof((a)[0]))

#define estimator_name sonine_converge_estimator_name
#define model_name sonine_converge_reference_name
#define grain_model_name sonine_converge_grain_model_name

/* Text of a value with its standard error ("0.2967 ± 3.1e-06"), or the plain value. */
static void value_text(char *buf, size_t len, double v, const double *err, int digits) {
  if (err) snprintf(buf, len, "%.*g ± %.2g", digits, v, *err);
  else snprintf(buf, len, "%.*g", digits, v);
}

/* The reference series' verdict in words. */
static void reference_verdict(const sonine_table *tab, char *buf, size_t len) {
  const sonine_reference_series *r = tab->reference;
  if (tab->reference_status == SONINE_SUCCESS && tab->P_max < 5)
    snprintf(buf, len, "converging (no envelope ratio below P = 5: judged by the decay of T*, "
                       "T0/T and the coefficients only)");
  else if (tab->reference_status == SONINE_SUCCESS)
    snprintf(buf, len, "converging (the last coefficients still decay: envelope ratios a %.3g, b %.3g)",
             r->a_ratio, r->b_ratio);
  else
    snprintf(buf, len,
             "SONINE_ENOCONV (%s): the coefficients stop decaying by P = %zu (envelope ratios "
             "a %.3g, b %.3g)%s",
             sonine_strerror(SONINE_ENOCONV), tab->P_max, r->a_ratio, r->b_ratio,
             r->T_over_Tb < 0.5 ? "; T/T_b < 1/2, where the series cannot converge in L²(f_M)" : "");
}

/* ---------------------------------------------------------------------------------------- */
/* JSON objects nested in a point's object */

/* The keys json_engine and json_reference write, for the help. */
#define ENGINE_SHAPE "{estimator, N, n_valid, cond[], check[]; mc/sobol also samples, replicas, seed}"
#define REFERENCE_SHAPE                                                                        \
  "{model, order, grain_model, a[], b[], T_star, T0_over_T, converging, verdict, dT_rel, "          \
  "dT0_over_T, a_last, b_last, a_ratio, b_ratio, T_over_Tb, consistent}"

static void json_engine(tool_buf *b, const converge_opts *co, const converge_point *pt) {
  tool_buf_printf(b, "{\"estimator\": \"%s\", \"N\": %zu, \"n_valid\": %zu, \"cond\": ",
                  estimator_name(co->lo.estimator), pt->N, pt->n_valid);
  tool_buf_json_list(b, pt->cond, pt->n_valid);
  tool_buf_printf(b, ", \"check\": ");
  tool_buf_json_list(b, pt->check, pt->n_valid);
  if (co->lo.estimator != SONINE_CONVERGE_EXACT)
    tool_buf_printf(b, ", \"samples\": %zu, \"replicas\": %zu, \"seed\": %lu", co->lo.samples,
                    co->lo.replicas, co->lo.seed);
  tool_buf_printf(b, "}");
}

static void json_reference(tool_buf *b, const converge_opts *co, const sonine_table *tab) {
  const sonine_reference_series *rs = tab->reference;
  const sonine_reference *r = &rs->order[tab->P_max];
  char verdict[512];
  reference_verdict(tab, verdict, sizeof verdict);
  tool_buf_printf(b, "{\"model\": \"%s\", \"order\": %zu, \"grain_model\": \"%s\", \"a\": ",
                  model_name(co->lo.reference_model), tab->P_max, grain_model_name(co->lo.grain_model));
  tool_buf_json_list(b, r->a, r->P + 1);
  tool_buf_printf(b, ", \"b\": ");
  tool_buf_json_list(b, r->b, r->P + 1);
  tool_buf_printf(b, ", \"T_star\": ");
  tool_buf_json_num(b, r->T_star);
  tool_buf_printf(b, ", \"T0_over_T\": ");
  tool_buf_json_num(b, r->tau0);
  tool_buf_printf(b, ", \"converging\": %s, \"verdict\": ",
                  tab->reference_status == SONINE_SUCCESS ? "true" : "false");
  tool_buf_json_str(b, verdict);
  const double diag[] = {rs->dT_rel, rs->dtau0, rs->a_last, rs->b_last, rs->a_ratio, rs->b_ratio,
                         rs->T_over_Tb};
  static const char *const dkey[] = {"dT_rel", "dT0_over_T", "a_last", "b_last", "a_ratio",
                                     "b_ratio", "T_over_Tb"};
  for (size_t i = 0; i < COUNT(diag); i++) {
    tool_buf_printf(b, ", \"%s\": ", dkey[i]);
    tool_buf_json_num(b, diag[i]);
  }
  tool_buf_printf(b, ", \"consistent\": %s}", tab->consistent ? "true" : "false");
}

/* ---------------------------------------------------------------------------------------- */
/* The row schema: every output field once (tool_table.h).  Its views: */
enum {
  V_JSON = TOOL_IN_JSON,       /* JSON, one object per point */
  V_CSV = TOOL_IN_CSV,         /* CSV, one row per (point, N) and (point, N, P < P_max) */
  V_SWEEP = TOOL_IN_TEXT,      /* text of a sweep, one row per point */
  V_ORDERS = TOOL_IN_USER,     /* text of one point, one row per order N */
  V_JORDERS = TOOL_IN_USER << 1, /* JSON "orders" list, one object per N */
  V_JTABLE = TOOL_IN_USER << 2,  /* JSON "table" list, one object per (N, P) */
  V_ROW = V_CSV | V_ORDERS | V_JORDERS, /* per-order fields */
};
/* Conditions of columns (tool_column.need, .label_need). */
enum { C_SAMPLED = 1, C_N_ABOVE_1, C_VARIES0 = 100 /* + TOOL_PHYS_*: the option varies */ };

/* What a getter reads: a point, and for rows per order its N (and P for rows per (N, P)). */
typedef struct {
  const converge_opts *co;
  const converge_point *pt;
  size_t n, P;
  int per;   /* PER_POINT, PER_ORDER (N at P_max, from the engine orders) or PER_CELL ((N, P)) */
} row_ref;
enum { PER_POINT, PER_ORDER, PER_CELL };

typedef struct {
  const converge_opts *co;
  const tool_phys *ph;
} schema_ctx;

static int schema_test(int cond, const void *vctx) {
  const schema_ctx *c = vctx;
  if (cond == C_SAMPLED) return c->co->lo.estimator != SONINE_CONVERGE_EXACT;
  if (cond == C_N_ABOVE_1) return c->co->lo.order > 1;
  if (cond >= C_VARIES0) return c->ph && tool_phys_varies(c->ph, cond - C_VARIES0);
  return 1;
}

/* One object of a JSON list nested in a point's object: the columns of view for row r. */
static void json_row(tool_buf *b, unsigned view, const row_ref *r);

#define ROW(r) const row_ref *r = vrow
#define OK(r) (!(r)->pt->stopped)

static void set_num(tool_value *v, double x) { v->type = TOOL_VAL_NUM, v->num = x; }
static void set_int(tool_value *v, long x) { v->type = TOOL_VAL_INT, v->integer = x; }
static void set_str(tool_value *v, const char *s) { v->type = TOOL_VAL_STR, v->str = s; }
static void set_finite(tool_value *v, double x) {
  if (isfinite(x)) set_num(v, x);
}

static void g_state(const tool_column *c, const void *vrow, tool_value *v) {
  ROW(r);
  if (!OK(r)) return;
  const sonine_state *s = &r->pt->state;
  const double x[] = {s->T_star, s->c, s->tau0, s->c0, s->gamma_star, s->gamma0_star,
                      s->closures.chi, s->closures.chi0, s->closures.R, s->closures.R0};
  set_num(v, x[c->arg]);
}

static void g_paper(const tool_column *c, const void *vrow, tool_value *v) {
  ROW(r);
  if (!OK(r)) return;
  const sonine_state *s = &r->pt->paper_state;
  const double x[] = {s->T_star, s->c, s->tau0, s->c0, s->gamma_star, s->gamma0_star};
  set_num(v, x[c->arg]);
}

static void g_closed(const tool_column *c, const void *vrow, tool_value *v) {
  ROW(r);
  if (!OK(r)) return;
  const sonine_closed_form *cf = &r->pt->closed_form;
  const double x[] = {cf->nu1, cf->nu2, cf->nu3, cf->nu4, cf->D1,
                      cf->D2, cf->lambda1, cf->lambda2, cf->eps_2, cf->eps0_2};
  set_num(v, x[c->arg]);
}

static void g_N(const tool_column *c, const void *vrow, tool_value *v) {
  ROW(r);
  (void)c;
  if (OK(r) && r->per != PER_POINT) set_int(v, (long)r->n);
}

static void g_P(const tool_column *c, const void *vrow, tool_value *v) {
  ROW(r);
  (void)c;
  if (OK(r) && r->per != PER_POINT) set_int(v, (long)r->P);
}

/* Quantity q at the row's order: engine orders (PER_ORDER) or the (N, P) table (PER_CELL);
 * 0 where the order was refused. */
static int row_quantity(const row_ref *r, int q, double *x) {
  const converge_point *pt = r->pt;
  if (!OK(r)) return 0;
  if (r->per == PER_ORDER) {
    if (r->n < 1 || r->n > pt->n_valid) return 0;
    *x = q_value(pt, q)[r->n - 1];
    return 1;
  }
  if (r->per == PER_CELL) {
    const sonine_table *tab = pt->table;
    if (r->n < 1 || r->n > tab->n_valid[r->P - 2]) return 0;
    *x = q == Q_D ? sonine_table_D_star(tab, r->n, r->P)
         : q == Q_LAMBDA ? sonine_table_lambda_star(tab, r->n, r->P)
         : q == Q_EPS ? sonine_table_eps(tab, r->n, r->P) : sonine_table_eps0(tab, r->n, r->P);
    return 1;
  }
  return 0;
}

static void g_q(const tool_column *c, const void *vrow, tool_value *v) {
  double x;
  if (row_quantity(vrow, c->arg, &x)) set_num(v, x);
}

static void g_qerr(const tool_column *c, const void *vrow, tool_value *v) {
  ROW(r);
  if (OK(r) && r->per == PER_ORDER && r->pt->estimator != SONINE_CONVERGE_EXACT &&
      r->n <= r->pt->n_valid)
    set_num(v, q_error(r->pt, c->arg)[r->n - 1]);
}

static void g_engine_check(const tool_column *c, const void *vrow, tool_value *v) {
  ROW(r);
  if (OK(r) && r->per == PER_ORDER && r->n <= r->pt->n_valid)
    set_num(v, (c->arg ? r->pt->check : r->pt->cond)[r->n - 1]);
}

static void g_note(const tool_column *c, const void *vrow, tool_value *v) {
  ROW(r);
  (void)c;
  if (!OK(r)) return;
  if (r->per == PER_ORDER && r->n > r->pt->n_valid) set_str(v, ST(r->pt, ORDERS).message);
  if (r->per == PER_CELL && r->n > r->pt->table->n_valid[r->P - 2])
    set_str(v, ST(r->pt, TABLE).message[0] ? ST(r->pt, TABLE).message : "order refused");
}

/* The best estimate and the shifts of the named approximations (unset where not available):
 * arg 0 ε0, 1 its error, 2 the shift of --reference, 3 of --grain-model, 4 ε0 - 1. */
static void g_best(const tool_column *c, const void *vrow, tool_value *v) {
  ROW(r);
  if (!OK(r)) return;
  const sonine_table *tab = r->pt->table;
  switch (c->arg) {
  case 0: set_finite(v, 1.0 + tab->eps0_minus_1); break;
  case 1: if (isfinite(tab->eps0_minus_1)) set_num(v, tab->eps0_error); break;
  case 2: set_finite(v, tab->shift_reference); break;
  case 3: set_finite(v, tab->shift_grain_model); break;
  default: if (isfinite(tab->eps0_minus_1)) set_num(v, tab->eps0_minus_1); break;
  }
}

/* JSON lists and objects nested in a point's object. */
static void g_json(const tool_column *c, const void *vrow, tool_value *v) {
  ROW(r);
  if (!OK(r)) return;
  const converge_point *pt = r->pt;
  const converge_opts *co = r->co;
  tool_buf *b = v->text;
  switch (c->arg) {
  case 0: /* orders */
    tool_buf_printf(b, "[");
    for (size_t n = 1; n <= pt->n_valid; n++) {
      const row_ref rn = {co, pt, n, pt->table->P_max, PER_ORDER};
      tool_buf_printf(b, "%s", n > 1 ? ", " : "");
      json_row(b, V_JORDERS, &rn);
    }
    tool_buf_printf(b, "]");
    break;
  case 1: json_engine(b, co, pt); break;
  case 2: json_reference(b, co, pt->table); break;
  case 3: { /* the (N, P) table */
    if (!co->show_table) return;
    const sonine_table *tab = pt->table;
    int first = 1;
    tool_buf_printf(b, "[");
    for (size_t P = 2; P <= tab->P_max; P++)
      for (size_t N = 1; N <= tab->n_valid[P - 2] && N <= tab->N_max; N++) {
        const row_ref rc = {co, pt, N, P, PER_CELL};
        tool_buf_printf(b, "%s", first ? "" : ", ");
        json_row(b, V_JTABLE, &rc);
        first = 0;
      }
    tool_buf_printf(b, "]");
    break;
  }
  case 4: /* spectrum */
    if (!co->omega.n || !pt->spectrum) return;
    tool_spectrum_json(b, pt->spectrum);
    break;
  case 6: /* the spectra's best estimate and its truncation error */
    if (!co->omega.n || !pt->spectrum_best) return;
    tool_spectrum_best_json(b, pt);
    break;
  default: { /* notes: refused orders, a reference that does not converge, refused
               * frequencies of the spectrum */
    const char *m[3] = {ST(pt, ORDERS).message, ST(pt, TABLE).message,
                        ST(pt, SPECTRUM).message};
    if (!m[0][0] && !m[1][0] && !m[2][0]) return;
    tool_buf_printf(b, "[");
    int first = 1;
    for (int q = 0; q < 3; q++) {
      if (!m[q][0]) continue;
      tool_buf_printf(b, first ? "" : ", ");
      tool_buf_json_str(b, m[q]);
      first = 0;
    }
    tool_buf_printf(b, "]");
    break;
  }
  }
  v->type = TOOL_VAL_RAW;
  v->str = tool_buf_text(b);
}

/* Text columns: quantity arg at the sweep's order N (PER_POINT) or at the row's order, as a
 * number or "value ± stderr" (the column's digits); ε0 as ε0 - 1. */
static void g_text_value(const tool_column *c, const void *vrow, tool_value *v) {
  ROW(r);
  if (!OK(r)) return;
  const converge_point *pt = r->pt;
  const size_t n = r->per == PER_POINT ? r->co->lo.order : r->n;
  if (n < 1 || n > pt->n_valid) return;
  const double x = q_value(pt, c->arg)[n - 1] - (c->arg == Q_EPS0 ? 1.0 : 0.0);
  if (pt->estimator == SONINE_CONVERGE_EXACT) {
    set_num(v, x);
    return;
  }
  char buf[128];
  value_text(buf, sizeof buf, x, &q_error(pt, c->arg)[n - 1], c->digits);
  tool_buf_printf(v->text, "%s", buf);
  set_str(v, tool_buf_text(v->text));
}

/* Change of quantity arg from order n - 1 to n. */
static void g_text_delta(const tool_column *c, const void *vrow, tool_value *v) {
  ROW(r);
  if (!OK(r)) return;
  const double *x = q_value(r->pt, c->arg);
  const size_t n = r->per == PER_POINT ? r->co->lo.order : r->n;
  if (n > 1 && n <= r->pt->n_valid) set_num(v, x[n - 1] - x[n - 2]);
}

static void g_text_reference(const tool_column *c, const void *vrow, tool_value *v) {
  ROW(r);
  (void)c;
  if (OK(r))
    set_str(v, r->pt->table->reference_status == SONINE_SUCCESS ? "converging" : "ENOCONV");
}

static void g_text_note(const tool_column *c, const void *vrow, tool_value *v) {
  ROW(r);
  (void)c;
  if (!OK(r)) return;
  if (ST(r->pt, TABLE).status == SONINE_ELOSS) {
    set_str(v, "table orders refused");
  } else if (r->pt->n_valid < r->co->lo.order) {
    tool_buf_printf(v->text, "orders > %zu refused", r->pt->n_valid);
    set_str(v, tool_buf_text(v->text));
  }
}

static void g_error(const tool_column *c, const void *vrow, tool_value *v) {
  ROW(r);
  if (OK(r)) return;
  if (c->arg) set_str(v, r->pt->message);
  else set_int(v, r->pt->status);
}

#define V_POINT (V_JSON | V_CSV | V_SWEEP)
#define STATE(key, label, vary, i, unit) \
  {"state." key, label, unit, 0, V_POINT, 0, vary, g_state, i}
#define PAPER(key, i, unit) {"paper_state." key, NULL, unit, 0, V_JSON | V_CSV, 0, 0, g_paper, i}
#define CLOSED(key, i, unit) {"closed_form." key, NULL, unit, 0, V_JSON | V_CSV, 0, 0, g_closed, i}

/* One line per output field.  The order of the lines is the order of the keys in JSON, of the
 * columns in CSV and in the text tables. */
static const tool_column CONVERGE_COLUMNS[] = {
  STATE("T_star", "T*", 0, 0, "grains' temperature T* = T/(m σ² γ_St²) of the model's reference state"),
  STATE("c", "c", 0, 1, "grains' fourth cumulant c = a_2 of the model"),
  STATE("T0_over_T", "T0/T", 0, 2, "intruders' temperature over the grains' of the model"),
  STATE("c0", "c0", 0, 3, "intruders' fourth cumulant c0 = b_2 of the model"),
  STATE("gamma_star", "γ*", C_VARIES0 + TOOL_PHYS_GAMMA_STAR, 4, "grains' drag γ* = γ/ν"),
  STATE("gamma0_star", "γ0*", C_VARIES0 + TOOL_PHYS_GAMMA0_STAR, 5, "intruders' drag γ0* = γ0/ν"),
  STATE("chi", "χ", C_VARIES0 + TOOL_PHYS_CHI, 6, "grain-grain pair correlation at contact"),
  STATE("chi0", "χ0", C_VARIES0 + TOOL_PHYS_CHI0, 7, "intruder-grain pair correlation at contact"),
  STATE("R", "R", C_VARIES0 + TOOL_PHYS_R, 8, "grains' drag coefficient R of (2.19)"),
  STATE("R0", "R0", C_VARIES0 + TOOL_PHYS_R0, 9, "intruders' drag coefficient R0 of (3.17)"),
  PAPER("T_star", 0, "T* of the paper's state (2.15)-(3.15)"),
  PAPER("c", 1, "c of the paper's state"),
  PAPER("T0_over_T", 2, "T0/T of the paper's state"),
  PAPER("c0", 3, "c0 of the paper's state"),
  PAPER("gamma_star", 4, "γ* of the paper's state"),
  PAPER("gamma0_star", 5, "γ0* of the paper's state"),
  CLOSED("nu1", 0, "collision frequency ν_1* of (4.24) on the paper's state"),
  CLOSED("nu2", 1, "ν_2* of (4.24)"),
  CLOSED("nu3", 2, "ν_3* of (B.5)"),
  CLOSED("nu4", 3, "ν_4* of (B.5)"),
  CLOSED("D1", 4, "D* at the first Sonine order (4.27)"),
  CLOSED("D2", 5, "D* at the second Sonine order (B.9)"),
  CLOSED("lambda1", 6, "λ* at the first Sonine order (4.28)"),
  CLOSED("lambda2", 7, "λ* at the second Sonine order (B.10)"),
  CLOSED("eps_2", 8, "ε = D/(T_b λ) at the second order"),
  CLOSED("eps0_2", 9, "ε0 = D/(T0 λ) at the second order"),
  {"N", "N", "Sonine order of D and λ", 0, V_ROW | V_JTABLE, 0, 0, g_N, 0},
  {"P", NULL, "Sonine order of the reference state", 0, V_CSV | V_JTABLE, 0, 0, g_P, 0},
  {"D_star", NULL, "D* = m0 ν D/(T n0) (4.26)", 0, V_CSV | V_JORDERS | V_JTABLE, 0, 0, g_q, Q_D},
  {"lambda_star", NULL, "λ* = m0 ν λ/n0 (4.26)", 0, V_CSV | V_JORDERS | V_JTABLE, 0, 0, g_q, Q_LAMBDA},
  {"eps", NULL, "ε = D/(T_b λ)", 0, V_CSV | V_JORDERS | V_JTABLE, 0, 0, g_q, Q_EPS},
  {"eps0", NULL, "ε0 = D/(T0 λ)", 0, V_CSV | V_JORDERS | V_JTABLE, 0, 0, g_q, Q_EPS0},
  {"D_star_stderr", NULL, "mc/sobol: standard error of D*", 0, V_CSV | V_JORDERS, C_SAMPLED, 0, g_qerr, Q_D},
  {"lambda_star_stderr", NULL, "mc/sobol: standard error of λ*", 0, V_CSV | V_JORDERS, C_SAMPLED, 0, g_qerr, Q_LAMBDA},
  {"eps_stderr", NULL, "mc/sobol: standard error of ε", 0, V_CSV | V_JORDERS, C_SAMPLED, 0, g_qerr, Q_EPS},
  {"eps0_stderr", NULL, "mc/sobol: standard error of ε0", 0, V_CSV | V_JORDERS, C_SAMPLED, 0, g_qerr, Q_EPS0},
  {"cond", NULL, "condition number of the engine's matrix K_N", 0, V_CSV, 0, 0, g_engine_check, 0},
  {"check", NULL, "the engine's quadrature self-check (relative)", 0, V_CSV, 0, 0, g_engine_check, 1},
  {"orders", NULL, "list, one object per order N", 0, V_JSON, 0, 0, g_json, 0},
  {"engine", NULL, "the engine: estimator, N, orders accepted (n_valid), cond and check per order", 0, V_JSON, 0, 0, g_json, 1},
  {"reference", NULL, "the reference state at P and the verdict on its series", 0, V_JSON, 0, 0, g_json, 2},
  {"table", NULL, "list, one object per (N, P) of the table (--table)", 0, V_JSON, 0, 0, g_json, 3},
  {"eps0_best.value", NULL, "best estimate of ε0: the corner (N, P) of the table", 0, V_JSON | V_CSV, 0, 0, g_best, 0},
  {"eps0_best.error", NULL, "its error: truncation in N and P", 0, V_JSON | V_CSV, 0, 0, g_best, 1},
  {"eps0_best.shift_reference", NULL, "change of ε0 with the other --reference", 0, V_JSON | V_CSV, 0, 0, g_best, 2},
  {"eps0_best.shift_grain_model", NULL, "change of ε0 with the other --grain-model", 0, V_JSON | V_CSV, 0, 0, g_best, 3},
  {"spectrum", NULL, "the frequency-resolved D*(ω), λ*(ω), ε0(ω), ε(ω) at every order (--omega)", 0, V_JSON, 0, 0, g_json, 4},
  {"spectrum_best", NULL, "per frequency, the spectra at the corner (N, P) with their truncation errors, the rule of eps0_best (--omega)", 0, V_JSON, 0, 0, g_json, 6},
  {"notes", NULL, "messages on refused orders and frequencies and on a reference series that does not converge", 0, V_JSON, 0, 0, g_json, 5},
  {"note", NULL, "why the row has no values (the order was refused)", 0, V_CSV, 0, 0, g_note, 0},
  /* text tables: the order-N values of a sweep, the orders of one point */
  {"text.v0", "D*[{N}]", "D* at order N", 8, V_SWEEP, 0, 0, g_text_value, Q_D},
  {"text.d0", "ΔD*", "change of D* from order N - 1 to N", 3, V_SWEEP, 0, C_N_ABOVE_1, g_text_delta, Q_D},
  {"text.v1", "λ*[{N}]", "λ* at order N", 8, V_SWEEP, 0, 0, g_text_value, Q_LAMBDA},
  {"text.d1", "Δλ*", "change of λ* from order N - 1 to N", 3, V_SWEEP, 0, C_N_ABOVE_1, g_text_delta, Q_LAMBDA},
  {"text.v2", "ε[{N}]", "ε at order N", 8, V_SWEEP, 0, 0, g_text_value, Q_EPS},
  {"text.d2", "Δε", "change of ε from order N - 1 to N", 3, V_SWEEP, 0, C_N_ABOVE_1, g_text_delta, Q_EPS},
  {"text.v3", "ε0[{N}]-1", "ε0 - 1 at order N", 8, V_SWEEP, 0, 0, g_text_value, Q_EPS0},
  {"text.d3", "Δε0", "change of ε0 from order N - 1 to N", 3, V_SWEEP, 0, C_N_ABOVE_1, g_text_delta, Q_EPS0},
  {"text.D", "D*", "D* at order N", 10, V_ORDERS, 0, 0, g_text_value, Q_D},
  {"text.dD", "ΔD*", "change from order N - 1", 3, V_ORDERS, 0, 0, g_text_delta, Q_D},
  {"text.L", "λ*", "λ* at order N", 10, V_ORDERS, 0, 0, g_text_value, Q_LAMBDA},
  {"text.dL", "Δλ*", "change from order N - 1", 3, V_ORDERS, 0, 0, g_text_delta, Q_LAMBDA},
  {"text.E", "ε", "ε at order N", 10, V_ORDERS, 0, 0, g_text_value, Q_EPS},
  {"text.dE", "Δε", "change from order N - 1", 3, V_ORDERS, 0, 0, g_text_delta, Q_EPS},
  {"text.E0", "ε0-1", "ε0 - 1 at order N", 10, V_ORDERS, 0, 0, g_text_value, Q_EPS0},
  {"text.dE0", "Δε0", "change from order N - 1", 3, V_ORDERS, 0, 0, g_text_delta, Q_EPS0},
  {"text.best", "ε0-1(best)", "best estimate of ε0 - 1 (the corner of the (N, P) table)", 8, V_SWEEP, 0, 0, g_best, 4},
  {"text.best_err", "±", "its error (truncation in N and P)", 2, V_SWEEP, 0, 0, g_best, 1},
  {"text.shift_ref", "shift-ref", "change of ε0 with the other --reference", 2, V_SWEEP, 0, 0, g_best, 2},
  {"text.shift_grain_model", "shift-grain-model", "change of ε0 with the other --grain-model", 2, V_SWEEP, 0, 0, g_best, 3},
  {"text.ref", "reference", "verdict on the reference series", 0, V_SWEEP, 0, 0, g_text_reference, 0},
  {"text.note", "note", "orders the engine refused", 0, V_SWEEP, 0, 0, g_text_note, 0},
  {"error.status", NULL, "a failed point: its status (sonine_errno.h)", 0, V_JSON | V_CSV, 0, 0, g_error, 0},
  {"error.message", "error", "a failed point: the library's message", 0, V_POINT, 0, 0, g_error, 1},
};

static void json_row(tool_buf *b, unsigned view, const row_ref *r) {
  const schema_ctx sc = {r->co, NULL};
  tool_columns_json_object(b, CONVERGE_COLUMNS, COUNT(CONVERGE_COLUMNS), view, schema_test, &sc, r);
}

/* The JSON shape of a point as printed, from the schema. */
static void help_json_shape(FILE *out) {
  tool_buf b;
  tool_buf_init(&b);
  tool_buf_printf(&b, "params{");
  for (size_t i = 0; tool_phys_param_key(i); i++)
    tool_buf_printf(&b, "%s%s", i ? ", " : "", tool_phys_param_key(i) + strlen("params."));
  tool_buf_printf(&b, "}");
  for (size_t i = 0; i < COUNT(CONVERGE_COLUMNS); i++) {
    const tool_column *c = &CONVERGE_COLUMNS[i];
    if (!(c->in & V_JSON)) continue;
    const char *dot = strchr(c->key, '.');
    if (dot) {
      const size_t gl = (size_t)(dot - c->key);
      char group[64];
      snprintf(group, sizeof group, "%.*s", (int)gl, c->key);
      if (i > 0 && strncmp(CONVERGE_COLUMNS[i - 1].key, c->key, gl + 1) == 0)
        continue; /* the group is printed at its first key */
      const int err = strcmp(group, "error") == 0;
      tool_buf_printf(&b, ", %s%s{", err ? "a failed point: params and " : "", group);
      tool_columns_keys(&b, CONVERGE_COLUMNS, COUNT(CONVERGE_COLUMNS), V_JSON, group);
      tool_buf_printf(&b, "}%s", err ? " only" : "");
      continue;
    }
    tool_buf_printf(&b, ", %s", c->key);
    switch (c->arg) {
    case 0:
      tool_buf_printf(&b, "[{");
      tool_columns_keys(&b, CONVERGE_COLUMNS, COUNT(CONVERGE_COLUMNS), V_JORDERS, NULL);
      tool_buf_printf(&b, "}] (the stderr keys with mc/sobol)");
      break;
    case 1: tool_buf_printf(&b, "%s", ENGINE_SHAPE); break;
    case 2: tool_buf_printf(&b, "%s", REFERENCE_SHAPE); break;
    case 3:
      tool_buf_printf(&b, "[{");
      tool_columns_keys(&b, CONVERGE_COLUMNS, COUNT(CONVERGE_COLUMNS), V_JTABLE, NULL);
      tool_buf_printf(&b, "}] (with --table)");
      break;
    case 4:
      tool_buf_printf(&b, "[{omega, N, D_re, D_im, lambda_re, lambda_im, eps0, eps}] (with "
                          "--omega)");
      break;
    case 6:
      tool_buf_printf(&b, "[{");
      tool_spectrum_best_keys(&b, NULL);
      tool_buf_printf(&b, "}] (with --omega)");
      break;
    default:
      tool_buf_printf(&b, "[messages] (orders refused, a reference that does not converge)");
      break;
    }
  }
  tool_buf_printf(&b, "; \"state\" is the model's (c = a_2, c0 = b_2), \"closed_form\" the "
                      "paper's on paper_state; eps0_best.value is ε0 itself");
  fputs("                       ", out);
  if (tool_buf_text(&b)) tool_wrap(out, tool_buf_text(&b), 23, 23, 92);
  tool_buf_free(&b);
}

/* Every field explained, from the schema. */
static void help_fields(FILE *out) {
  fputs("\nFields (JSON keys; CSV columns are the same keys joined by '.'; text labels in\n"
        "parentheses; params are the physical parameters above):\n",
        out);
  tool_columns_help(out, CONVERGE_COLUMNS, COUNT(CONVERGE_COLUMNS), V_JSON | V_CSV, 2, 92);
  fputs("Columns of the text table of a sweep (besides the params and state that vary, and\n"
        "T*, c, T0/T, c0 always):\n",
        out);
  tool_columns_help(out, CONVERGE_COLUMNS, COUNT(CONVERGE_COLUMNS), V_SWEEP, 2, 92);
}

/* ---------------------------------------------------------------------------------------- */
/* The outputs of a sweep (and of one point in JSON or CSV) */

static unsigned format_view(tool_format fmt) {
  return fmt == TOOL_FORMAT_JSON ? V_JSON : fmt == TOOL_FORMAT_CSV ? V_CSV : V_SWEEP;
}

static int declare_table(const converge_opts *co, const tool_phys *ph, tool_table *t) {
  const schema_ctx sc = {co, ph};
  if (co->fmt == TOOL_FORMAT_CSV && co->omega.n) /* one row per (point, ω) */
    return tool_phys_columns(ph, t) != 0 || tool_spectrum_best_columns(t) != 0 ||
                   tool_table_column(t, "error.status", NULL) != 0 ||
                   tool_table_column(t, "error.message", NULL) != 0
               ? -1 : 0;
  if (tool_phys_columns(ph, t) != 0 ||
      tool_table_schema(t, CONVERGE_COLUMNS, COUNT(CONVERGE_COLUMNS), format_view(co->fmt),
                        schema_test, &sc, (long)co->lo.order) != 0)
    return -1;
  if (co->fmt != TOOL_FORMAT_TEXT) return 0;
  int bad = tool_table_note(t, "T* = T/(m σ² γ_St²); D* = m0 ν D/(T n0), λ* = m0 ν λ/n0 (4.26); "
                               "ε = D/(T_b λ), ε0 = D/(T0 λ); [%zu]: Sonine order %zu%s%s",
                            co->lo.order, co->lo.order, co->lo.order > 1 ? "; Δ: change from order N - 1" : "",
                            co->lo.estimator != SONINE_CONVERGE_EXACT ? "; ±: standard error" : "") != 0;
  bad |= tool_table_note(t, "model: %s reference state to P = %zu, %s grains in the collisions; "
                            "[%zu]: at P = %zu", model_name(co->lo.reference_model), co->lo.ref_order,
                         co->lo.grain_model ? "Sonine-corrected" : "Maxwellian", co->lo.order, co->lo.ref_order) != 0;
  bad |= tool_table_note(t, "best ε0-1 ± error: corner of the (N, P) table, error from its tail "
                            "(truncation in N and P); shift-ref: change of ε0 with the %s "
                            "reference; shift-grain-model: with %s grains",
                         co->lo.reference_model == SONINE_REFERENCE_FULL ? "paper's" : "full",
                         co->lo.grain_model ? "Maxwellian" : "Sonine-corrected") != 0;
  return bad ? -1 : 0;
}

/* The params of a CSV row of the spectra (tool_spectrum_best_rows). */
static int fill_params(tool_table *t, const void *vpt) {
  return tool_phys_record(&((const converge_point *)vpt)->params, t);
}

/* The rows of one point: one (JSON, text) or one per N at P_max and, with --table, one per
 * (N, P < P_max) (CSV); with --omega, CSV: one per frequency (a failed point: one row with
 * its error). */
static int record_point(tool_table *t, const tool_phys *ph, const converge_opts *co,
                        const converge_point *pt) {
  const schema_ctx sc = {co, ph};
  const unsigned view = format_view(co->fmt);
  const size_t P = pt->table->P_max;
  int bad = 0;
  if (co->fmt == TOOL_FORMAT_CSV && co->omega.n) {
    if (!pt->stopped) return tool_spectrum_best_rows(t, pt, fill_params, pt);
    return tool_table_row(t) != 0 || tool_phys_record(&pt->params, t) != 0 ||
                   tool_table_set_int(t, "error.status", pt->status) != 0 ||
                   tool_table_set_str(t, "error.message", pt->message) != 0
               ? -1 : 0;
  }
#define FILL(r) (tool_table_row(t) != 0 || tool_phys_record(&pt->params, t) != 0 || \
                 tool_table_fill(t, CONVERGE_COLUMNS, COUNT(CONVERGE_COLUMNS), view, \
                                 schema_test, &sc, &(r)) != 0)
  if (co->fmt != TOOL_FORMAT_CSV || pt->stopped) {
    const row_ref r = {co, pt, 0, P, PER_POINT};
    return FILL(r) ? -1 : 0;
  }
  for (size_t n = 1; n <= co->lo.order && !bad; n++) {
    const row_ref r = {co, pt, n, P, PER_ORDER};
    bad = FILL(r);
  }
  for (size_t p = 2; co->show_table && p < P && !bad; p++) /* P_max: the rows above */
    for (size_t n = 1; n <= pt->table->N_max && !bad; n++) {
      const row_ref r = {co, pt, n, p, PER_CELL};
      bad = FILL(r);
    }
#undef FILL
  return bad ? -1 : 0;
}

/* ---------------------------------------------------------------------------------------- */
/* Text, one point: header block, then the order table or the (N, P) table */

static int header_notes(tool_table *t, const converge_opts *co, const converge_point *pt) {
  const sonine_state *s = &pt->state, *ps = &pt->paper_state;
  const sonine_closed_form *cf = &pt->closed_form;
  int bad = 0;
  bad |= tool_table_note(t, "model: %s reference state to P = %zu, %s grains in the collision "
                            "integrals (options --reference, --ref-order, --grain-model)",
                         model_name(co->lo.reference_model), co->lo.ref_order,
                         co->lo.grain_model ? "Sonine-corrected" : "Maxwellian") != 0;
  bad |= tool_table_note(t, "state: T* = %.10g, c = %.6g, T0/T = %.10g, c0 = %.6g (c = a_2, "
                            "c0 = b_2 at P = %zu)", s->T_star, s->c, s->tau0, s->c0, co->lo.ref_order) != 0;
  bad |= tool_table_note(t, "       γ* = %.6g, γ0* = %.6g, χ = %.6g, χ0 = %.6g, R = %.6g, R0 = %.6g",
                         s->gamma_star, s->gamma0_star, s->closures.chi, s->closures.chi0,
                         s->closures.R, s->closures.R0) != 0;
  bad |= tool_table_note(t, "paper's state (2.15)-(3.15): T* = %.10g, c = %.6g, T0/T = %.10g, "
                            "c0 = %.6g", ps->T_star, ps->c, ps->tau0, ps->c0) != 0;
  bad |= tool_table_note(t, "paper's closed forms on it: D*[2] = %.10g, λ*[2] = %.10g, "
                            "ε[2] = %.10g, ε0[2]-1 = %.6g (4.27)-(4.31)", cf->D2, cf->lambda2,
                         cf->eps_2, cf->eps0_2 - 1.0) != 0;
  const converge_point *o = pt;
  if (co->lo.estimator == SONINE_CONVERGE_EXACT)
    bad |= tool_table_note(t, "engine: exact quadrature, orders 1..%zu", co->lo.order) != 0;
  else
    bad |= tool_table_note(t, "engine: %s estimator, %zu replicas of %zu samples of the "
                              "collision direction and centre of mass, seed %lu; ±: standard "
                              "error",
                           estimator_name(co->lo.estimator), co->lo.replicas, co->lo.samples,
                           co->lo.seed) != 0;
  if (o->n_valid >= 1)
    bad |= tool_table_note(t, "        cond(K_%zu) = %.3g, quadrature self-check %.2g", o->n_valid,
                           o->cond[o->n_valid - 1], o->check[o->n_valid - 1]) != 0;
  if (o->n_valid < co->lo.order)
    bad |= tool_table_note(t, "REFUSED: orders %zu..%zu: %s", o->n_valid + 1, co->lo.order,
                           ST(pt, ORDERS).message) != 0;
  bad |= tool_table_note(t, "D* = m0 ν D/(T n0), λ* = m0 ν λ/n0 (4.26); ε = D/(T_b λ), "
                            "ε0 = D/(T0 λ); Δ: change from order N - 1") != 0;
  return bad ? -1 : 0;
}

/* The best estimate, the shifts of the named approximations and the reference verdict. */
static int write_best(const converge_opts *co, const converge_point *pt, FILE *out) {
  const sonine_table *tab = pt->table;
  const sonine_reference_series *rs = tab->reference;
  const sonine_reference *r = &rs->order[tab->P_max];
  char verdict[512];
  reference_verdict(tab, verdict, sizeof verdict);
  const size_t nv = tab->n_valid[tab->P_max - 2];
  if (isfinite(tab->eps0_minus_1)) {
    fprintf(out, "best estimate: ε0 - 1 = %.10g ± %.2g (corner N = %zu, P = %zu; the error is the "
                 "truncation in N and P: tail changes along N %.2g, along P %.2g)%s\n",
            tab->eps0_minus_1, tab->eps0_error, nv, tab->P_max, tab->eps0_change_N,
            tab->eps0_change_P,
            tab->reference_status == SONINE_SUCCESS
                ? "" : "; unreliable: the reference series does not converge");
    fprintf(out, "shift of ε0 by a modelling choice (not covered by the error): --reference %s: ",
            co->lo.reference_model == SONINE_REFERENCE_FULL ? "paper" : "full");
    if (isfinite(tab->shift_reference)) fprintf(out, "%+.3g", tab->shift_reference);
    else fputs("not available", out);
    fprintf(out, "; --grain-model %s: ", co->lo.grain_model ? "maxwellian" : "sonine");
    if (isfinite(tab->shift_grain_model)) fprintf(out, "%+.3g\n", tab->shift_grain_model);
    else fputs("not available\n", out);
  } else {
    fputs("best estimate: none (no valid engine order at P_max)\n", out);
  }
  if (!tab->consistent)
    fprintf(out, "warning: P = %zu < N + 1 = %zu: the reference is incomplete at the largest N "
                 "(order N needs b_p up to p = N + 1); the error bar does not cover that\n",
            tab->P_max, tab->N_max + 1);
  fprintf(out, "reference (%s, P = 2..%zu): %s\n", model_name(co->lo.reference_model), tab->P_max, verdict);
  fprintf(out, "  at P = %zu: T* = %.12g, T0/T = %.12g; change from P = %zu: |ΔT*|/T* = %.2g, "
               "|Δ(T0/T)| = %.2g\n",
          tab->P_max, r->T_star, r->tau0, tab->P_max - 1, rs->dT_rel, rs->dtau0);
  fprintf(out, "  last coefficients: |a_%zu| = %.2g, |b_%zu| = %.2g\n", tab->P_max, rs->a_last,
          tab->P_max, rs->b_last);
  if (ST(pt, TABLE).status == SONINE_ELOSS) fprintf(out, "REFUSED: %s\n", ST(pt, TABLE).message);
  return ferror(out) ? -1 : 0;
}

static int write_single_orders(const tool_phys *ph, const converge_opts *co,
                               const converge_point *pt, FILE *out) {
  const schema_ctx sc = {co, ph};
  tool_table *t = tool_table_alloc(TOOL_FORMAT_TEXT);
  int bad = t == NULL || tool_phys_columns(ph, t) != 0 || header_notes(t, co, pt) != 0 ||
            tool_table_schema(t, CONVERGE_COLUMNS, COUNT(CONVERGE_COLUMNS), V_ORDERS,
                              schema_test, &sc, (long)co->lo.order) != 0;
  bad = bad || tool_table_note(t, "orders N = 1..%zu at P = %zu:", co->lo.order, co->lo.ref_order) != 0;
  for (size_t n = 1; n <= pt->n_valid && !bad; n++) {
    const row_ref r = {co, pt, n, pt->table->P_max, PER_ORDER};
    bad = tool_table_row(t) != 0 || tool_table_fill(t, CONVERGE_COLUMNS, COUNT(CONVERGE_COLUMNS),
                                                    V_ORDERS, schema_test, &sc, &r) != 0;
  }
  int st = bad ? -1 : tool_table_write(t, out);
  tool_table_free(t);
  if (st) return st;
  st = write_best(co, pt, out);
  if (!st && co->omega.n && pt->spectrum)
    st = tool_spectrum_text(out, pt->spectrum, pt->spectrum_best);
  return st;
}

static int write_single_reference(const tool_phys *ph, const converge_opts *co,
                                  const converge_point *pt, FILE *out) {
  const sonine_table *tab = pt->table;
  tool_table *t = tool_table_alloc(TOOL_FORMAT_TEXT);
  int bad = t == NULL || tool_phys_columns(ph, t) != 0 || header_notes(t, co, pt) != 0;
  bad = bad || tool_table_note(t, "ε0 - 1 on the (N, P) grid: rows N (engine order), columns P "
                                  "(%s reference state to order P%s)",
                               model_name(co->lo.reference_model),
                               co->lo.grain_model ? ", grains' a_p inside the collisions"
                                          : ", Maxwellian grains in the collisions") != 0;
  bad = bad || tool_table_column(t, "N", "N") != 0;
  char key[32], label[32];
  for (size_t P = 2; P <= tab->P_max && !bad; P++) {
    snprintf(key, sizeof key, "P%zu", P);
    snprintf(label, sizeof label, "P=%zu", P);
    bad |= tool_table_column(t, key, label) != 0 || tool_table_digits(t, key, 9) != 0;
  }
  for (size_t N = 1; N <= tab->N_max && !bad; N++) {
    bad |= tool_table_row(t) != 0 || tool_table_set_int(t, "N", (long)N) != 0;
    for (size_t P = 2; P <= tab->P_max; P++) {
      if (N > tab->n_valid[P - 2]) continue;
      snprintf(key, sizeof key, "P%zu", P);
      bad |= tool_table_set_num(t, key, sonine_table_eps0(tab, N, P) - 1.0) != 0;
    }
  }
  int st = bad ? -1 : tool_table_write(t, out);
  tool_table_free(t);
  if (st) return st;
  return write_best(co, pt, out);
}

static int write_single_failure(const tool_phys *ph, const converge_point *pt, FILE *out) {
  tool_table *t = tool_table_alloc(TOOL_FORMAT_TEXT);
  int bad = t == NULL || tool_phys_columns(ph, t) != 0 || tool_table_row(t) != 0 ||
            tool_table_column(t, "error.message", "error") != 0 ||
            tool_table_set_str(t, "error.message", pt->message) != 0;
  int st = bad ? -1 : tool_table_write(t, out);
  tool_table_free(t);
  return st;
}

/* ---------------------------------------------------------------------------------------- */
/* Options */

static int parse_options(int argc, char **argv, tool_phys *ph, converge_opts *co) {
  tool_opts op;
  tool_opts_init(&op, PROG, usage);
  tool_opts_add_phys(&op, ph);
  tool_opts_add(&op, "order", required_argument, OPT_ORDER);
  tool_opts_add(&op, "omega", required_argument, OPT_OMEGA);
  tool_opts_add_format(&op, &co->fmt);
  tool_opts_add(&op, "estimator", required_argument, OPT_ESTIMATOR);
  tool_opts_add(&op, "samples", required_argument, OPT_SAMPLES);
  tool_opts_add(&op, "replicas", required_argument, OPT_REPLICAS);
  tool_opts_add(&op, "seed", required_argument, OPT_SEED);
  tool_opts_add(&op, "reference", required_argument, OPT_REFERENCE);
  tool_opts_add(&op, "ref-order", required_argument, OPT_REF_ORDER);
  tool_opts_add(&op, "grain-model", required_argument, OPT_GRAIN_MODEL);
  tool_opts_add(&op, "grains", required_argument, OPT_GRAINS_FORMER);
  tool_opts_add(&op, "grains-in-collisions", no_argument, OPT_GRAINS_OLD);
  tool_opts_add(&op, "table", no_argument, OPT_TABLE);

  /* the words of the choices are the library's (sonine_converge_*_name) */
  static const int EST_VALS[] = {SONINE_CONVERGE_EXACT, SONINE_CONVERGE_MC, SONINE_CONVERGE_SOBOL};
  static const int REF_VALS[] = {SONINE_REFERENCE_PAPER, SONINE_REFERENCE_FULL};
  static const int GRAIN_VALS[] = {SONINE_GRAIN_MODEL_SONINE, SONINE_GRAIN_MODEL_MAXWELLIAN};
  const char *EST_WORDS[3], *REF_WORDS[2], *GRAIN_WORDS[2];
  for (int k = 0; k < 3; k++) EST_WORDS[k] = sonine_converge_estimator_name(EST_VALS[k]);
  for (int k = 0; k < 2; k++) REF_WORDS[k] = sonine_converge_reference_name(REF_VALS[k]);
  for (int k = 0; k < 2; k++) GRAIN_WORDS[k] = sonine_converge_grain_model_name(GRAIN_VALS[k]);
  char msg[1024];
  int c;
  while ((c = tool_opts_next(&op, argc, argv)) >= 0) {
    unsigned long long v = 0;
    int bad = 0;
    switch (c) {
    case OPT_ORDER:
      if (tool_opts_uint("order", optarg, 1, SONINE_ENGINE_N_TESTED, NULL, &v, msg, sizeof msg)) {
        snprintf(msg, sizeof msg, "--order: '%s' is not a Sonine order (valid: 1 <= N <= %d, the "
                 "engine's tested range)", optarg, SONINE_ENGINE_N_TESTED);
        bad = 1;
      }
      co->lo.order = (size_t)v;
      break;
    case OPT_ESTIMATOR:
      bad = tool_opts_choice("estimator", optarg, "an estimator", EST_WORDS, EST_VALS, 3,
                             &co->lo.estimator, msg, sizeof msg);
      break;
    case OPT_SAMPLES:
      bad = tool_opts_uint("samples", optarg, 2, SONINE_ENGINE_MC_SAMPLES_MAX, NULL, &v, msg, sizeof msg);
      co->lo.samples = (size_t)v;
      co->mc_option_given = 1, co->mc_option = "--samples";
      break;
    case OPT_REPLICAS:
      bad = tool_opts_uint("replicas", optarg, 2, SONINE_ENGINE_MC_REPLICAS_MAX, NULL, &v, msg, sizeof msg);
      co->lo.replicas = (size_t)v;
      co->mc_option_given = 1, co->mc_option = "--replicas";
      break;
    case OPT_SEED:
      bad = tool_opts_uint("seed", optarg, 0, SONINE_ENGINE_MC_SEED_MAX, NULL, &v, msg, sizeof msg);
      co->lo.seed = (unsigned long)v;
      co->mc_option_given = 1, co->mc_option = "--seed";
      break;
    case OPT_REFERENCE:
      bad = tool_opts_choice("reference", optarg, "a reference model", REF_WORDS, REF_VALS, 2,
                             &co->lo.reference_model, msg, sizeof msg);
      break;
    case OPT_REF_ORDER:
      bad = tool_opts_uint("ref-order", optarg, 2, SONINE_REFERENCE_PMAX, NULL, &v, msg, sizeof msg);
      co->lo.ref_order = (size_t)v;
      break;
    case OPT_GRAINS_FORMER:
      snprintf(msg, sizeof msg, "--grains %s: the grains' model in the collision integrals is "
               "now --grain-model (sonine or maxwellian); grains are a count (sonine-dsmc "
               "--grains N)", optarg);
      bad = 1;
      break;
    case OPT_GRAIN_MODEL:
      bad = tool_opts_choice("grain-model", optarg, "a choice of grains in the collision integrals",
                             GRAIN_WORDS, GRAIN_VALS, 2, &co->lo.grain_model, msg, sizeof msg);
      break;
    case OPT_GRAINS_OLD:
      snprintf(msg, sizeof msg, "--grains-in-collisions: the grains' Sonine series in the "
               "collision integrals is now the default (--grain-model sonine; the paper's choice is "
               "--grain-model maxwellian)");
      bad = 1;
      break;
    case OPT_TABLE:
      co->show_table = 1;
      break;
    case OPT_OMEGA:
      tool_sweep_free(&co->omega);
      {
        char why[900];
        if (tool_sweep_parse(optarg, &co->omega, why, sizeof why) != 0 ||
            tool_spectrum_check_omega(&co->omega, why, sizeof why) != 0) {
          snprintf(msg, sizeof msg, "%s%s", strncmp(why, "--omega", 7) ? "--omega: " : "", why);
          bad = 1;
        }
      }
      break;
    }
    if (bad) tool_opts_error(&op, "%s", msg);
  }
  tool_opts_free(&op);
  if (op.status != TOOL_OPTS_OK) return op.status == 0 ? -1 : op.status;
  if (co->mc_option_given && co->lo.estimator == SONINE_CONVERGE_EXACT) {
    snprintf(msg, sizeof msg, "%s: only the sampled estimators use it (give --estimator mc or sobol)",
             co->mc_option);
    return tool_opts_error(&op, "%s", msg);
  }
  if (co->lo.ref_order == 0) co->lo.ref_order = SONINE_TABLE_P_DEFAULT(co->lo.order);
  if (tool_phys_finish(ph, msg, sizeof msg) != 0) return tool_opts_error(&op, "%s", msg);
  if (co->omega.n && co->lo.estimator != SONINE_CONVERGE_EXACT)
    return tool_opts_error(&op, "--omega: the spectra use the exact rules only, and --estimator "
                           "%s samples the orders' collision integrals: give --omega with the "
                           "exact estimator (the default)", estimator_name(co->lo.estimator));
  if (co->omega.n && ((co->fmt == TOOL_FORMAT_TEXT && ph->npoints > 1) || co->show_table))
    return tool_opts_error(&op, "--omega: the spectra are printed in JSON and CSV (any point or "
                           "sweep) and in the text output of a single point, all without "
                           "--table");
  return 0;
}

/* ---------------------------------------------------------------------------------------- */

static void report_point(FILE *out, const tool_phys *ph, size_t k, const converge_point *pt) {
  char where[512];
  tool_phys_describe(ph, &pt->params, where, sizeof where);
  char at[600];
  snprintf(at, sizeof at, "point %zu of %zu%s%s%s", k + 1, ph->npoints, where[0] ? " (" : "",
           where, where[0] ? ")" : "");
  if (pt->stopped) {
    fprintf(out, PROG ": %s: %s (%s)\n", at, pt->message, sonine_strerror(pt->status));
    return;
  }
  if (ST(pt, ORDERS).status == SONINE_ELOSS)
    fprintf(out, PROG ": %s: orders %zu..%zu refused: %s\n", at, pt->n_valid + 1,
            pt->N, ST(pt, ORDERS).message);
  if (ST(pt, SPECTRUM).status == SONINE_ELOSS)
    fprintf(out, PROG ": %s: spectrum orders %zu..%zu refused: %s\n", at,
            pt->spectrum->n_valid + 1, pt->spectrum->N, ST(pt, SPECTRUM).message);
  else if (ST(pt, SPECTRUM).status == SONINE_EDOM) /* refused frequencies: missing values */
    fprintf(out, PROG ": %s: spectrum: %s\n", at, ST(pt, SPECTRUM).message);
  if (ST(pt, TABLE).status == SONINE_ELOSS)
    fprintf(out, PROG ": %s: reference table: %s\n", at, ST(pt, TABLE).message);
  else if (ST(pt, TABLE).status == SONINE_ENOCONV)
    fprintf(out, PROG ": %s: warning: %s\n", at, ST(pt, TABLE).message);
}

/* ---- the points of a sweep over MPI ranks (tool_mpi.h) ----------------------------------- */

/* Whatever computes a point (any rank): its table rows, its messages and whether it failed. */
typedef struct {
  const tool_phys *ph;
  const converge_opts *co;
  sonine_converge *w;
  converge_point *pt;
  tool_buf *b;
  tool_table *t;    /* rank 0: the output */
  tool_progress *pg;
  int failed, oom;  /* rank 0 */
  size_t emitted;   /* rank 0: points written into the output so far */
} sweep_ctx;

/* Point k as bytes: [failed][messages][rows of a table declared as the output's]. */
static int sweep_point(size_t k, sonine_bytes *out, void *vctx) {
  sweep_ctx *c = vctx;
  converge_point *pt = c->pt;
  /* Ctrl-C (or the launcher's SIGTERM): no further point starts; the points done are
   * printed (converge_main) */
  if (tool_mpi_signalled()) return 1;
  sonine_params p;
  tool_phys_point(c->ph, k, &p);
  const int failed = sonine_converge_point(c->w, &p, pt) != SONINE_SUCCESS;
  char *msg = NULL;
  size_t msglen = 0;
  FILE *f = open_memstream(&msg, &msglen);
  if (!f) return 1;
  if (failed) report_point(f, c->ph, k, pt); /* as the one-point loop below */
  fclose(f);
  tool_table *t = tool_table_alloc(c->co->fmt);
  void *rows = NULL;
  size_t rowlen = 0;
  int bad = !msg || !t || declare_table(c->co, c->ph, t) != 0 ||
            record_point(t, c->ph, c->co, pt) != 0 || tool_table_pack_rows(t, 0, &rows, &rowlen) != 0;
  sonine_bytes_put_u64(out, (uint64_t)failed);
  sonine_bytes_put_str(out, msg ? msg : "");
  sonine_bytes_put(out, rows, rowlen);
  free(msg);
  free(rows);
  tool_table_free(t);
  return bad || out->oom;
}

/* On rank 0, in point order: the messages to stderr, the rows into the output. */
static int sweep_emit(size_t k, const void *bytes, size_t len, void *vctx) {
  sweep_ctx *c = vctx;
  (void)k;
  sonine_bytes_reader rd;
  sonine_bytes_reader_init(&rd, bytes, len);
  uint64_t failed;
  const char *msg;
  size_t msglen;
  if (sonine_bytes_get_u64(&rd, &failed) || sonine_bytes_get_str(&rd, &msg, &msglen)) return c->oom = 1;
  if (failed) c->failed = 1;
  if (msglen) {
    tool_progress_end(c->pg); /* a message of this point: clear the line first */
    fwrite(msg, 1, msglen, stderr);
  }
  if (tool_table_unpack_rows(c->t, rd.p + rd.pos, rd.len - rd.pos) != 0) return c->oom = 1;
  c->emitted++;
  return 0;
}

static void sweep_progress(size_t done, void *vctx) {
  tool_progress_update(((sweep_ctx *)vctx)->pg, done);
}

static int converge_main(int argc, char **argv, const tool_mpi *mpi) {
  sonine_set_error_handler_off();
  tool_phys ph;
  tool_phys_init(&ph);
  converge_opts co = {.fmt = TOOL_FORMAT_TEXT};
  sonine_converge_options_default(&co.lo);
  int status = parse_options(argc, argv, &ph, &co);
  if (status != 0) {
    tool_phys_free(&ph);
    tool_sweep_free(&co.omega);
    return status < 0 ? 0 : status;
  }

  const int single_text = ph.npoints == 1 && co.fmt == TOOL_FORMAT_TEXT;
  tool_table *t = single_text ? NULL : tool_table_alloc(co.fmt);
  co.lo.nomega = co.omega.n;
  co.lo.omega = co.omega.v;
  /* the plans and tensors of the whole sweep, in one workspace; the point's result */
  sonine_converge *w = sonine_converge_alloc(&co.lo);
  converge_point *pt = w ? sonine_converge_result_alloc(w) : NULL;
  tool_buf b;
  tool_buf_init(&b);
  int oom = (!single_text && t == NULL) || !pt;
  if (!oom && t) oom = declare_table(&co, &ph, t) != 0;
  int failed = 0, werr = 0, interrupted = 0;
  tool_progress pg;
  tool_progress_start(&pg, PROG, ph.npoints);
  if (!single_text && !oom) {
    /* a sweep: the points over the ranks (one process without a launcher), rows in order.
     * Ctrl-C (SIGINT; SIGTERM from a launcher) stops it between points and the points done
     * are printed, marked interrupted; one point keeps the default (nothing to keep). */
    if (ph.npoints > 1) tool_mpi_catch_signals();
    sweep_ctx sc = {&ph, &co, w, pt, &b, t, &pg, 0, 0, 0};
    const int rc = tool_mpi_sweep(mpi, ph.npoints, sweep_point, sweep_emit, sweep_progress, &sc);
    /* a failed point is a row with its error: only memory or a signal stop a sweep */
    interrupted = tool_mpi_any(mpi, tool_mpi_signalled());
    if (rc != 0 && !interrupted) sc.oom = 1;
    failed = sc.failed;
    oom = sc.oom;
    if (interrupted && mpi->rank == 0) {
      tool_progress_end(&pg);
      fprintf(stderr, PROG ": interrupted after %zu of %zu points; printing those\n",
              sc.emitted, ph.npoints);
      if (tool_table_note(t, "INTERRUPTED: the first %zu of %zu points", sc.emitted,
                          ph.npoints) != 0)
        oom = 1;
    }
  }
  for (size_t k = 0; single_text && k < ph.npoints && !oom; k++) {
    sonine_params p;
    tool_phys_point(&ph, k, &p);
    const int st = sonine_converge_point(w, &p, pt);
    tool_progress_update(&pg, k + 1);
    if (st != SONINE_SUCCESS) {
      failed = 1;
      tool_progress_end(&pg); /* a message of this point: clear the line first */
      report_point(stderr, &ph, k, pt);
    }
    if (pt->stopped) werr = write_single_failure(&ph, pt, stdout);
    else if (co.show_table) werr = write_single_reference(&ph, &co, pt, stdout);
    else werr = write_single_orders(&ph, &co, pt, stdout);
    if (werr == 0 && (fflush(stdout) != 0 || ferror(stdout))) werr = -1;
  }
  tool_progress_end(&pg);
  if (!oom && t) werr = tool_table_write(t, stdout);
  if (oom) fputs(PROG ": out of memory\n", stderr);
  else if (werr) fputs(PROG ": error writing the output\n", stderr);
  tool_buf_free(&b);
  sonine_converge_result_free(pt);
  sonine_converge_free(w);
  tool_sweep_free(&co.omega);
  tool_table_free(t);
  tool_phys_free(&ph);
  return (failed || werr || oom || interrupted) ? EXIT_NUMERIC : 0;
}

int main(int argc, char **argv) {
  tool_mpi mpi;
  char msg[256];
  if (tool_mpi_init(&mpi, &argc, &argv, msg, sizeof msg) != 0) {
    fprintf(stderr, PROG ": %s\n", msg);
    return tool_mpi_finish(&mpi, EXIT_NUMERIC);
  }
  char why[1024];
  if (tool_mpi_same_args(&mpi, argc, argv, why, sizeof why) != 0) {
    if (mpi.rank == 0) fprintf(stderr, PROG ": %s\n", why);
    return tool_mpi_finish(&mpi, TOOL_EXIT_USAGE);
  }
  return tool_mpi_finish(&mpi, converge_main(argc, argv, &mpi));
}
