/* The DSMC spectra inside sonine.dsmc (sonine_py_dsmcspec.h). */
#include "sonine_py_dsmcspec.h"

#include <stdio.h>
#include <string.h>

#include "sonine.h"
#include "sonine_py_internal.h"

int sonine_py_dsmc_spectrum_check(const sonine_py_points *pts, size_t i,
                                  const sonine_dsmc_options *o,
                                  const sonine_dsmc_spectrum_options *so, sonine_py_error *err) {
  sonine_error_handler_t *previous = sonine_set_error_handler_off();
  memset(err, 0, sizeof *err);
  sonine_clear_error();
  sonine_params p;
  sonine_py_point_params(pts, i, &p);
  const int st = sonine_dsmc_spectrum_check(&p, o, so);
  if (st) {
    err->status = st;
    err->index = i;
    err->nfailed = 1;
    snprintf(err->message, sizeof err->message, "%s",
             sonine_last_error()[0] ? sonine_last_error() : sonine_strerror(st));
  }
  sonine_set_error_handler(previous);
  return st;
}
