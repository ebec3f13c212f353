/* workspace_sum.c - overflow-checked sums of arena blocks, for the
 * workspace bound each module states next to the code that allocates. */
#include <stdint.h>
#include "mem/arena.h"

void tfti_wsum_add(tfti_wsum *s, size_t bytes)
{
    if (bytes > SIZE_MAX - s->v)
        s->overflow = 1;
    else
        s->v += bytes;
}

size_t tfti_wsum_mul(tfti_wsum *s, size_t a, size_t b)
{
    size_t r = tfti_mul(a, b);
    if (r == 0 && a != 0 && b != 0)
        s->overflow = 1;
    return r;
}

void tfti_wsum_block(tfti_wsum *s, size_t bytes)
{
    size_t b = tfti_arena_block(bytes);
    if (bytes == 0)
        return;
    if (b == 0)
        s->overflow = 1;
    tfti_wsum_add(s, b);
}

void tfti_wsum_doubles(tfti_wsum *s, size_t n)
{
    tfti_wsum_block(s, tfti_wsum_mul(s, n, sizeof(double)));
}

void tfti_wsum_features(tfti_wsum *s, size_t c, size_t n, size_t a,
                        size_t m, size_t b)
{
    tfti_wsum t = {c, 0};
    tfti_wsum_add(&t, tfti_wsum_mul(s, n, a));
    tfti_wsum_add(&t, tfti_wsum_mul(s, m, b));
    s->overflow |= t.overflow;
    tfti_wsum_doubles(s, t.v);
}

void tfti_wsum_add_max(tfti_wsum *s, const tfti_wsum *x, const tfti_wsum *y)
{
    s->overflow |= x->overflow | y->overflow;
    tfti_wsum_add(s, x->v > y->v ? x->v : y->v);
}

void tfti_wsum_add_sum(tfti_wsum *s, const tfti_wsum *x)
{
    s->overflow |= x->overflow;
    tfti_wsum_add(s, x->v);
}
