/* tool_converge.h: the pipeline workspace of the cooling study programs. */
#ifndef SONINE_TOOL_CONVERGE_H
#define SONINE_TOOL_CONVERGE_H

#include <stddef.h>

#include "sonine.h"

/* A workspace of the full model at orders 1…order on the reference state of order ref_order,
 * the table kept where the paper-level state fails (sonine_converge_options.keep_table: its
 * status is then the table stage's), and a result for it.  0 on success; 1 with *w, *r NULL
 * and "prog: the library's message" on stderr otherwise. */
int tool_converge_kept_table(const char *prog, size_t order, size_t ref_order,
                             sonine_converge **w, sonine_converge_result **r);

#endif
