/* The DSMC workspace: shared model, replicas, FFTW plans, options. */
#ifndef SONINE_DSMC_INTERNAL_H
#define SONINE_DSMC_INTERNAL_H

#include "replica.h"
#include "sonine_dsmc.h"
#include "sonine_params.h"

struct sonine_dsmc {
  sonine_params p;
  sonine_dsmc_options o;
  sonine_dsmc_model m;
  int R;                       /* replicas */
  sonine_dsmc_replica *rep;
  fftw_plan fwd, bwd;
  long long nwarm, nmeas;      /* steps */
  long long tick_steps;        /* steps between MSD snapshots (W/4) */
  int have_run;
};

/* Reset a replica to fresh initial conditions for stream `stream`. */
void sonine_dsmc_replica_reset(sonine_dsmc *w, sonine_dsmc_replica *r, int stream);
/* Allocate / release the arrays of a replica (0 or SONINE_ENOMEM). */
int sonine_dsmc_replica_alloc(sonine_dsmc *w, sonine_dsmc_replica *r);
void sonine_dsmc_replica_free(sonine_dsmc_replica *r);

/* Shared state of a run for progress and cancellation. */
typedef struct {
  long long total;        /* steps over all replicas */
  long long done;         /* updated atomically */
  int stop;               /* set when the callback asks to stop */
  double t_last;          /* wall time of the last callback */
} sonine_dsmc_shared;

/* Run replica r through warm-up and measurement; returns SONINE_EINTR if stopped. */
int sonine_dsmc_replica_run(sonine_dsmc *w, sonine_dsmc_replica *r, sonine_dsmc_shared *sh);

/* Combine the replicas' accumulators into res. */
void sonine_dsmc_reduce(const sonine_dsmc *w, sonine_dsmc_result *res);

/* Monotonic wall clock in seconds. */
double sonine_dsmc_wtime(void);

#endif
