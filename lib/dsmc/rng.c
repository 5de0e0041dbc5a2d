/* xoshiro256** / xoshiro128++ streams and the vectorised Box–Muller transform. */
#include "rng.h"

#include <math.h>
#include <string.h>

static uint64_t splitmix64(uint64_t *x) {
  uint64_t z = (*x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

void sonine_dsmc_rng_jump(sonine_dsmc_rng *g) {
  static const uint64_t JUMP[] = {0x180ec6d33cfd0abaULL, 0xd5a61266f0c9392cULL,
                                  0xa9582618e03fc9aaULL, 0x39abdc4529b1661cULL};
  uint64_t s0 = 0, s1 = 0, s2 = 0, s3 = 0;
  for (int i = 0; i < 4; i++)
    for (int b = 0; b < 64; b++) {
      if (JUMP[i] & (UINT64_C(1) << b)) {
        s0 ^= g->s[0];
        s1 ^= g->s[1];
        s2 ^= g->s[2];
        s3 ^= g->s[3];
      }
      sonine_dsmc_rng_next(g);
    }
  g->s[0] = s0;
  g->s[1] = s1;
  g->s[2] = s2;
  g->s[3] = s3;
}

void sonine_dsmc_rng_seed(sonine_dsmc_rng *g, uint64_t seed, uint64_t stream) {
  uint64_t x = seed;
  for (int i = 0; i < 4; i++) g->s[i] = splitmix64(&x);
  for (uint64_t k = 0; k < stream; k++) sonine_dsmc_rng_jump(g);
}

double sonine_dsmc_rng_normal(sonine_dsmc_rng *g) {
  for (;;) {
    const double x = 2.0 * sonine_dsmc_rng_uniform(g) - 1.0;
    const double y = 2.0 * sonine_dsmc_rng_uniform(g) - 1.0;
    const double s = x * x + y * y;
    if (s > 0.0 && s < 1.0) return x * sqrt(-2.0 * log(s) / s);
  }
}

static inline uint32_t rotl32(uint32_t x, int k) { return (x << k) | (x >> (32 - k)); }

typedef struct {
  uint32_t s[4];
} x128;

static uint32_t x128_next(x128 *g) {
  uint32_t *s = g->s;
  const uint32_t r = rotl32(s[0] + s[3], 7) + s[0];
  const uint32_t t = s[1] << 9;
  s[2] ^= s[0];
  s[3] ^= s[1];
  s[1] ^= s[2];
  s[0] ^= s[3];
  s[2] ^= t;
  s[3] = rotl32(s[3], 11);
  return r;
}

static void x128_jump(x128 *g) {
  static const uint32_t JUMP[] = {0x8764000b, 0xf542d2d3, 0x6fa035c3, 0x77f2db5b};
  uint32_t t[4] = {0, 0, 0, 0};
  for (int i = 0; i < 4; i++)
    for (int b = 0; b < 32; b++) {
      if (JUMP[i] & (UINT32_C(1) << b))
        for (int k = 0; k < 4; k++) t[k] ^= g->s[k];
      x128_next(g);
    }
  memcpy(g->s, t, sizeof t);
}

void sonine_dsmc_nrng_seed(sonine_dsmc_nrng *ng, sonine_dsmc_rng *g) {
  x128 x;
  const uint64_t a = sonine_dsmc_rng_next(g), b = sonine_dsmc_rng_next(g);
  x.s[0] = (uint32_t)a;
  x.s[1] = (uint32_t)(a >> 32);
  x.s[2] = (uint32_t)b;
  x.s[3] = (uint32_t)(b >> 32) | 1u; /* never the all-zero state */
  for (int l = 0; l < SONINE_DSMC_LANES; l++) {
    ng->s0[l] = x.s[0];
    ng->s1[l] = x.s[1];
    ng->s2[l] = x.s[2];
    ng->s3[l] = x.s[3];
    x128_jump(&x);
  }
}

/* ln u for u in (0, 1] in single precision: exponent from the bits, mantissa m in
 * [√½, √2) through atanh series 2(s + s³/3 + ...), s = (m−1)/(m+1); relative error ~1e-7. */
static inline float fast_logf(float u) {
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
static inline float fast_sqrtf(float x) {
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

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && \
    !defined(__SANITIZE_ADDRESS__)
#define NRNG_CLONES __attribute__((target_clones("arch=skylake-avx512", "arch=haswell", "default")))
#else
#define NRNG_CLONES
#endif

NRNG_CLONES
void sonine_dsmc_nrng_fill(sonine_dsmc_nrng *ng, float *restrict out, size_t nblocks) {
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
        w[r][l] = rotl32(s0[l] + s3[l], 7) + s0[l];
        const uint32_t t = s1[l] << 9;
        s2[l] ^= s0[l];
        s3[l] ^= s1[l];
        s1[l] ^= s2[l];
        s0[l] ^= s3[l];
        s2[l] ^= t;
        s3[l] = rotl32(s3[l], 11);
      }
    float *o = out + b * (2 * L);
    for (int l = 0; l < L; l++) {
      /* radius from 24 bits (u never 0), angle uniform in (−π/4, π/4) from 24 bits, and a
       * random quarter turn from 2 more bits: the pair is uniform on the circle */
      const float u = ((float)(int32_t)(w[0][l] >> 8) + 0.5f) * 0x1.0p-24f;
      const float x = (((float)(int32_t)(w[1][l] >> 8) + 0.5f) * 0x1.0p-24f - 0.5f) *
                      1.5707963268f;
      const uint32_t k = w[1][l] & 3u;
      const float rad = fast_sqrtf(-2.0f * fast_logf(u));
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
