/* From the replicas' accumulators to estimates with error bars, and the series accessors.
 * Error bars: blocks of equal length pooled over replicas (T, c, τ0, c0, λ, collision
 * rates), intruders as independent samples (D from the MSD), VACF segments (Green–Kubo). */
#include "dsmc_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sonine_errno.h"

static const sonine_dsmc_estimate NONE = {NAN, NAN, 0};

/* Running mean and variance (Welford). */
typedef struct {
  long n;
  double mean, m2;
} stat;

static void stat_add(stat *s, double x) {
  if (!isfinite(x)) return;
  s->n++;
  const double dl = x - s->mean;
  s->mean += dl / (double)s->n;
  s->m2 += dl * (x - s->mean);
}

static sonine_dsmc_estimate stat_est(const stat *s) {
  if (s->n < 2) return NONE;
  sonine_dsmc_estimate e = {s->mean, sqrt(s->m2 / (double)(s->n - 1) / (double)s->n), s->n};
  return e;
}

/* a·b^p with independent relative errors combined in quadrature. */
static sonine_dsmc_estimate est_mul(sonine_dsmc_estimate a, double pa, sonine_dsmc_estimate b,
                                    double pb, double factor) {
  if (a.n == 0 || b.n == 0) return NONE;
  sonine_dsmc_estimate e;
  e.value = factor * pow(a.value, pa) * pow(b.value, pb);
  const double ra = pa * a.err / a.value, rb = pb * b.err / b.value;
  e.err = fabs(e.value) * sqrt(ra * ra + rb * rb);
  e.n = a.n < b.n ? a.n : b.n;
  return e;
}

