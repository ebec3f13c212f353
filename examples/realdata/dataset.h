/*
 * dataset.h - one Oxford VGG multi-view set: reference cameras (*.P),
 * measured corners and line segments per view, reference 3D points (p3d)
 * and 3D segments (l3d), and the n-view match tables.
 */
#ifndef VGG_DATASET_H
#define VGG_DATASET_H

#include "table.h"

#define VGG_MAX_VIEWS 16

/* Where a set lives: its folder below the data folder ("." for the data
 * folder itself), the name reports use, and the file prefix ("house.",
 * "bt.", ""), all taken from the files found (discover.c). */
#define VGG_MAX_SETS 64
typedef struct vgg_set_info {
    char folder[256];
    char name[256];
    char prefix[64];
} vgg_set_info;

typedef struct vgg_set {
    const vgg_set_info *info;
    int nviews;
    int first_id;                     /* file id of view 0 (000 or 001) */
    double P[VGG_MAX_VIEWS][12];      /* row-major 3x4 */
    vgg_table corners[VGG_MAX_VIEWS]; /* x y */
    vgg_table lines[VGG_MAX_VIEWS];   /* x0 y0 x1 y1 [more, ignored] */
    vgg_table p3d, l3d;               /* X Y Z / X0 Y0 Z0 X1 Y1 Z1 */
    vgg_table nvc, nvl;               /* 0-based row per view, NaN = '*' */
} vgg_set;

/* Every set in VGG format in dir: dir itself, or each folder below it,
 * that holds PREFIX + NNN.P and PREFIX + NNN.corners files. Sorted by
 * name; returns how many (at most max), or -1 if dir cannot be read. */
int vgg_find_sets(const char *dir, vgg_set_info *out, int max);

/* Load set `info` from dir/info->folder. Returns a VGG_READ_* status (MISSING
 * when the set's first camera file is absent); err explains failures. */
int vgg_set_load(const char *dir, const vgg_set_info *info, vgg_set *s,
                 char *err, size_t len);

void vgg_set_free(vgg_set *s);

/* Row index of feature `row` of an nview table in view v, or -1 if '*'. */
long vgg_match(const vgg_table *nview, size_t row, int v);

#endif
