#include "tool_spectrum.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* s right-aligned in w columns, counting UTF-8 characters (not bytes), then a space. */
static int put_label(FILE *out, const char *s, int w) {
  int chars = 0;
  for (const unsigned char *c = (const unsigned char *)s; *c; c++)
    if ((*c & 0xC0) != 0x80) chars++;
  for (int k = chars; k < w; k++)
    if (fputc(' ', out) == EOF) return -1;
  return fprintf(out, "%s ", s) < 0 ? -1 : 0;
}

static int put_labels(FILE *out, const char *const *lab, const int *w, int n) {
  int bad = 0;
  for (int k = 0; k < n; k++) bad |= put_label(out, lab[k], w[k]);
  return (bad || fputc('\n', out) == EOF) ? -1 : 0;
}

int tool_spectrum_check_omega(const tool_sweep *w, char *msg, size_t len) {
  for (size_t k = 0; k < w->n; k++)
    if (!isfinite(w->v[k]) || w->v[k] < 0.0) {
      snprintf(msg, len, "--omega: %g is outside its valid range [0, inf) (reduced frequency "
               "ω* = ω/ν)", w->v[k]);
      return -1;
    }
  return 0;
}

void tool_spectrum_json(tool_buf *b, const sonine_spectrum_result *r) {
  const size_t N = r->N;
  tool_buf_printf(b, "[");
  int first = 1;
  for (size_t k = 0; k < r->nomega; k++)
    for (size_t n = 0; n < r->n_valid; n++) {
      const size_t i = k * N + n;
      const char *key[8] = {"omega", "N", "D_re", "D_im", "lambda_re", "lambda_im", "eps0", "eps"};
      const double v[8] = {r->omega[k], (double)(n + 1), r->D_re[i], r->D_im[i], r->lambda_re[i],
                           r->lambda_im[i], r->eps0[i], r->eps[i]};
      tool_buf_printf(b, first ? "{" : ", {");
      first = 0;
      for (int q = 0; q < 8; q++) {
        tool_buf_printf(b, q ? ", \"%s\": " : "\"%s\": ", key[q]);
        if (q == 1) tool_buf_printf(b, "%zu", n + 1);
        else tool_buf_json_num(b, v[q]);
      }
      tool_buf_printf(b, "}");
    }
  tool_buf_printf(b, "]");
}

/* The fields of the library's group spectrum_best, in its order: their indices (at most
 * max); the count. */
static size_t best_fields(size_t *idx, size_t max) {
  size_t n = 0;
  for (size_t i = 0; sonine_converge_field_info(i) && n < max; i++)
    if (!strcmp(sonine_converge_field_info(i)->group, "spectrum_best")) idx[n++] = i;
  return n;
}
#define BEST_MAX 32

void tool_spectrum_best_keys(tool_buf *b, const char *prefix) {
  size_t idx[BEST_MAX];
  const size_t nf = best_fields(idx, BEST_MAX);
  for (size_t q = 0; q < nf; q++)
    tool_buf_printf(b, "%s%s%s%s", q ? ", " : "", prefix ? prefix : "", prefix ? "." : "",
                    sonine_converge_field_info(idx[q])->key);
}

/* The values of the group's fields for r: one malloc'd block, field q at v[q] (per
 * frequency, or one number for a scalar field: scalar[q]).  NULL out of memory. */
static double *best_values(const sonine_converge_result *r, const size_t *idx, size_t nf,
                           const double **v, int *scalar) {
  size_t total = 0;
  for (size_t q = 0; q < nf; q++) total += sonine_converge_field_size(r, idx[q]);
  double *block = malloc((total ? total : 1) * sizeof *block);
  if (!block) return NULL;
  double *at = block;
  for (size_t q = 0; q < nf; q++) {
    scalar[q] = sonine_converge_field_info(idx[q])->shape == SONINE_CONVERGE_SCALAR;
    v[q] = at;
    at += sonine_converge_field_get(r, idx[q], at);
  }
  return block;
}

void tool_spectrum_best_json(tool_buf *b, const sonine_converge_result *r) {
  size_t idx[BEST_MAX];
  const size_t nf = best_fields(idx, BEST_MAX);
  const double *v[BEST_MAX];
  int scalar[BEST_MAX];
  double *block = best_values(r, idx, nf, v, scalar);
  if (!block) {
    b->oom = 1;
    return;
  }
  const size_t nw = r->spectrum_best->nomega;
  tool_buf_printf(b, "[");
  for (size_t k = 0; k < nw; k++) {
    tool_buf_printf(b, k ? ", {" : "{");
    for (size_t q = 0; q < nf; q++) {
      const sonine_converge_field *f = sonine_converge_field_info(idx[q]);
      tool_buf_printf(b, q ? ", \"%s\": " : "\"%s\": ", f->key);
      if (!strcmp(f->key, "N")) tool_buf_printf(b, "%zu", r->spectrum_best->N);
      else tool_buf_json_num(b, scalar[q] ? v[q][0] : v[q][k]);
    }
    tool_buf_printf(b, "}");
  }
  tool_buf_printf(b, "]");
  free(block);
}

