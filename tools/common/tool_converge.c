/* tool_converge.c: the pipeline workspace of the cooling study programs. */
#include "tool_converge.h"

#include <stdio.h>

int tool_converge_kept_table(const char *prog, size_t order, size_t ref_order,
                             sonine_converge **w, sonine_converge_result **r) {
  sonine_converge_options o;
  sonine_converge_options_default(&o);
  o.order = order;
  o.ref_order = ref_order;
  o.keep_table = 1;
  *w = sonine_converge_alloc(&o);
  *r = *w ? sonine_converge_result_alloc(*w) : NULL;
  if (*r) return 0;
  fprintf(stderr, "%s: %s\n", prog, sonine_last_error());
  sonine_converge_free(*w);
  *w = NULL;
  return 1;
}
