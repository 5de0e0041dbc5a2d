/* Private entry points of the reference-state module. */
#ifndef SONINE_REFERENCE_INTERNAL_H
#define SONINE_REFERENCE_INTERNAL_H

#include <stddef.h>

/* The Gauss rules of a tensor of orders (P, Q, R) in dimension d, to be reused by every tensor
 * of those orders (they do not depend on β, μ, α). */
typedef struct ref_tensor_rules ref_tensor_rules;
ref_tensor_rules *ref_tensor_rules_alloc(int d, size_t P, size_t Q, size_t R);
void ref_tensor_rules_free(ref_tensor_rules *r);

/* The test-species collision tensor contracted with the field species' coefficients a_0…a_R:
 * out[p(P+1)+q] = Σ_r a_r K_pqr and out[(P+1)² + p(P+1)+q] = K_pq0, 0 ≤ p, q ≤ P.  Costs one
 * tensor pass with the r loop folded in; rules may be NULL (built and freed here). */
int ref_collision_contracted(const ref_tensor_rules *rules, int d, double beta, double mu,
                             double alpha, double scale, size_t P, size_t R, const double *a,
                             double *out);

/* sonine_reference_series_solve / sonine_reference_solve with the grains' collision tensor
 * sonine_reference_collision_tensor(d, 1, 1/2, α, 1, P, P, P) precomputed by the caller (it
 * depends on d, α and P only; NULL: computed here).  Used by the table to reuse it. */
#include "sonine_reference.h"
int ref_series_solve_tensor(const sonine_params *p, const sonine_reference_options *opt,
                            const double *gK, sonine_reference_series *out);
int ref_solve_tensor(const sonine_params *p, const sonine_reference_options *opt, const double *gK,
                     sonine_reference *out);

#endif
