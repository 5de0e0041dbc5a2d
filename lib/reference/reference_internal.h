/* Private entry points of the reference-state module. */
#ifndef SONINE_REFERENCE_INTERNAL_H
#define SONINE_REFERENCE_INTERNAL_H

#include <stddef.h>

/* The test-species collision tensor contracted with the field species' coefficients a_0…a_R:
 * out[p(P+1)+q] = Σ_r a_r K_pqr and out[(P+1)² + p(P+1)+q] = K_pq0, 0 ≤ p, q ≤ P.  Costs one
 * tensor pass with the r loop folded in. */
int ref_collision_contracted(int d, double beta, double mu, double alpha, double scale, size_t P,
                             size_t R, const double *a, double *out);

#endif
