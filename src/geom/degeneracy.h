/*
 * degeneracy.h - is the tensor determined, and if not, why? Indicators
 * (tfti_diag, tft_get_diagnostic) are measured in O(n) after the linear
 * solve; the decision and its policy are in degeneracy.c.
 */
#ifndef TFT_GEOM_DEGENERACY_H
#define TFT_GEOM_DEGENERACY_H

#include "geom/system.h"

/* Degeneracy indicators of one solve, kept apart from its results so
 * that a solve failing with a degeneracy code reports them too. value[]
 * is indexed by tft_diagnostic; noise is the image noise (pixels) that
 * the linear tensor's residuals imply, spread[v] the mean distance of
 * view v's features from their centroid (pixels): the scales of the
 * tolerances; collinear_view the view (0-2) of the smallest
 * TFT_DIAG_IMAGE_COLLINEARITY. When the null space is clearly
 * one-dimensional only COLLINEAR can be the verdict, and only the cheap
 * indicators are measured (complete 0: the homographies and the pencils
 * are measured when asked for, from t, the normalised linear tensor, and
 * sv, the singular values, kept here for that). */
typedef struct tfti_diag {
    int valid, complete;
    double value[8];
    double noise, spread[3];
    int collinear_view;
    double t[27], sv[27];
} tfti_diag;

/* s26 / s1 at or below which exact data leave the tensor undetermined
 * (a null space of dimension >= 2; degeneracy.c, and all the minimal core
 * tests: geom/minimal.c). */
#define TFTI_GAP_EXACT 1e-9

/* Stand-in distance (pixels) of a point a homography sends to infinity. */
#define TFTI_FAR 1e6

/* homography_fit.c: the streamed normal matrix of the fit u_b ~ H u_a in
 * normalised coordinates, kept in Kronecker form: pm[k] sums the point
 * weight k times u_a u_a^T, lm the line terms l_b l_b^T (x) q q^T (6
 * distinct entries of each symmetric 3 x 3). Zero it to start. */
typedef struct tfti_hfit {
    double pm[4][6];
    double lm[6][6];
} tfti_hfit;

void tfti_hfit_point(tfti_hfit *h, const double ua[3], const double ub[3]);
void tfti_hfit_line(tfti_hfit *h, const double qa[2][3], const double lb[3]);
/* The fit as a pixel homography Ninv_b Hn N_a. */
int tfti_hfit_solve(const tfti_hfit *h, const double Na[9],
                    const double Nbinv[9], double H[9]);
/* Symmetric squared transfer errors (pixels), H from view a to b and Hi
 * its inverse: a point (x_a -> x_b and back); a line, the endpoints ea of
 * view a against its line lb in view b and eb against la. */
double tfti_hfit_point_sq(const double H[9], const double Hi[9],
                          const double xa[2], const double xb[2]);
double tfti_hfit_line_sq(const double H[9], const double Hi[9],
                         const double ea[4], const double la[3],
                         const double eb[4], const double lb[3]);

/* degeneracy_errors.c. The unit normal of the total least-squares line
 * through the origin of the scatter S = (xx, xy, yy) and the squared
 * distance of u to it; the squared distance (pixels) of a segment's two
 * endpoints e to the best line through the homogeneous pixel point x; the
 * squared pixel distance of a transferred point u (normalised, Ninv back
 * to pixels) to xy, and of view 1's endpoints e to a transferred line
 * (normalised, N^T back to pixels). */
void tfti_tls_normal(const double S[3], double n[2]);
double tfti_tls_sq(const double n[2], const double u[3]);
double tfti_pencil_sq(const double x[3], const double e[4]);
double tfti_point_transfer_sq(const double Ninv[9], const double u[3],
                              const double xy[2]);
double tfti_line_transfer_sq(const double N[9], const double ln[3],
                             const double e[4]);
/* Approximate median of a stream of squares (quarter-octave bins). */
#define TFTI_HIST_BINS 512
typedef struct tfti_hist {
    double count[TFTI_HIST_BINS], n;
} tfti_hist;
void tfti_hist_add(tfti_hist *h, double sq);
double tfti_hist_median(const tfti_hist *h);
/* Squared Sampson distances (pixels^2) of a line's view-1 endpoints from
 * eq. (4)'s incidence q . l1 = 0, l1 = T(l2, l3), l_v through the
 * endpoints u[v][0], u[v][1] (normalised, third coordinate 1; scale[v]
 * normalised units per pixel): the first-order distance in the 12
 * endpoint coordinates, about the noise sigma whatever the transfer's
 * conditioning (the transfer error alone grows with it). */
void tfti_line_sampson_sq(const double t[27], const double u[3][2][3],
                          const double scale[3], double out[2]);
/* Squared Sampson distance (pixels^2) of (xa, xb) from x_b^T F x_a = 0. */
double tfti_sampson_sq(const double F[9], const double xa[2],
                       const double xb[2]);

/* degeneracy_measure.c: the indicators of d from the normalised frames f,
 * the normalised linear tensor t and the singular values sv: all of them
 * (full), or the singular values, collinearity and noise only. Its sums
 * are allocated through c: TFT_ERR_NOMEM, TFT_ERR_LAPACK. */
int tfti_diag_measure(const tfti_ctx *c, const tfti_input *in,
                      const tfti_frames *f, const double t[27],
                      const double sv[27], int full, tfti_diag *d);
/* Bytes tfti_diag_measure holds (one block, freed before it returns). */
void tfti_diag_measure_workspace(tfti_wsum *w);

/* degeneracy.c: measure into d, then TFT_OK if the tensor is determined,
 * or fail with the code of the cause (COLLINEAR, PLANAR,
 * COINCIDENT_CENTRES, CONCURRENT, else DEGENERATE) and a message naming
 * the indicator. */
int tfti_degeneracy_check(const tfti_ctx *c, const tfti_input *in,
                          const tfti_frames *f, const double t[27],
                          const double sv[27], tfti_diag *d);
/* The epipole or camera step failed with rc: fail with rc, or with the
 * cause the indicators d name (completed first) when rc is
 * TFT_ERR_DEGENERATE. */
int tfti_degeneracy_camera(const tfti_ctx *c, const tfti_input *in,
                           const tfti_frames *f, tfti_diag *d, int rc,
                           const char *what);

#endif
