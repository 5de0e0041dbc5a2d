/* tool_sweep.h: lists of values for a command-line option ("0.3", "0.3,0.5,0.7",
 * "0.1:1:0.05", or comma-separated mixtures such as "0.1:0.5:0.1,0.8"). */
#ifndef SONINE_TOOL_SWEEP_H
#define SONINE_TOOL_SWEEP_H

#include <stddef.h>

/* Largest number of values one option may take (guards against a mistyped step). */
#define TOOL_SWEEP_MAX 100000

typedef struct {
  size_t n;  /* number of values (0: option not given) */
  double *v; /* the values, in the order written */
} tool_sweep;

/* Parse arg into sw (which must be empty or previously freed).  A range start:stop:step runs
 * from start up to stop inclusive, stop included when it lies within 1e-9 steps of a grid
 * point; values are start + i*step rounded to the decimal places written (so 0.1:1:0.05 gives
 * exactly the doubles of "0.15", "0.2", ...).  Returns 0, or -1 with a one-line reason in msg
 * (empty list or element, non-numeric text, step <= 0, stop < start, too many values). */
int tool_sweep_parse(const char *arg, tool_sweep *sw, char *msg, size_t msglen);

/* Release the values; sw becomes empty. */
void tool_sweep_free(tool_sweep *sw);

#endif
