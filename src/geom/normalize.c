/*
 * normalize.c - isotropic normalisation of one image (Section 4,
 * "Normalization"; Section 6 step 1): the centroid of all points and line
 * endpoints goes to the origin and their mean distance from it becomes
 * sqrt(2).
 */
#include <math.h>
#include "internal.h"

typedef struct moments {
    double n, sx, sy;
} moments;

static void add_pt(moments *m, double x, double y)
{
    m->n += 1.0;
    m->sx += x;
    m->sy += y;
}

/* Calls fn on every point and endpoint of view v. */
static void each_point(const tft_problem *p, int v,
                       void (*fn)(void *, double, double), void *ctx)
{
    for (size_t i = 0; i < p->n_points; i++)
        fn(ctx, p->pts[6 * i + 2 * v], p->pts[6 * i + 2 * v + 1]);
    for (size_t i = 0; i < p->n_lines; i++) {
        const double *e = p->lines[i].ends[v];
        fn(ctx, e[0], e[1]);
        fn(ctx, e[2], e[3]);
    }
}

static void centroid_fn(void *ctx, double x, double y)
{
    add_pt(ctx, x, y);
}

typedef struct spread {
    double cx, cy, dist, xx, xy, yy;
} spread;

static void spread_fn(void *ctx, double x, double y)
{
    spread *s = ctx;
    double dx = x - s->cx, dy = y - s->cy;
    s->dist += sqrt(dx * dx + dy * dy);
    s->xx += dx * dx;
    s->xy += dx * dy;
    s->yy += dy * dy;
}

/* Ratio of the small to the large axis of the 2x2 scatter. */
static double flatness(const spread *s)
{
    double tr = s->xx + s->yy, det = s->xx * s->yy - s->xy * s->xy;
    double disc = sqrt(fmax(tr * tr / 4.0 - det, 0.0));
    double big = tr / 2.0 + disc;
    double small = det / big; /* stable smaller root */
    return big > 0.0 ? sqrt(fmax(small, 0.0) / big) : 0.0;
}

int tfti_normalization(const tft_problem *p, int v, double N[9])
{
    moments m = {0.0, 0.0, 0.0};
    each_point(p, v, centroid_fn, &m);
    spread s = {m.sx / m.n, m.sy / m.n, 0.0, 0.0, 0.0, 0.0};
    each_point(p, v, spread_fn, &s);
    double mean = s.dist / m.n;
    double mag = fabs(s.cx) + fabs(s.cy) + mean;
    if (!(mean > 1e-12 * mag))
        return TFT_ERR_COINCIDENT;
    if (flatness(&s) < 1e-10)
        return TFT_ERR_COLLINEAR;
    double k = sqrt(2.0) / mean;
    N[0] = k;   N[1] = 0.0; N[2] = -k * s.cx;
    N[3] = 0.0; N[4] = k;   N[5] = -k * s.cy;
    N[6] = 0.0; N[7] = 0.0; N[8] = 1.0;
    return TFT_OK;
}
