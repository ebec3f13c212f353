/*
 * arena.h - the allocator of tft_problem_create_in(): a first-fit heap
 * living inside the caller's buffer (no global state, no malloc).
 *
 * Buffer layout (offsets from buf, all multiples of TFTI_ARENA_ALIGN):
 *   [handle slot][tfti_arena state][blocks ... ]
 * The slot (its size given at set-up, so that this layer need not know
 * the handle) serves the first fresh request that fits it.
 * Each block is a TFTI_ARENA_HDR header (size of the previous block, own
 * size | used bit) followed by its payload; free neighbours are always
 * coalesced, so the layout is a function of the blocks in use.
 */
#ifndef TFT_MEM_ARENA_H
#define TFT_MEM_ARENA_H

#include "mem/mem.h"

#define TFTI_ARENA_ALIGN 16u /* payload alignment, and that of buf */
#define TFTI_ARENA_HDR 16u   /* block header bytes */

typedef struct tfti_arena tfti_arena;

/* Bytes before the first block: a slot of slot bytes and the state. */
size_t tfti_arena_overhead(size_t slot);
/* Bytes one allocation of size bytes takes in the arena (header and
 * rounding), or 0 if that would overflow size_t. */
size_t tfti_arena_block(size_t size);

/* Set up the arena in buf (aligned, non-NULL) of size bytes with a slot
 * of slot bytes at its start; NULL if the buffer cannot hold the slot and
 * the arena state. */
tfti_arena *tfti_arena_init(void *buf, size_t size, size_t slot);
/* The tft_alloc_fn of an arena (ud = the tfti_arena). The first fresh
 * request that fits the slot gets it (the handle, see api/create_in.c). */
void *tfti_arena_fn(void *ud, void *ptr, size_t old_size, size_t new_size);

/* Highest offset from buf ever in use: a buffer of this many bytes would
 * have served every request so far. 0 if m is not an arena's hook. */
size_t tfti_arena_peak(const tfti_mem *m);
/* Bytes of the blocks in use now (headers included), slot excluded. */
size_t tfti_arena_live(const tfti_mem *m);

#endif
