/*
 * geom.h - the correspondences as the geometry sees them, the image
 * normalisations, and the small geometric operations shared by the
 * tensor solve, the cameras, the structure, the degeneracy tests and the
 * LM (tensor utilities, transfer, epipoles, fundamental matrices, local
 * coordinates, residuals, the normalised <-> pixel maps).
 */
#ifndef TFT_GEOM_H
#define TFT_GEOM_H

#include "linalg/linalg.h"

/* One line correspondence. Every view holds two weighted homogeneous
 * points q[v][0], q[v][1] (pixels) such that the sum of squared distances
 * of the measured points to a line l with l1^2 + l2^2 = 1 is
 * xi0[v] + (q[v][0].l)^2 + (q[v][1].l)^2 (Appendix C). A segment has
 * q = (xa, ya, 1), (xb, yb, 1), xi0 = 0 and count = 2. */
typedef struct tfti_line {
    double q[3][2][3];
    double xi0[3];
    double count[3];   /* measured points in each view */
    double ends[3][4]; /* endpoints (xa ya xb yb) per view */
} tfti_line;

/* The correspondences of one solve: n points (n x 6 pixels, x1 y1 x2 y2
 * x3 y3) and m lines. */
typedef struct tfti_input {
    const double *pts;
    size_t n;
    const tfti_line *lines;
    size_t m;
} tfti_input;

/* Normalisations N_v (pixels -> normalised) and their inverses. */
typedef struct tfti_frames {
    double N[3][9], Ninv[3][9];
} tfti_frames;

/* ---- normalize.c: Section 6 step 1 ----
 * Isotropic normalisation of view v. TFT_ERR_COINCIDENT when every feature
 * of the view is at one place (collinear images are judged after the
 * solve, degeneracy.c). */
int tfti_normalization(const tfti_input *in, int v, double N[9]);
/* The exact inverse of a normalisation [k 0 -k cx; 0 k -k cy; 0 0 1]. */
void tfti_normalization_inverse(const double N[9], double Ninv[9]);
/* Normalised view-v coordinates of point i / the two points of line i
 * and the unit line through them. The point's is inline: it runs several
 * times per point in every pass over the data. */
static inline void tfti_norm_point(const tfti_input *in,
                                   const tfti_frames *f, size_t i, int v,
                                   double u[3])
{
    const double *N = f->N[v], *x = in->pts + 6 * i + 2 * v;
    u[0] = N[0] * x[0] + N[2];
    u[1] = N[4] * x[1] + N[5];
    u[2] = 1.0;
}
void tfti_norm_line(const tfti_input *in, const tfti_frames *f, size_t i,
                    int v, double q[2][3], double l[3]);

/* ---- equations.c: rows (27 wide, row-major), normalised coordinates ---- */
void tfti_point_rows9(const double u1[3], const double u2[3],
                      const double u3[3], double rows[9 * 27]);
void tfti_point_rows4(const double u1[3], const double u2[3],
                      const double u3[3], double rows[4 * 27]);
void tfti_point_rows9_compact(const double u1[3], const double u2[3],
                              const double u3[3], double rows[4 * 27]);
void tfti_line_rows(const double q1[2][3], const double l2[3],
                    const double l3[3], const double w[2],
                    double rows[2 * 27]);

/* ---- tensor utilities (tensor_ops.c, transfer.c, epipoles.c,
 * fundamental.c) ---- */
void tfti_tensor_of_cameras_I(const double P2[12], const double P3[12],
                              double T[27]); /* eq. 3, P1 = [I|0] */
void tfti_tensor_change(const double T[27], const double H1inv[9],
                        const double H2[9], const double H3[9],
                        double out[27]); /* eq. 12, no normalising */
int tfti_epipoles(const double T[27], double e21[3], double e31[3]);
void tfti_fundamental(const double T[27], const double e21[3],
                      const double e31[3], double F21[9], double F31[9]);
/* Eq. (4) without normalising: l1_i = l2_j l3_k T_i^{jk}. */
void tfti_transfer_line_raw(const double T[27], const double l2[3],
                            const double l3[3], double l1[3]);
/* Eq. (7), homogeneous in and out (not normalised). */
void tfti_transfer_point_raw(const double T[27], const double u1[3],
                             const double u2[3], double u3[3]);

/* ---- line_points.c: Appendix C reduction of a point set (n x 2) ---- */
int tfti_line_view_from_points(const double *xy, size_t n, double q[2][3],
                               double *xi0, double ends[4]);

/* ---- tangent.c: local coordinates ----
 * B (4 x 3, row-major): orthonormal complement of the unit 4-vector X;
 * N (two 4-vectors): orthonormal complement of the orthonormal pair L. */
void tfti_point_tangent(const double X[4], double B[12]);
void tfti_line_complement(const double L[8], double N[8]);

/* ---- residuals.c: the paper's residuals (Section 7), pixel frame ---- */
double tfti_point_sq(const double P[36], const double xy[6],
                     const double X[4]);
double tfti_line_sq(const double P[36], const tfti_line *ln,
                    const double X[8]);
void tfti_residuals(const tfti_input *in, const double P[36],
                    const double *X, const double *L, double *point_res,
                    double *line_res, double *points_rms, double *lines_rms);

/* ---- denormalize.c / frames_map.c: Section 6 step 6 and its inverse ----
 * P_v = N_v^-1 P^_v G, X = G^-1 X^ with G = diag(N_1, 1); the inverse
 * maps give unit results. */
void tfti_denormalize_camera(const tfti_frames *f, int v, const double Pn[12],
                             double P[12]);
void tfti_denormalize_point(const tfti_frames *f, const double Xn[4],
                            double X[4]);
void tfti_camera_to_normalised(const tfti_frames *f, int v, const double P[12],
                               double Pn[12]);
void tfti_point_to_normalised(const tfti_frames *f, const double X[4],
                              double Xn[4]);
/* Two points of a line -> an orthonormal basis of their span; 0 if they
 * do not span a line. */
int tfti_line_basis(const double L[8], double out[8]);

#endif
