/* sonine_py_spectrum.h: batch entry points of the Python extension for the spectra
 * (sonine_py_spectrum.c).  Also read as cffi declarations: plain C declarations only (the
 * build script strips the preprocessor lines). */
#ifndef SONINE_PY_SPECTRUM_H
#define SONINE_PY_SPECTRUM_H

#include "sonine_dsmc_spectrum.h"
#include "sonine_py.h"

/* Outputs of sonine_py_spectrum.  Quantity k (D_re D_im lambda_re lambda_im eps0 eps) of point
 * i at frequency w and order N at [((k * n + i) * nomega + w) * order + (N − 1)]. */
enum { SONINE_PY_NSPECTRUM = 6 };

typedef struct {
  size_t order;       /* orders 1..order */
  void *plans[2];     /* engine plans for d = 2, 3 at .order (sonine_py_plan_alloc), or NULL */
  size_t grain_order; /* plans built here: grains' Sonine order in the collision block */
  size_t ref_P;       /* 0: the paper's reference state; P >= 2: the reference state to order P */
  int ref_model;      /* SONINE_REFERENCE_PAPER or SONINE_REFERENCE_FULL */
  size_t nomega;
  const double *omega; /* reduced frequencies ω* */
  double *spectrum;   /* SONINE_PY_NSPECTRUM quantities, layout above */
  int *status;        /* per point status (may be NULL) */
} sonine_py_spectrum_out;

/* sonine_spectrum_eval at every point (failures as in sonine_py_eval: NaN and a status when
 * stop_on_error is 0).  Returns the number of failed points. */
size_t sonine_py_spectrum(const sonine_py_points *pts, sonine_py_spectrum_out *out,
                          int stop_on_error, sonine_py_error *err);

/* sonine_dsmc_spectrum_run at point i of pts; *out is NULL on failure (message in *err). */
int sonine_py_dsmc_spectrum(const sonine_py_points *pts, size_t i, const sonine_dsmc_options *o,
                            const sonine_dsmc_spectrum_options *so,
                            sonine_dsmc_spectrum_result **out, sonine_py_error *err);

#endif
