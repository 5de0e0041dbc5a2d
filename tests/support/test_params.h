/* Small fixtures shared by the C tests. */
#ifndef SONINE_TEST_PARAMS_H
#define SONINE_TEST_PARAMS_H

#include <check.h>
#include <string.h>

#include "sonine_errno.h"
#include "sonine_params.h"
#include "sonine_reference.h"

/* call must return status with a message that contains needle. */
#define EXPECT_FAIL(call, status, needle)                                              \
  do {                                                                                 \
    sonine_clear_error();                                                              \
    int st_ = (call);                                                                  \
    ck_assert_int_eq(st_, (status));                                                   \
    ck_assert_msg(strstr(sonine_last_error(), (needle)) != NULL,                       \
                  "message \"%s\" does not name \"%s\"", sonine_last_error(), (needle)); \
  } while (0)

/* Plain-value drag closures R, R0: d = 2 has no default drag law, so every d = 2 test gives
 * its own (the values only need to be positive and unequal). */
void sonine_test_set_drag(sonine_params *p, double R, double R0);

/* The default parameters in dimension d; d = 2 with the drag closures R = 1.8, R0 = 2.1. */
void sonine_test_params_in(sonine_params *p, int d);

/* |a − b| / |b| (b = 0 treated as the smallest positive double). */
double sonine_test_rel(double a, double b);

/* The default reference options with the model and order P set (returns o). */
const sonine_reference_options *sonine_test_ref_opt(sonine_reference_options *o, int model, size_t P);

/* The same on a temporary of the enclosing block: sonine_reference_solve(&p, SONINE_TEST_REF(
 * SONINE_REFERENCE_FULL, 8), &r). */
#define SONINE_TEST_REF(model, P) sonine_test_ref_opt(&(sonine_reference_options){0}, (model), (P))

#endif
