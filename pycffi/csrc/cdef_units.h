/* cffi declarations of the physical units (include/sonine_units.h) and their batch entry
 * points (sonine_py_units.h).  Not compiled. */
typedef struct {
  double sigma, sigma0, rho, rho0, eta_g, T_b, phi, rho_g;
} sonine_units_physical;

typedef struct {
  sonine_units_physical phys;
  double m, m0, n, gamma_St, gamma0_St, T_unit, length, time, Re_b;
} sonine_units;

int sonine_py_units_init(sonine_units *u, const sonine_units_physical *x, double *reduced,
                         sonine_py_error *err);
int sonine_py_units_physical(const sonine_units *u, const double *reduced,
                             sonine_units_physical *x, sonine_py_error *err);
int sonine_py_units_values(const sonine_units *u, size_t n, const double *T_star,
                           const double *tau0, const double *gamma_star,
                           const double *gamma0_star, const double *chi, const double *D_star,
                           const double *lambda_star, double *out, sonine_py_error *err);
int sonine_py_units_reduce(const sonine_units *u, size_t n, const double *T,
                           const double *T_star, const double *chi, const double *D_s,
                           const double *mu_E, double *out, sonine_py_error *err);
