/*
 * tdegenerate.h - generated scenes in which the tensor or the cameras are
 * not determined (and near misses that are): planar structure, coincident
 * camera centres, concurrent lines, collinear images, duplicates. Each
 * starts from tfs_scene_random (its cameras and its random points and
 * segments), replaces part of the structure and re-projects everything, so
 * the result is an ordinary tfs_scene (tfs_scene_free, tfs_scene_add_noise
 * apply). Views are 0-based. Every function returns 0, or -1 when out of
 * memory.
 */
#ifndef TFT_TEST_TDEGENERATE_H
#define TFT_TEST_TDEGENERATE_H

#include "scene.h"

/* n points and m_in segments on one 3D plane (tilted, through the scene
 * centre), plus m_off random segments off it. */
int td_planar(tfs_scene *s, size_t n, size_t m_in, size_t m_off,
              unsigned long seed);
/* Random points and segments; camera b gets the centre of camera a (its
 * orientation is a's turned by a few degrees). */
int td_coincident(tfs_scene *s, int a, int b, size_t n, size_t m,
                  unsigned long seed);
/* m segments on lines through one 3D point, plus n random points. */
int td_concurrent(tfs_scene *s, size_t n, size_t m, unsigned long seed);
/* n points and m segments, all on one 3D line. */
int td_on_line(tfs_scene *s, size_t n, size_t m, unsigned long seed);
/* n points and m_in segments on a plane through camera v's centre (so
 * they image onto one line in view v), plus m_off random segments. */
int td_image_line(tfs_scene *s, int v, size_t n, size_t m_in, size_t m_off,
                  unsigned long seed);
/* n points of which only the first n_distinct differ (the rest repeat
 * them in turn), likewise m segments with m_distinct distinct. */
int td_duplicates(tfs_scene *s, size_t n, size_t n_distinct, size_t m,
                  size_t m_distinct, unsigned long seed);

#endif
