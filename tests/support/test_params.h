/* Small fixtures shared by the C tests. */
#ifndef SONINE_TEST_PARAMS_H
#define SONINE_TEST_PARAMS_H

#include "sonine_params.h"

/* Plain-value drag closures R, R0: d = 2 has no default drag law, so every d = 2 test gives
 * its own (the values only need to be positive and unequal). */
void sonine_test_set_drag(sonine_params *p, double R, double R0);

/* |a − b| / |b| (b = 0 treated as the smallest positive double). */
double sonine_test_rel(double a, double b);

#endif
