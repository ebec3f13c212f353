/* alloc.c - every allocation of the core goes through the handle's hook. */
#include <stdint.h>
#include <stdlib.h>
#include "mem/mem.h"

/* Default hook over the C library (lua_Alloc style). */
void *tfti_default_alloc(void *ud, void *ptr, size_t old_size,
                         size_t new_size)
{
    (void)ud;
    (void)old_size;
    if (new_size == 0) {
        free(ptr);
        return NULL;
    }
    return realloc(ptr, new_size);
}

void *tfti_alloc(const tfti_ctx *c, size_t size)
{
    if (size == 0)
        return NULL;
    return c->mem.fn(c->mem.ud, NULL, 0, size);
}

void *tfti_grow(const tfti_ctx *c, void *ptr, size_t old_size,
                size_t new_size)
{
    return c->mem.fn(c->mem.ud, ptr, old_size, new_size);
}

void tfti_free(const tfti_ctx *c, void *ptr, size_t size)
{
    if (ptr)
        c->mem.fn(c->mem.ud, ptr, size, 0);
}

size_t tfti_mul(size_t n, size_t size)
{
    if (size != 0 && n > SIZE_MAX / size)
        return 0;
    return n * size;
}
