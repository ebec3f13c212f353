/* system.h - the equation system A t = 0 of one solve, normalised frame. */
#ifndef TFT_GEOM_SYSTEM_H
#define TFT_GEOM_SYSTEM_H

#include "geom/geom.h"

/* Settings of the linear pipeline (Sections 4-6; the public options). */
typedef struct tfti_linear_opts {
    int eq_per_point;      /* 9 (eq. 8/9) or 4 (eq. 11) */
    int camera_method;     /* tft_camera_method */
    int line_reweight;     /* Section 4 passes, 0 = off */
    int tri_iters;         /* per-point triangulation refinement steps */
    int epipole_method;    /* tft_epipole_method */
    int point_reweight;    /* passes, 0 = off */
    int point_weight_kind; /* TFTI_PW_*, the variant of point_reweight */
} tfti_linear_opts;

/* Variants of the point re-weighting (point_weights.c): one weight per
 * point (keeps the Kronecker form of the normal matrix), one per
 * equation, or the point's equations whitened by (J J^T)^(-1/2). */
enum { TFTI_PW_POINT = 0, TFTI_PW_ROW = 1, TFTI_PW_SAMPSON = 2 };

/*
 * The equations of one solve, column-major, in one of two storages:
 *  - TFTI_SYS_GRAM: their normal matrix G = A^T A (27 x 27) and its Cholesky
 *    factor R, the 27 x 27 triangle with R^T R = A^T A that the solves use;
 *  - TFTI_SYS_QR: row blocks folded into R by Householder updates (dtpqrt),
 *    eps * cond(A) accurate where G would give eps * cond(A)^2.
 * Both use memory independent of the input size. The system remembers
 * which input, frames, row count and weights built it, so that exact
 * products A^T A t can be formed from the equations again.
 */
enum { TFTI_SYS_GRAM = 0, TFTI_SYS_QR = 1 };
#define TFTI_BLOCK_ROWS 512 /* rows folded per QR update, at most */
#define TFTI_STAGE 128      /* features per moment product, at most */

typedef struct tfti_sys {
    const tfti_input *in;
    const tfti_frames *f;
    int eq;             /* rows per point: 4 or 9 */
    int pw_kind;        /* TFTI_PW_* of weighted point rows */
    int mode;
    double *M;          /* G, or R (QR) */
    double *mom;        /* GRAM: moments not yet in G (gram.c) */
    double *pmom;       /* GRAM: reduced moments of eq. 11 points */
    double *stage;      /* GRAM: factors of features not yet in the moments */
    size_t stage_cap;   /* features the stage holds (of each kind) */
    size_t staged9, staged4; /* staged: full moments (eq. 9, lines), reduced */
    size_t rows;        /* rows of A folded or added */
    double *blk, *work; /* QR: the block being filled, dtpqrt workspace */
    size_t blk_rows, blk_used;
    double *R;          /* GRAM: R^T R = G + shift I (27 x 27) */
    double shift;       /* keeps R defined when G is singular (exact data) */
    const double *tw;   /* tensor weighting the line rows, or NULL */
    double twbuf[27];
    const double *pw;   /* tensor weighting the point rows, or NULL */
    double pwbuf[27];
} tfti_sys;

/* Set up s for the input in (frames f, o's rows per point and weighting
 * kind) in the given mode; total_rows sizes the QR block. */
int tfti_sys_init(const tfti_ctx *c, tfti_sys *s, const tfti_input *in,
                  const tfti_frames *f, const tfti_linear_opts *o, int mode,
                  size_t total_rows);
void tfti_sys_free(const tfti_ctx *c, tfti_sys *s);
/* Bytes tfti_sys_init holds, the larger of the two modes, for total_rows
 * rows of features correspondences (tfti_linear_tensor may set up one
 * after the other). */
void tfti_sys_workspace(tfti_wsum *w, size_t total_rows, size_t features);
/* Append nrows row-major rows of 27. */
int tfti_sys_add(tfti_sys *s, const double *rows, int nrows);
/* Complete G and factor it (normal-matrix mode). */
int tfti_sys_flush(tfti_sys *s);
/* The 27 x 27 triangle R (|R t| = |A t|) the solves use in place of A. */
const double *tfti_sys_matrix(const tfti_sys *s);
/* Back to the state of tfti_sys_init (no rows), for a re-weighted pass. */
void tfti_sys_clear(tfti_sys *s);

