/*
 * talloc.c - counting, failure-injecting allocator for the tests. Each
 * block carries a header with its size, so frees and resizes can be
 * checked against what the library believes it holds.
 */
#include <stdlib.h>
#include "talloc.h"

/* Header sized and aligned like the strictest scalar type. */
typedef union header {
    size_t size;
    long double ld;
    void *p;
} header;

void talloc_init(talloc *t, long fail_at)
{
    t->fail_at = fail_at;
    t->requests = 0;
    t->refused = 0;
    t->live = 0;
    t->blocks = 0;
    t->bad_size = 0;
}

static void release(talloc *t, void *ptr, size_t old_size)
{
    header *h = (header *)ptr - 1;
    if (h->size != old_size)
        t->bad_size = 1;
    t->live -= h->size;
    t->blocks--;
    free(h);
}

/* Fresh block (ptr NULL) or resize, unless this request is the one that
 * must fail; on failure ptr is left untouched, as realloc does. */
static void *obtain(talloc *t, void *ptr, size_t old_size, size_t new_size)
{
    header *h = ptr ? (header *)ptr - 1 : NULL;
    header *n;
    if (t->requests++ == t->fail_at) {
        t->refused++;
        return NULL;
    }
    if (h && h->size != old_size)
        t->bad_size = 1;
    n = realloc(h, sizeof *n + new_size);
    if (!n)
        return NULL;
    if (h) {
        t->live -= n->size;
        t->blocks--;
    }
    n->size = new_size;
    t->live += new_size;
    t->blocks++;
    return n + 1;
}

void *talloc_fn(void *ud, void *ptr, size_t old_size, size_t new_size)
{
    talloc *t = ud;
    if (new_size == 0) {
        if (ptr)
            release(t, ptr, old_size);
        return NULL;
    }
    return obtain(t, ptr, old_size, new_size);
}
