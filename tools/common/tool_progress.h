/* tool_progress.h: a one-line progress counter on stderr for long sweeps.  It is shown only
 * when stderr is a terminal (never in pipes, files or tests), appears after half a second,
 * is redrawn at most five times a second, and is erased at the end. */
#ifndef SONINE_TOOL_PROGRESS_H
#define SONINE_TOOL_PROGRESS_H

#include <stddef.h>

typedef struct {
  int on;            /* stderr is a terminal and there is more than one point */
  const char *prog;  /* program name shown in the line */
  size_t n;          /* number of points */
  double t0, last;   /* start and last redraw (seconds, monotonic) */
  size_t width;      /* characters of the line on screen (0: nothing shown) */
} tool_progress;

/* Start counting n points for program prog. */
void tool_progress_start(tool_progress *pg, const char *prog, size_t n);

/* done of n points finished. */
void tool_progress_update(tool_progress *pg, size_t done);

/* Erase the line (if it was drawn). */
void tool_progress_end(tool_progress *pg);

#endif