void sonine_dsmc_reduce(const sonine_dsmc *w, sonine_dsmc_result *res) {
  const sonine_dsmc_model *m = &w->m;
  const double d = m->d;
  memset(res, 0, sizeof *res);
  stat T = {0}, c = {0}, T0 = {0}, tau = {0}, c0 = {0}, mu1 = {0}, mu2 = {0}, cf = {0},
       cf0 = {0};
  long long meas_steps = 0;
  for (int k = 0; k < w->R; k++) {
    const sonine_dsmc_replica *r = &w->rep[k];
    for (int b = 0; b < r->nblocks; b++) {
      const sonine_dsmc_block *B = &r->blocks[b];
      if (B->grain.count > 0.0) {
        const double Tb = B->grain.sv2 / (d * B->grain.count);
        stat_add(&T, Tb);
        stat_add(&c, B->grain.sv4 / B->grain.count / (d * (d + 2) * Tb * Tb) - 1.0);
        const double nu = sonine_dsmc_nu(m->d, m->n, m->chi, Tb);
        if (B->time > 0.0) {
          stat_add(&cf, 2.0 * (double)B->coll / ((double)m->N * B->time) / nu);
          stat_add(&cf0, (double)B->coll0 / ((double)m->N0 * B->time) / nu);
        }
        if (B->intr.count > 0.0) {
          const double T0b = m->m0 * B->intr.sv2 / (d * B->intr.count);
          stat_add(&T0, T0b);
          stat_add(&tau, T0b / Tb);
          stat_add(&c0, m->m0 * m->m0 * B->intr.sv4 / B->intr.count / (d * (d + 2) * T0b * T0b) -
                            1.0);
        }
      }
      if (m->ngroups == 3 && B->nvx[1] > 0.0 && B->nvx[2] > 0.0) {
        stat_add(&mu1, B->svx[1] / B->nvx[1] / m->E);
        stat_add(&mu2, B->svx[2] / B->nvx[2] / (2.0 * m->E));
      }
    }
    res->collisions += r->coll;
    res->collisions0 += r->coll0;
    res->candidates += r->cand;
    res->candidates0 += r->cand0;
    res->raises += r->raises;
    res->raises0 += r->raises0;
    if (r->measuring) {
      res->raises_measured += r->raises - r->raises_at_start;
      res->raises0_measured += r->raises0 - r->raises0_at_start;
    }
    if (r->gmax > res->g_max) res->g_max = r->gmax;
    if (r->g0max > res->g0_max) res->g0_max = r->g0max;
    for (int b = 0; b < r->nblocks; b++) meas_steps += (long long)floor(r->blocks[b].time / m->dt + 0.5);
  }
  res->steps = (w->nwarm + w->nmeas);
  res->measured_time = (double)meas_steps / (double)w->R * w->o.dt;
  res->T_star = stat_est(&T);
  res->c = stat_est(&c);
  res->T0_over_T = stat_est(&tau);
  res->c0 = stat_est(&c0);
  res->coll_freq = stat_est(&cf);
  res->coll_freq0 = stat_est(&cf0);
  res->mu_E = stat_est(&mu1);
  const sonine_dsmc_estimate mu_2E = stat_est(&mu2);
  res->n = m->n;
  res->chi = m->chi;
  res->chi0 = m->chi0;
  res->gamma = w->rep[0].gamma;
  res->gamma0 = w->rep[0].gamma0;
  res->nu_b = m->nu_b;
  res->dt = m->dt;
  res->E = m->E;
  res->nu = res->T_star.n ? sonine_dsmc_nu(m->d, m->n, m->chi, res->T_star.value) : NAN;

  /* D_s from the MSD slope over [W/4, W]: one estimate per intruder (independent tracers) */
  stat Ds = {0};
  const double span = 3.0 * (double)w->tick_steps * m->dt;
  for (int k = 0; k < w->R; k++) {
    const sonine_dsmc_replica *r = &w->rep[k];
    if (r->nwin == 0) continue;
    for (size_t i = 0; i < r->n_msd; i++)
      stat_add(&Ds, r->qsum[i] / ((double)r->nwin * 2.0 * d * span));
  }
  res->D_s = stat_est(&Ds);
  stat gk = {0};
  for (int k = 0; k < w->R; k++)
    for (size_t s = 0; s < w->rep[k].nseg; s++) stat_add(&gk, w->rep[k].dgk[s]);
  const sonine_dsmc_estimate Dgk = stat_est(&gk);

  /* D* = m0 ν D_s/T ∝ D_s T^{-1/2}; λ* = m0 ν μ_E ∝ μ_E T^{1/2} (ν ∝ √T at fixed n) */
  const double k_nu = res->T_star.n ? res->nu / sqrt(res->T_star.value) : NAN;
  res->D_star = est_mul(res->D_s, 1.0, res->T_star, -0.5, m->m0 * k_nu);
  res->D_star_gk = est_mul(Dgk, 1.0, res->T_star, -0.5, m->m0 * k_nu);
  if (m->ngroups == 3) {
    res->lambda_star = est_mul(res->mu_E, 1.0, res->T_star, 0.5, m->m0 * k_nu);
    res->lambda_star_2E = est_mul(mu_2E, 1.0, res->T_star, 0.5, m->m0 * k_nu);
    sonine_dsmc_estimate lin = est_mul(mu_2E, 1.0, res->mu_E, -1.0, 1.0);
    if (lin.n) lin.value -= 1.0;
    res->linearity = lin;
    res->eps = est_mul(res->D_s, 1.0, res->mu_E, -1.0, 1.0 / m->Tb);
    const sonine_dsmc_estimate T0e = stat_est(&T0);
    res->eps0 = est_mul(res->D_s, 1.0, res->mu_E, -1.0, 1.0);
    res->eps0 = est_mul(res->eps0, 1.0, T0e, -1.0, 1.0);
  } else {
    res->lambda_star = res->lambda_star_2E = res->linearity = res->eps = res->eps0 = NONE;
  }
}

size_t sonine_dsmc_series_length(const sonine_dsmc *w) { return w ? w->rep[0].K : 0; }

