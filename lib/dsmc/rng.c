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

/* The generator and the OU update compiled for three instruction sets and chosen at run time:
 * the library is built for baseline x86-64, and these two loops are where vector width pays. */
#define NRNG_NAME(x) x##_base
#include "nrng_body.h"
#undef NRNG_NAME
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define NRNG_WIDE 1
#pragma GCC push_options
#pragma GCC target("arch=haswell")
#define NRNG_NAME(x) x##_256
#include "nrng_body.h"
#undef NRNG_NAME
#pragma GCC pop_options
#pragma GCC push_options
#pragma GCC target("arch=skylake-avx512,prefer-vector-width=512")
#define NRNG_NAME(x) x##_512
#include "nrng_body.h"
#undef NRNG_NAME
#pragma GCC pop_options
static int has_512(void) {
  return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
         __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl");
}
static int has_256(void) { return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"); }
#endif

void sonine_dsmc_nrng_fill(sonine_dsmc_nrng *ng, float *restrict out, size_t nblocks) {
#ifdef NRNG_WIDE
  if (has_512()) {
    fill_512(ng, out, nblocks);
    return;
  }
  if (has_256()) {
    fill_256(ng, out, nblocks);
    return;
  }
#endif
  fill_base(ng, out, nblocks);
}

void sonine_dsmc_ou_apply(double *restrict v, const float *restrict z, size_t n, double a,
                          double b) {
#ifdef NRNG_WIDE
  if (has_512()) {
    ou_512(v, z, n, a, b);
    return;
  }
  if (has_256()) {
    ou_256(v, z, n, a, b);
    return;
  }
#endif
  ou_base(v, z, n, a, b);
}

void sonine_dsmc_nrng_bits(sonine_dsmc_nrng *ng, uint32_t *restrict out, size_t nblocks) {
#ifdef NRNG_WIDE
  if (has_512()) {
    bits_512(ng, out, nblocks);
    return;
  }
  if (has_256()) {
    bits_256(ng, out, nblocks);
    return;
  }
#endif
  bits_base(ng, out, nblocks);
}
