/*
 * toutlier.c - random wrong matches (see toutlier.h).
 */
#include <math.h>
#include <string.h>
#include "toutlier.h"

/* Bounding box of view v's measurements: x0 y0 x1 y1. */
static void box(const tfs_scene *s, int v, double b[4])
{
    b[0] = b[1] = HUGE_VAL;
    b[2] = b[3] = -HUGE_VAL;
    for (size_t i = 0; i < s->n_points + 2 * s->n_lines; i++) {
        const double *q = i < s->n_points
            ? s->pts + 6 * i + 2 * v
            : s->segs + 12 * ((i - s->n_points) / 2) + 4 * v +
                  2 * ((i - s->n_points) % 2);
        b[0] = fmin(b[0], q[0]);
        b[1] = fmin(b[1], q[1]);
        b[2] = fmax(b[2], q[0]);
        b[3] = fmax(b[3], q[1]);
    }
}

static void random_xy(tfs_rng *g, const double b[4], double xy[2])
{
    xy[0] = tfs_rng_range(g, b[0], b[2]);
    xy[1] = tfs_rng_range(g, b[1], b[3]);
}

/* Indices 0..n-1 shuffled (Fisher-Yates), first k marked in bad. */
static void choose(tfs_rng *g, size_t n, size_t k, unsigned char *bad)
{
    memset(bad, 0, n);
    for (size_t c = 0; c < k; c++) {
        size_t i;
        do
            i = (size_t)(tfs_rng_uniform(g) * (double)n);
        while (i >= n || bad[i]);
        bad[i] = 1;
    }
}

static void corrupt_point(tfs_scene *s, tfs_rng *g, size_t i, int v,
                          double min_px, double b[3][4])
{
    double *q = s->pts + 6 * i + 2 * v, xy[2];
    do
        random_xy(g, b[v], xy);
    while (hypot(xy[0] - q[0], xy[1] - q[1]) < min_px);
    q[0] = xy[0];
    q[1] = xy[1];
}

/* The segment's line moves so that both old endpoints are >= min_px off. */
static void corrupt_line(tfs_scene *s, tfs_rng *g, size_t j, int v,
                         double min_px, double b[3][4])
{
    double *q = s->segs + 12 * j + 4 * v, a[2], c[2];
    for (;;) {
        random_xy(g, b[v], a);
        random_xy(g, b[v], c);
        double dx = c[0] - a[0], dy = c[1] - a[1], len = hypot(dx, dy);
        if (len < 30.0)
            continue;
        double d0 = fabs(dy * (q[0] - a[0]) - dx * (q[1] - a[1])) / len;
        double d1 = fabs(dy * (q[2] - a[0]) - dx * (q[3] - a[1])) / len;
        if (d0 >= min_px && d1 >= min_px)
            break;
    }
    q[0] = a[0];
    q[1] = a[1];
    q[2] = c[0];
    q[3] = c[1];
}

void to_corrupt(tfs_scene *s, double frac, double min_px, unsigned long seed,
                unsigned char *truth)
{
    tfs_rng g;
    double b[3][4];
    size_t n = s->n_points, m = s->n_lines;
    tfs_rng_seed(&g, seed);
    for (int v = 0; v < 3; v++)
        box(s, v, b[v]);
    choose(&g, n, (size_t)floor(frac * (double)n + 0.5), truth);
    choose(&g, m, (size_t)floor(frac * (double)m + 0.5), truth + n);
    for (size_t i = 0; i < n + m; i++) {
        for (int v = 1; v < 3 && truth[i]; v++)
            if (i < n)
                corrupt_point(s, &g, i, v, min_px, b);
            else
                corrupt_line(s, &g, i - n, v, min_px, b);
        truth[i] = !truth[i];
    }
}
