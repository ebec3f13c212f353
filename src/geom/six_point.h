/*
 * six_point.h - minimal solver for six points in three views (Quan 1995;
 * Hartley & Zisserman, 2nd ed., Section 20.2.4; Schaffalitzky,
 * Zisserman, Hartley & Torr 2000).
 *
 * Four of the points are the projective basis: in view v a homography H_v
 * sends their images to e1, e2, e3, (1,1,1); in space they are E1..E4 and
 * the fifth point is X5 = (1,1,1,1). Every camera is then
 * P_v = [[a,0,0,d],[0,b,0,d],[0,0,c,d]], and P_v X = M(X) c_v with
 * c_v = (a,b,c,d) and M(X) = [[X,0,0,W],[0,Y,0,W],[0,0,Z,W]]
 * (Carlsson-Weinshall duality): the three cameras c_v are "points" seen by
 * the two "cameras" M(X5), M(X6), whose "fundamental matrix" F has a zero
 * diagonal and entries summing to zero (the basis points E1..E4 project to
 * e1, e2, e3, (1,1,1) in both dual images).
 */
#ifndef TFT_GEOM_SIX_POINT_H
#define TFT_GEOM_SIX_POINT_H

#include "geom/geom.h"

/* Up to 3 solutions from 6 point correspondences xy[6][6] =
 * {x1,y1,x2,y2,x3,y3} (pixels). For each solution s < *count: cameras
 * P2 = P[s][0..11], P3 = P[s][12..23] (row-major 3x4, pixel frame,
 * P1 = [I|0], unit norm each) and the tensor T[s] (27, T[9i+3j+k], unit
 * norm, the tensor of [I|0], P2, P3 by tfti_tensor_of_cameras_I). Returns
 * TFT_OK with *count >= 1, TFT_ERR_NONFINITE for NaN/Inf input,
 * TFT_ERR_DEGENERATE when the sample is degenerate (three of the basis
 * points collinear or coincident in an image, coplanar 3D configuration,
 * no real solution, a solution with a camera at the basis...),
 * TFT_ERR_INVALID_ARGUMENT for a NULL pointer. No allocation, no I/O.
 * The basis is chosen among the 15 four-subsets: the one whose image
 * triangles are best conditioned, then, when its reconstruction shows that
 * the frame squeezes the scene (a nearly coplanar basis in space), the one
 * that reconstruction predicts best. So DEGENERATE means: every subset has
 * three points collinear or coincident in an image (sine 1e-9), or the
 * equations leave more than a pencil of dual F (all six points coplanar in
 * space, a point given twice), or every root was rejected (a camera
 * centre at one of the six points). Three collinear image points alone
 * are not degenerate: another basis solves them. */
int tfti_six_point(const double xy[36], double P[3][24], double T[3][27],
                   int *count);
/* The same without the frame test: the first basis by image score that
 * gives a solution is kept even when its frame squeezes the scene (on the
 * tests' 4000 exact scenes the truth to 1e-9 in 3996 of them, to 1e-6 in
 * all). A quarter cheaper: for RANSAC hypotheses, which the local
 * optimisation refines. */
int tfti_six_point_quick(const double xy[36], double P[3][24],
                         double T[3][27], int *count);

/* ---- the dual problem, basis frame (six_point_dual.c) ----
 * A zero-diagonal F is held as f[6] = (F01, F02, F10, F12, F20, F21).
 * u + 3v, w + 3v: unit images of X5 and X6 in view v after H_v (flat
 * arrays: a const 2-D array parameter is not portable C99). */

/* Orthonormal basis F1, F2 of the F satisfying w_v^T F u_v = 0 (v = 0..2)
 * with entries summing to zero; TFT_ERR_DEGENERATE when the equations
 * leave more than a pencil (coplanar points, coincident points). */
int tfti_six_family(const double u[9], const double w[9],
                    double F1[6], double F2[6]);
/* X6 (homogeneous) whose dual F is f (rank 2); TFT_ERR_DEGENERATE when f
 * does not determine it. */
int tfti_six_point6(const double f[6], double X6[4]);
/* Cameras c + 4v = (a,b,c,d) seeing X5, X6 at u + 3v, w + 3v; DEGENERATE
 * when a camera centre lies at one of the six points. */
int tfti_six_cameras(const double X6[4], const double u[9],
                     const double w[9], double c[12]);

/* ---- conditioning of a basis frame (six_point_frame.c) ---- */
/* Centres C + 4v (homogeneous) of the cameras c + 4v. */
void tfti_six_centres(const double c[12], double C[12]);
/* Spread of the frame: the smallest sine between two of the 4-vectors
 * E1..E4, X5 = (1,1,1,1), X6 and the centres C0..C2 (0 when one
 * vanishes). Small when the frame squeezes the scene. */
double tfti_six_spread(const double X6[4], const double C[12]);
/* The spread that basis nb (others ne, X5 = point ne[0]) would have, from
 * the six points Y + 4i (by input index) and centres C of another frame;
 * 0 when nb is singular there. */
double tfti_six_spread_in(const double Y[24], const double C[12],
                          const int nb[4], const int ne[2]);

/* ---- det(cos t F1 + sin t F2) = 0 (six_point_cubic.c) ----
 * The real roots t (angles; t and t + pi give the same F), polished: 1 or
 * 3 of them (0 when the determinant vanishes on the whole pencil). */
int tfti_six_roots(const double F1[6], const double F2[6], double t[3]);

#endif
