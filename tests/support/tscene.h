/*
 * tscene.h - glue between synthetic scenes and problem handles for tests.
 */
#ifndef TFT_TEST_TSCENE_H
#define TFT_TEST_TSCENE_H

#include "trifocal.h"
#include "scene.h"

/* Scene with n points and m lines; the test fails on allocation errors. */
void ts_scene(tfs_scene *s, size_t n, size_t m, unsigned long seed);
/* Deep copy of a scene (free it with tfs_scene_free). */
void ts_scene_copy(const tfs_scene *s, tfs_scene *out);
/* A new handle holding all of the scene's points and lines. */
tft_problem *ts_problem(const tfs_scene *s);
/* Set an integer option, asserting success. */
void ts_option(tft_problem *p, int key, double value);
/* tft_solve, asserting TFT_OK (the message names the handle's error). */
void ts_solve(tft_problem *p);
/* Tensor of the scene's true cameras (tft_tensor_from_cameras). */
void ts_true_tensor(const tfs_scene *s, double T[27]);
/* tft_add_line_points from three separate point sets (at most 256 points
 * per view): the views' points are laid end to end as the API takes
 * them. */
int ts_add_line_points(tft_problem *p, const double *const pts[3],
                       const size_t n[3]);
/* Image in view v (0-based) of 3D line j by the true camera. */
void ts_true_line(const tfs_scene *s, size_t j, int v, double l[3]);

#endif
