/* The DSMC workspace: the main set of replicas and the companion set at k·dt, options. */
#ifndef SONINE_DSMC_INTERNAL_H
#define SONINE_DSMC_INTERNAL_H

#include "reduce.h"
#include "replica.h"
#include "sonine_dsmc.h"
#include "sonine_params.h"

struct sonine_dsmc {
  sonine_params p;
  sonine_dsmc_options o;       /* resolved: no automatic value left */
  sonine_dsmc_plan plan;
  int R;                       /* replicas per set */
  int nsets;                   /* 1, or 2 with the companion */
  sonine_dsmc_set set[2];
  sonine_dsmc_replica *rep[2];
  int have_run;
  double t_start;              /* wall time at the start of the latest run */
};

/* Run replicas k0..k1-1 of every set (SONINE_EINTR: stopped by the callback), and reduce all
 * replicas of the workspace with the bias and the trust checks (dsmc.c; partial.c uses them
 * for replicas run in several processes). */
int sonine_dsmc_run_range(sonine_dsmc *w, int k0, int k1);
int sonine_dsmc_finish(sonine_dsmc *w, sonine_dsmc_result *res, int stopped);

#endif
