/* The C side of Python callable closures (sonine_py_closures.h). */
#include "sonine_py_closures.h"

double sonine_py_closure_call(const sonine_params *p, void *ctx) {
  const double v[SONINE_PY_CLOSURE_NVALUES] = {p->alpha,      p->alpha0, p->mass_ratio,
                                               p->size_ratio, p->phi,    p->Tb_star};
  return sonine_py_closure_eval(p->d, v, ctx);
}
