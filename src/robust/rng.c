/* rng.c - splitmix64 (Steele, Lea & Flood 2014): a small seeded stream for
 * the sampler, independent of the C library's rand(). */
#include "robust/robust.h"

void tfti_rng_seed(tfti_rng *r, uint64_t seed) { r->s = seed; }

uint64_t tfti_rng_next(tfti_rng *r)
{
    uint64_t z = (r->s += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

/* Rejection keeps the draw unbiased for every n. */
size_t tfti_rng_below(tfti_rng *r, size_t n)
{
    uint64_t lim = UINT64_MAX - UINT64_MAX % (uint64_t)n, x;
    do
        x = tfti_rng_next(r);
    while (x >= lim);
    return (size_t)(x % (uint64_t)n);
}
