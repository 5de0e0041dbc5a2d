/* tool_opts.h: the command-line options of the tools in one place: a long-option table that
 * sizes itself, the options every tool has (the physical parameters of tool_phys.h, --format,
 * --help, --version; the hidden --help-markdown), one getopt loop with one message style, and value parsers whose
 * messages name the option and its valid range.  A usage error is one line on stderr,
 * "prog: --name: ..." and exit status 2, with nothing on stdout.
 *
 *   tool_opts op;
 *   tool_opts_init(&op, "sonine-foo", usage);
 *   tool_opts_add_phys(&op, &ph);
 *   tool_opts_add_format(&op, &fmt);
 *   tool_opts_add(&op, "order", required_argument, OPT_ORDER);
 *   for (int c; (c = tool_opts_next(&op, argc, argv)) >= 0;) switch (c) { ... }
 *   if (op.status != TOOL_OPTS_OK) exit with op.status (0 after --help/--version);
 *   tool_opts_free(&op);
 */
#ifndef SONINE_TOOL_OPTS_H
#define SONINE_TOOL_OPTS_H

#include <getopt.h>
#include <stddef.h>
#include <stdio.h>

#include "tool_phys.h"
#include "tool_table.h"

/* tool_opts_next returns the val of one of the tool's own options (>= 0), or one of these. */
enum {
  TOOL_OPTS_DONE = -1, /* every argument read (op.status is TOOL_OPTS_OK) */
  TOOL_OPTS_STOP = -2  /* stop: op.status is the exit status (0 after --help/--version) */
};

/* op.status while parsing goes well. */
#define TOOL_OPTS_OK (-1)

/* Exit statuses of the tools. */
enum { TOOL_EXIT_NUMERIC = 1, TOOL_EXIT_USAGE = 2 };

/* vals reserved for the common options; a tool's own options use 256..899. */
enum { TOOL_OPTS_VAL_FORMAT = 900, TOOL_OPTS_VAL_PHYS0 = 1000 };

typedef struct {
  const char *prog;
  void (*usage)(FILE *);
  struct option *opts; /* n entries and a terminator */
  size_t n, cap;
  int oom;
  tool_phys *ph;       /* physical options parsed into it (NULL: none) */
  tool_format *fmt;    /* --format parsed into it (NULL: none) */
  int status;          /* TOOL_OPTS_OK, or the exit status once parsing stopped */
} tool_opts;

/* A table holding --help (prints usage to stdout) and --version. */
void tool_opts_init(tool_opts *op, const char *prog, void (*usage)(FILE *));

void tool_opts_free(tool_opts *op);

/* Add a long option; getopt_long returns val for it (256 <= val < 900). */
void tool_opts_add(tool_opts *op, const char *name, int has_arg, int val);

/* The physical options of tool_phys.h, parsed into ph by tool_opts_next. */
void tool_opts_add_phys(tool_opts *op, tool_phys *ph);

/* --format text|csv|json, parsed into fmt by tool_opts_next. */
void tool_opts_add_format(tool_opts *op, tool_format *fmt);

/* The next of the tool's own options (its val; optarg holds its argument), handling the
 * common ones; TOOL_OPTS_DONE when all are read (a positional argument is a usage error) or
 * TOOL_OPTS_STOP with op->status set. */
int tool_opts_next(tool_opts *op, int argc, char **argv);

/* Print "prog: message" on stderr; sets and returns op->status = TOOL_EXIT_USAGE. */
int tool_opts_error(tool_opts *op, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* Value parsers: 0 on success, -1 with "--name: ... (valid ...)" in msg. */

/* A decimal integer lo <= v <= hi; range is the valid range as the message says it
 * (NULL: "[lo, hi]"). */
int tool_opts_uint(const char *name, const char *arg, unsigned long long lo,
                   unsigned long long hi, const char *range, unsigned long long *out, char *msg,
                   size_t len);

/* A finite number. */
int tool_opts_num(const char *name, const char *arg, double *out, char *msg, size_t len);

/* One of n words ("--name: 'x' is not <what> (valid: a, b, c)"); *out = vals[i]. */
int tool_opts_choice(const char *name, const char *arg, const char *what,
                     const char *const words[], const int vals[], size_t n, int *out, char *msg,
                     size_t len);

/* The help lines of --help and --version, in the layout of every tool's help. */
void tool_opts_help_common(FILE *out);

/* The option tables of the user guide (docs/cli.md, the hidden option --help-markdown, which
 * tools/sonine-cli-docs.py reads): with phys, the physical parameters from the library's
 * table and their --help lines (tool_phys_help_markdown); then every section of usage's text
 * that lists options, as a table of option and meaning.  0, or -1 when out of memory. */
int tool_help_markdown(FILE *out, void (*usage)(FILE *), int phys);

#endif