int tool_spectrum_best_columns(tool_table *t) {
  size_t idx[BEST_MAX];
  const size_t nf = best_fields(idx, BEST_MAX);
  char key[96];
  for (size_t q = 0; q < nf; q++) {
    snprintf(key, sizeof key, "spectrum_best.%s", sonine_converge_field_info(idx[q])->key);
    if (tool_table_column(t, key, NULL) != 0) return -1;
  }
  return tool_table_column(t, "note", NULL);
}

int tool_spectrum_best_rows(tool_table *t, const sonine_converge_result *r,
                            int (*fill)(tool_table *t, const void *ctx), const void *ctx) {
  size_t idx[BEST_MAX];
  const size_t nf = best_fields(idx, BEST_MAX);
  const double *v[BEST_MAX];
  int scalar[BEST_MAX];
  double *block = best_values(r, idx, nf, v, scalar);
  if (!block) return -1;
  const sonine_converge_spectrum_best *best = r->spectrum_best;
  const char *why = r->stage[SONINE_CONVERGE_STAGE_SPECTRUM].message;
  char key[96];
  int bad = 0;
  for (size_t k = 0; k < best->nomega && !bad; k++) {
    bad = tool_table_row(t) != 0 || (fill && fill(t, ctx) != 0);
    for (size_t q = 0; q < nf && !bad; q++) {
      const sonine_converge_field *f = sonine_converge_field_info(idx[q]);
      snprintf(key, sizeof key, "spectrum_best.%s", f->key);
      if (!strcmp(f->key, "N")) bad = tool_table_set_int(t, key, (long)best->N) != 0;
      else bad = tool_table_set_num(t, key, scalar[q] ? v[q][0] : v[q][k]) != 0;
    }
    /* a refused frequency: its values missing, the spectrum's message beside them */
    if (!bad && !isfinite(best->eps0[k]) && why[0]) bad = tool_table_set_str(t, "note", why) != 0;
  }
  free(block);
  return bad ? -1 : 0;
}

/* A number of the text table in the field width w, or "-" for a missing one (NaN: a
 * refused frequency; docs/cli.md "Missing values"). */
static int put_num(FILE *out, const char *fmt, int w, double x, const char *sep) {
  if (isfinite(x)) return fprintf(out, fmt, w, x) < 0 || fputs(sep, out) < 0;
  return fprintf(out, "%*s%s", w, "-", sep) < 0;
}

int tool_spectrum_text(FILE *out, const sonine_spectrum_result *r,
                       const sonine_converge_spectrum_best *best) {
  const size_t N = r->N, n = r->n_valid;
  if (n < 1) return 0;
  int bad = fprintf(out, "\nFrequency-resolved Einstein relation at order N = %zu:\n"
                    "# ω* = ω/ν; D*(ω), λ*(ω): transforms of C(t) = <v_x(t) v_x(0)> and of the "
                    "response R(t) to a force impulse, in the units of D*, λ* (4.26)\n"
                    "# ε0(ω) = Re D*/(τ0 Re λ*) = T_eff(ω)/T0, ε(ω) = T_eff(ω)/T_b; Δ: change of "
                    "ε0 - 1 from order N - 1; ±: truncation errors of ε0(ω) (after Δ) and of ε(ω) "
                    "(after it) in N and P (the tail rule of the best estimate)\n", n) < 0;
  {
    static const char *const lab[10] = {"ω*",        "Re D*", "Im D*", "Re λ*", "Im λ*",
                                        "ε0(ω) - 1", "Δ",     "±",     "ε(ω)",  "±"};
    static const int w[10] = {10, 15, 15, 15, 15, 15, 10, 10, 15, 10};
    bad |= put_labels(out, lab, w, 10);
  }
  for (size_t k = 0; k < r->nomega; k++) {
    const size_t i = k * N + n - 1;
    const double d = n > 1 ? r->eps0[i] - r->eps0[i - 1] : 0.0;
    bad |= put_num(out, "%*.4g", 10, r->omega[k], " ");
    bad |= put_num(out, "%*.9f", 15, r->D_re[i], " ");
    bad |= put_num(out, "%*.9f", 15, r->D_im[i], " ");
    bad |= put_num(out, "%*.9f", 15, r->lambda_re[i], " ");
    bad |= put_num(out, "%*.9f", 15, r->lambda_im[i], " ");
    bad |= put_num(out, "%*.6e", 15, r->eps0[i] - 1.0, " ");
    bad |= put_num(out, "%*.1e", 10, d, " ");
    bad |= put_num(out, "%*.1e", 10, best ? best->eps0_error[k] : NAN, " ");
    bad |= put_num(out, "%*.12f", 15, r->eps[i], " ");
    bad |= put_num(out, "%*.1e", 10, best ? best->eps_error[k] : NAN, "\n");
  }
  return bad ? -1 : 0;
}

