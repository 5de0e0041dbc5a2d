/* sonine_py_dsmcspec.h: the DSMC spectra inside sonine.dsmc (sonine_py_dsmcspec.c). */
#ifndef SONINE_PY_DSMCSPEC_H
#define SONINE_PY_DSMCSPEC_H

#include "sonine_dsmc_spectrum.h"
#include "sonine_py.h"

/* sonine_dsmc_spectrum_check at point i of pts (before any run): the library's status, with
 * its message in *err. */
int sonine_py_dsmc_spectrum_check(const sonine_py_points *pts, size_t i,
                                  const sonine_dsmc_options *o,
                                  const sonine_dsmc_spectrum_options *so, sonine_py_error *err);

#endif
