/*
 * arena.c - first-fit allocator inside a caller's buffer (see arena.h).
 * Boundary tags (each header holds the size of the block before it) make
 * coalescing with both neighbours O(1); first fit walks the blocks in
 * address order, cheap here since the core holds about a dozen blocks.
 * A resize grows in place into a free successor, else slides down into a
 * free predecessor, and only then moves: the input arrays, which grow by
 * doubling, mostly stay where they are.
 */
#include <stdint.h>
#include <string.h>
#include "mem/arena.h"

typedef union ablk {
    struct {
        size_t prev; /* bytes of the block before, 0 for the first */
        size_t size; /* bytes of this block (header included) | USED */
    } h;
    unsigned char pad[TFTI_ARENA_HDR];
} ablk;

struct tfti_arena {
    unsigned char *buf;     /* the caller's buffer; its start is the slot */
    unsigned char *lo, *hi; /* the blocks cover [lo, hi) */
    size_t peak;            /* high-water mark, bytes from buf */
    size_t slot;            /* bytes of the slot */
    int slot_used;
};

#define USED ((size_t)1)
#define MIN_BLOCK (TFTI_ARENA_HDR + TFTI_ARENA_ALIGN)

static size_t round_up(size_t n)
{
    return (n + (TFTI_ARENA_ALIGN - 1)) & ~(size_t)(TFTI_ARENA_ALIGN - 1);
}

size_t tfti_arena_overhead(size_t slot)
{
    return round_up(slot) + round_up(sizeof(tfti_arena));
}

size_t tfti_arena_block(size_t size)
{
    if (size > SIZE_MAX - TFTI_ARENA_HDR - TFTI_ARENA_ALIGN)
        return 0;
    size = TFTI_ARENA_HDR + round_up(size);
    return size < MIN_BLOCK ? MIN_BLOCK : size;
}

static size_t bsize(const ablk *b) { return b->h.size & ~USED; }
static int is_used(const ablk *b) { return (b->h.size & USED) != 0; }
static void *payload(ablk *b) { return (unsigned char *)b + TFTI_ARENA_HDR; }

static ablk *header_of(void *ptr)
{
    return (ablk *)(void *)((unsigned char *)ptr - TFTI_ARENA_HDR);
}

static ablk *next_of(const tfti_arena *a, ablk *b)
{
    unsigned char *n = (unsigned char *)b + bsize(b);
    return n < a->hi ? (ablk *)(void *)n : NULL;
}

static ablk *prev_of(ablk *b)
{
    return b->h.prev ? (ablk *)(void *)((unsigned char *)b - b->h.prev)
                     : NULL;
}

/* Size and state of b; the next block's back link follows. */
static void set_block(const tfti_arena *a, ablk *b, size_t size, size_t used)
{
    ablk *n;
    b->h.size = size | used;
    if ((n = next_of(a, b)) != NULL)
        n->h.prev = size;
}

static void merge_next(const tfti_arena *a, ablk *b)
{
    ablk *n = next_of(a, b);
    if (n && !is_used(n))
        set_block(a, b, bsize(b) + bsize(n), b->h.size & USED);
}

/* Keep need bytes of the used block b, give the rest back when it can
 * form a block, and record the high-water mark. */
static void trim(tfti_arena *a, ablk *b, size_t need)
{
    size_t have = bsize(b), end;
    if (have - need >= MIN_BLOCK) {
        ablk *r = (ablk *)(void *)((unsigned char *)b + need);
        set_block(a, b, need, USED);
        set_block(a, r, have - need, 0);
        merge_next(a, r);
    }
    end = (size_t)((unsigned char *)b + need - a->buf);
    if (end > a->peak)
        a->peak = end;
}

static void release(tfti_arena *a, ablk *b)
{
    ablk *p = prev_of(b);
    set_block(a, b, bsize(b), 0);
    merge_next(a, b);
    if (p && !is_used(p))
        merge_next(a, p);
}

static void *obtain(tfti_arena *a, size_t size)
{
    size_t need = tfti_arena_block(size);
    ablk *b = a->lo < a->hi ? (ablk *)(void *)a->lo : NULL;
    for (; need && b; b = next_of(a, b))
        if (!is_used(b) && bsize(b) >= need) {
            set_block(a, b, bsize(b), USED);
            trim(a, b, need);
            return payload(b);
        }
    return NULL;
}

/* realloc: on failure NULL, and ptr keeps its block and contents. */
static void *resize(tfti_arena *a, void *ptr, size_t old_size,
                    size_t new_size)
{
    ablk *b = header_of(ptr), *n = next_of(a, b), *p = prev_of(b);
    size_t need = tfti_arena_block(new_size), have = bsize(b);
    size_t after = n && !is_used(n) ? bsize(n) : 0, keep = have - TFTI_ARENA_HDR;
    void *q;
    if (old_size < keep)
        keep = old_size;
    if (!need)
        return NULL;
    if (need <= have + after) { /* in place */
        merge_next(a, b);
        trim(a, b, need);
        return ptr;
    }
    if (p && !is_used(p) && need <= bsize(p) + have + after) {
        memmove(payload(p), ptr, keep);
        set_block(a, p, bsize(p) + have + after, USED);
        trim(a, p, need);
        return payload(p);
    }
    if ((q = obtain(a, new_size)) != NULL) {
        memcpy(q, ptr, keep);
        release(a, b);
    }
    return q;
}

void *tfti_arena_fn(void *ud, void *ptr, size_t old_size, size_t new_size)
{
    tfti_arena *a = ud;
    if (ptr == a->buf) { /* the handle: freed by destroy, never resized */
        if (new_size == 0)
            a->slot_used = 0;
        return NULL;
    }
    if (new_size == 0) {
        if (ptr)
            release(a, header_of(ptr));
        return NULL;
    }
    if (ptr)
        return resize(a, ptr, old_size, new_size);
    if (!a->slot_used && new_size <= a->slot) {
        a->slot_used = 1;
        return a->buf;
    }
    return obtain(a, new_size);
}

tfti_arena *tfti_arena_init(void *buf, size_t size, size_t slot)
{
    unsigned char *base = buf;
    size_t over = tfti_arena_overhead(slot), region;
    tfti_arena *a;
    if (size < over)
        return NULL;
    region = (size - over) & ~(size_t)(TFTI_ARENA_ALIGN - 1);
    if (region < MIN_BLOCK)
        region = 0;
    a = (tfti_arena *)(void *)(base + round_up(slot));
    a->buf = base;
    a->lo = base + over;
    a->hi = a->lo + region;
    a->peak = over;
    a->slot = round_up(slot);
    a->slot_used = 0;
    if (region) {
        ablk *f = (ablk *)(void *)a->lo;
        f->h.prev = 0;
        f->h.size = region;
    }
    return a;
}

static const tfti_arena *arena_of(const tfti_mem *m)
{
    return m && m->fn == tfti_arena_fn ? m->ud : NULL;
}

size_t tfti_arena_peak(const tfti_mem *m)
{
    const tfti_arena *a = arena_of(m);
    return a ? a->peak : 0;
}

size_t tfti_arena_live(const tfti_mem *m)
{
    const tfti_arena *a = arena_of(m);
    size_t live = 0;
    ablk *b = a && a->lo < a->hi ? (ablk *)(void *)a->lo : NULL;
    for (; b; b = next_of(a, b))
        if (is_used(b))
            live += bsize(b);
    return live;
}
