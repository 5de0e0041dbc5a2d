/* DSMC spectra against the theory (tests of sonine_dsmc_spectrum.h): the theory's C*(t),
 * R*(t) at the run's sample times go through the run's own estimator (window and sampling),
 * so that the comparison is free of the estimator's bias. */
#ifndef SONINE_TEST_SPECTRUM_CHECK_H
#define SONINE_TEST_SPECTRUM_CHECK_H

#include <stddef.h>

#include "sonine.h"

/* The theory through the estimator at the run's frequencies: Re D*(ω)/D*(0) and
 * Re λ*(ω)/λ*(0) (nomega values each).  order N on the full reference state at P = N + 1 with
 * the grains' series in the collisions (the converged theory for N = 10); N = 1 is the single
 * Lorentzian.  Fails the test on any error. */
void spectrum_theory_ratios(const sonine_params *p, size_t N, const sonine_dsmc_spectrum_result *r,
                            double *D_ratio, double *lambda_ratio);

/* The frequency indices nearest to the ω* listed (nw of them, within the run's grid). */
void spectrum_pick(const sonine_dsmc_spectrum_result *r, size_t nw, const double *omega,
                   size_t *idx);

#endif