/* Point rows; t (normalised tensor) non-NULL re-weights them as
 * s->pw_kind says (point_weights.c), else weight 1. */
int tfti_add_point_rows(tfti_sys *s, const double *t);

/* point_weights.c, u = (u1, u2, u3) normalised with u[v][2] = 1, t the
 * tensor the weights are evaluated at. The weight of TFTI_PW_POINT
 * (2 / |J|_F, J the 4 x 6 derivatives of the point's 4 independent
 * equations); the rows of TFTI_PW_ROW (eq rows) or TFTI_PW_SAMPSON (4
 * rows), returning their number. */
double tfti_point_weight(int eq, const double u[3][3], const double t[27]);
int tfti_point_rows_weighted(int eq, int kind, const double u[3][3],
                             const double t[27], double rows[9 * 27]);
/* Line rows; t (normalised tensor) non-NULL gives the Section 4 weights
 * (l1^2 + l2^2)^(-1/2) of the transferred line, else weight 1. */
int tfti_add_line_rows(tfti_sys *s, const double *t);

/* gram.c: the moments (216 distinct entries, see gram.c) += the normal
 * matrix of the point's 9 (eq. 9) or 4 (eq. 11) rows, or of a line's 2
 * (eq. 5, both rows weighted by w); the lower triangle of G += the
 * moments (then zeroed); G += rows^T rows (lower triangle); g += A_i^T
 * A_i t, returning |A_i t|^2. */
void tfti_gram_point9(const double u1[3], const double u2[3],
                      const double u3[3], double mom[216]);
void tfti_gram_point4(const double u1[3], const double u2[3],
                      const double u3[3], double pm[96]);
/* mom += the reduced moments of tfti_gram_point4 (then zeroed). */
void tfti_moments_fold_pair(double pm[96], double mom[216]);
void tfti_gram_line(const double q1[2][3], const double l2[3],
                    const double l3[3], double w, double mom[216]);
void tfti_moments_expand(double mom[216], double *G);
/* The same, staged: each feature's factors wait in s->stage, and a full
 * stage (or tfti_stage_flush) adds them to the moments by one matrix
 * product. */
void tfti_stage_point9(tfti_sys *s, const double u1[3], const double u2[3],
                       const double u3[3]);
void tfti_stage_point4(tfti_sys *s, const double u1[3], const double u2[3],
                       const double u3[3]);
void tfti_stage_line(tfti_sys *s, const double q1[2][3], const double l2[3],
                     const double l3[3], double w);
void tfti_stage_flush(tfti_sys *s);
/* Doubles of a stage of cap features. */
size_t tfti_stage_doubles(size_t cap);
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
double tfti_normal_apply(const tfti_sys *s, const double t[27],
                         double g[27]);
/* refine_null.c: corrects an eigenvector of the factored G with exact
 * products A^T A t (inverse iteration with the residual computed from the
 * equations), restoring the accuracy that forming G loses. */
void tfti_refine_null(const tfti_sys *s, const double sv[27],
                      const double Vt[27 * 27], double t[27], double *resid2);

/* Section 4 solve (linear_tensor.c) into the storage s: mode
 * TFTI_SYS_GRAM is the normal matrix, falling back to QR when it is too
 * ill-conditioned (and QR for tiny inputs); TFTI_SYS_QR is QR always (the
 * tests compare the two). Sets s up itself; free it with tfti_sys_free. */
int tfti_linear_tensor(const tfti_ctx *c, const tfti_input *in,
                       const tfti_frames *f, const tfti_linear_opts *o,
                       int mode, tfti_sys *s, double t[27], double sv[27]);
/* Bytes tfti_linear_tensor holds at most beyond tfti_sys_workspace (its
 * temporaries, all freed before it returns). */
void tfti_linear_tensor_workspace(tfti_wsum *w);

#endif
