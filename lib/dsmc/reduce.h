/* From the accumulators of a set's replicas to estimates with error bars, and the series
 * accessors.  Every function visits the replicas in index order, so that replicas run in
 * several processes and gathered into one array reduce bit for bit as in one process. */
#ifndef SONINE_DSMC_REDUCE_H
#define SONINE_DSMC_REDUCE_H

#include "replica.h"
#include "sonine_dsmc.h"

/* Blocks per group of the error bars: consecutive blocks are merged into groups at least
 * twice the correlation time corr long (at most nblocks/2 per group). */
int sonine_dsmc_group_size(const sonine_dsmc_set *s, double corr);

/* Combine the accumulators of reps[0 .. R) (all of set s) into res (bias fields NaN). */
void sonine_dsmc_reduce(const sonine_dsmc_set *s, const sonine_dsmc_replica *reps, int R,
                        sonine_dsmc_result *res);

/* The series, direct MSD and histograms of sonine_dsmc.h over reps[0 .. R). */
int sonine_dsmc_reduce_series(const sonine_dsmc_set *s, const sonine_dsmc_replica *reps, int R,
                              double *t, double *vacf, double *vacf_err, double *msd,
                              size_t len);
void sonine_dsmc_reduce_msd(const sonine_dsmc_set *s, const sonine_dsmc_replica *reps, int R,
                            double t[4], double msd[4], double msd_err[4]);
void sonine_dsmc_reduce_histogram(const sonine_dsmc_set *s, const sonine_dsmc_replica *reps,
                                  int R, int species, double *xi, double *pdf, double *pdf_err);

#endif
