/*
 * normalize.c - isotropic normalisation of one image (Section 4,
 * "Normalization"; Section 6 step 1): the centroid of all points and line
 * endpoints goes to the origin and their mean distance from it becomes
 * sqrt(2). It fails only when that is impossible (every feature at one
 * place). A collinear image normalises fine; whether it leaves the tensor
 * undetermined is judged with the lines, after the solve
 * (degeneracy.c, TFT_ERR_COLLINEAR).
 */
#include <math.h>
#include "geom/geom.h"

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
static void each_point(const tfti_input *in, int v,
                       void (*fn)(void *, double, double), void *ctx)
{
    for (size_t i = 0; i < in->n; i++)
        fn(ctx, in->pts[6 * i + 2 * v], in->pts[6 * i + 2 * v + 1]);
    for (size_t i = 0; i < in->m; i++) {
        const double *e = in->lines[i].ends[v];
        fn(ctx, e[0], e[1]);
        fn(ctx, e[2], e[3]);
    }
}

static void centroid_fn(void *ctx, double x, double y)
{
    add_pt(ctx, x, y);
}

typedef struct spread {
    double cx, cy, dist;
} spread;

static void spread_fn(void *ctx, double x, double y)
{
    spread *s = ctx;
    double dx = x - s->cx, dy = y - s->cy;
    s->dist += sqrt(dx * dx + dy * dy);
}

int tfti_normalization(const tfti_input *in, int v, double N[9])
{
    moments m = {0.0, 0.0, 0.0};
    each_point(in, v, centroid_fn, &m);
    spread s = {m.sx / m.n, m.sy / m.n, 0.0};
    each_point(in, v, spread_fn, &s);
    double mean = s.dist / m.n;
    double mag = fabs(s.cx) + fabs(s.cy) + mean;
    if (!(mean > 1e-12 * mag))
        return TFT_ERR_COINCIDENT;
    double k = sqrt(2.0) / mean;
    N[0] = k;   N[1] = 0.0; N[2] = -k * s.cx;
    N[3] = 0.0; N[4] = k;   N[5] = -k * s.cy;
    N[6] = 0.0; N[7] = 0.0; N[8] = 1.0;
    return TFT_OK;
}

/* N = [k 0 -k cx; 0 k -k cy; 0 0 1] has the exact inverse [1/k 0 cx;
 * 0 1/k cy; 0 0 1]. tfti_inv3's relative test would call N singular for
 * a tiny k (an image with a far-away point) and leave Ninv unset. */
void tfti_normalization_inverse(const double N[9], double Ninv[9])
{
    for (int k = 0; k < 9; k++)
        Ninv[k] = 0.0;
    Ninv[0] = Ninv[4] = 1.0 / N[0];
    Ninv[2] = -N[2] / N[0];
    Ninv[5] = -N[5] / N[4];
    Ninv[8] = 1.0;
}
