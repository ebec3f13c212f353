/*
 * trefine.h - helpers for the refinement tests: solve + refine a scene,
 * read refine info, and the sum of squared pixel residuals recomputed
 * independently (tgeom) from the returned cameras and structure.
 */
#ifndef TFT_TEST_TREFINE_H
#define TFT_TEST_TREFINE_H

#include "trifocal.h"
#include "scene.h"

/* tft_refine, asserting TFT_OK. */
void tr_refine(tft_problem *p);
/* One figure of the last refinement (a cost from tft_get_refine_info, a
 * count from tft_get_refine_count), asserting TFT_OK. */
double tr_info(const tft_problem *p, int key);
/* 3n points_rms^2 + 6m lines_rms^2 of the residual kind. */
double tr_rms_cost(const tft_problem *p, int kind);
/* Sum over views of squared point distances and squared perpendicular
 * endpoint distances (pixels^2), measured (s->pts, s->segs) against the
 * projections of tft_get_cameras / _points_h / _lines_h. */
double tr_pixel_cost(const tft_problem *p, const tfs_scene *s);
/* Residual count N (6 per point and line) minus parameters d (3 per point,
 * 4 per line, 18 for the cameras). */
double tr_dof(size_t n, size_t m);
/* |a - b| / max(|a|, |b|, tiny). */
double tr_rel(double a, double b);

#endif
