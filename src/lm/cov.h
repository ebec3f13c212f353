/*
 * cov.h - the first-order covariance of the refinement's estimate from
 * its Gauss-Newton normal equations (Hartley & Zisserman 2nd ed., Section
 * 5.2 and Appendix A6.4, Schur complement on the cameras), formed one
 * feature at a time so that it needs no memory per feature:
 *
 *   S = Bc^T (sum_i U_i - W_i V_i^+ W_i^T) Bc   (18 x 18, gauge-free)
 *   C = S^+                             (their covariance, sigma = 1 px)
 *   C_ii = V_i^+ + V_i^+ W_i^T C W_i V_i^+,   C_ic = -V_i^+ W_i^T C
 *
 * for a feature i (3 tangent coordinates of a point, 4 of a line). The
 * matrices are those of tfti_lm_evaluate (residuals in pixels, weighted by
 * the loss), undamped, in the coordinates dP = Bc c of the 18 camera
 * dimensions left by the gauge (gauge.c). The sum runs over the 24 camera
 * entries of P2, P3, each feature's share formed from its residuals
 * (cov_sum.c), and is projected by Bc once at the end: the same S (Bc^T
 * W_i is the W_i of the 18 coordinates) without projecting every
 * residual's Jacobian. The sums (12 KB) live where the caller puts them
 * (pipeline/cov_prepare.c: the handle's allocator), so that no frame
 * exceeds 4 KB.
 */
#ifndef TFT_LM_COV_H
#define TFT_LM_COV_H

#include "lm/lm.h"

/* Sums over the features seen so far. */
typedef struct tfti_lm_cov_sum {
    double U24[24 * 24]; /* sum of U_i - W_i V_i^+ W_i^T over the 24
                            entries of P2, P3 (on and above the diagonal,
                            row-major); then the SVD's U */
    double K[10 * 21];   /* the points' shares E (x) X X^T, by the pairs
                            of X X^T's and of E's entries (cov_sum.c) */
    double S[18 * 18];   /* tfti_lm_cov_cameras' reduced system */
    double Vt[18 * 18];  /* its SVD's V^T */
    double cost;         /* robust cost, pixels^2 */
    double residuals;    /* N: measured coordinates' residuals */
    double params;       /* d: 18 + 3 per point + 4 per line */
} tfti_lm_cov_sum;

void tfti_lm_cov_begin(tfti_lm_cov_sum *a);
/* Add feature i of lp->in (points first, then lines) at state s. */
void tfti_lm_cov_add(const tfti_lm_problem *lp, const tfti_lm_state *s,
                     size_t i, tfti_lm_cov_sum *a);
/* S = Bc^T (the sum) Bc (18 x 18 row-major, full); a's sums are spent. */
void tfti_lm_cov_reduced(tfti_lm_cov_sum *a, const double *Bc,
                         double S[18 * 18]);
/* C = S^+ of that S (18 x 18 row-major, symmetric); a's sums are spent
 * (its arrays hold the SVD). Codes: TFT_OK, TFT_ERR_LAPACK,
 * TFT_ERR_DEGENERATE (S vanishes or is not finite). */
int tfti_lm_cov_cameras(tfti_lm_cov_sum *a, const double *Bc,
                        double C[18 * 18]);
/* V^+ of a feature's symmetric PSD block V (k x k): the inverse when V
 * is definite, else without the eigenvalues below 1e-12 of the largest
 * (a direction no residual sees has no covariance of its own). */
void tfti_lm_block_pinv(const double *V, int k, double *Vi);
/* Blocks of feature i given C: Cii (k x k) and Cic (k x 18), row-major;
 * returns k (3 or 4). U24 is scratch (off the stack: 4 KiB frames). */
int tfti_lm_cov_feature(const tfti_lm_problem *lp, const tfti_lm_state *s,
                        size_t i, const double *Bc, const double C[18 * 18],
                        double *Cii, double *Cic, double U24[24 * 24]);

#endif
