/* Closure evaluation with an explicit statement of which drag closures are needed, so that
 * d = 2 (no default drag law) works whenever the overrides make R or R0 unnecessary. */
#ifndef SONINE_CLOSURES_INTERNAL_H
#define SONINE_CLOSURES_INTERNAL_H

#include "sonine_params.h"

/* R is needed for γ* = δ/√T* (unless gamma_star is overridden) and for the ratio R0/R of
 * (3.11) (unless gamma0_star is overridden); R0 only for (3.11). */
int sonine_internal_needs_R(const sonine_params *p);
int sonine_internal_needs_R0(const sonine_params *p);

/* Evaluate the closures of an already validated p.  A closure that is not needed and has no
 * default is set to 0 (never used). */
int sonine_internal_closures_eval(const sonine_params *p, sonine_closure_values *out);

#endif
