/* fuzz_alloc.c - checking, failure-injecting allocator for the fuzzers.
 * Each block carries its size in a header, so the old_size that the
 * library passes on a resize or free can be verified. */
#include <stdlib.h>
#include "fuzz_common.h"

typedef union header { /* keeps the payload aligned for double */
    size_t size;
    long double ld;
    void *p;
} header;

void fz_alloc_init(fz_alloc *a, long fail_at, int fail_all)
{
    a->fail_at = fail_at;
    a->fail_all = fail_all;
    a->requests = 0;
    a->refused = 0;
    a->live = 0;
    a->blocks = 0;
}

static int refuse(fz_alloc *a)
{
    long k = a->requests++;
    if (a->fail_at < 0)
        return 0;
    return a->fail_all ? k >= a->fail_at : k == a->fail_at;
}

void *fz_alloc_fn(void *ud, void *ptr, size_t old_size, size_t new_size)
{
    fz_alloc *a = ud;
    header *h = ptr ? (header *)ptr - 1 : NULL;
    header *n;
    FZ_REQUIRE(!h || h->size == old_size);
    if (new_size == 0) {
        if (h) {
            a->live -= h->size;
            a->blocks--;
            free(h);
        }
        return NULL;
    }
    if (refuse(a)) {
        a->refused++;
        return NULL; /* ptr stays valid, as with realloc */
    }
    n = realloc(h, sizeof *n + new_size);
    if (!n)
        return NULL;
    if (h) {
        a->live -= n->size;
        a->blocks--;
    }
    n->size = new_size;
    a->live += new_size;
    a->blocks++;
    return n + 1;
}
