/* sonine-bench-dsmc: speed of the DSMC kernels at N = 10^5 on one core (collision step,
 * bath step, memory per particle) and the wall time to measure D* of the default case to
 * ±0.3 % on all cores, extrapolated from a shorter run's error bar (err ∝ 1/√t).  Medians of
 * repeated measurements; the machine may be shared, so the numbers are noisy. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "sonine.h"
#include "dsmc/dsmc_internal.h"

/* CPU time of the calling thread: on a shared machine it leaves out the time the thread
 * waits for a core, which wall time would count. */
static double cpu_time(void) {
  struct timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int cmp(const void *a, const void *b) {
  const double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

static double median(double *x, int n) {
  qsort(x, (size_t)n, sizeof *x, cmp);
  return n % 2 ? x[n / 2] : 0.5 * (x[n / 2 - 1] + x[n / 2]);
}

int main(int argc, char **argv) {
  int reps = 7;
  double dtime = 40.0;
  for (int i = 1; i < argc; i++) {
    if (!strcmp(argv[i], "--help")) {
      printf("usage: sonine-bench-dsmc [--reps K] [--time T]\n"
             "  --reps K  repetitions of each kernel timing (median reported; default 7)\n"
             "  --time T  measured mean free times of the D* run (default 40)\n");
      return 0;
    } else if (!strcmp(argv[i], "--reps") && i + 1 < argc) {
      reps = atoi(argv[++i]);
    } else if (!strcmp(argv[i], "--time") && i + 1 < argc) {
      dtime = atof(argv[++i]);
    } else {
      fprintf(stderr, "sonine-bench-dsmc: unknown option %s (see --help)\n", argv[i]);
      return 2;
    }
  }
  if (reps < 1 || reps > 1000 || !(dtime > 0.0)) {
    fprintf(stderr, "sonine-bench-dsmc: --reps must be in [1, 1000] and --time > 0\n");
    return 2;
  }
  sonine_params p;
  sonine_params_default(&p);
  sonine_dsmc_options o;
  sonine_dsmc_options_default(&o);
  o.grains = 100000;
  o.intruders = 30000;
  o.replicas = 1;
  o.threads = 1;
  o.time = 100.0; /* the workspace is only stepped by hand here; 100 leaves room for the VACF segments its checks ask for */
  sonine_dsmc *w = sonine_dsmc_alloc(&p, &o);
  if (!w) return 1;
  sonine_dsmc_replica *r = &w->rep[0][0];
  if (sonine_dsmc_replica_alloc_state(r)) return 1; /* the particles (a run allocates them) */
  sonine_dsmc_replica_reset(r, o.seed, 0);
  /* settle the grains near their steady state first */
  for (int s = 0; s < 200; s++) {
    sonine_dsmc_bath_grains(r, r->m->dt);
    sonine_dsmc_collide_grains(r, r->m->dt);
    sonine_dsmc_bath_intruders(r, r->m->dt, 0);
    sonine_dsmc_collide_intruders(r, r->m->dt);
  }
  double *tc = malloc((size_t)reps * sizeof *tc), *tb = malloc((size_t)reps * sizeof *tb),
         *ti = malloc((size_t)reps * sizeof *ti);
  for (int k = 0; k < reps; k++) {
    /* collisions timed alone, interleaved with untimed bath steps so that the gas stays
     * in its steady state (the acceptance ⟨|g|⟩/g_max depends on T) */
    const long long c0 = r->coll;
    double t = 0.0;
    for (int s = 0; s < 50; s++) {
      const double t1 = cpu_time();
      sonine_dsmc_collide_grains(r, r->m->dt);
      t += cpu_time() - t1;
      sonine_dsmc_bath_grains(r, r->m->dt);
    }
    tc[k] = (double)(r->coll - c0) / t;
    t = cpu_time();
    for (int s = 0; s < 50; s++) sonine_dsmc_bath_grains(r, r->m->dt);
    t = cpu_time() - t;
    tb[k] = 50.0 * (double)r->m->N / t;
    const long long i0 = r->coll0;
    t = 0.0;
    for (int s = 0; s < 50; s++) {
      const double t1 = cpu_time();
      sonine_dsmc_collide_intruders(r, r->m->dt);
      t += cpu_time() - t1;
      sonine_dsmc_bath_intruders(r, r->m->dt, 0);
    }
    ti[k] = (double)(r->coll0 - i0) / t;
  }
  const double acc = (double)r->coll / (double)r->cand;
  printf("# DSMC kernels, d = 3, N = %zu grains, one core, per second of thread CPU time (median of %d; shared machine: noisy)\n",
         r->m->N, reps);
  printf("grain collisions per second (accepted)    %.3g   (acceptance %.3f)\n",
         median(tc, reps), acc);
  printf("intruder collisions per second (accepted) %.3g\n", median(ti, reps));
  printf("bath particle updates per second          %.3g\n", median(tb, reps));
  const size_t d = 3;
  const double bg = (double)(d * sizeof(double));
  /* every intruder has a velocity; group 0 (a third) also a position, five MSD snapshots
   * and an MSD sum */
  const double bi = (double)(d * sizeof(double)) +
                    (6.0 * (double)(d * sizeof(double)) + (double)sizeof(double)) / 3.0;
  printf("bytes per grain                           %.0f\n", bg);
  printf("bytes per intruder                        %.0f (with the field groups)\n", bi);
  sonine_dsmc_free(w);
  free(tc);
  free(tb);
  free(ti);

  /* D* of the default case on all cores: two replicas, one per core */
  sonine_dsmc_options_default(&o);
  o.time = dtime;
  o.replicas = 2;
  w = sonine_dsmc_alloc(&p, &o);
  if (!w) return 1;
  sonine_dsmc_result res;
  if (sonine_dsmc_run(w, &res)) return 1; /* its wall_s is wall-clock time */
  const double rel = res.D_star.err / res.D_star.value;
  const double tneed = res.measured_time * (rel / 0.003) * (rel / 0.003);
  const double wall_per_t = res.wall_s / (res.warmup_mft + o.time);
  printf("# default case (phi = 0.1, alpha = alpha0 = 0.5, m0/m = 0.5), N = %zu, N0 = %zu, "
         "%d replicas on 2 threads\n", o.grains, o.intruders, o.replicas);
  printf("D* = %.5f +- %.5f (%.2f %%) after %.0f mean free times in %.1f s\n", res.D_star.value,
         res.D_star.err, 100.0 * rel, res.measured_time, res.wall_s);
  printf("time to +-0.3 %% (1/sqrt(t) scaling)       %.0f mean free times, %.1f s wall "
         "(+ warm-up)\n", tneed, tneed * wall_per_t);
  sonine_dsmc_free(w);
  return 0;
}
