/* tool_spectrum.h: the frequency-resolved Einstein relation for the tools: the theory's
 * spectra (sonine-converge --omega, computed by sonine_converge_point) and the DSMC's
 * (sonine-dsmc --spectrum) as JSON lists and text tables.  The physics is the library's
 * (sonine_converge.h, sonine_spectrum.h, sonine_dsmc_spectrum.h). */
#ifndef SONINE_TOOL_SPECTRUM_H
#define SONINE_TOOL_SPECTRUM_H

#include <stddef.h>
#include <stdio.h>

#include "sonine.h"
#include "tool_buf.h"
#include "tool_table.h"
#include "tool_sweep.h"

/* Check an --omega list: every ω* finite and ≥ 0.  0, or -1 with the reason in msg. */
int tool_spectrum_check_omega(const tool_sweep *w, char *msg, size_t len);

/* JSON list of {omega, N, D_re, D_im, lambda_re, lambda_im, eps0, eps}, one object per
 * frequency and valid order (orders fastest). */
void tool_spectrum_json(tool_buf *b, const sonine_spectrum_result *r);

/* JSON list of the spectra's best estimate of the point r (its spectrum_best), one object per
 * frequency with the keys of the library's field group spectrum_best in its order (omega, N,
 * eps0, eps0_error, eps0_change_N, eps0_change_P, eps, eps_error, eps_change_N, eps_change_P,
 * D_re, D_im, D_error, lambda_re, lambda_im, lambda_error; sonine_converge_field_info; null
 * where missing). */
void tool_spectrum_best_json(tool_buf *b, const sonine_converge_result *r);

/* The same keys as "spectrum_best.<key>", for the help texts and the CSV header (", "
 * between them; prefix NULL: the bare keys). */
void tool_spectrum_best_keys(tool_buf *b, const char *prefix);

/* The CSV of the spectra.  _columns declares "spectrum_best.<key>" for every key of the
 * field group and "note" (after the caller's columns, e.g. the params).  _rows adds one row
 * per frequency of the point r: fill(t, ctx) first sets the caller's fields of the row, then
 * the values of spectrum_best follow (a missing field where the JSON has null) and, at a
 * refused frequency, "note" the spectrum's message.  0, or -1 out of memory. */
int tool_spectrum_best_columns(tool_table *t);
int tool_spectrum_best_rows(tool_table *t, const sonine_converge_result *r,
                            int (*fill)(tool_table *t, const void *ctx), const void *ctx);

/* Text table: one row per frequency at the largest valid order N, with the change of
 * ε0 − 1 from order N − 1 and, with best, the truncation errors of ε0(ω) and of ε(ω) (the
 * rule of the best estimate).  Returns 0 or -1 on a write error. */
int tool_spectrum_text(FILE *out, const sonine_spectrum_result *r,
                       const sonine_converge_spectrum_best *best);

/* JSON list of the DSMC spectrum (sonine-dsmc --spectrum): one object per frequency,
 * {omega, D_re, D_re_stderr, D_im, D_im_stderr, lambda_re, lambda_re_stderr, lambda_im,
 * lambda_im_stderr, eps0, eps0_stderr, eps, eps_stderr, D_ratio, D_ratio_stderr,
 * lambda_ratio, lambda_ratio_stderr} (the names of tool_spectrum_json, plus _stderr). */
void tool_spectrum_dsmc_json(tool_buf *b, const sonine_dsmc_spectrum_result *r);

/* JSON object of the measured series {t_star, C_star, C_stderr, R_star, R_stderr}. */
void tool_spectrum_dsmc_series_json(tool_buf *b, const sonine_dsmc_spectrum_result *r);

/* Text table of the DSMC spectrum, one row per frequency.  Returns 0 or -1 on a write error. */
int tool_spectrum_dsmc_text(FILE *out, const sonine_dsmc_spectrum_result *r);

#endif
