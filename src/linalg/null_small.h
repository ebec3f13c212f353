/* null_small.h - least-squares null vector of a small dense system in the
 * caller's memory (RANSAC's minimal linear samples: 26-28 rows, 27
 * unknowns). */
#ifndef TFT_LINALG_NULL_SMALL_H
#define TFT_LINALG_NULL_SMALL_H

#include "linalg/linalg.h"

#define TFTI_NULL_MAX_ROWS 32
#define TFTI_NULL_COLS 27
/* Doubles of tfti_null_small's work (A copied column-major): 6.9 KB,
 * beyond the 4 KiB frame bound of .ci/footprint.sh. */
#define TFTI_NULL_SMALL_SCRATCH (TFTI_NULL_MAX_ROWS * TFTI_NULL_COLS)

/* For the m x 27 row-major A (destroyed; 26 <= m <= TFTI_NULL_MAX_ROWS):
 * x, the unit vector minimising |A x| (the null vector when m = 26), and
 * M (27 x 27, column-major) with |M y| = |A y| for every y (the triangle
 * of A's QR factorisation with its columns in A's order). By Householder
 * QR with column pivoting, then back-substitution and, for m > 26,
 * inverse iteration (fast when the smallest singular value is well below
 * the next, as for RANSAC's samples). TFT_ERR_DEGENERATE when A has rank
 * below 26 (a pivot below 1e-10 of the first) or the result is not
 * finite; TFT_ERR_INVALID_ARGUMENT for m out of range. W is the work
 * (TFTI_NULL_SMALL_SCRATCH doubles). */
int tfti_null_small(int m, double *A, double M[27 * 27], double x[27],
                    double *W);

#endif
