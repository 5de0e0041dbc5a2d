/* The engine on a reference state to arbitrary Sonine order (sonine_reference.h): the state
 * variables and the coefficients b_p, a_p replace those of the paper's linearised state. */
#include <stddef.h>

#include "engine_internal.h"
#include "sonine_errno.h"

int sonine_engine_solve_reference(const sonine_engine *e, const sonine_params *p,
                                  const sonine_state *s, const sonine_reference *ref,
                                  sonine_engine_result *r) {
  if (!e || !p || !s || !ref || !r)
    return SONINE_ERROR(SONINE_EINVAL, "engine, params, state, reference or result is NULL");
  if (ref->d != sonine_engine_dim(e))
    return SONINE_ERROR(SONINE_EINVAL, "reference d = %d differs from the plan's d = %d", ref->d,
                        sonine_engine_dim(e));
  if (ref->P < 2 || ref->P > SONINE_REFERENCE_PMAX)
    return SONINE_ERROR(SONINE_EINVAL, "reference P = %zu is outside its valid range [2, %d]",
                        ref->P, SONINE_REFERENCE_PMAX);
  sonine_state t;
  int st = sonine_reference_state(ref, s, &t);
  if (st) return st;
  size_t na = ref->P + 1;
  if (na > e->opt.grain_order + 1) na = e->opt.grain_order + 1; /* the plan's rules cap it */
  sonine_engine_coeffs co = {ref->P + 1, ref->b, e->opt.grain_order >= 2 ? na : 0, ref->a};
  return sonine_engine_solve_coeffs(e, p, &t, &co, r);
}
