/*
 * tscene.c - scene and handle helpers; failures are test failures.
 */
#include <check.h>
#include <stdlib.h>
#include <string.h>
#include "tscene.h"
#include "tgeom.h"

void ts_scene(tfs_scene *s, size_t n, size_t m, unsigned long seed)
{
    ck_assert_int_eq(tfs_scene_random(s, n, m, seed), 0);
}

/* malloc'd copy of n doubles (NULL for n == 0). */
static double *dup_array(const double *a, size_t n)
{
    double *c;
    if (n == 0)
        return NULL;
    c = malloc(n * sizeof *c);
    ck_assert_ptr_nonnull(c);
    memcpy(c, a, n * sizeof *c);
    return c;
}

void ts_scene_copy(const tfs_scene *s, tfs_scene *out)
{
    *out = *s;
    out->X = dup_array(s->X, 4 * s->n_points);
    out->pts = dup_array(s->pts, 6 * s->n_points);
    out->L = dup_array(s->L, 8 * s->n_lines);
    out->segs = dup_array(s->segs, 12 * s->n_lines);
}

tft_problem *ts_problem(const tfs_scene *s)
{
    tft_problem *p = NULL;
    ck_assert_int_eq(tft_problem_create(&p), TFT_OK);
    if (s->n_points)
        ck_assert_int_eq(tft_add_points(p, s->pts, s->n_points), TFT_OK);
    if (s->n_lines)
        ck_assert_int_eq(tft_add_lines(p, s->segs, s->n_lines), TFT_OK);
    return p;
}

void ts_option(tft_problem *p, int key, double value)
{
    ck_assert_int_eq(tft_set_option(p, key, value), TFT_OK);
}

void ts_solve(tft_problem *p)
{
    int rc = tft_solve(p);
    ck_assert_msg(rc == TFT_OK, "tft_solve: %d (%s): %s", rc,
                  tft_strerror(rc), tft_errmsg(p));
}

void ts_true_tensor(const tfs_scene *s, double T[27])
{
    ck_assert(tg_tensor_of_cameras(s->P, T)); /* independent of the core */
}

void ts_true_line(const tfs_scene *s, size_t j, int v, double l[3])
{
    tg_project_line(s->P + 12 * v, s->L + 8 * j, s->L + 8 * j + 4, l);
}

int ts_add_line_points(tft_problem *p, const double *const pts[3],
                       const size_t n[3])
{
    double xy[3 * 2 * 256];
    size_t at = 0;
    for (int v = 0; v < 3; v++) {
        ck_assert_uint_le(n[v], 256);
        memcpy(xy + at, pts[v], 2 * n[v] * sizeof(double));
        at += 2 * n[v];
    }
    return tft_add_line_points(p, xy, n);
}
