/* Helpers shared by the C files of the Python extension (not part of the cffi declarations). */
#ifndef SONINE_PY_INTERNAL_H
#define SONINE_PY_INTERNAL_H

#include <stddef.h>

#include "sonine_params.h"
#include "sonine_py.h"

/* The parameters of point i of pts, as sonine_py_eval reads them (sonine_py.c). */
void sonine_py_point_params(const sonine_py_points *pts, size_t i, sonine_params *p);

#endif
