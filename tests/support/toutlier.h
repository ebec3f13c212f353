/*
 * toutlier.h - wrong matches for the robust tests: a chosen fraction of a
 * scene's points and lines keep their view-1 feature but are matched to
 * random features in views 2 and 3 (uniform inside each view's image
 * area). A single wrong view is not always detectable: a 3D line lying
 * near an epipolar plane of the other two views is free to fit it.
 */
#ifndef TFT_TEST_TOUTLIER_H
#define TFT_TEST_TOUTLIER_H

#include "scene.h"

/* Corrupts round(frac * n) points and round(frac * m) lines (chosen at
 * random) of s in place; truth[i] (n + m, points first) is set to 1 for
 * the untouched correspondences. Every corrupted measurement lies at
 * least min_px away from its true position. */
void to_corrupt(tfs_scene *s, double frac, double min_px, unsigned long seed,
                unsigned char *truth);

#endif
