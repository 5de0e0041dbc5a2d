/* cffi declarations of the spectrum types used by the bindings (the compiler fills in the
 * rest of each struct: "..." keeps them in step with include/sonine_dsmc_spectrum.h).  Not
 * compiled; the entry points are in sonine_py_spectrum.h. */
/* DSMC spectra (include/sonine_dsmc_spectrum.h). */
typedef struct {
  double window;
  double kick;
  double omega_max;
  size_t pad;
  size_t nomega;
  const double *omega;
  ...;
} sonine_dsmc_spectrum_options;

typedef struct {
  size_t nt;
  double h_star;
  double *t_star, *C_star, *C_err, *R_star, *R_err;
  size_t nomega;
  double *omega;
  sonine_dsmc_estimate *D_re, *D_im, *lambda_re, *lambda_im;
  sonine_dsmc_estimate *D_ratio, *lambda_ratio, *eps0;
  sonine_dsmc_estimate T_star, T0_over_T;
  double nu;
  long segments;
  long blocks;
  double wall_s;
  sonine_dsmc_estimate *eps;
  ...;
} sonine_dsmc_spectrum_result;

void sonine_dsmc_spectrum_options_default(sonine_dsmc_spectrum_options *so);
void sonine_dsmc_spectrum_result_free(sonine_dsmc_spectrum_result *r);

