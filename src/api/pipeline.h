/* pipeline.h - steps shared by tft_solve, tft_set_cameras and tft_refine. */
#ifndef TFT_API_PIPELINE_H
#define TFT_API_PIPELINE_H

#include "geom/reconstruct.h"

/* Normalisations of the three views (TFT_ERR_COINCIDENT). */
int tfti_make_frames(tft_problem *p, tfti_frames *f);
/* Cameras of the normalised frames -> views for reconstruction. */
void tfti_views_of(const tfti_frames *f, double Pn[3][12], tfti_views *vw);
/* Sections 4-5 in the normalised frames: linear tensor t, singular values
 * (p->res.sv), epipoles and cameras Pn[1], Pn[2] (solve.c). */
int tfti_estimate(tft_problem *p, const tfti_frames *f, int full,
                  double t[27], double Pn[3][12]);
int tfti_alloc_results(tft_problem *p);
/* Triangulate every point and line with the cameras fixed. */
int tfti_reconstruct(tft_problem *p, const tfti_frames *f,
                     const tfti_views *vw);
/* Pixel cameras, tensor, linear tensor (t may be NULL), epipoles, F. */
void tfti_pixel_results(tft_problem *p, const tfti_frames *f,
                        const double *t, const double Pn[3][12]);
/* All of the above plus residuals; marks p solved. */
int tfti_finish(tft_problem *p, const tfti_frames *f, const double *t,
                double Pn[3][12]);

/* frames_map.c: pixel frame -> normalised frames (unit results). */
void tfti_camera_to_normalised(const tfti_frames *f, int v, const double P[12],
                               double Pn[12]);
void tfti_point_to_normalised(const tfti_frames *f, const double X[4],
                              double Xn[4]);
int tfti_line_basis(const double L[8], double out[8]);

#endif
