/* DSMC replicas spread over processes from Python (any concurrent.futures.Executor): a block
 * of replicas of point i run in a worker, their accumulators as bytes, and the reduction of
 * all blocks in the calling process, bit for bit as sonine_py_dsmc_run. */
#ifndef SONINE_PY_SCALE_H
#define SONINE_PY_SCALE_H

#include "sonine_py.h"

/* Run replicas k0..k1-1 of point i; *bytes (free with sonine_py_scale_free) and *len receive
 * their accumulators.  Returns a status, the message in err. */
int sonine_py_dsmc_block(const sonine_py_points *pts, size_t i, const sonine_dsmc_options *o,
                         int k0, int k1, unsigned char **bytes, size_t *len, sonine_py_error *err);

void sonine_py_scale_free(void *p);

/* Load nblk blocks (replicas cuts[j]..cuts[j+1]-1 from bytes[j], lens[j]) into a workspace of
 * point i and reduce: the statuses, keep and phase of sonine_py_dsmc_run. */
int sonine_py_dsmc_gather(const sonine_py_points *pts, size_t i, const sonine_dsmc_options *o,
                          int nblk, const int *cuts, unsigned char **bytes, const size_t *lens,
                          int stopped, sonine_dsmc_result *r, sonine_py_error *err,
                          sonine_dsmc **keep, int *phase);

#endif
