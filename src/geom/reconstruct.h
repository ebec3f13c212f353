/* reconstruct.h - structure from fixed cameras, normalised frame. */
#ifndef TFT_GEOM_RECONSTRUCT_H
#define TFT_GEOM_RECONSTRUCT_H

#include "geom/system.h"

/* The three cameras in the normalised frames (P[0] = [I | 0]) and each
 * view's scale (normalised units per pixel). */
typedef struct tfti_views {
    double P[3][12];
    double px[3];     /* pixels per normalised unit (1 / N[v][0]) */
    double weight[3]; /* 1 / |P_v|, balances the views' DLT rows */
} tfti_views;

/* Linear triangulation of point i, then iters Gauss-Newton/LM steps on its
 * reprojection error in pixels. X: unit homogeneous 4-vector. */
int tfti_triangulate(const tfti_input *in, const tfti_frames *f,
                     const tfti_views *vw, size_t i, int iters, double X[4]);
/* Line i by least-squares intersection of its three back-projected planes:
 * an orthonormal pair of 4-vectors spanning it (normalised frame). */
int tfti_line3d(const tfti_input *in, const tfti_frames *f,
                const tfti_views *vw, size_t i, double X[8]);

/* The points of the line span(A, B) that project nearest the endpoints e
 * (x y x y, same frame, P1 = [I | 0]) in view 1, unit norm, last
 * coordinate >= 0: how tft_get_lines reports a line. Inside, lines are
 * kept as the pair they were found as: when the line is nearly a ray of
 * camera 1 these two points nearly coincide and would lose the line's
 * direction to rounding. */
void tfti_line_points_near(const double e[4], const double A[4],
                           const double B[4], double X[8]);

#endif
