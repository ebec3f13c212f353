/*
 * tgeom.h - independent geometry for the tests (written apart from the
 * core so that a shared mistake cannot hide): projection, camera centres,
 * eq. (3), comparisons up to scale and sign.
 */
#ifndef TFT_TEST_TGEOM_H
#define TFT_TEST_TGEOM_H

#include <stddef.h>

void tg_cross(const double a[3], const double b[3], double c[3]);
double tg_dot(const double *a, const double *b, size_t n);
double tg_norm(const double *x, size_t n);
/* Unit norm, entry of largest magnitude positive (the library's rule). */
void tg_unit_sign(double *x, size_t n);
double tg_max_abs_diff(const double *a, const double *b, size_t n);
/* max |a - b| after scaling both to unit norm, over both signs of b. */
double tg_diff_projective(const double *a, const double *b, size_t n);

/* C (m x n) = A (m x k) B (k x n), row-major; C must not alias. */
void tg_matmul(const double *A, const double *B, int m, int k, int n,
               double *C);
double tg_det3(const double A[9]);
int tg_inv3(const double A[9], double Ainv[9]); /* 0 if singular */
/* Inverse of a 4 x 4 matrix by Gauss-Jordan; 0 if singular. */
int tg_inv4(const double A[16], double Ainv[16]);

/* x = P X (homogeneous) and its pixel coordinates. */
void tg_project_h(const double P[12], const double X[4], double x[3]);
void tg_project(const double P[12], const double X[4], double xy[2]);
/* Camera centre: the null vector of P by cofactors. */
void tg_camera_centre(const double P[12], double C[4]);
/* Image line through two pixels, unit norm. */
void tg_line_through(const double a[2], const double b[2], double l[3]);
/* Image of the 3D line through X1, X2 under P, unit norm. */
void tg_project_line(const double P[12], const double X1[4],
                     const double X2[4], double l[3]);
/* Perpendicular distance (pixels) from xy to l. */
double tg_point_line_dist(const double l[3], const double xy[2]);
double tg_dist2d(const double a[2], const double b[2]);

/* Eq. (3) for P1 = [I | 0]: T[9i+3j+k] = P2[j][i] P3[k][3] - P2[j][3] P3[k][i]. */
void tg_tensor_eq3(const double P2[12], const double P3[12], double T[27]);
/* The three cameras re-expressed (P_v H) so that P1 = [I | 0]. */
int tg_canonical(const double P[36], double Q[36]);
/* Similarity x' = S x: scale s, rotation theta, translation (tx, ty). */
void tg_similarity(double s, double theta, double tx, double ty,
                   double S[9]);
/* Pixel point xy mapped by the 3x3 homography H. */
void tg_map_point(const double H[9], const double xy[2], double out[2]);

/* The oracles of the free functions (eq. 3 for any P1 of rank 3 by
 * determinants, eq. 7, eq. 4, eq. 12), unit norm and the library's sign
 * where the library gives them so; 0 when undefined. */
int tg_tensor_of_cameras(const double P[36], double T[27]);
int tg_transfer_point(const double T[27], const double x1[2],
                      const double x2[2], double x3[2]);
void tg_transfer_line(const double T[27], const double l2[3],
                      const double l3[3], double l1[3]);
int tg_tensor_transform(const double T[27], const double H1[9],
                        const double H2[9], const double H3[9],
                        double Tout[27]);

#endif
