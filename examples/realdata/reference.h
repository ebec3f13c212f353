/*
 * reference.h - residuals of given cameras and structure on a triple's
 * measurements, computed here independently of the library, in the
 * paper's Section 7 terms (the terms libtrifocal's refinement minimises).
 */
#ifndef VGG_REFERENCE_H
#define VGG_REFERENCE_H

#include "triple.h"

typedef struct vgg_fit {
    double points_rms; /* RMS over (point, view) of the 2D distance, px */
    double lines_rms;  /* RMS over (line, view, endpoint) of the
                        * perpendicular distance to the projected line, px */
    double cost;       /* sum of all those squares, px^2 */
} vgg_fit;

/* Sums of squares of view k (0..2): points and line endpoints. */
void vgg_view_sums(const vgg_triple *t, const double P[12], int k,
                   double *points_ss, double *lines_ss);

/* The reference cameras t->P with the reference structure t->X, t->L. */
void vgg_reference_fit(const vgg_triple *t, vgg_fit *f);

/* Fill f->cost from the two RMS values (n points, m lines). */
void vgg_fit_cost(vgg_fit *f, size_t n, size_t m);

#endif
