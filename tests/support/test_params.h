/* Small fixtures shared by the C tests. */
#ifndef SONINE_TEST_PARAMS_H
#define SONINE_TEST_PARAMS_H

#include "sonine_params.h"
#include "sonine_reference.h"

/* Plain-value drag closures R, R0: d = 2 has no default drag law, so every d = 2 test gives
 * its own (the values only need to be positive and unequal). */
void sonine_test_set_drag(sonine_params *p, double R, double R0);

/* |a − b| / |b| (b = 0 treated as the smallest positive double). */
double sonine_test_rel(double a, double b);

/* The default reference options with the model and order P set (returns o). */
const sonine_reference_options *sonine_test_ref_opt(sonine_reference_options *o, int model, size_t P);

/* The same on a temporary of the enclosing block: sonine_reference_solve(&p, SONINE_TEST_REF(
 * SONINE_REFERENCE_FULL, 8), &r). */
#define SONINE_TEST_REF(model, P) sonine_test_ref_opt(&(sonine_reference_options){0}, (model), (P))

#endif
