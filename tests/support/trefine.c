/*
 * trefine.c - refinement helpers; failures are test failures.
 */
#include <check.h>
#include <math.h>
#include <stdlib.h>
#include "tgeom.h"
#include "trefine.h"

void tr_refine(tft_problem *p)
{
    int rc = tft_refine(p);
    ck_assert_msg(rc == TFT_OK, "tft_refine: %d (%s): %s", rc,
                  tft_strerror(rc), tft_errmsg(p));
}

double tr_info(const tft_problem *p, int key)
{
    double v = -1;
    int n = -1;
    if (key == TFT_INFO_INITIAL_COST || key == TFT_INFO_FINAL_COST) {
        ck_assert_int_eq(tft_get_refine_info(p, key, &v), TFT_OK);
        return v;
    }
    ck_assert_int_eq(tft_get_refine_count(p, key, &n), TFT_OK);
    return n;
}

double tr_rms_cost(const tft_problem *p, int kind)
{
    double pr, lr;
    size_t n, m;
    ck_assert_int_eq(tft_get_residuals(p, kind, &pr, &lr), TFT_OK);
    ck_assert_int_eq(tft_point_count(p, &n), TFT_OK);
    ck_assert_int_eq(tft_line_count(p, &m), TFT_OK);
    return 3.0 * (double)n * pr * pr + 6.0 * (double)m * lr * lr;
}

static double points_cost(const double P[36], const double *X,
                          const double *pts, size_t n)
{
    double sum = 0, xy[2];
    size_t i;
    int v;
    for (i = 0; i < n; i++)
        for (v = 0; v < 3; v++) {
            double d;
            tg_project(P + 12 * v, X + 4 * i, xy);
            d = tg_dist2d(xy, pts + 6 * i + 2 * v);
            sum += d * d;
        }
    return sum;
}

static double lines_cost(const double P[36], const double *L,
                         const double *segs, size_t m)
{
    double sum = 0, l[3];
    size_t j;
    int v, e;
    for (j = 0; j < m; j++)
        for (v = 0; v < 3; v++) {
            tg_project_line(P + 12 * v, L + 8 * j, L + 8 * j + 4, l);
            for (e = 0; e < 2; e++) {
                const double *xy = segs + 12 * j + 4 * v + 2 * e;
                double d = tg_point_line_dist(l, xy);
                sum += d * d;
            }
        }
    return sum;
}

double tr_pixel_cost(const tft_problem *p, const tfs_scene *s)
{
    double P[36], *X = malloc((4 * s->n_points + 1) * sizeof *X);
    double *L = malloc((8 * s->n_lines + 1) * sizeof *L), cost;
    ck_assert_ptr_nonnull(X);
    ck_assert_ptr_nonnull(L);
    ck_assert_int_eq(tft_get_cameras(p, P), TFT_OK);
    if (s->n_points)
        ck_assert_int_eq(tft_get_points_h(p, X), TFT_OK);
    if (s->n_lines)
        ck_assert_int_eq(tft_get_lines_h(p, L), TFT_OK);
    cost = points_cost(P, X, s->pts, s->n_points) +
           lines_cost(P, L, s->segs, s->n_lines);
    free(X);
    free(L);
    return cost;
}

double tr_dof(size_t n, size_t m)
{
    return 6.0 * (double)(n + m) - 3.0 * (double)n - 4.0 * (double)m - 18.0;
}

double tr_rel(double a, double b)
{
    double big = fmax(fmax(fabs(a), fabs(b)), 1e-300);
    return fabs(a - b) / big;
}
