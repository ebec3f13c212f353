/*
 * rng.c - xoshiro256** seeded through splitmix64 (Blackman and Vigna).
 * Integer-only state updates, so a seed gives the same stream everywhere.
 */
#include <math.h>
#include "scene.h"

static uint64_t rotl(uint64_t x, int k)
{
    return (x << k) | (x >> (64 - k));
}

/* splitmix64 spreads one seed over the 256-bit state (never all zero). */
static uint64_t splitmix64(uint64_t *x)
{
    uint64_t z = (*x += 0x9e3779b97f4a7c15u);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
    return z ^ (z >> 31);
}

void tfs_rng_seed(tfs_rng *r, uint64_t seed)
{
    int i;
    for (i = 0; i < 4; i++)
        r->s[i] = splitmix64(&seed);
}

uint64_t tfs_rng_next(tfs_rng *r)
{
    uint64_t *s = r->s;
    uint64_t out = rotl(s[1] * 5, 7) * 9;
    uint64_t t = s[1] << 17;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = rotl(s[3], 45);
    return out;
}

/* The top 53 bits give every double of the form k * 2^-53 in [0, 1). */
double tfs_rng_uniform(tfs_rng *r)
{
    return (double)(tfs_rng_next(r) >> 11) * (1.0 / 9007199254740992.0);
}

double tfs_rng_range(tfs_rng *r, double lo, double hi)
{
    return lo + (hi - lo) * tfs_rng_uniform(r);
}

/* Marsaglia's polar method; the second deviate is dropped so that the
 * generator needs no cached state beyond s[]. */
double tfs_rng_normal(tfs_rng *r)
{
    double u, v, q;
    do {
        u = 2.0 * tfs_rng_uniform(r) - 1.0;
        v = 2.0 * tfs_rng_uniform(r) - 1.0;
        q = u * u + v * v;
    } while (q >= 1.0 || q == 0.0);
    return u * sqrt(-2.0 * log(q) / q);
}
