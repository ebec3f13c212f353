/*
 * fuzz_decode.h - turns fuzzer bytes into counts and doubles for fuzz_api.
 * Past the end every read gives 0. A double starts with a selector byte:
 *   0x00-0x7f  with one more byte: a pixel-like value ((s << 8 | b) -
 *              16384) / 16, in [-1024, 1024), step 1/16;
 *   0x80 | k   k = 0 NaN, 1 +Inf, 2 -Inf, 3 1e300, 4 -1e300, 5 1e-310
 *              (denormal), 6 -1e-310, 7 0, 8 -0, 9 the previous value
 *              again, 10 the next double after the previous value, 11 a
 *              small integer (one signed byte), 12 eight raw bytes
 *              (little-endian IEEE 754, for exact scenes), 13 1e150 (its
 *              square overflows), 14 DBL_MAX, 15 1e-20.
 * tests/fuzz/make_api_seeds.py writes the same encoding.
 */
#ifndef TFT_FUZZ_DECODE_H
#define TFT_FUZZ_DECODE_H

#include <stddef.h>
#include <stdint.h>

typedef struct fz_src {
    const uint8_t *data;
    size_t size, at;
    double last; /* previous double read (selectors 9, 10) */
} fz_src;

void fz_src_init(fz_src *s, const uint8_t *data, size_t size);
int fz_src_done(const fz_src *s);
unsigned fz_u8(fz_src *s);
/* A count in 0..max. */
size_t fz_count(fz_src *s, size_t max);
double fz_f64(fz_src *s);
void fz_fill(fz_src *s, double *x, size_t n);

#endif
