/* Random numbers of the DSMC module: no global state, one generator object per stream.
 *
 * sonine_dsmc_rng: xoshiro256** (Blackman & Vigna), for the collision step; streams are
 * separated by jumps of 2^128.  sonine_dsmc_nrng: sixteen xoshiro128++ lanes feeding a
 * branch-free Box–Muller transform in single precision, for the bath (a loop the compiler
 * vectorises); lanes are separated by jumps of 2^64. */
#ifndef SONINE_DSMC_RNG_H
#define SONINE_DSMC_RNG_H

#include <stddef.h>
#include <stdint.h>

typedef struct {
  uint64_t s[4];
} sonine_dsmc_rng;

#define SONINE_DSMC_LANES 16
/* Normals come in blocks of this many. */
#define SONINE_DSMC_NBLOCK (2 * SONINE_DSMC_LANES)

typedef struct {
  uint32_t s0[SONINE_DSMC_LANES], s1[SONINE_DSMC_LANES], s2[SONINE_DSMC_LANES],
      s3[SONINE_DSMC_LANES];
} sonine_dsmc_nrng;

/* Seed stream `stream` of `seed`: splitmix64 expands the seed, then `stream` jumps. */
void sonine_dsmc_rng_seed(sonine_dsmc_rng *g, uint64_t seed, uint64_t stream);
/* Advance by 2^128 draws. */
void sonine_dsmc_rng_jump(sonine_dsmc_rng *g);

static inline uint64_t sonine_dsmc_rng_rotl(uint64_t x, int k) {
  return (x << k) | (x >> (64 - k));
}

/* Next 64 random bits. */
static inline uint64_t sonine_dsmc_rng_next(sonine_dsmc_rng *g) {
  uint64_t *s = g->s;
  const uint64_t r = sonine_dsmc_rng_rotl(s[1] * 5, 7) * 9;
  const uint64_t t = s[1] << 17;
  s[2] ^= s[0];
  s[3] ^= s[1];
  s[1] ^= s[2];
  s[0] ^= s[3];
  s[2] ^= t;
  s[3] = sonine_dsmc_rng_rotl(s[3], 45);
  return r;
}

/* Uniform double in [0, 1) with 53 random bits. */
static inline double sonine_dsmc_rng_uniform(sonine_dsmc_rng *g) {
  return (double)(sonine_dsmc_rng_next(g) >> 11) * 0x1.0p-53;
}

/* Index in [0, n) from 32 random bits (n < 2^32; bias below n/2^32, negligible here). */
static inline uint32_t sonine_dsmc_rng_index(uint32_t bits, uint32_t n) {
  return (uint32_t)(((uint64_t)bits * n) >> 32);
}

/* Seed the sixteen lanes of a normal generator from a scalar stream (consumes nothing of it:
 * lane k starts k·2^64 draws into a state drawn from g). */
void sonine_dsmc_nrng_seed(sonine_dsmc_nrng *ng, sonine_dsmc_rng *g);

/* Fill out[0 .. nblocks·SONINE_DSMC_NBLOCK) with standard normal deviates (single precision;
 * |z| ≤ 5.9, the tail beyond having probability 4e-9). */
void sonine_dsmc_nrng_fill(sonine_dsmc_nrng *ng, float *out, size_t nblocks);

/* Fill out[0 .. nblocks·SONINE_DSMC_NBLOCK) with random 32-bit words (the same lanes). */
void sonine_dsmc_nrng_bits(sonine_dsmc_nrng *ng, uint32_t *restrict out, size_t nblocks);

/* A buffer of random words refilled in blocks from its own lanes: cheap scalar draws for the
 * collision loop, whose serial dependence on one generator state would cost more. */
#define SONINE_DSMC_UBUF 4096
typedef struct {
  sonine_dsmc_nrng lanes;
  size_t pos;
  uint32_t w[SONINE_DSMC_UBUF];
} sonine_dsmc_ubuf;

static inline uint32_t sonine_dsmc_ubuf_next(sonine_dsmc_ubuf *u) {
  if (u->pos == SONINE_DSMC_UBUF) {
    sonine_dsmc_nrng_bits(&u->lanes, u->w, SONINE_DSMC_UBUF / SONINE_DSMC_NBLOCK);
    u->pos = 0;
  }
  return u->w[u->pos++];
}

/* Uniform in [0, 1) with 32 bits. */
static inline double sonine_dsmc_ubuf_uniform(sonine_dsmc_ubuf *u) {
  return (double)sonine_dsmc_ubuf_next(u) * 0x1.0p-32;
}

/* v[j] ← a v[j] + b z[j] for j < n (the Ornstein–Uhlenbeck update of a block). */
void sonine_dsmc_ou_apply(double *restrict v, const float *restrict z, size_t n, double a,
                          double b);

/* One standard normal in double precision by the polar method (slow path, initial states). */
double sonine_dsmc_rng_normal(sonine_dsmc_rng *g);

#endif
