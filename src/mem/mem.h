/*
 * mem.h - every allocation of the core goes through the handle's hook
 * (tft_alloc_fn, lua_Alloc style), carried in a context together with the
 * message a failure is described in. Also the arithmetic of the
 * workspace bounds each module states for itself (tft_workspace_size).
 */
#ifndef TFT_MEM_H
#define TFT_MEM_H

#include "base/base.h"

typedef struct tfti_mem {
    tft_alloc_fn fn;
    void *ud;
} tfti_mem;

/* What every internal call that may allocate or fail is given. */
typedef struct tfti_ctx {
    tfti_mem mem;
    tfti_msg *msg; /* NULL: failures are not described (RANSAC samples) */
} tfti_ctx;

/* The default hook over the C library. */
void *tfti_default_alloc(void *ud, void *ptr, size_t old_size,
                         size_t new_size);
void *tfti_alloc(const tfti_ctx *c, size_t size); /* NULL on failure or 0 */
void *tfti_grow(const tfti_ctx *c, void *ptr, size_t old_size,
                size_t new_size);
void tfti_free(const tfti_ctx *c, void *ptr, size_t size);
/* n * size, or 0 when that would overflow. */
size_t tfti_mul(size_t n, size_t size);

/* ---- workspace bounds (workspace_sum.c) ---------------------------------
 * A module's need is the sum of the arena blocks its allocations take
 * (mem/arena.h: header + rounding each); overflow is remembered. */
typedef struct tfti_wsum {
    size_t v;
    int overflow;
} tfti_wsum;

void tfti_wsum_add(tfti_wsum *s, size_t bytes);
size_t tfti_wsum_mul(tfti_wsum *s, size_t a, size_t b);
/* One block of bytes (nothing for 0: tfti_alloc(0) asks nothing). */
void tfti_wsum_block(tfti_wsum *s, size_t bytes);
void tfti_wsum_doubles(tfti_wsum *s, size_t n);
/* c + a n + b m doubles in one block. */
void tfti_wsum_features(tfti_wsum *s, size_t c, size_t n, size_t a,
                        size_t m, size_t b);
/* s += the larger of x and y (alternatives that never coexist). */
void tfti_wsum_add_max(tfti_wsum *s, const tfti_wsum *x, const tfti_wsum *y);
/* s += x, overflow included. */
void tfti_wsum_add_sum(tfti_wsum *s, const tfti_wsum *x);

#endif
