/* cffi declarations for closures given as Python callables (sonine._closures): the callable
 * behind a cffi handle, called from C with the point's d and (alpha, alpha0, mass_ratio,
 * size_ratio, phi, Tb_star).  Not compiled. */
extern "Python+C" double sonine_py_closure_eval(int d, const double *values, void *ctx);
