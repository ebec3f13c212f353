/*
 * talloc.h - test allocator (tft_alloc_fn) that counts live bytes, checks
 * the old_size the library passes back, and can refuse the k-th request.
 */
#ifndef TFT_TEST_TALLOC_H
#define TFT_TEST_TALLOC_H

#include <stddef.h>

typedef struct talloc {
    long fail_at;    /* 0-based index of the request to refuse; -1 never */
    long requests;   /* allocations and resizes asked for so far */
    long refused;    /* requests refused */
    size_t live;     /* bytes held by the library */
    long blocks;     /* blocks held by the library */
    int bad_size;    /* old_size differed from the block's size */
} talloc;

void talloc_init(talloc *t, long fail_at);
void *talloc_fn(void *ud, void *ptr, size_t old_size, size_t new_size);

#endif
