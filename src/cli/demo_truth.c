/*
 * demo_truth.c - what the true cameras achieve on the noisy measurements,
 * the yardstick for the linear residuals in the demo summary.
 */
#include <math.h>
#include "demo.h"

/* x = P X for a 3x4 camera and a homogeneous point. */
static void project(const double *P, const double *X, double x[3])
{
    int r;
    for (r = 0; r < 3; r++)
        x[r] = P[4 * r] * X[0] + P[4 * r + 1] * X[1] + P[4 * r + 2] * X[2] +
               P[4 * r + 3] * X[3];
}

static double point_sq(const tfs_scene *s, size_t i, int v)
{
    double x[3];
    const double *m = s->pts + 6 * i + 2 * v;
    project(s->P + 12 * v, s->X + 4 * i, x);
    return pow(x[0] / x[2] - m[0], 2) + pow(x[1] / x[2] - m[1], 2);
}

/* Squared distances of view v's measured endpoints of line j to the
 * projection of the true 3D segment. */
static double line_sq(const tfs_scene *s, size_t j, int v)
{
    double a[3], b[3], l[3], h;
    const double *m = s->segs + 12 * j + 4 * v;
    project(s->P + 12 * v, s->L + 8 * j, a);
    project(s->P + 12 * v, s->L + 8 * j + 4, b);
    l[0] = a[1] * b[2] - a[2] * b[1];
    l[1] = a[2] * b[0] - a[0] * b[2];
    l[2] = a[0] * b[1] - a[1] * b[0];
    h = l[0] * l[0] + l[1] * l[1];
    return (pow(l[0] * m[0] + l[1] * m[1] + l[2], 2) +
            pow(l[0] * m[2] + l[1] * m[3] + l[2], 2)) / h;
}

void demo_true_residuals(const tfs_scene *s, double *points_rms,
                         double *lines_rms)
{
    double sp = 0, sl = 0;
    size_t i;
    int v;
    for (i = 0; i < s->n_points; i++)
        for (v = 0; v < 3; v++)
            sp += point_sq(s, i, v);
    for (i = 0; i < s->n_lines; i++)
        for (v = 0; v < 3; v++)
            sl += line_sq(s, i, v);
    *points_rms = s->n_points ? sqrt(sp / (3.0 * s->n_points)) : 0;
    *lines_rms = s->n_lines ? sqrt(sl / (6.0 * s->n_lines)) : 0;
}

/* Both tensors have unit norm; the sign is compared both ways in case the
 * two sign conventions pick different entries of equal magnitude. */
double demo_tensor_error(const tfs_scene *s, const double T[27])
{
    double Tt[27], dp = 0, dm = 0;
    int k;
    if (tft_tensor_from_cameras(s->P, s->P + 12, s->P + 24, Tt) != TFT_OK)
        return -1;
    for (k = 0; k < 27; k++) {
        dp += (T[k] - Tt[k]) * (T[k] - Tt[k]);
        dm += (T[k] + Tt[k]) * (T[k] + Tt[k]);
    }
    return sqrt(dp < dm ? dp : dm);
}
