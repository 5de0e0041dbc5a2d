/* Bracketed root refinement shared by the grain and intruder solvers. */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>
#include <math.h>

#include "sonine_errno.h"
#include "state/state_internal.h"

/* GSL reports a non-finite function value through its process-global handler, which aborts
 * by default; the library never touches that handler, so non-finite values are caught here and
 * the search is stopped instead. */
typedef struct {
  double (*f)(double, void *);
  void *ctx;
  int bad;
} guarded;

static double guarded_f(double x, void *vp) {
  guarded *g = vp;
  const double y = g->f(x, g->ctx);
  if (isfinite(y)) return y;
  g->bad = 1;
  return 0.0; /* ends the iteration; the caller sees bad */
}

int sonine_internal_brent(double (*f)(double, void *), void *ctx, double lo, double hi,
                          double flo, double fhi, double epsabs, double epsrel, double *root,
                          int *iterations) {
  *iterations = 0;
  if (!isfinite(flo) || !isfinite(fhi) || !isfinite(lo) || !isfinite(hi)) return SONINE_ENOROOT;
  if (flo == 0.0) { *root = lo; return SONINE_SUCCESS; }
  if (fhi == 0.0) { *root = hi; return SONINE_SUCCESS; }
  if ((flo > 0.0) == (fhi > 0.0) || !(lo < hi)) return SONINE_ENOROOT;

  gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  if (!s) return SONINE_ENOMEM;
  guarded g = {f, ctx, 0};
  gsl_function F = {guarded_f, &g};
  gsl_root_fsolver_set(s, &F, lo, hi);
  int status = GSL_CONTINUE, it = 0;
  while (status == GSL_CONTINUE && it < SONINE_ROOT_MAXITER && !g.bad) {
    it++;
    if (gsl_root_fsolver_iterate(s) != GSL_SUCCESS || g.bad) break;
    const double a = gsl_root_fsolver_x_lower(s), b = gsl_root_fsolver_x_upper(s);
    /* Brent cannot shrink the bracket below about one ulp of the root; accept that too. */
    if (a == b || fabs(b - a) <= epsabs + epsrel * fmin(fabs(a), fabs(b)) ||
        nextafter(a, b) == b)
      status = GSL_SUCCESS;
  }
  *root = gsl_root_fsolver_root(s);
  *iterations = it;
  gsl_root_fsolver_free(s);
  if (g.bad) return SONINE_ENOROOT;
  return status == GSL_SUCCESS ? SONINE_SUCCESS : SONINE_EMAXITER;
}
