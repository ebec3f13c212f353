/*
 * tcov.h - helpers of the covariance tests (check_covariance*.c): a scene
 * whose epipole e21 lies near the image, the Section 4 normalisations of a
 * scene's true images and the tensor (with its covariance) moved there by
 * eq. 12, a symmetric eigen-decomposition, and covariance getters that
 * assert success.
 */
#ifndef TFT_TEST_TCOV_H
#define TFT_TEST_TCOV_H

#include "trifocal.h"
#include "scene.h"

/* tfs_scene_random's points and segments (n, m, seed), their box
 * stretched to depths 3 .. 7, seen instead by cameras 1 and 2 looking
 * ahead, camera 2 moved 1 unit forwards (and 0.5 right), so that e21 is
 * at about (717, 383) px, near the 600 x 600 image; camera 3 to the left,
 * looking at the box. Each view sees the whole 3D segment. */
void tc_forward_scene(tfs_scene *s, size_t n, size_t m, unsigned long seed);
/* tfs_scene_random's structure seen by cameras K [I | -c_v] of the given
 * centres. */
void tc_rig_scene(tfs_scene *s, size_t n, size_t m, unsigned long seed,
                  const double centres[3][3]);
/* s->pts and s->segs: the exact images of s->X, s->L by s->P. */
void tc_reproject(tfs_scene *s);

/* Section 4's normalisation of each view of the scene's true images:
 * centroid of the points and segment endpoints to the origin, mean
 * distance sqrt(2). N[v] row-major, x_n = N[v] x. */
void tc_normalisations(const tfs_scene *s, double N[3][9]);

/* L (27 x 27): eq. 12 as a linear map, the tensor in the frames N,
 * T'_a^{st} = (N1^-1)^i_a N2^s_j N3^t_k T_i^{jk}, before any scaling. */
void tc_frames_map(const double N[3][9], double L[27 * 27]);
/* The tensor T (pixel frame) moved by L, unit norm, its sign that of
 * dot(., ref) >= 0 when ref is not NULL; and C (27 x 27, may be NULL)
 * mapped to Cn by the derivative of that (exact: L is linear). */
void tc_tensor_in_frames(const double L[27 * 27], const double T[27],
                         const double *ref, const double *C, double Tn[27],
                         double *Cn);

/* Eigenvalues w (ascending) and eigenvectors (columns of V, row-major
 * n x n) of the symmetric A (n x n, not changed). */
void tc_sym_eigen(int n, const double *A, double *w, double *V);

/* tft_get_covariance, asserting TFT_OK. */
void tc_cov(tft_problem *p, int kind, size_t index, double *out);

/* 3D test points away from the data: midpoints of point i and point
 * i + n / 2 (i < k) of the scene's true points. X: k x 4. */
void tc_test_points(const tfs_scene *s, size_t k, double *X);

#endif
