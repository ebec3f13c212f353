/* system.h - the equation system A t = 0 of one solve, normalised frame. */
#ifndef TFT_GEOM_SYSTEM_H
#define TFT_GEOM_SYSTEM_H

#include "internal.h"

/* Normalisations N_v (pixels -> normalised) and their inverses. */
typedef struct tfti_frames {
    double N[3][9], Ninv[3][9];
} tfti_frames;

/*
 * Storage of the equations, column-major:
 *  - TFTI_SYS_GRAM: their normal matrix G = A^T A (27 x 27) and its Cholesky
 *    factor R, the 27 x 27 triangle with R^T R = A^T A that the solves use;
 *  - TFTI_SYS_QR: row blocks folded into R by Householder updates (dtpqrt),
 *    eps * cond(A) accurate where G would give eps * cond(A)^2;
 *  - TFTI_SYS_FULL_A / _FULL_N: the whole A (the benchmark's baselines,
 *    solved by dgesvd with jobu = 'A' / 'N').
 * The first two use memory independent of the input size.
 */
enum { TFTI_SYS_GRAM = 0, TFTI_SYS_FULL_A = 1, TFTI_SYS_FULL_N = 2,
       TFTI_SYS_QR = 3 };
#define TFTI_BLOCK_ROWS 512

typedef struct tfti_sys {
    int mode;
    int full;         /* mode is FULL_A or FULL_N */
    double *M;        /* G, R (QR) or A (ld = cap rows) */
    size_t ld, rows;  /* rows of A stored, folded or added */
    size_t cap;       /* bytes of M */
    double *blk, *work; /* QR: the block being filled, dtpqrt workspace */
    size_t blk_used;
    double R[27 * 27];  /* GRAM: R^T R = G + shift I */
    double shift;       /* keeps R defined when G is singular (exact data) */
    const double *tw;   /* tensor weighting the line rows, or NULL */
    double twbuf[27];
    const double *pw;   /* tensor weighting the point rows, or NULL */
    double pwbuf[27];
} tfti_sys;

int tfti_sys_init(tft_problem *p, tfti_sys *s, int mode, size_t total_rows);
void tfti_sys_free(tft_problem *p, tfti_sys *s);
/* Append nrows row-major rows of 27. */
int tfti_sys_add(tfti_sys *s, const double *rows, int nrows);
/* Complete G and factor it (normal-matrix mode). */
int tfti_sys_flush(tfti_sys *s);
/* The matrix the solves use in place of A: R (27 rows) or A itself. */
const double *tfti_sys_matrix(const tfti_sys *s, size_t *ld);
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

/* Point rows; t (normalised tensor) non-NULL re-weights them as
 * p->point_weight_kind says (point_weights.c), else weight 1. */
int tfti_add_point_rows(const tft_problem *p, const tfti_frames *f,
                        const double *t, tfti_sys *s);

/* point_weights.c, u = (u1, u2, u3) normalised with u[v][2] = 1, t the
 * tensor the weights are evaluated at. The weight of TFTI_PW_POINT
 * (2 / |J|_F, J the 4 x 6 derivatives of the point's 4 independent
 * equations); the rows of TFTI_PW_ROW (eq rows) or TFTI_PW_SAMPSON (4
 * rows), returning their number. */
double tfti_point_weight(int eq, const double u[3][3], const double t[27]);
int tfti_point_rows_weighted(int eq, int kind, const double u[3][3],
                             const double t[27], double rows[9 * 27]);
/* Orthonormal U[0], U[1] orthogonal to the non-zero u. */
void tfti_perp_basis(const double u[3], double U[2][3]);
/* Line rows; t (normalised tensor) non-NULL gives the Section 4 weights
 * (l1^2 + l2^2)^(-1/2) of the transferred line, else weight 1. */
int tfti_add_line_rows(const tft_problem *p, const tfti_frames *f,
                       const double *t, tfti_sys *s);

/* gram.c: G += the normal matrix of the point's 9 (eq. 9) or 4 (eq. 11)
 * rows / rows^T rows (lower triangle); g += A_i^T A_i t, returning
 * |A_i t|^2. */
void tfti_gram_point9(const double u1[3], const double u2[3],
                      const double u3[3], double *G);
void tfti_gram_point4(const double u1[3], const double u2[3],
                      const double u3[3], double *G);
void tfti_gram_rows(const double *rows, int n, double *G);
double tfti_normal_point9(const double u1[3], const double u2[3],
                          const double u3[3], const double t[27],
                          double g[27]);
double tfti_normal_point4(const double u1[3], const double u2[3],
                          const double u3[3], const double t[27],
                          double g[27]);
double tfti_normal_rows(const double *rows, int n, const double t[27],
                        double g[27]);
/* g = A^T A t over all correspondences, exactly as the equations are
 * built (point weights s->pw, line weights s->tw); returns |A t|^2. */
double tfti_normal_apply(const tft_problem *p, const tfti_frames *f,
                         const tfti_sys *s, const double t[27], double g[27]);
/* refine_null.c: corrects an eigenvector of the factored G with exact
 * products A^T A t (inverse iteration with the residual computed from the
 * equations), restoring the accuracy that forming G loses. */
void tfti_refine_null(const tft_problem *p, const tfti_frames *f,
                      const tfti_sys *s, const double sv[27],
                      const double Vt[27 * 27], double t[27], double *resid2);

/* Section 4 solve (linear_tensor.c) into the storage s (its mode decides
 * the method); sets s up itself, free it with tfti_sys_free. */
int tfti_linear_tensor(tft_problem *p, const tfti_frames *f, tfti_sys *s,
                       int mode, double t[27], double sv[27]);
/* Section 6 step 6 (denormalize.c). */
void tfti_denormalize_camera(const tfti_frames *f, int v, const double Pn[12],
                             double P[12]);
void tfti_denormalize_point(const tfti_frames *f, const double Xn[4],
                            double X[4]);

#endif
