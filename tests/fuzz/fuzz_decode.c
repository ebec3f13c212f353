/* fuzz_decode.c - the byte encoding of fuzz_decode.h. */
#include <float.h>
#include <math.h>
#include <string.h>
#include "fuzz_decode.h"

void fz_src_init(fz_src *s, const uint8_t *data, size_t size)
{
    s->data = data;
    s->size = size;
    s->at = 0;
    s->last = 0.0;
}

int fz_src_done(const fz_src *s) { return s->at >= s->size; }

unsigned fz_u8(fz_src *s)
{
    return s->at < s->size ? s->data[s->at++] : 0u;
}

size_t fz_count(fz_src *s, size_t max)
{
    return fz_u8(s) % (max + 1);
}

static double raw(fz_src *s)
{
    uint64_t bits = 0;
    double v;
    for (int i = 0; i < 8; i++)
        bits |= (uint64_t)fz_u8(s) << (8 * i);
    memcpy(&v, &bits, sizeof v);
    return v;
}

static double special(fz_src *s, unsigned k)
{
    switch (k) {
    case 0: return NAN;
    case 1: return INFINITY;
    case 2: return -INFINITY;
    case 3: return 1e300;
    case 4: return -1e300;
    case 5: return 1e-310;
    case 6: return -1e-310;
    case 7: return 0.0;
    case 8: return -0.0;
    case 9: return s->last;
    case 10: return nextafter(s->last, INFINITY);
    case 11: return (double)(int8_t)fz_u8(s);
    case 12: return raw(s);
    case 13: return 1e150;
    case 14: return DBL_MAX;
    default: return 1e-20;
    }
}

double fz_f64(fz_src *s)
{
    unsigned sel = fz_u8(s);
    double v;
    if (sel < 0x80)
        v = ((double)(sel << 8 | fz_u8(s)) - 16384.0) / 16.0;
    else
        v = special(s, sel & 15u);
    s->last = v;
    return v;
}

void fz_fill(fz_src *s, double *x, size_t n)
{
    for (size_t i = 0; i < n; i++)
        x[i] = fz_f64(s);
}
