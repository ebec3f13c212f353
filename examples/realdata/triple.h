/*
 * triple.h - the measurements of three views of a set that are matched in
 * all three (points and lines), in libtrifocal's layout, with the reference
 * cameras and the reference 3D structure of the same features.
 */
#ifndef VGG_TRIPLE_H
#define VGG_TRIPLE_H

#include <stddef.h>
#include "dataset.h"

typedef struct vgg_triple {
    int view[3];   /* view indices into the set */
    size_t n, m;   /* points and lines seen in all three views */
    double *xy;    /* n x 6: x1 y1 x2 y2 x3 y3 */
    double *seg;   /* m x 12: the segment (xa ya xb yb) in each view */
    double *X;     /* n x 4: reference 3D points, homogeneous */
    double *L;     /* m x 8: reference 3D segment end points, homogeneous */
    double P[36];  /* reference cameras of the three views */
} vgg_triple;

/* Gather views v0, v0 + 1, v0 + 2 of s. Returns 0, or -1 out of memory. */
int vgg_triple_build(const vgg_set *s, int v0, vgg_triple *t);

void vgg_triple_free(vgg_triple *t);

#endif
