/* Closures given as Python callables: a C closure function (sonine_closure_fn) that hands the
 * point's parameters to the Python side (sonine._closures) and returns its value. */
#ifndef SONINE_PY_CLOSURES_H
#define SONINE_PY_CLOSURES_H

#include "sonine_params.h"

/* Number of parameters passed to Python besides d, in this order: alpha, alpha0, mass_ratio,
 * size_ratio, phi, Tb_star. */
#define SONINE_PY_CLOSURE_NVALUES 6

/* Defined in Python (cffi extern "Python+C", declared in cdef_closures.h): evaluates the
 * callable behind ctx (a cffi handle) with the GIL held; returns NaN on any failure, which
 * the library reports as SONINE_ECLOSURE, and the Python side keeps the exception. */
double sonine_py_closure_eval(int d, const double *values, void *ctx);

/* The sonine_closure_fn the batch entry points install for a callable closure. */
double sonine_py_closure_call(const sonine_params *p, void *ctx);

#endif
