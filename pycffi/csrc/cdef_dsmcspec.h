/* cffi declarations: the DSMC spectra inside sonine.dsmc (sonine_py_dsmcspec.h). */
int sonine_py_dsmc_spectrum_check(const sonine_py_points *pts, size_t i,
                                  const sonine_dsmc_options *o,
                                  const sonine_dsmc_spectrum_options *so, sonine_py_error *err);
#define SONINE_DSMC_SPECTRUM_NOMEGA_MAX ...
