/* Progress line.  Erasing by overwriting with blanks (not an ANSI sequence) keeps it correct on
 * terminals without escape support. */
#define _POSIX_C_SOURCE 200809L
#include "tool_progress.h"

#include <stdio.h>
#include <time.h>
#include <unistd.h>

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

void tool_progress_start(tool_progress *pg, const char *prog, size_t n) {
  pg->on = n > 1 && isatty(fileno(stderr));
  pg->prog = prog;
  pg->n = n;
  pg->t0 = pg->last = pg->on ? now() : 0.0;
  pg->width = 0;
}

void tool_progress_update(tool_progress *pg, size_t done) {
  if (!pg->on) return;
  double t = now();
  if (t - pg->t0 < 0.5 || t - pg->last < 0.2) return;
  pg->last = t;
  double rate = done / (t - pg->t0);
  double left = rate > 0 ? (pg->n - done) / rate : 0.0;
  int w = fprintf(stderr, "\r%s: point %zu of %zu (%.0f%%), about %.0f s left", pg->prog, done,
                  pg->n, 100.0 * done / pg->n, left);
  if (w > 1) {
    size_t nw = (size_t)w - 1;
    for (size_t i = nw; i < pg->width; i++) fputc(' ', stderr);
    if (nw > pg->width) pg->width = nw;
  }
  fflush(stderr);
}

void tool_progress_end(tool_progress *pg) {
  if (!pg->on || pg->width == 0) return;
  fputc('\r', stderr);
  for (size_t i = 0; i < pg->width; i++) fputc(' ', stderr);
  fputc('\r', stderr);
  fflush(stderr);
  pg->width = 0;
}
