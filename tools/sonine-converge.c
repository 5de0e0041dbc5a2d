/* sonine-converge: the steady state and the Sonine-order transport of intruders for one
 * parameter point or a sweep (closed forms: orders 1 and 2). */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sonine.h"
#include "tool_number.h"
#include "tool_phys.h"
#include "tool_table.h"

#define PROG "sonine-converge"

/* Orders with a closed form; higher ones belong to the arbitrary-order engine. */
#define CONVERGE_ORDER_CLOSED 2
/* Room for the per-order arrays once the engine provides higher orders. */
#define CONVERGE_ORDER_CAP 64

enum { EXIT_NUMERIC = 1, EXIT_USAGE = 2 };
enum { OPT_ORDER = 256, OPT_FORMAT, OPT_PHYS0 = 1000 };

/* Transport at Sonine orders 1..n: index k holds order k + 1. */
typedef struct {
  int n;
  double D[CONVERGE_ORDER_CAP];      /* D*[k+1] */
  double lambda[CONVERGE_ORDER_CAP]; /* λ*[k+1] */
  double eps[CONVERGE_ORDER_CAP];    /* ε[k+1] = D/(T_b λ) */
  double eps0[CONVERGE_ORDER_CAP];   /* ε0[k+1] = D/(T0 λ) */
} converge_orders;

static void usage(FILE *out) {
  fputs("Usage: " PROG " [OPTION]...\n"
        "Steady homogeneous state of grains and intruders in a granular suspension, and the\n"
        "intruders' diffusion D* and mobility λ* with the Einstein ratios ε = D/(T_b λ) and\n"
        "ε0 = D/(T0 λ) at Sonine orders 1..N (closed forms of the paper, §4 and App. B).\n"
        "Without options: the paper's default case (d = 3, φ = 0.1, T_b* = 1, σ0 = σ,\n"
        "m0/m = 0.5, α = α0 = 0.5).\n\n",
        out);
  tool_phys_help(out);
  fputs("\nOutput:\n"
        "  --order N          Sonine orders shown in the text table, 1 <= N <= 2 (default 2);\n"
        "                     orders above 2 need the arbitrary-order engine.  CSV and JSON\n"
        "                     always hold both closed-form orders (stable keys).\n"
        "  --format F         text (default: aligned table, one row per point), csv (header +\n"
        "                     one row per point, every field) or json (a list, one object per\n"
        "                     point with keys params{d, phi, Tb_star, alpha, alpha0, mass_ratio,\n"
        "                     size_ratio}, state{T_star, c, T0_over_T, c0, gamma_star,\n"
        "                     gamma0_star, chi, chi0, R, R0}, closed_form{nu1, nu2, nu3, nu4,\n"
        "                     D1, D2, lambda1, lambda2, eps_2, eps0_2}; a failed point has\n"
        "                     params and error{status, message} instead)\n"
        "  --help             this help\n"
        "  --version          version of the tool and of the library\n\n"
        "Units: T* = T/(m σ² γ_St²); D* = m0 ν D/(T n0), λ* = m0 ν λ/n0 as in (4.26).\n\n"
        "Exit status: 0 success; 1 a point failed numerically (reported on stderr and, in\n"
        "JSON, as an error object; the other points are still computed); 2 bad option or\n"
        "value (nothing is computed).\n",
        out);
}

static int usage_error(const char *msg) {
  fprintf(stderr, PROG ": %s\n", msg);
  return EXIT_USAGE;
}

/* Fill the per-order arrays for orders 1..n from the closed forms. */
static void orders_from_closed_form(const sonine_closed_form *cf, int n, converge_orders *o) {
  o->n = n;
  const double D[CONVERGE_ORDER_CLOSED] = {cf->D1, cf->D2};
  const double lambda[CONVERGE_ORDER_CLOSED] = {cf->lambda1, cf->lambda2};
  const double eps[CONVERGE_ORDER_CLOSED] = {cf->eps_1, cf->eps_2};
  const double eps0[CONVERGE_ORDER_CLOSED] = {cf->eps0_1, cf->eps0_2};
  for (int k = 0; k < n; k++) {
    o->D[k] = D[k];
    o->lambda[k] = lambda[k];
    o->eps[k] = eps[k];
    o->eps0[k] = eps0[k];
  }
}

/* JSON key, text label (NULL: not in the text table unless the option varies), option whose
 * variation labels it (-1: none). */
static const struct {
  const char *key, *label;
  int opt;
} STATE_COLUMNS[] = {
  {"state.T_star", "T*", -1},
  {"state.c", "c", -1},
  {"state.T0_over_T", "T0/T", -1},
  {"state.c0", "c0", -1},
  {"state.gamma_star", "γ*", TOOL_PHYS_GAMMA_STAR},
  {"state.gamma0_star", "γ0*", TOOL_PHYS_GAMMA0_STAR},
  {"state.chi", "χ", TOOL_PHYS_CHI},
  {"state.chi0", "χ0", TOOL_PHYS_CHI0},
  {"state.R", "R", TOOL_PHYS_R},
  {"state.R0", "R0", TOOL_PHYS_R0},
};

