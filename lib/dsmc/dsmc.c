/* Options, validation, workspace allocation and the parallel driver of the DSMC module. */
#include "dsmc_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "sonine_errno.h"

void sonine_dsmc_options_default(sonine_dsmc_options *o) {
  if (!o) return;
  memset(o, 0, sizeof *o);
  o->grains = 100000;
  o->intruders = 30000;
  o->replicas = 2;
  o->threads = 0;
  o->seed = 1;
  o->time = 200.0;
  o->warmup = 10.0;
  o->dt = 0.05;
  o->field = 0.05;
  o->bath = SONINE_DSMC_BATH_EXACT;
  o->splitting = SONINE_DSMC_SPLIT_STRANG;
  o->msd_window = 32.0;
  o->vacf_time = 10.0;
  o->vacf_intruders = 1024;
  o->sample_every = 10;
  o->blocks = 16;
  o->histograms = 0;
  o->hist_bins = 60;
  o->hist_max = 3.5;
  o->progress = NULL;
  o->progress_ctx = NULL;
  o->progress_every = 0.5;
}

double sonine_dsmc_density(int d, double phi) {
  /* (2.6) at σ = 1: φ = π^{d/2} n /(2^{d−1} d Γ(d/2)) */
  return phi * pow(2.0, d - 1) * d * tgamma(0.5 * d) / pow(M_PI, 0.5 * d);
}

double sonine_dsmc_nu(int d, double n, double chi, double T) {
  /* (2.17) at m = σ = 1 */
  return M_SQRT2 * pow(M_PI, 0.5 * (d - 1)) / tgamma(0.5 * d) * n * chi * sqrt(2.0 * T);
}

double sonine_dsmc_sonine_pdf(int d, double c, double xi) {
  const double x2 = xi * xi;
  const double omega = d == 3 ? 4.0 * M_PI : 2.0 * M_PI;
  const double poly = 1.0 + 0.5 * c * (x2 * x2 - (d + 2) * x2 + 0.25 * d * (d + 2));
  return omega * pow(xi, d - 1) * pow(M_PI, -0.5 * d) * exp(-x2) * poly;
}

