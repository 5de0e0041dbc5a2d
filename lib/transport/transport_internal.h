/* Shared checks of the transport module. */
#ifndef SONINE_TRANSPORT_INTERNAL_H
#define SONINE_TRANSPORT_INTERNAL_H

#include "sonine_state.h"

/* SONINE_EINVAL unless s looks like the output of sonine_state_solve(). */
int sonine_internal_state_check(const sonine_state *s);

#endif
