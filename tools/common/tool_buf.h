/* tool_buf.h: a growable text buffer for building JSON fragments (lists of objects) that the
 * table writer then prints verbatim. */
#ifndef SONINE_TOOL_BUF_H
#define SONINE_TOOL_BUF_H

#include <stddef.h>

typedef struct tool_buf_s {
  char *s;    /* NUL-terminated text ("" after init) */
  size_t len; /* characters in s */
  size_t cap;
  int oom;    /* nonzero once an allocation failed: later appends are ignored */
} tool_buf;

/* Empty buffer (no allocation yet). */
void tool_buf_init(tool_buf *b);

/* Release the text; b becomes empty. */
void tool_buf_free(tool_buf *b);

/* Forget the text but keep the memory. */
void tool_buf_clear(tool_buf *b);

/* Append formatted text. */
void tool_buf_printf(tool_buf *b, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* Append a JSON number: %.17g (round-trip exact), null when not finite (JSON has no NaN). */
void tool_buf_json_num(tool_buf *b, double x);

/* Append a JSON string literal with the needed escapes. */
void tool_buf_json_str(tool_buf *b, const char *s);

/* Append a JSON list of the n numbers x[0..n-1]. */
void tool_buf_json_list(tool_buf *b, const double *x, size_t n);

/* The text, or NULL if an allocation failed. */
const char *tool_buf_text(const tool_buf *b);

#endif
