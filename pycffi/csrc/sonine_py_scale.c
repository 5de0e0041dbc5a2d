/* DSMC replicas spread over processes from Python (sonine_py_scale.h). */
#include "sonine_py_scale.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sonine.h"
#include "sonine_py_internal.h"

int sonine_py_dsmc_block(const sonine_py_points *pts, size_t i, const sonine_dsmc_options *o,
                         int k0, int k1, unsigned char **bytes, size_t *len, sonine_py_error *err) {
  sonine_error_handler_t *previous = sonine_py_enter(err);
  *bytes = NULL;
  *len = 0;
  int st;
  sonine_dsmc *w = sonine_py_dsmc_open(pts, i, o, NULL, NULL, &st);
  if (w) {
    st = sonine_dsmc_run_replicas(w, k0, k1);
    size_t n = 0;
    if (st == SONINE_SUCCESS || st == SONINE_EINTR) {
      int ps = sonine_dsmc_replicas_pack(w, k0, k1, NULL, &n);
      unsigned char *b = ps ? NULL : malloc(n ? n : 1);
      if (!ps && !b) ps = SONINE_ERROR(SONINE_ENOMEM, "out of memory packing replicas");
      if (!ps) ps = sonine_dsmc_replicas_pack(w, k0, k1, b, &n);
      if (ps) {
        free(b);
        st = ps;
      } else {
        *bytes = b;
        *len = n;
      }
    }
  }
  if (st && st != SONINE_EINTR) sonine_py_error_set(err, i, st);
  sonine_py_dsmc_close(w, st, NULL);
  sonine_set_error_handler(previous);
  return st;
}

void sonine_py_scale_free(void *p) { free(p); }

int sonine_py_dsmc_gather(const sonine_py_points *pts, size_t i, const sonine_dsmc_options *o,
                          int nblk, const int *cuts, unsigned char **bytes, const size_t *lens,
                          int stopped, sonine_dsmc_result *r, sonine_py_error *err,
                          sonine_dsmc **keep, int *phase) {
  sonine_error_handler_t *previous = sonine_py_enter(err);
  int st;
  sonine_dsmc *w = sonine_py_dsmc_open(pts, i, o, keep, phase, &st);
  if (w) {
    for (int j = 0; j < nblk && !st; j++)
      st = sonine_dsmc_replicas_unpack(w, cuts[j], cuts[j + 1], bytes[j], lens[j]);
    if (phase && !st) *phase = 1;
    if (!st) st = sonine_dsmc_reduce_replicas(w, stopped, r);
  }
  if (st) sonine_py_error_set(err, i, st);
  sonine_py_dsmc_close(w, st, keep);
  sonine_set_error_handler(previous);
  return st;
}
