/*
 * whole_a.h - the benchmark's baseline for the paper's Table 1: the linear
 * pipeline of the paper (9 equations per point, Proposition 2, Section
 * 5.2) with the whole equation matrix A kept in memory and handed to
 * dgesvd, with jobu = 'N' or jobu = 'A' (U formed: what the paper warns
 * against). The library itself never holds A (it folds it into a 27 x 27
 * triangle); this file exists only to measure what that saves.
 */
#ifndef TFT_BENCH_WHOLE_A_H
#define TFT_BENCH_WHOLE_A_H

#include "api/handle.h"

/* tft_solve with the whole A; p set to the paper's method. */
int wa_solve(tft_problem *p, int jobu_all);

#endif
