/*
 * table.h - whitespace-separated numeric text tables (the VGG file formats).
 * A '*' entry (an unobserved feature in the nview-* tables) is read as NaN.
 */
#ifndef VGG_TABLE_H
#define VGG_TABLE_H

#include <stddef.h>

typedef struct vgg_table {
    double *v;   /* rows x cols, row-major */
    size_t rows;
    size_t cols; /* same on every non-blank line */
} vgg_table;

/* Status of vgg_table_read. */
enum { VGG_READ_OK = 0, VGG_READ_MISSING = 1, VGG_READ_BAD = 2 };

/* Read path into t (zeroed on failure). On VGG_READ_BAD, err (len bytes)
 * says where and why. */
int vgg_table_read(const char *path, vgg_table *t, char *err, size_t len);

void vgg_table_free(vgg_table *t);

/* Entry (r, c). */
double vgg_at(const vgg_table *t, size_t r, size_t c);

#endif
