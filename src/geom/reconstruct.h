/* reconstruct.h - structure from fixed cameras, normalised frame. */
#ifndef TFT_GEOM_RECONSTRUCT_H
#define TFT_GEOM_RECONSTRUCT_H

#include "geom/system.h"

/* The three cameras in the normalised frames (P[0] = [I | 0]) and each
 * view's scale (normalised units per pixel). */
typedef struct tfti_views {
    double P[3][12];
    double scale[3];
    double weight[3]; /* 1 / |P_v|, balances the views' DLT rows */
} tfti_views;

/* Linear triangulation of point i, then iters Gauss-Newton/LM steps on its
 * reprojection error in pixels. X: unit homogeneous 4-vector. */
int tfti_triangulate(const tfti_input *in, const tfti_frames *f,
                     const tfti_views *vw, size_t i, int iters, double X[4]);
/* Line i by least-squares intersection of its three back-projected planes;
 * two points on it nearest view 1's endpoints. */
int tfti_line3d(const tfti_input *in, const tfti_frames *f,
                const tfti_views *vw, size_t i, double X[8]);

/* The points of the line span(A, B) (normalised frame) that project
 * nearest line i's endpoints in view 1. */
void tfti_line_points_near(const tfti_input *in, const tfti_frames *f,
                           size_t i, const double A[4], const double B[4],
                           double X[8]);

#endif
