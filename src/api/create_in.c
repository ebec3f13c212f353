/* create_in.c - a handle inside a caller-owned buffer (embedded use): the
 * handle takes the buffer's first slot and every later allocation comes
 * from the arena behind it (mem/arena.c), so nothing reaches malloc. */
#include <stdint.h>
#include "api/handle.h"
#include "mem/arena.h"

int tft_problem_create_in(void *buf, size_t size, tft_problem **out)
{
    tfti_arena *a;
    if (!out)
        return TFT_ERR_INVALID_ARGUMENT;
    *out = NULL;
    if (!buf || (uintptr_t)buf % TFTI_ARENA_ALIGN != 0)
        return TFT_ERR_INVALID_ARGUMENT;
    if ((a = tfti_arena_init(buf, size, sizeof(tft_problem))) == NULL)
        return TFT_ERR_NOMEM;
    /* create_with's one request, the handle, is served by the slot. */
    return tft_problem_create_with(tfti_arena_fn, a, out);
}
