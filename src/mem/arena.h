/*
 * arena.h - the allocator of tft_problem_create_in(): a first-fit heap
 * living inside the caller's buffer (no global state, no malloc).
 *
 * Buffer layout (offsets from buf, all multiples of TFTI_ARENA_ALIGN):
 *   [handle slot: tft_problem][tfti_arena state][blocks ... ]
 * Each block is a TFTI_ARENA_HDR header (size of the previous block, own
 * size | used bit) followed by its payload; free neighbours are always
 * coalesced, so the layout is a function of the blocks in use.
 */
#ifndef TFT_MEM_ARENA_H
#define TFT_MEM_ARENA_H

#include "internal.h"

#define TFTI_ARENA_ALIGN 16u /* payload alignment, and that of buf */
#define TFTI_ARENA_HDR 16u   /* block header bytes */

typedef struct tfti_arena tfti_arena;

/* Bytes before the first block: the handle slot and the arena state. */
size_t tfti_arena_overhead(void);
/* Bytes one allocation of size bytes takes in the arena (header and
 * rounding), or 0 if that would overflow size_t. */
size_t tfti_arena_block(size_t size);

/* Set up the arena in buf (aligned, non-NULL) of size bytes; NULL if the
 * buffer cannot hold the handle slot and the arena state. */
tfti_arena *tfti_arena_init(void *buf, size_t size);
/* The tft_alloc_fn of an arena (ud = the tfti_arena). The first fresh
 * request that fits the slot gets it (the handle, see create_in.c). */
void *tfti_arena_fn(void *ud, void *ptr, size_t old_size, size_t new_size);

/* Highest offset from buf ever in use: a buffer of this many bytes would
 * have served every request so far. 0 if p is not an arena handle. */
size_t tfti_arena_peak(const tft_problem *p);
/* Bytes of the blocks in use now (headers included), slot excluded. */
size_t tfti_arena_live(const tft_problem *p);

#endif
