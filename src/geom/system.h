/* system.h - the equation system A t = 0 of one solve, normalised frame. */
#ifndef TFT_GEOM_SYSTEM_H
#define TFT_GEOM_SYSTEM_H

#include "internal.h"

/* Normalisations N_v (pixels -> normalised) and their inverses. */
typedef struct tfti_frames {
    double N[3][9], Ninv[3][9];
} tfti_frames;

/*
 * Rows are either folded block by block into a 27 x 27 triangle R with
 * R^T R = A^T A (full == 0: memory independent of the input size) or kept
 * whole (full != 0, the benchmark baseline). M is column-major.
 */
typedef struct tfti_sys {
    int full;
    double *M;        /* R (ld 27) or A (ld = cap rows) */
    size_t ld, rows;  /* rows: rows stored so far (full) or folded */
    double *blk, *work;
    size_t blk_used;
    size_t cap;       /* bytes of M */
} tfti_sys;

#define TFTI_BLOCK_ROWS 512

int tfti_sys_init(tft_problem *p, tfti_sys *s, int full, size_t total_rows);
void tfti_sys_free(tft_problem *p, tfti_sys *s);
/* Append nrows row-major rows of 27. */
int tfti_sys_add(tfti_sys *s, const double *rows, int nrows);
int tfti_sys_flush(tfti_sys *s);
/* Save/restore the state after the point rows (line re-weighting). */
void tfti_sys_mark(const tfti_sys *s, double *saved, size_t *saved_rows);
void tfti_sys_reset(tfti_sys *s, const double *saved, size_t saved_rows);
/* Number of rows M holds (27 for R, rows for A). */
size_t tfti_sys_height(const tfti_sys *s);

/* Normalised view-v coordinates of point i / the two points of line i. */
void tfti_norm_point(const tft_problem *p, const tfti_frames *f, size_t i,
                     int v, double u[3]);
void tfti_norm_line(const tft_problem *p, const tfti_frames *f, size_t i,
                    int v, double q[2][3], double l[3]);

int tfti_add_point_rows(const tft_problem *p, const tfti_frames *f,
                        tfti_sys *s);
/* Line rows; t (normalised tensor) non-NULL gives the Section 4 weights
 * (l1^2 + l2^2)^(-1/2) of the transferred line, else weight 1. */
int tfti_add_line_rows(const tft_problem *p, const tfti_frames *f,
                       const double *t, tfti_sys *s);

/* Section 4 solve (linear_tensor.c); full as in tfti_solve_mode. */
int tfti_linear_tensor(tft_problem *p, const tfti_frames *f, tfti_sys *s,
                       int full, double t[27], double sv[27]);
/* Section 6 step 6 (denormalize.c). */
void tfti_denormalize_camera(const tfti_frames *f, int v, const double Pn[12],
                             double P[12]);
void tfti_denormalize_point(const tfti_frames *f, const double Xn[4],
                            double X[4]);

#endif
