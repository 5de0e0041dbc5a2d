/* Command-line options shared by the tools. */
#include "tool_opts.h"

#include <errno.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "sonine.h"
#include "tool_number.h"

enum { VAL_HELP = 'h', VAL_VERSION = 'V', VAL_HELP_MARKDOWN = 901 };

void tool_opts_init(tool_opts *op, const char *prog, void (*usage)(FILE *)) {
  memset(op, 0, sizeof *op);
  op->prog = prog;
  op->usage = usage;
  op->status = TOOL_OPTS_OK;
  tool_opts_add(op, "help", no_argument, VAL_HELP);
  tool_opts_add(op, "version", no_argument, VAL_VERSION);
  /* not in --help: the option tables of docs/cli.md (tools/sonine-cli-docs.py) */
  tool_opts_add(op, "help-markdown", no_argument, VAL_HELP_MARKDOWN);
}

void tool_opts_free(tool_opts *op) {
  free(op->opts);
  op->opts = NULL;
  op->n = op->cap = 0;
}

void tool_opts_add(tool_opts *op, const char *name, int has_arg, int val) {
  if (op->oom) return;
  if (op->n + 2 > op->cap) { /* room for the new entry and the terminator */
    size_t nc = op->cap ? 2 * op->cap : 32;
    struct option *p = realloc(op->opts, nc * sizeof *p);
    if (!p) {
      op->oom = 1;
      return;
    }
    op->opts = p;
    op->cap = nc;
  }
  op->opts[op->n++] = (struct option){name, has_arg, NULL, val};
  op->opts[op->n] = (struct option){NULL, 0, NULL, 0};
}

void tool_opts_add_phys(tool_opts *op, tool_phys *ph) {
  op->ph = ph;
  for (int i = 0; i < TOOL_PHYS_COUNT; i++)
    tool_opts_add(op, tool_phys_name(i), required_argument, TOOL_OPTS_VAL_PHYS0 + i);
}

void tool_opts_add_format(tool_opts *op, tool_format *fmt) {
  op->fmt = fmt;
  tool_opts_add(op, "format", required_argument, TOOL_OPTS_VAL_FORMAT);
}

int tool_opts_error(tool_opts *op, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  fprintf(stderr, "%s: ", op->prog);
  vfprintf(stderr, fmt, ap);
  fputc('\n', stderr);
  va_end(ap);
  return op->status = TOOL_EXIT_USAGE;
}

/* After --help or --version: exit 0, or 1 when stdout could not take the text. */
static int written(tool_opts *op, const char *what) {
  if (fflush(stdout) != 0 || ferror(stdout)) {
    fprintf(stderr, "%s: cannot write the %s: %s\n", op->prog, what,
            errno ? strerror(errno) : "write error");
    return op->status = TOOL_EXIT_NUMERIC;
  }
  return op->status = 0;
}

