/* The steady homogeneous state: closures, then grains, then intruders (the tracer intruders
 * do not act back on the grains). */
#include <string.h>

#include "sonine_errno.h"
#include "sonine_state.h"
#include "core/closures_internal.h"
#include "state/state_internal.h"

int sonine_state_solve(const sonine_params *p, sonine_state *s) {
  if (!s) return SONINE_ERROR(SONINE_EINVAL, "output pointer s is NULL");
  int st = sonine_params_check(p);
  if (st) return st;
  sonine_state r;
  memset(&r, 0, sizeof r);
  if ((st = sonine_internal_closures_eval(p, &r.closures))) return st;
  if ((st = sonine_internal_grain_solve(p, &r.closures, &r))) return st;
  if ((st = sonine_internal_intruder_solve(p, &r.closures, &r))) return st;
  *s = r;
  return SONINE_SUCCESS;
}
