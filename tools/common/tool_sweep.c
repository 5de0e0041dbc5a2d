/* Sweep lists.  Range points are computed as start + i*step (never by accumulation, which
 * drifts) and then snapped to the decimal grid the user wrote, so that a range and the
 * equivalent comma list give bit-identical parameters. */
#include "tool_sweep.h"
#include "tool_number.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* A grid point within this many steps of stop counts as stop (absorbs (stop-start)/step
 * rounding such as 0.9/0.05 = 17.999999999999996). */
#define TOOL_SWEEP_SNAP 1e-9

static int push(tool_sweep *sw, size_t *cap, double v, char *msg, size_t msglen) {
  if (sw->n >= TOOL_SWEEP_MAX) {
    snprintf(msg, msglen, "more than %d values", TOOL_SWEEP_MAX);
    return -1;
  }
  if (sw->n == *cap) {
    size_t nc = *cap ? 2 * *cap : 8;
    double *nv = realloc(sw->v, nc * sizeof *nv);
    if (nv == NULL) {
      snprintf(msg, msglen, "out of memory");
      return -1;
    }
    sw->v = nv;
    *cap = nc;
  }
  sw->v[sw->n++] = v;
  return 0;
}

static double snap_decimal(double v, int places) {
  if (places < 0 || places > 17 || fabs(v) >= 1e15) return v;
  char buf[64];
  snprintf(buf, sizeof buf, "%.*f", places, v);
  return strtod(buf, NULL);
}

static int parse_range(char *text, tool_sweep *sw, size_t *cap, char *msg, size_t msglen) {
  char *part[3];
  part[0] = text;
  part[1] = strchr(part[0], ':');
  if (part[1] == NULL) goto shape;
  *part[1]++ = '\0';
  part[2] = strchr(part[1], ':');
  if (part[2] == NULL) goto shape;
  *part[2]++ = '\0';
  if (strchr(part[2], ':') != NULL) goto shape;

  double x[3];
  for (int k = 0; k < 3; k++) {
    if (tool_parse_double(part[k], &x[k]) != 0) {
      snprintf(msg, msglen, "'%s' is not a number (range start:stop:step)", part[k]);
      return -1;
    }
  }
  double start = x[0], stop = x[1], step = x[2];
  if (!(step > 0)) {
    snprintf(msg, msglen, "range step must be > 0 (got %s)", part[2]);
    return -1;
  }
  if (stop < start) {
    snprintf(msg, msglen, "range %s:%s:%s is empty (stop < start)", part[0], part[1], part[2]);
    return -1;
  }
  double span = (stop - start) / step;
  if (!(span < TOOL_SWEEP_MAX)) {
    snprintf(msg, msglen, "range gives more than %d values", TOOL_SWEEP_MAX);
    return -1;
  }
  size_t count = (size_t)floor(span + TOOL_SWEEP_SNAP) + 1;
  int p0 = tool_decimal_places(part[0]), p2 = tool_decimal_places(part[2]);
  int places = (p0 < 0 || p2 < 0) ? -1 : (p0 > p2 ? p0 : p2);
  for (size_t i = 0; i < count; i++) {
    double v = start + (double)i * step;
    if (fabs(v - stop) <= TOOL_SWEEP_SNAP * step) v = stop;
    else v = snap_decimal(v, places);
    if (push(sw, cap, v, msg, msglen) != 0) return -1;
  }
  return 0;
shape:
  snprintf(msg, msglen, "a range needs exactly start:stop:step");
  return -1;
}

int tool_sweep_parse(const char *arg, tool_sweep *sw, char *msg, size_t msglen) {
  sw->n = 0;
  sw->v = NULL;
  size_t cap = 0;
  if (arg == NULL || arg[0] == '\0') {
    snprintf(msg, msglen, "empty value list");
    return -1;
  }
  char *copy = strdup(arg);
  if (copy == NULL) {
    snprintf(msg, msglen, "out of memory");
    return -1;
  }
  int status = 0;
  char *cursor = copy;
  for (;;) {
    char *comma = strchr(cursor, ',');
    if (comma) *comma = '\0';
    double v;
    if (strspn(cursor, " \t") == strlen(cursor)) {
      snprintf(msg, msglen, "empty element in list '%s'", arg);
      status = -1;
    } else if (strchr(cursor, ':') != NULL) {
      status = parse_range(cursor, sw, &cap, msg, msglen);
    } else if (tool_parse_double(cursor, &v) != 0) {
      snprintf(msg, msglen, "'%s' is not a number", cursor);
      status = -1;
    } else {
      status = push(sw, &cap, v, msg, msglen);
    }
    if (status != 0 || comma == NULL) break;
    cursor = comma + 1;
  }
  free(copy);
  if (status != 0) tool_sweep_free(sw);
  return status;
}

void tool_sweep_free(tool_sweep *sw) {
  free(sw->v);
  sw->v = NULL;
  sw->n = 0;
}