static const char *const CLOSED_FORM_KEYS[] = {
  "closed_form.nu1", "closed_form.nu2", "closed_form.nu3", "closed_form.nu4",
  "closed_form.D1", "closed_form.D2", "closed_form.lambda1", "closed_form.lambda2",
  "closed_form.eps_2", "closed_form.eps0_2",
};

#define COUNT(a) (sizeof(a) / sizeof((a)[0]))

static int declare_columns(const tool_phys *ph, int order, tool_table *t) {
  if (tool_phys_columns(ph, t) != 0) return -1;
  for (size_t i = 0; i < COUNT(STATE_COLUMNS); i++) {
    int opt = STATE_COLUMNS[i].opt;
    const char *label = (opt < 0 || tool_phys_varies(ph, opt)) ? STATE_COLUMNS[i].label : NULL;
    if (tool_table_column(t, STATE_COLUMNS[i].key, label) != 0) return -1;
  }
  for (size_t i = 0; i < COUNT(CLOSED_FORM_KEYS); i++)
    if (tool_table_column(t, CLOSED_FORM_KEYS[i], NULL) != 0) return -1;
  for (int n = 1; n <= order; n++) {
    char key[64], label[64];
    static const char *const what[4] = {"D", "lambda", "eps", "eps0m1"};
    static const char *const sym[4] = {"D*[%d]", "λ*[%d]", "ε[%d]", "ε0[%d]-1"};
    for (int w = 0; w < 4; w++) {
      snprintf(key, sizeof key, "order.%s%d", what[w], n);
      snprintf(label, sizeof label, sym[w], n);
      if (tool_table_text_column(t, key, label) != 0) return -1;
    }
  }
  if (tool_table_column(t, "error.status", NULL) != 0) return -1;
  if (tool_table_column(t, "error.message", "error") != 0) return -1;
  return tool_table_note(t, "T* = T/(m σ² γ_St²); D* = m0 ν D/(T n0), λ* = m0 ν λ/n0 (4.26); "
                            "ε = D/(T_b λ), ε0 = D/(T0 λ); [n]: Sonine order n");
}

static int record_point(tool_table *t, const sonine_state *s, const sonine_closed_form *cf,
                        const converge_orders *o) {
  const double state[] = {s->T_star, s->c, s->tau0, s->c0, s->gamma_star, s->gamma0_star,
                          s->closures.chi, s->closures.chi0, s->closures.R, s->closures.R0};
  const double closed[] = {cf->nu1, cf->nu2, cf->nu3, cf->nu4, cf->D1,
                           cf->D2, cf->lambda1, cf->lambda2, cf->eps_2, cf->eps0_2};
  int bad = 0;
  for (size_t i = 0; i < COUNT(STATE_COLUMNS); i++)
    bad |= tool_table_set_num(t, STATE_COLUMNS[i].key, state[i]);
  for (size_t i = 0; i < COUNT(CLOSED_FORM_KEYS); i++)
    bad |= tool_table_set_num(t, CLOSED_FORM_KEYS[i], closed[i]);
  for (int k = 0; k < o->n; k++) {
    char key[64];
    snprintf(key, sizeof key, "order.D%d", k + 1);
    bad |= tool_table_set_num(t, key, o->D[k]);
    snprintf(key, sizeof key, "order.lambda%d", k + 1);
    bad |= tool_table_set_num(t, key, o->lambda[k]);
    snprintf(key, sizeof key, "order.eps%d", k + 1);
    bad |= tool_table_set_num(t, key, o->eps[k]);
    snprintf(key, sizeof key, "order.eps0m1%d", k + 1);
    bad |= tool_table_set_num(t, key, o->eps0[k] - 1.0);
  }
  return bad ? -1 : 0;
}

/* Solve one point; on failure returns the library status (its message in sonine_last_error). */
static int compute(const sonine_params *p, int order, sonine_state *s, sonine_closed_form *cf,
                   converge_orders *o) {
  sonine_clear_error();
  int status = sonine_state_solve(p, s);
  if (status == SONINE_SUCCESS) status = sonine_closed_form_eval(p, s, cf);
  if (status == SONINE_SUCCESS) orders_from_closed_form(cf, order, o);
  if (status != SONINE_SUCCESS) return status;
  /* A success with a non-finite number would be a library defect; never print it as data. */
  const double all[] = {s->T_star, s->c, s->tau0, s->c0, s->gamma_star, s->gamma0_star,
                        s->closures.chi, s->closures.chi0, s->closures.R, s->closures.R0,
                        cf->nu1, cf->nu2, cf->nu3, cf->nu4, cf->D1, cf->D2, cf->lambda1,
                        cf->lambda2, cf->eps_1, cf->eps0_1, cf->eps_2, cf->eps0_2};
  for (size_t i = 0; i < COUNT(all); i++)
    if (!isfinite(all[i]))
      return SONINE_ERROR(SONINE_ESANITY, "the library returned a non-finite result (field %zu)", i);
  return SONINE_SUCCESS;
}

