#include "test_params.h"

#include <math.h>

void sonine_test_set_drag(sonine_params *p, double R, double R0) {
  p->R.kind = SONINE_CLOSURE_VALUE;
  p->R.value = R;
  p->R0.kind = SONINE_CLOSURE_VALUE;
  p->R0.value = R0;
}

double sonine_test_rel(double a, double b) { return fabs(a - b) / fmax(fabs(b), 1e-300); }

const sonine_reference_options *sonine_test_ref_opt(sonine_reference_options *o, int model, size_t P) {
  sonine_reference_options_default(o);
  o->model = model;
  o->P = P;
  return o;
}

void sonine_test_params_in(sonine_params *p, int d) {
  sonine_params_default(p);
  p->d = d;
  if (d == 2) sonine_test_set_drag(p, 1.8, 2.1);
}
