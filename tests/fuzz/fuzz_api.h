/* fuzz_api.h - state shared by the operations of the fuzz_api target. */
#ifndef TFT_FUZZ_API_H
#define TFT_FUZZ_API_H

#include "fuzz_common.h"
#include "fuzz_decode.h"

#define FZ_MAX_FEATURES 64 /* points or lines per call */
#define FZ_MAX_LINE_POINTS 16
#define FZ_MAX_OPS 32

typedef struct fz_ctx {
    fz_src s;
    fz_alloc a;
    tft_problem *p;
    fz_state st;
} fz_ctx;

/* Input calls (fuzz_api_input.c); op picks which. */
void fz_op_input(fz_ctx *c, unsigned op);
#define FZ_INPUT_OPS 6
/* Free functions on raw arrays (fuzz_api_free.c); op picks which. */
void fz_op_free(fz_ctx *c, unsigned op);
#define FZ_FREE_OPS 6
/* tft_solve_robust; a second handle in caller memory (fuzz_api_robust.c). */
void fz_op_robust(fz_ctx *c);
void fz_op_workspace(fz_ctx *c);
/* NULL and zero-count arguments: INVALID_ARGUMENT, never a crash. */
void fz_op_nulls(fz_ctx *c);
/* 27 decoded doubles or the handle's current tensor (linear or valid). */
void fz_tensor_arg(fz_ctx *c, double T[27]);

#endif