int main(int argc, char **argv) {
  sonine_set_error_handler_off();

  struct option opts[TOOL_PHYS_COUNT + 5];
  int nopt = tool_phys_long_options(opts, OPT_PHYS0);
  opts[nopt++] = (struct option){"order", required_argument, NULL, OPT_ORDER};
  opts[nopt++] = (struct option){"format", required_argument, NULL, OPT_FORMAT};
  opts[nopt++] = (struct option){"help", no_argument, NULL, 'h'};
  opts[nopt++] = (struct option){"version", no_argument, NULL, 'V'};
  opts[nopt] = (struct option){NULL, 0, NULL, 0};

  tool_phys ph;
  tool_phys_init(&ph);
  long order = CONVERGE_ORDER_CLOSED;
  tool_format fmt = TOOL_FORMAT_TEXT;
  char msg[1024];
  int status = 0;

  opterr = 0; /* messages are printed here, in one format */
  int c;
  while (status == 0 && (c = getopt_long(argc, argv, ":hV", opts, NULL)) != -1) {
    if (c >= OPT_PHYS0 && c < OPT_PHYS0 + TOOL_PHYS_COUNT) {
      if (tool_phys_parse(&ph, c - OPT_PHYS0, optarg, msg, sizeof msg) != 0)
        status = usage_error(msg);
      continue;
    }
    switch (c) {
    case OPT_ORDER:
      if (tool_parse_long(optarg, &order) != 0 || order < 1) {
        snprintf(msg, sizeof msg, "--order: '%s' is not a Sonine order (valid: 1 <= N <= %d)",
                 optarg, CONVERGE_ORDER_CLOSED);
        status = usage_error(msg);
      } else if (order > CONVERGE_ORDER_CLOSED) {
        snprintf(msg, sizeof msg,
                 "--order %ld: orders above %d need the arbitrary-order Sonine engine, which "
                 "this tool does not use yet (valid: 1 <= N <= %d)",
                 order, CONVERGE_ORDER_CLOSED, CONVERGE_ORDER_CLOSED);
        status = usage_error(msg);
      }
      break;
    case OPT_FORMAT:
      if (tool_format_parse(optarg, &fmt) != 0) {
        snprintf(msg, sizeof msg, "--format: '%s' is not a format (valid: text, csv, json)",
                 optarg);
        status = usage_error(msg);
      }
      break;
    case 'h':
      usage(stdout);
      tool_phys_free(&ph);
      return 0;
    case 'V':
      printf(PROG " (sonine) %s\n", sonine_version());
      tool_phys_free(&ph);
      return 0;
    case ':':
      snprintf(msg, sizeof msg, "option '%s' needs a value", argv[optind - 1]);
      status = usage_error(msg);
      break;
    default:
      snprintf(msg, sizeof msg, "unknown option '%s' (see --help)", argv[optind - 1]);
      status = usage_error(msg);
      break;
    }
  }
  if (status == 0 && optind < argc) {
    snprintf(msg, sizeof msg, "unexpected argument '%s' (all input is given by options)",
             argv[optind]);
    status = usage_error(msg);
  }
  if (status == 0 && tool_phys_finish(&ph, msg, sizeof msg) != 0) status = usage_error(msg);
  if (status != 0) {
    tool_phys_free(&ph);
    return status;
  }

  tool_table *t = tool_table_alloc(fmt);
  if (t == NULL || declare_columns(&ph, (int)order, t) != 0) {
    fputs(PROG ": out of memory\n", stderr);
    tool_table_free(t);
    tool_phys_free(&ph);
    return EXIT_NUMERIC;
  }
  int failed = 0, oom = 0;
  for (size_t k = 0; k < ph.npoints; k++) {
    sonine_params p;
    sonine_state s;
    sonine_closed_form cf;
    converge_orders o;
    tool_phys_point(&ph, k, &p);
    oom |= tool_table_row(t) != 0 || tool_phys_record(&p, t) != 0;
    int st = compute(&p, (int)order, &s, &cf, &o);
    if (st == SONINE_SUCCESS) {
      oom |= record_point(t, &s, &cf, &o) != 0;
      continue;
    }
    const char *why = sonine_last_error()[0] ? sonine_last_error() : sonine_strerror(st);
    char where[512];
    tool_phys_describe(&ph, &p, where, sizeof where);
    fprintf(stderr, PROG ": point %zu of %zu%s%s%s: %s (%s)\n", k + 1, ph.npoints,
            where[0] ? " (" : "", where, where[0] ? ")" : "", why, sonine_strerror(st));
    oom |= tool_table_set_int(t, "error.status", st) != 0 ||
           tool_table_set_str(t, "error.message", why) != 0;
    failed = 1;
  }
  int werr = oom ? -1 : tool_table_write(t, stdout);
  if (oom) fputs(PROG ": out of memory\n", stderr);
  else if (werr) fputs(PROG ": error writing the output\n", stderr);
  tool_table_free(t);
  tool_phys_free(&ph);
  return (failed || werr) ? EXIT_NUMERIC : 0;
}
