/* Growable text buffer.  An allocation failure is remembered rather than returned from every
 * append, so that callers check once, when they take the text. */
#include "tool_buf.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void tool_buf_init(tool_buf *b) { memset(b, 0, sizeof *b); }

void tool_buf_free(tool_buf *b) {
  free(b->s);
  tool_buf_init(b);
}

void tool_buf_clear(tool_buf *b) {
  b->len = 0;
  if (b->s) b->s[0] = '\0';
}

static int reserve(tool_buf *b, size_t extra) {
  if (b->oom) return -1;
  if (b->len + extra + 1 <= b->cap) return 0;
  size_t nc = b->cap ? b->cap : 256;
  while (nc < b->len + extra + 1) nc *= 2;
  char *ns = realloc(b->s, nc);
  if (ns == NULL) {
    b->oom = 1;
    return -1;
  }
  b->s = ns;
  b->cap = nc;
  return 0;
}

void tool_buf_printf(tool_buf *b, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  int n = vsnprintf(NULL, 0, fmt, ap);
  va_end(ap);
  if (n < 0 || reserve(b, (size_t)n) != 0) {
    b->oom = 1;
    return;
  }
  va_start(ap, fmt);
  vsnprintf(b->s + b->len, (size_t)n + 1, fmt, ap);
  va_end(ap);
  b->len += (size_t)n;
}

void tool_buf_json_num(tool_buf *b, double x) {
  if (isfinite(x)) tool_buf_printf(b, "%.17g", x);
  else tool_buf_printf(b, "null");
}

void tool_buf_json_str(tool_buf *b, const char *s) {
  tool_buf_printf(b, "\"");
  for (; *s; s++) {
    unsigned char ch = (unsigned char)*s;
    if (ch == '"' || ch == '\\') tool_buf_printf(b, "\\%c", ch);
    else if (ch == '\n') tool_buf_printf(b, "\\n");
    else if (ch == '\t') tool_buf_printf(b, "\\t");
    else if (ch < 0x20) tool_buf_printf(b, "\\u%04x", ch);
    else tool_buf_printf(b, "%c", ch);
  }
  tool_buf_printf(b, "\"");
}

void tool_buf_json_list(tool_buf *b, const double *x, size_t n) {
  tool_buf_printf(b, "[");
  for (size_t i = 0; i < n; i++) {
    if (i) tool_buf_printf(b, ", ");
    tool_buf_json_num(b, x[i]);
  }
  tool_buf_printf(b, "]");
}

const char *tool_buf_text(const tool_buf *b) {
  if (b->oom) return NULL;
  return b->s ? b->s : "";
}
