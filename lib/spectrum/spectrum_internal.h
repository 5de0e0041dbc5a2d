/* Internal layout of a spectrum plan (sonine_spectrum.h). */
#ifndef SONINE_SPECTRUM_INTERNAL_H
#define SONINE_SPECTRUM_INTERNAL_H

#include <stddef.h>

#include "sonine_spectrum.h"

struct sonine_spectrum {
  int d;
  size_t N;
  size_t n_valid;        /* orders that passed the static checks */
  sonine_spectrum_options opt;
  double sa;             /* √(d/2) */
  double tau0;           /* T0/T */
  double T_ratio;        /* T* / T_b* */
  double *K;             /* N×N row-major, K_FP + K_coll */
  double *rD, *rL;       /* right-hand sides */
};

#endif