void tool_spectrum_dsmc_json(tool_buf *b, const sonine_dsmc_spectrum_result *r) {
  tool_buf_printf(b, "[");
  for (size_t j = 0; j < r->nomega; j++) {
    const char *key[8] = {"D_re", "D_im", "lambda_re", "lambda_im", "eps0", "eps", "D_ratio",
                          "lambda_ratio"};
    const sonine_dsmc_estimate *e[8] = {&r->D_re[j],      &r->D_im[j], &r->lambda_re[j],
                                        &r->lambda_im[j], &r->eps0[j], &r->eps[j],
                                        &r->D_ratio[j],   &r->lambda_ratio[j]};
    tool_buf_printf(b, j ? ", {\"omega\": " : "{\"omega\": ");
    tool_buf_json_num(b, r->omega[j]);
    for (int q = 0; q < 8; q++) {
      tool_buf_printf(b, ", \"%s\": ", key[q]);
      tool_buf_json_num(b, e[q]->value);
      tool_buf_printf(b, ", \"%s_stderr\": ", key[q]);
      tool_buf_json_num(b, e[q]->err);
    }
    tool_buf_printf(b, "}");
  }
  tool_buf_printf(b, "]");
}

void tool_spectrum_dsmc_series_json(tool_buf *b, const sonine_dsmc_spectrum_result *r) {
  tool_buf_printf(b, "{\"t_star\": ");
  tool_buf_json_list(b, r->t_star, r->nt);
  tool_buf_printf(b, ", \"C_star\": ");
  tool_buf_json_list(b, r->C_star, r->nt);
  tool_buf_printf(b, ", \"C_stderr\": ");
  tool_buf_json_list(b, r->C_err, r->nt);
  tool_buf_printf(b, ", \"R_star\": ");
  tool_buf_json_list(b, r->R_star, r->nt);
  tool_buf_printf(b, ", \"R_stderr\": ");
  tool_buf_json_list(b, r->R_err, r->nt);
  tool_buf_printf(b, "}");
}

int tool_spectrum_dsmc_text(FILE *out, const sonine_dsmc_spectrum_result *r) {
  int bad = fprintf(out, "\nDSMC spectra (a second run of the same options and seed with "
                    "re-synchronised, kicked twins: %ld windows, %ld jackknife blocks; T* = %.6g "
                    "+- %.2g, T0/T = %.6g +- %.2g)%s:\n"
                    "# ω* = ω/ν; D*(ω), λ*(ω): transforms of C(t) and of the response to a force "
                    "impulse, in the units of D*, λ* (4.26); ε0(ω) = Re D*/(τ0 Re λ*), ε(ω) = "
                    "T_eff(ω)/T_b; +- one standard error (no time-step bias estimate)\n",
                    r->segments, r->blocks, r->T_star.value, r->T_star.err, r->T0_over_T.value,
                    r->T0_over_T.err, r->interrupted ? " (INTERRUPTED: partial)" : "") < 0;
  {
    static const char *const lab[6] = {"ω*", "Re D*", "Re λ*", "Re D*(ω)/D*(0)", "ε0(ω) - 1",
                                       "ε(ω)"};
    static const int w[6] = {10, 24, 24, 24, 24, 24};
    bad |= put_labels(out, lab, w, 6);
  }
  for (size_t j = 0; j < r->nomega; j++)
    bad |= fprintf(out, "%10.4g %11.6f +- %9.6f %11.6f +- %9.6f %11.6f +- %9.6f %11.5f +- %9.5f "
                   "%11.5f +- %9.5f\n", r->omega[j], r->D_re[j].value, r->D_re[j].err,
                   r->lambda_re[j].value, r->lambda_re[j].err, r->D_ratio[j].value,
                   r->D_ratio[j].err, r->eps0[j].value - 1.0, r->eps0[j].err, r->eps[j].value,
                   r->eps[j].err) < 0;
  return bad ? -1 : 0;
}
