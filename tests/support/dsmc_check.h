/* Shared helpers of the DSMC tests: run a simulation and compare an estimate with an
 * expectation within Z standard errors plus an allowance (the theory's own truncation). */
#ifndef SONINE_TEST_DSMC_CHECK_H
#define SONINE_TEST_DSMC_CHECK_H

#include "sonine.h"

/* Four standard errors: two-sided probability 6e-5 for a Gaussian estimate. */
#define DSMC_Z_TOL 4.0

/* The short-run options of the default suite: 5000 grains, 6000 intruders, 80 mean free times
 * after 5 of warm-up, field 0.1, a small VACF; msd_window and seed as given.  About a second. */
void dsmc_short_options(sonine_dsmc_options *o, double msd_window, unsigned long seed);

/* Run p with o into r; fails the test on any error. */
void dsmc_run_ok(const sonine_params *p, const sonine_dsmc_options *o, sonine_dsmc_result *r);

/* |e − expect| ≤ DSMC_Z_TOL e.err + extra, with a message naming what. */
void dsmc_within(const char *what, sonine_dsmc_estimate e, double expect, double extra);

/* The engine's D*[N], λ*[N] (d = 3) on the paper's state s of p, failing the test unless the
 * last order moves D* by less than 1e-8 of it (converged far below any DSMC error). */
void dsmc_engine_converged(const sonine_params *p, const sonine_state *s, size_t N, double *D,
                           double *L);

/* Compare a run with sonine_state_solve and sonine_closed_form_eval; rel_T, rel_tau, abs_c:
 * allowances for the theory's truncation; rel_tr for D* and λ* vs the second Sonine forms. */
void dsmc_vs_theory(const sonine_params *p, const sonine_dsmc_result *r, double rel_T,
                    double abs_c, double rel_tau, double rel_tr);

#endif
