/*
 * scene.h - seeded synthetic three-view scenes (not part of the library ABI).
 *
 * Used by the tests, the benchmarks and the CLI demo. Cameras resemble a
 * 35 mm camera with a 50 mm lens (f = 50/36 * 600 px), images about
 * 600 x 600 px, the scene about 5 units in front of the cameras.
 */
#ifndef TFT_SYNTH_SCENE_H
#define TFT_SYNTH_SCENE_H

#include <stddef.h>
#include <stdint.h>

/* xoshiro256** generator; deterministic for a seed on every platform. */
typedef struct tfs_rng { uint64_t s[4]; } tfs_rng;
void tfs_rng_seed(tfs_rng *r, uint64_t seed);
uint64_t tfs_rng_next(tfs_rng *r);
double tfs_rng_uniform(tfs_rng *r);          /* [0, 1) */
double tfs_rng_range(tfs_rng *r, double lo, double hi);
double tfs_rng_normal(tfs_rng *r);           /* N(0, 1) */

typedef struct tfs_scene {
    size_t n_points, n_lines;
    double P[36];   /* true cameras (3 x 12, pixels, general form) */
    double *X;      /* n x 4 true 3D points, homogeneous (w = 1) */
    double *L;      /* m x 8 true 3D segments: two homogeneous points each */
    double *pts;    /* n x 6 image points (x1 y1 x2 y2 x3 y3) */
    double *segs;   /* m x 12 image segments; each view sees its own
                       sub-segment of the 3D segment */
} tfs_scene;

/* Random points in a box and random 3D segments; returns 0, -1 on OOM. */
int tfs_scene_random(tfs_scene *s, size_t n_points, size_t n_lines,
                     uint64_t seed);
/* Two synthetic houses: corners as points, edges as lines. */
int tfs_scene_house(tfs_scene *s, uint64_t seed);
/* Add N(0, sigma^2) noise to every image coordinate (points and segment
 * endpoints), in place. */
void tfs_scene_add_noise(tfs_scene *s, double sigma, uint64_t seed);
/* Free the arrays; the struct may be reused. */
void tfs_scene_free(tfs_scene *s);

#endif
