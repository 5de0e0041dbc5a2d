/* Body of the normal generator and of the OU update, included once per instruction set by
 * rng.c with NRNG_NAME(x) naming the functions (no include guard on purpose). */
static inline uint32_t NRNG_NAME(rotl)(uint32_t x, int k) { return (x << k) | (x >> (32 - k)); }

/* ln u for u in (0, 1] in single precision: exponent from the bits, mantissa m in
 * [√½, √2) through atanh series 2(s + s³/3 + ...), s = (m−1)/(m+1); relative error ~1e-7. */
static inline float NRNG_NAME(logf)(float u) {
  uint32_t ix;
  memcpy(&ix, &u, sizeof ix);
  /* shift so that the mantissa lands in [√½, √2): 0x3f3504f3 is √½ */
  const uint32_t t = ix - 0x3f3504f3u;
  const int32_t e = (int32_t)t >> 23;
  const uint32_t mb = (t & 0x007fffffu) + 0x3f3504f3u;
  float m;
  memcpy(&m, &mb, sizeof m);
  const float s = (m - 1.0f) / (m + 1.0f), s2 = s * s;
  const float p = 2.0f + s2 * (0.6666666667f + s2 * (0.4f + s2 * (0.2857142857f + s2 * 0.2222222222f)));
  return s * p + (float)e * 0.69314718056f;
}

/* √x for x > 0 by the bit-level estimate of 1/√x and three Newton steps (relative error at
 * float rounding): unlike sqrtf, whose errno path blocks vectorisation, it is plain arithmetic. */
static inline float NRNG_NAME(sqrtf)(float x) {
  uint32_t ix;
  memcpy(&ix, &x, sizeof ix);
  ix = 0x5f3759dfu - (ix >> 1);
  float y;
  memcpy(&y, &ix, sizeof y);
  const float hx = 0.5f * x;
  y = y * (1.5f - hx * y * y);
  y = y * (1.5f - hx * y * y);
  y = y * (1.5f - hx * y * y);
  return x * y;
}

static void NRNG_NAME(fill)(sonine_dsmc_nrng *ng, float *restrict out, size_t nblocks) {
  enum { L = SONINE_DSMC_LANES };
  uint32_t s0[L], s1[L], s2[L], s3[L];
  memcpy(s0, ng->s0, sizeof s0);
  memcpy(s1, ng->s1, sizeof s1);
  memcpy(s2, ng->s2, sizeof s2);
  memcpy(s3, ng->s3, sizeof s3);
  for (size_t b = 0; b < nblocks; b++) {
    uint32_t w[2][L];
    for (int r = 0; r < 2; r++)
      for (int l = 0; l < L; l++) {
        w[r][l] = NRNG_NAME(rotl)(s0[l] + s3[l], 7) + s0[l];
        const uint32_t t = s1[l] << 9;
        s2[l] ^= s0[l];
        s3[l] ^= s1[l];
        s1[l] ^= s2[l];
        s0[l] ^= s3[l];
        s2[l] ^= t;
        s3[l] = NRNG_NAME(rotl)(s3[l], 11);
      }
    float *o = out + b * (2 * L);
    for (int l = 0; l < L; l++) {
      /* radius from 24 bits (u never 0), angle uniform in (−π/4, π/4) from 24 bits, and a
       * random quarter turn from 2 more bits: the pair is uniform on the circle */
      const float u = ((float)(int32_t)(w[0][l] >> 8) + 0.5f) * 0x1.0p-24f;
      const float x = (((float)(int32_t)(w[1][l] >> 8) + 0.5f) * 0x1.0p-24f - 0.5f) *
                      1.5707963268f;
      const uint32_t k = w[1][l] & 3u;
      const float rad = NRNG_NAME(sqrtf)(-2.0f * NRNG_NAME(logf)(u));
      const float x2 = x * x;
      const float sn = x * (1.0f + x2 * (-1.6666667e-1f + x2 * (8.3333333e-3f +
                                                                x2 * (-1.9841270e-4f +
                                                                      x2 * 2.7557319e-6f))));
      const float cs = 1.0f + x2 * (-0.5f + x2 * (4.1666667e-2f +
                                                   x2 * (-1.3888889e-3f + x2 * 2.4801587e-5f)));
      const float a = (k & 1u) ? sn : cs;
      const float c = (k & 1u) ? cs : sn;
      const float z1 = (k == 1u || k == 2u) ? -a : a;
      const float z2 = (k >= 2u) ? -c : c;
      o[l] = rad * z1;
      o[L + l] = rad * z2;
    }
  }
  memcpy(ng->s0, s0, sizeof s0);
  memcpy(ng->s1, s1, sizeof s1);
  memcpy(ng->s2, s2, sizeof s2);
  memcpy(ng->s3, s3, sizeof s3);
}

static void NRNG_NAME(ou)(double *restrict v, const float *restrict z, size_t n, double a,
                          double b) {
  for (size_t j = 0; j < n; j++) v[j] = a * v[j] + b * (double)z[j];
}

static void NRNG_NAME(bits)(sonine_dsmc_nrng *ng, uint32_t *restrict out, size_t nblocks) {
  enum { L = SONINE_DSMC_LANES };
  uint32_t s0[L], s1[L], s2[L], s3[L];
  memcpy(s0, ng->s0, sizeof s0);
  memcpy(s1, ng->s1, sizeof s1);
  memcpy(s2, ng->s2, sizeof s2);
  memcpy(s3, ng->s3, sizeof s3);
  for (size_t b = 0; b < nblocks; b++)
    for (int r = 0; r < 2; r++)
      for (int l = 0; l < L; l++) {
        out[b * 2 * L + (size_t)r * L + (size_t)l] = NRNG_NAME(rotl)(s0[l] + s3[l], 7) + s0[l];
        const uint32_t t = s1[l] << 9;
        s2[l] ^= s0[l];
        s3[l] ^= s1[l];
        s1[l] ^= s2[l];
        s0[l] ^= s3[l];
        s2[l] ^= t;
        s3[l] = NRNG_NAME(rotl)(s3[l], 11);
      }
  memcpy(ng->s0, s0, sizeof s0);
  memcpy(ng->s1, s1, sizeof s1);
  memcpy(ng->s2, s2, sizeof s2);
  memcpy(ng->s3, s3, sizeof s3);
}
