/* Bracketed root refinement shared by the grain and intruder solvers. */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>
#include <math.h>

#include "sonine_errno.h"
#include "state/state_internal.h"

int sonine_internal_brent(double (*f)(double, void *), void *ctx, double lo, double hi,
                          double flo, double fhi, double epsabs, double epsrel, double *root,
                          int *iterations) {
  *iterations = 0;
  if (flo == 0.0) { *root = lo; return SONINE_SUCCESS; }
  if (fhi == 0.0) { *root = hi; return SONINE_SUCCESS; }
  if ((flo > 0.0) == (fhi > 0.0) || !(lo < hi)) return SONINE_ENOROOT;

  gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  if (!s) return SONINE_ENOMEM;
  gsl_function F = {f, ctx};
  gsl_root_fsolver_set(s, &F, lo, hi);
  int status = GSL_CONTINUE, it = 0;
  while (status == GSL_CONTINUE && it < SONINE_ROOT_MAXITER) {
    it++;
    if (gsl_root_fsolver_iterate(s) != GSL_SUCCESS) break;
    const double a = gsl_root_fsolver_x_lower(s), b = gsl_root_fsolver_x_upper(s);
    /* Brent cannot shrink the bracket below about one ulp of the root; accept that too. */
    if (a == b || fabs(b - a) <= epsabs + epsrel * fmin(fabs(a), fabs(b)) ||
        nextafter(a, b) == b)
      status = GSL_SUCCESS;
  }
  *root = gsl_root_fsolver_root(s);
  *iterations = it;
  gsl_root_fsolver_free(s);
  return status == GSL_SUCCESS ? SONINE_SUCCESS : SONINE_EMAXITER;
}
