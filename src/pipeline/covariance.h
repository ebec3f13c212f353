/*
 * covariance.h - first-order covariances of a job's refined solution
 * (tft_get_covariance): the camera blocks formed once from the normal
 * equations at the solution (lm/cov.h), then every requested block from
 * them. Everything is for noise of variance s2 (pixels^2) on every image
 * coordinate; the caller chooses s2 (given, or cost / redundancy).
 *
 * The gauge (the projective frame's freedom) is the refinement's: P1 =
 * [I | 0] exact, P2 and P3 of unit norm as returned, and a move of the
 * cameras orthogonal, in the normalised frames of the job's
 * correspondences (Section 4), to the six directions that leave the
 * tensor unchanged (geom/cov_maps.h, lm/gauge.c): the minimum-norm gauge
 * there. The 3D points are in the same gauge. The tensor, the epipoles
 * and transferred points do not depend on it.
 */
#ifndef TFT_PIPELINE_COVARIANCE_H
#define TFT_PIPELINE_COVARIANCE_H

#include "pipeline/pipeline.h"

typedef struct tfti_cov {
    int valid;
    tfti_lm_options lm;   /* the loss of the refinement (its weights) */
    tfti_frames f;        /* where the normal equations were formed */
    double Pn[3][12];     /* the cameras there */
    double Bc[24 * 18];   /* their gauge-free coordinates (lm/gauge.c) */
    double C[18 * 18];    /* covariance of those coordinates, 1 px */
    double cost;          /* cost of the features used, pixels^2 */
    double redundancy;    /* N - d of those features */
    double work[24 * 24]; /* the derivative of the tensor's, an epipole's
                             or the transfer's covariance (27 x 18 at
                             most), a point's U scratch (24 x 24): off the
                             stack (4 KB frames) */
} tfti_cov;

/* Form cv from j's refined solution over the features whose byte in
 * mask (n + m, points first) is set, or all when mask is NULL; cv->lm
 * must hold the refinement's options. One pass over the features (about
 * one linearisation of the refinement); its sums (12 KB) through j's
 * allocator, freed on return. Codes: TFT_OK, DEGENERATE, LAPACK,
 * COINCIDENT, NOMEM (with a message). */
int tfti_cov_prepare(const tfti_job *j, const unsigned char *mask,
                     tfti_cov *cv);
/* Bytes tfti_cov_prepare holds while it runs (freed on return). */
void tfti_cov_prepare_workspace(tfti_wsum *w);

/* Feature i of j alone at the solution, as cv saw it: lp1 over in1
 * (one point or line, index 0), the state s1 with its structure in buf. */
int tfti_cov_feature_view(const tfti_job *j, const tfti_cov *cv, size_t i,
                          tfti_lm_problem *lp1, tfti_input *in1,
                          tfti_lm_state *s1, double buf[8]);

/* 27 x 27 of the returned unit tensor (rank 18). */
void tfti_cov_tensor(const tfti_job *j, tfti_cov *cv, double s2,
                     double out[27 * 27]);
/* 24 x 24 of P2, P3 as returned (row-major entries, P2 first). */
void tfti_cov_cameras(const tfti_job *j, const tfti_cov *cv, double s2,
                      double out[24 * 24]);
/* 2 x 2 of e21 (v = 1) or e31 (v = 2) in pixels; 0 when at infinity. */
int tfti_cov_epipole(const tfti_job *j, tfti_cov *cv, int v,
                     double s2, double out[4]);
/* 3 x 3 of point i's Euclidean coordinates (pixel frame). Codes:
 * TFT_OK, TFT_ERR_AT_INFINITY, TFT_ERR_DEGENERATE. */
int tfti_cov_point(const tfti_job *j, tfti_cov *cv, size_t i,
                   double s2, double out[9]);
/* Eq. 7 of x1, x2 by the returned tensor and the 2 x 2 covariance of x3:
 * the tensor's, plus that of the measured x1, x2 when cov12 (4 x 4 of
 * x1, y1, x2, y2, pixels^2) is not NULL. 0 when the transfer is
 * undefined or at infinity. */
int tfti_cov_transfer(const tfti_job *j, tfti_cov *cv, double s2,
                      const double x1[2], const double x2[2],
                      const double *cov12, double x3[2], double out[4]);

#endif