int sonine_dsmc_series(const sonine_dsmc *w, double *t, double *vacf, double *vacf_err,
                       double *msd, size_t len) {
  if (!w) return SONINE_ERROR(SONINE_EINVAL, "workspace pointer w is NULL");
  const size_t K = w->rep[0].K;
  if (len > K) return SONINE_ERROR(SONINE_EDOM, "len = %zu is outside its valid range [0, %zu]",
                                   len, K);
  double nseg = 0.0;
  for (int k = 0; k < w->R; k++) nseg += (double)w->rep[k].nseg;
  const double h = w->m.dt, d = w->m.d;
  double *C = calloc(K ? K : 1, sizeof *C);
  if (!C) return SONINE_ERROR(SONINE_ENOMEM, "out of memory in sonine_dsmc_series");
  for (size_t j = 0; j < len; j++) {
    double s = 0.0, s2 = 0.0;
    for (int k = 0; k < w->R; k++) {
      s += w->rep[k].vacf_sum[j];
      s2 += w->rep[k].vacf_sum2[j];
    }
    const double mean = nseg > 0 ? s / nseg : NAN;
    C[j] = mean;
    if (t) t[j] = (double)j * h;
    if (vacf) vacf[j] = mean;
    if (vacf_err)
      vacf_err[j] = nseg > 1 ? sqrt(fmax(s2 / nseg - mean * mean, 0.0) / (nseg - 1.0)) : NAN;
  }
  if (msd) {
    /* MSD_k = d h² [k C_0 + 2 Σ_{j=1}^{k−1} (k − j) C_j]: x advances by v·h each step */
    for (size_t k = 0; k < len; k++) {
      double s = (double)k * C[0];
      for (size_t j = 1; j < k; j++) s += 2.0 * (double)(k - j) * C[j];
      msd[k] = d * h * h * s;
    }
  }
  free(C);
  return SONINE_SUCCESS;
}

int sonine_dsmc_msd_direct(const sonine_dsmc *w, double t[4], double msd[4], double msd_err[4]) {
  if (!w) return SONINE_ERROR(SONINE_EINVAL, "workspace pointer w is NULL");
  for (int j = 0; j < 4; j++) {
    double s = 0.0, s2 = 0.0, n = 0.0;
    for (int k = 0; k < w->R; k++) {
      s += w->rep[k].msd_sum[j];
      s2 += w->rep[k].msd_sum2[j];
      n += w->rep[k].msd_cnt[j];
    }
    const double mean = n > 0 ? s / n : NAN;
    if (t) t[j] = (double)(j + 1) * (double)w->tick_steps * w->m.dt;
    if (msd) msd[j] = mean;
    /* overlapping origins are correlated: this error treats (intruder, origin) pairs as
     * independent and is a lower bound; D itself uses per-intruder estimates */
    if (msd_err) msd_err[j] = n > 1 ? sqrt(fmax(s2 / n - mean * mean, 0.0) / (n - 1.0)) : NAN;
  }
  return SONINE_SUCCESS;
}

int sonine_dsmc_histogram(const sonine_dsmc *w, int species, double *xi, double *pdf,
                          double *pdf_err, size_t nbins) {
  if (!w) return SONINE_ERROR(SONINE_EINVAL, "workspace pointer w is NULL");
  if (species != 0 && species != 1)
    return SONINE_ERROR(SONINE_EDOM, "species = %d is outside its valid range {0, 1}", species);
  if (!w->o.histograms)
    return SONINE_ERROR(SONINE_EINVAL, "histograms were not requested (options.histograms = 0)");
  const size_t bins = w->o.hist_bins;
  if (nbins != bins)
    return SONINE_ERROR(SONINE_EDOM, "nbins = %zu must equal hist_bins = %zu", nbins, bins);
  const double dx = w->o.hist_max / (double)bins;
  for (size_t j = 0; j < bins; j++) {
    stat s = {0};
    double tot_all = 0.0, cnt_all = 0.0;
    for (int k = 0; k < w->R; k++) {
      const sonine_dsmc_replica *r = &w->rep[k];
      const double *h = species == 0 ? r->hist_g : r->hist_0;
      for (int b = 0; b < r->nblocks; b++) {
        /* normalise by the samples taken (all particles, including those beyond hist_max) */
        const double np = (species == 0 ? r->blocks[b].grain.count
                                        : r->blocks[b].grain.count / (double)w->m.N *
                                              (double)r->n_msd);
        if (np > 0.0) {
          stat_add(&s, h[(size_t)b * bins + j] / (np * dx));
          tot_all += h[(size_t)b * bins + j];
          cnt_all += np;
        }
      }
    }
    if (xi) xi[j] = (j + 0.5) * dx;
    if (pdf) pdf[j] = cnt_all > 0.0 ? tot_all / (cnt_all * dx) : NAN;
    if (pdf_err) pdf_err[j] = s.n > 1 ? stat_est(&s).err : NAN;
  }
  return SONINE_SUCCESS;
}
