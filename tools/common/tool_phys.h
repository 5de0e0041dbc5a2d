/* tool_phys.h: the physical command-line options shared by the tools (--d, --alpha, ...,
 * closures, overrides), each taking a sweep list, and the Cartesian product of their values
 * as sonine_params points. */
#ifndef SONINE_TOOL_PHYS_H
#define SONINE_TOOL_PHYS_H

#include <stdio.h>

#include "sonine.h"
#include "tool_sweep.h"
#include "tool_table.h"

/* The options: the library's parameters (sonine_params_info), in the order of the Cartesian
 * product: the first is the outermost loop and the last the innermost (fastest varying). */
enum {
  TOOL_PHYS_D = SONINE_PARAMS_D,
  TOOL_PHYS_PHI = SONINE_PARAMS_PHI,
  TOOL_PHYS_TB_STAR = SONINE_PARAMS_TB_STAR,
  TOOL_PHYS_ALPHA = SONINE_PARAMS_ALPHA,
  TOOL_PHYS_ALPHA0 = SONINE_PARAMS_ALPHA0,
  TOOL_PHYS_MASS_RATIO = SONINE_PARAMS_MASS_RATIO,
  TOOL_PHYS_SIZE_RATIO = SONINE_PARAMS_SIZE_RATIO,
  TOOL_PHYS_CHI = SONINE_PARAMS_CHI,
  TOOL_PHYS_CHI0 = SONINE_PARAMS_CHI0,
  TOOL_PHYS_R = SONINE_PARAMS_R,
  TOOL_PHYS_R0 = SONINE_PARAMS_R0,
  TOOL_PHYS_GAMMA_STAR = SONINE_PARAMS_GAMMA_STAR,
  TOOL_PHYS_GAMMA0_STAR = SONINE_PARAMS_GAMMA0_STAR,
  TOOL_PHYS_TAU0 = SONINE_PARAMS_TAU0,
  TOOL_PHYS_C0 = SONINE_PARAMS_C0,
  TOOL_PHYS_C = SONINE_PARAMS_C,
  TOOL_PHYS_SYSTEM = SONINE_PARAMS_SYSTEM,
  TOOL_PHYS_FIELD_PROTOCOL = SONINE_PARAMS_FIELD_PROTOCOL,
  TOOL_PHYS_COUNT = SONINE_PARAMS_COUNT
};

typedef struct {
  tool_sweep sweep[TOOL_PHYS_COUNT]; /* sweep[i].n == 0: option i not given */
  size_t npoints;                    /* size of the Cartesian product (set by _finish) */
} tool_phys;

/* Empty set of options (every one at its default). */
void tool_phys_init(tool_phys *ph);

/* Release the value lists. */
void tool_phys_free(tool_phys *ph);

/* Print the help lines of the physical options and of the sweep syntax. */
void tool_phys_help(FILE *out);

/* The physical options as a Markdown table (docs/cli.md, --help-markdown): per option of the
 * library's table its option, Python keyword, symbol, valid range and default, and the
 * meaning its --help line gives. */
void tool_phys_help_markdown(FILE *out);

/* Text as one cell of a Markdown table: a line break and the indentation after it become one
 * space, an option ("--name") becomes code, and '|', '*', '`', '$' (math in the docs) and
 * '\\' are escaped. */
void tool_markdown_cell(FILE *out, const char *text);

/* Long option name of option i ("alpha", "mass-ratio", ...). */
const char *tool_phys_name(int i);

/* Parse the argument of option i (a repeated option replaces the earlier list).  0 on success,
 * -1 with "--name: reason (valid range)" in msg. */
int tool_phys_parse(tool_phys *ph, int i, const char *arg, char *msg, size_t msglen);

/* Count the points; then check every point with sonine_params_check(),
 * sonine_params_closures_eval() and the derived-quantity check of sonine_state_solve()
 * (SONINE_EDOM: an override that makes c or c0 inadmissible).  0 on success, -1 with a
 * message naming the option in msg. */
int tool_phys_finish(tool_phys *ph, char *msg, size_t msglen);

/* Parameters of point k < npoints: sonine_params_default() with the given options applied;
 * α0 follows α when --alpha0 is not given. */
void tool_phys_point(const tool_phys *ph, size_t k, sonine_params *p);

/* Nonzero when option i takes more than one value, or (α0) follows a varying α. */
int tool_phys_varies(const tool_phys *ph, int i);

/* Declare the params.* columns (d, phi, Tb_star, alpha, alpha0, mass_ratio, size_ratio, system,
 * field_protocol) with text labels on those that vary, and add a text note with the values
 * held fixed (a choice only when it is not its default). */
int tool_phys_columns(const tool_phys *ph, tool_table *t);

/* Key of the i-th params.* column ("params.d", ...), NULL past the last. */
const char *tool_phys_param_key(size_t i);

/* Set the params.* fields of the current row from p. */
int tool_phys_record(const sonine_params *p, tool_table *t);

/* "alpha=0.5, mass_ratio=2" for the options that vary (for messages); "" if none vary. */
void tool_phys_describe(const tool_phys *ph, const sonine_params *p, char *buf, size_t len);

#endif