int tool_opts_next(tool_opts *op, int argc, char **argv) {
  if (op->status != TOOL_OPTS_OK) return TOOL_OPTS_STOP;
  if (op->oom) {
    fprintf(stderr, "%s: out of memory\n", op->prog);
    op->status = TOOL_EXIT_NUMERIC;
    return TOOL_OPTS_STOP;
  }
  char msg[1024];
  opterr = 0; /* messages are printed here, in one format */
  for (;;) {
    const int c = getopt_long(argc, argv, ":hV", op->opts, NULL);
    if (c == -1) break;
    if (op->ph && c >= TOOL_OPTS_VAL_PHYS0 && c < TOOL_OPTS_VAL_PHYS0 + TOOL_PHYS_COUNT) {
      if (tool_phys_parse(op->ph, c - TOOL_OPTS_VAL_PHYS0, optarg, msg, sizeof msg) != 0) {
        tool_opts_error(op, "%s", msg);
        return TOOL_OPTS_STOP;
      }
      continue;
    }
    switch (c) {
    case TOOL_OPTS_VAL_FORMAT:
      if (op->fmt && tool_format_parse(optarg, op->fmt) == 0) continue;
      tool_opts_error(op, "--format: '%s' is not a format (valid: text, csv, json)", optarg);
      return TOOL_OPTS_STOP;
    case VAL_HELP:
      errno = 0;
      op->usage(stdout);
      written(op, "help");
      return TOOL_OPTS_STOP;
    case VAL_HELP_MARKDOWN:
      errno = 0;
      if (tool_help_markdown(stdout, op->usage, op->ph != NULL) != 0) {
        fprintf(stderr, "%s: out of memory\n", op->prog);
        op->status = TOOL_EXIT_NUMERIC;
        return TOOL_OPTS_STOP;
      }
      written(op, "tables");
      return TOOL_OPTS_STOP;
    case VAL_VERSION:
      errno = 0;
      printf("%s (sonine) %s\n", op->prog, sonine_version());
      written(op, "version");
      return TOOL_OPTS_STOP;
    case ':':
      tool_opts_error(op, "option '%s' needs a value (see --help)", argv[optind - 1]);
      return TOOL_OPTS_STOP;
    case '?':
      tool_opts_error(op, "unknown option '%s' (see --help)", argv[optind - 1]);
      return TOOL_OPTS_STOP;
    default:
      return c;
    }
  }
  if (optind < argc) {
    tool_opts_error(op, "unexpected argument '%s' (all input is given by options, see --help)",
                    argv[optind]);
    return TOOL_OPTS_STOP;
  }
  return TOOL_OPTS_DONE;
}

int tool_opts_uint(const char *name, const char *arg, unsigned long long lo,
                   unsigned long long hi, const char *range, unsigned long long *out, char *msg,
                   size_t len) {
  char own[96];
  if (!range) {
    snprintf(own, sizeof own, "[%llu, %llu]", lo, hi);
    range = own;
  }
  const char *q = arg;
  while (*q == ' ') q++;
  char *end = NULL;
  errno = 0;
  const int sign = *q == '-' || *q == '+';
  const unsigned long long v = sign ? 0 : strtoull(q, &end, 10);
  if (sign || end == q || errno == ERANGE || (end && *end)) {
    if ((*q == '-' && q[1] >= '0' && q[1] <= '9') || (!sign && errno == ERANGE))
      snprintf(msg, len, "--%s: %s is outside its valid range %s", name, arg, range);
    else
      snprintf(msg, len, "--%s: '%s' is not an integer (valid: %s)", name, arg, range);
    return -1;
  }
  if (v < lo || v > hi) {
    snprintf(msg, len, "--%s: %s is outside its valid range %s", name, arg, range);
    return -1;
  }
  *out = v;
  return 0;
}

int tool_opts_num(const char *name, const char *arg, double *out, char *msg, size_t len) {
  if (tool_parse_double(arg, out) != 0) {
    snprintf(msg, len, "--%s: '%s' is not a finite number", name, arg);
    return -1;
  }
  return 0;
}

int tool_opts_choice(const char *name, const char *arg, const char *what,
                     const char *const words[], const int vals[], size_t n, int *out, char *msg,
                     size_t len) {
  for (size_t i = 0; i < n; i++)
    if (strcmp(arg, words[i]) == 0) {
      *out = vals[i];
      return 0;
    }
  int w = snprintf(msg, len, "--%s: '%s' is not %s (valid: ", name, arg, what);
  for (size_t i = 0; i < n && w >= 0 && (size_t)w < len; i++)
    w += snprintf(msg + w, len - (size_t)w, "%s%s", i ? ", " : "", words[i]);
  if (w >= 0 && (size_t)w < len) snprintf(msg + w, len - (size_t)w, ")");
  return -1;
}

void tool_opts_help_common(FILE *out) {
  fputs("  --help             this help\n"
        "  --version          version of the tool and of the library\n",
        out);
}