double sonine_dsmc_wtime(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int check_positive(double x, const char *name, const char *range) {
  if (!isfinite(x)) return SONINE_ERROR(SONINE_ENONFINITE, "%s = %g is not finite", name, x);
  if (!(x > 0.0))
    return SONINE_ERROR(SONINE_EDOM, "%s = %g is outside its valid range %s", name, x, range);
  return SONINE_SUCCESS;
}

/* Steps of a duration in mean free times (at least 1). */
static long long steps_of(double t, double dt) {
  const double s = floor(t / dt + 0.5);
  return s < 1.0 ? 1 : (long long)s;
}

int sonine_dsmc_check(const sonine_params *p, const sonine_dsmc_options *o) {
  int st = sonine_params_check(p);
  if (st) return st;
  if (!o) return SONINE_ERROR(SONINE_EINVAL, "options pointer o is NULL");
  sonine_closure_values cv;
  st = sonine_params_closures_eval(p, &cv);
  if (st) return st;
  if (p->gamma_star.set && p->gamma_star.value < 0.0)
    return SONINE_ERROR(SONINE_EDOM, "gamma_star = %g is outside its valid range [0, inf)",
                        p->gamma_star.value);
  if (p->gamma0_star.set && p->gamma0_star.value < 0.0)
    return SONINE_ERROR(SONINE_EDOM, "gamma0_star = %g is outside its valid range [0, inf)",
                        p->gamma0_star.value);
  if (p->alpha < 1.0 && p->gamma_star.set && p->gamma_star.value == 0.0)
    return SONINE_ERROR(SONINE_ENOSTEADY,
                        "gamma_star = 0 with alpha = %g < 1: a freely cooling gas has no "
                        "steady state", p->alpha);
  if (o->grains < 2 || o->grains > (size_t)INT32_MAX)
    return SONINE_ERROR(SONINE_EDOM, "grains = %zu is outside its valid range [2, 2^31)",
                        o->grains);
  const size_t ngroups = o->field != 0.0 ? 3 : 1;
  if (o->intruders < ngroups || o->intruders > (size_t)INT32_MAX)
    return SONINE_ERROR(SONINE_EDOM,
                        "intruders = %zu is outside its valid range [%zu, 2^31) (one per "
                        "field group at least)", o->intruders, ngroups);
  if (o->replicas < 1 || o->replicas > 4096)
    return SONINE_ERROR(SONINE_EDOM, "replicas = %d is outside its valid range [1, 4096]",
                        o->replicas);
  if (o->threads < 0 || o->threads > 4096)
    return SONINE_ERROR(SONINE_EDOM, "threads = %d is outside its valid range [0, 4096]",
                        o->threads);
  if ((st = check_positive(o->dt, "dt", "(0, 1] mean free times"))) return st;
  if (o->dt > 1.0)
    return SONINE_ERROR(SONINE_EDOM, "dt = %g is outside its valid range (0, 1] mean free times",
                        o->dt);
  if ((st = check_positive(o->time, "time", "(0, inf) mean free times"))) return st;
  if (!isfinite(o->warmup) || o->warmup < 0.0)
    return SONINE_ERROR(SONINE_EDOM, "warmup = %g is outside its valid range [0, inf)",
                        o->warmup);
  if (!isfinite(o->field) || o->field < 0.0)
    return SONINE_ERROR(SONINE_EDOM, "field = %g is outside its valid range [0, inf)", o->field);
  if (o->bath != SONINE_DSMC_BATH_EXACT && o->bath != SONINE_DSMC_BATH_PAPER)
    return SONINE_ERROR(SONINE_EINVAL, "bath = %d is not SONINE_DSMC_BATH_EXACT (0) or _PAPER (1)",
                        o->bath);
  if (o->splitting != SONINE_DSMC_SPLIT_STRANG && o->splitting != SONINE_DSMC_SPLIT_SEQUENTIAL)
    return SONINE_ERROR(SONINE_EINVAL,
                        "splitting = %d is not SONINE_DSMC_SPLIT_STRANG (0) or _SEQUENTIAL (1)",
                        o->splitting);
  if ((st = check_positive(o->msd_window, "msd_window", "[4 dt, time]"))) return st;
  if (o->msd_window < 4.0 * o->dt || o->msd_window > o->time * (1.0 + 1e-12))
    return SONINE_ERROR(SONINE_EDOM,
                        "msd_window = %g is outside its valid range [4 dt, time] = [%g, %g]",
                        o->msd_window, 4.0 * o->dt, o->time);
  if ((st = check_positive(o->vacf_time, "vacf_time", "[dt, time/2]"))) return st;
  {
    const long long K = steps_of(o->vacf_time, o->dt), nm = steps_of(o->time, o->dt);
    const long long nseg = (nm / (2 * K)) * o->replicas;
    if (o->vacf_time < o->dt || nseg < 2)
      return SONINE_ERROR(SONINE_EDOM,
                          "vacf_time = %g is outside its valid range [dt, time/2] with at "
                          "least two VACF segments of 2 vacf_time over all replicas (here %lld)",
                          o->vacf_time, nseg);
    if (nm < o->blocks)
      return SONINE_ERROR(SONINE_EDOM, "time = %g mean free times is shorter than blocks = %d "
                          "steps", o->time, o->blocks);
  }
  if (o->vacf_intruders < 1)
    return SONINE_ERROR(SONINE_EDOM, "vacf_intruders = %zu is outside its valid range [1, N0]",
                        o->vacf_intruders);
  if (o->sample_every < 1)
    return SONINE_ERROR(SONINE_EDOM, "sample_every = %d is outside its valid range [1, inf)",
                        o->sample_every);
  if (o->blocks < 2 || o->blocks > 100000)
    return SONINE_ERROR(SONINE_EDOM, "blocks = %d is outside its valid range [2, 100000]",
                        o->blocks);
  if (o->histograms && (o->hist_bins < 1 || o->hist_bins > 100000))
    return SONINE_ERROR(SONINE_EDOM, "hist_bins = %zu is outside its valid range [1, 100000]",
                        o->hist_bins);
  if (o->histograms && (st = check_positive(o->hist_max, "hist_max", "(0, inf)"))) return st;
  if (o->progress && (st = check_positive(o->progress_every, "progress_every", "(0, inf) s")))
    return st;
  return SONINE_SUCCESS;
}

static int setup_model(sonine_dsmc *w) {
  const sonine_params *p = &w->p;
  const sonine_dsmc_options *o = &w->o;
  sonine_dsmc_model *m = &w->m;
  sonine_closure_values cv;
  int st = sonine_params_closures_eval(p, &cv);
  if (st) return st;
  memset(m, 0, sizeof *m);
  m->d = p->d;
  m->N = o->grains;
  m->ngroups = o->field != 0.0 ? 3 : 1;
  m->group_size = o->intruders / m->ngroups;
  m->N0 = m->group_size * m->ngroups; /* the remainder of N0/3 is left out */
  m->n = sonine_dsmc_density(p->d, p->phi);
  m->chi = cv.chi;
  m->chi0 = cv.chi0;
  m->alpha = p->alpha;
  m->alpha0 = p->alpha0;
  m->m0 = p->mass_ratio;
  m->mu = 1.0 / (1.0 + p->mass_ratio);
  m->sigma_bar = 0.5 * (1.0 + p->size_ratio);
  m->Tb = p->Tb_star;
  /* γ = γ_St R, γ0 = γ0_St R0 with γ0_St/γ_St = σ0 m/(σ m0) (2.27) */
  m->gamma_override = p->gamma_star.set;
  m->gamma_star = p->gamma_star.value;
  m->gamma0_override = p->gamma0_star.set;
  m->gamma0_star = p->gamma0_star.value;
  m->gamma = m->gamma_override ? 0.0 : cv.R;
  m->gamma0 = m->gamma0_override ? 0.0 : p->size_ratio / p->mass_ratio * cv.R0;
  if (!m->gamma_override && !(m->gamma > 0.0) && p->alpha < 1.0)
    return SONINE_ERROR(SONINE_ENOSTEADY, "R = %g gives no bath on the grains with alpha = %g "
                        "< 1: no steady state", cv.R, p->alpha);
  m->nu_b = sonine_dsmc_nu(p->d, m->n, m->chi, m->Tb);
  m->dt = o->dt / m->nu_b;
  m->E = o->field * m->nu_b * sqrt(m->m0 * m->Tb);
  m->bath = o->bath;
  m->splitting = o->splitting;
  m->S = p->d == 3 ? M_PI : 2.0;
  return SONINE_SUCCESS;
}

sonine_dsmc *sonine_dsmc_alloc(const sonine_params *p, const sonine_dsmc_options *o) {
  if (sonine_dsmc_check(p, o)) return NULL;
  sonine_dsmc *w = calloc(1, sizeof *w);
  if (!w) {
    SONINE_ERROR(SONINE_ENOMEM, "out of memory allocating the DSMC workspace");
    return NULL;
  }
  w->p = *p;
  w->o = *o;
  if (setup_model(w)) {
    free(w);
    return NULL;
  }
  w->nwarm = o->warmup > 0.0 ? steps_of(o->warmup, o->dt) : 0;
  w->nmeas = steps_of(o->time, o->dt);
  w->tick_steps = steps_of(0.25 * o->msd_window, o->dt);
  w->R = o->replicas;
  w->rep = calloc((size_t)w->R, sizeof *w->rep);
  if (!w->rep) goto nomem;
  for (int k = 0; k < w->R; k++)
    if (sonine_dsmc_replica_alloc(w, &w->rep[k])) goto nomem;
  {
    const int n2 = (int)(2 * w->rep[0].L);
    w->fwd = fftw_plan_dft_r2c_1d(n2, w->rep[0].fft_in, w->rep[0].fft_out, FFTW_ESTIMATE);
    w->bwd = fftw_plan_dft_c2r_1d(n2, w->rep[0].fft_out, w->rep[0].cbuf, FFTW_ESTIMATE);
    if (!w->fwd || !w->bwd) goto nomem;
  }
  return w;
nomem:
  sonine_dsmc_free(w);
  SONINE_ERROR(SONINE_ENOMEM, "out of memory allocating the DSMC workspace (grains = %zu, "
               "intruders = %zu, replicas = %d)", o->grains, o->intruders, o->replicas);
  return NULL;
}

void sonine_dsmc_free(sonine_dsmc *w) {
  if (!w) return;
  if (w->rep)
    for (int k = 0; k < w->R; k++) sonine_dsmc_replica_free(&w->rep[k]);
  free(w->rep);
  if (w->fwd) fftw_destroy_plan(w->fwd);
  if (w->bwd) fftw_destroy_plan(w->bwd);
  free(w);
}

int sonine_dsmc_run(sonine_dsmc *w, sonine_dsmc_result *res) {
  if (!w) return SONINE_ERROR(SONINE_EINVAL, "workspace pointer w is NULL");
  if (!res) return SONINE_ERROR(SONINE_EINVAL, "result pointer r is NULL");
  const double t0 = sonine_dsmc_wtime();
  for (int k = 0; k < w->R; k++) sonine_dsmc_replica_reset(w, &w->rep[k], k);
  sonine_dsmc_shared sh = {(long long)w->R * (w->nwarm + w->nmeas), 0, 0, t0};
  int stopped = 0;
  int nthreads = w->o.threads > 0 ? w->o.threads : w->R;
  if (nthreads > w->R) nthreads = w->R;
#ifdef _OPENMP
#pragma omp parallel for num_threads(nthreads) schedule(static, 1) reduction(| : stopped)
#endif
  for (int k = 0; k < w->R; k++)
    stopped |= sonine_dsmc_replica_run(w, &w->rep[k], &sh) == SONINE_EINTR;
  (void)nthreads;
  w->have_run = 1;
  sonine_dsmc_reduce(w, res);
  res->wall_s = sonine_dsmc_wtime() - t0;
  res->interrupted = stopped;
  if (stopped) return SONINE_ERROR(SONINE_EINTR, "DSMC run stopped by the progress callback");
  return SONINE_SUCCESS;
}
