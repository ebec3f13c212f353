/*
 * dataset.c - load a VGG set and check that its files agree with each
 * other (table shapes, match indices in range).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "dataset.h"

/* Read dir/name/prefix+file into t and check its shape (cols == 0: any
 * count >= min_cols). */
static int read_file(const char *dir, const vgg_set *s, const char *file,
                     vgg_table *t, size_t min_cols, size_t cols, char *err,
                     size_t len)
{
    char path[4096];
    int rc;
    snprintf(path, sizeof path, "%s/%s/%s%s", dir, s->info->folder,
             s->info->prefix, file);
    if ((rc = vgg_table_read(path, t, err, len)) != VGG_READ_OK)
        return rc;
    if (t->cols < min_cols || (cols && t->cols != cols)) {
        snprintf(err, len, "%s: %zu columns, expected %zu", path, t->cols,
                 cols ? cols : min_cols);
        return VGG_READ_BAD;
    }
    return VGG_READ_OK;
}

/* Load the camera, corners and lines of view v (file id s->first_id + v). */
static int read_view(const char *dir, vgg_set *s, int v, char *err,
                     size_t len)
{
    char file[64];
    vgg_table P;
    int id = s->first_id + v, rc;
    snprintf(file, sizeof file, "%03d.P", id);
    if ((rc = read_file(dir, s, file, &P, 4, 4, err, len)) != VGG_READ_OK)
        return rc;
    if (P.rows != 3) {
        vgg_table_free(&P);
        snprintf(err, len, "%s/%s: camera %03d is not 3x4", dir,
                 s->info->name, id);
        return VGG_READ_BAD;
    }
    memcpy(s->P[v], P.v, sizeof s->P[v]);
    vgg_table_free(&P);
    snprintf(file, sizeof file, "%03d.corners", id);
    if ((rc = read_file(dir, s, file, &s->corners[v], 2, 0, err, len)))
        return VGG_READ_BAD;
    snprintf(file, sizeof file, "%03d.lines", id);
    if ((rc = read_file(dir, s, file, &s->lines[v], 4, 0, err, len)))
        return VGG_READ_BAD;
    return VGG_READ_OK;
}

/* Views: ids from 000 (or 001) up to the first missing camera file. */
static int read_views(const char *dir, vgg_set *s, char *err, size_t len)
{
    int rc = VGG_READ_MISSING;
    for (s->first_id = 0; s->first_id < 2 && rc == VGG_READ_MISSING;
         s->first_id++)
        rc = read_view(dir, s, 0, err, len);
    s->first_id--;
    if (rc == VGG_READ_MISSING)
        snprintf(err, len, "not found (no %s/%s/%s000.P or 001.P)", dir,
                 s->info->folder, s->info->prefix);
    if (rc != VGG_READ_OK)
        return rc;
    for (s->nviews = 1; s->nviews < VGG_MAX_VIEWS; s->nviews++) {
        rc = read_view(dir, s, s->nviews, err, len);
        if (rc == VGG_READ_MISSING)
            break;
        if (rc != VGG_READ_OK)
            return VGG_READ_BAD;
    }
    if (s->nviews < 3) {
        snprintf(err, len, "%s/%s: fewer than 3 views", dir, s->info->name);
        return VGG_READ_BAD;
    }
    return VGG_READ_OK;
}

/* Every entry of an nview table is '*' or a row index of its view's file. */
static int check_nview(const vgg_set *s, const vgg_table *nv,
                       const vgg_table *feat, const vgg_table *per_view,
                       const char *what, char *err, size_t len)
{
    if (nv->rows != feat->rows || nv->cols != (size_t)s->nviews) {
        snprintf(err, len, "%s: nview-%s is %zux%zu, expected %zux%d",
                 s->info->name, what, nv->rows, nv->cols, feat->rows,
                 s->nviews);
        return VGG_READ_BAD;
    }
    for (size_t r = 0; r < nv->rows; r++)
        for (int v = 0; v < s->nviews; v++) {
            double x = vgg_at(nv, r, (size_t)v);
            if (isnan(x))
                continue;
            if (x < 0 || x != floor(x) || x >= (double)per_view[v].rows) {
                snprintf(err, len, "%s: nview-%s row %zu view %d: bad index"
                         " %g", s->info->name, what, r, v, x);
                return VGG_READ_BAD;
            }
        }
    return VGG_READ_OK;
}

/* The 3D structure and the match tables. */
static int read_structure(const char *dir, vgg_set *s, char *err, size_t len)
{
    if (read_file(dir, s, "p3d", &s->p3d, 3, 3, err, len) ||
        read_file(dir, s, "l3d", &s->l3d, 6, 6, err, len) ||
        read_file(dir, s, "nview-corners", &s->nvc, 1, 0, err, len) ||
        read_file(dir, s, "nview-lines", &s->nvl, 1, 0, err, len))
        return VGG_READ_BAD;
    if (check_nview(s, &s->nvc, &s->p3d, s->corners, "corners", err, len) ||
        check_nview(s, &s->nvl, &s->l3d, s->lines, "lines", err, len))
        return VGG_READ_BAD;
    return VGG_READ_OK;
}

int vgg_set_load(const char *dir, const vgg_set_info *info, vgg_set *s,
                 char *err, size_t len)
{
    int rc;
    memset(s, 0, sizeof *s);
    s->info = info;
    rc = read_views(dir, s, err, len);
    if (rc == VGG_READ_OK)
        rc = read_structure(dir, s, err, len);
    if (rc != VGG_READ_OK) {
        vgg_set_free(s);
        s->info = info;
    }
    return rc;
}

void vgg_set_free(vgg_set *s)
{
    for (int v = 0; v < VGG_MAX_VIEWS; v++) {
        vgg_table_free(&s->corners[v]);
        vgg_table_free(&s->lines[v]);
    }
    vgg_table_free(&s->p3d);
    vgg_table_free(&s->l3d);
    vgg_table_free(&s->nvc);
    vgg_table_free(&s->nvl);
    memset(s, 0, sizeof *s);
}

long vgg_match(const vgg_table *nview, size_t row, int v)
{
    double x = vgg_at(nview, row, (size_t)v);
    return isnan(x) ? -1 : (long)x;
}
