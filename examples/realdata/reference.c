/*
 * reference.c - reprojection of homogeneous 3D points and of 3D lines given
 * by two homogeneous points, as /work/shared/data/check_data.py does it.
 */
#include <math.h>
#include "reference.h"

static void project(const double P[12], const double X[4], double x[3])
{
    for (int r = 0; r < 3; r++)
        x[r] = P[4 * r] * X[0] + P[4 * r + 1] * X[1] + P[4 * r + 2] * X[2] +
               P[4 * r + 3] * X[3];
}

/* Squared distance of the measured point m (x, y) to the projection of X. */
static double point_sq(const double P[12], const double X[4], const double *m)
{
    double x[3];
    project(P, X, x);
    double dx = x[0] / x[2] - m[0], dy = x[1] / x[2] - m[1];
    return dx * dx + dy * dy;
}

/* Sum of the squared distances of the two endpoints seg (xa ya xb yb) to
 * the image line through the projections of the 3D points A and B. */
static double line_sq(const double P[12], const double A[4], const double B[4],
                      const double *seg)
{
    double a[3], b[3], l[3], s = 0.0;
    project(P, A, a);
    project(P, B, b);
    l[0] = a[1] * b[2] - a[2] * b[1];
    l[1] = a[2] * b[0] - a[0] * b[2];
    l[2] = a[0] * b[1] - a[1] * b[0];
    double nrm = hypot(l[0], l[1]);
    for (int e = 0; e < 2; e++) {
        double d = (l[0] * seg[2 * e] + l[1] * seg[2 * e + 1] + l[2]) / nrm;
        s += d * d;
    }
    return s;
}

void vgg_view_sums(const vgg_triple *t, const double P[12], int k,
                   double *points_ss, double *lines_ss)
{
    *points_ss = *lines_ss = 0.0;
    for (size_t i = 0; i < t->n; i++)
        *points_ss += point_sq(P, t->X + 4 * i, t->xy + 6 * i + 2 * k);
    for (size_t i = 0; i < t->m; i++)
        *lines_ss += line_sq(P, t->L + 8 * i, t->L + 8 * i + 4,
                             t->seg + 12 * i + 4 * k);
}

void vgg_reference_fit(const vgg_triple *t, vgg_fit *f)
{
    double pss = 0.0, lss = 0.0;
    for (int k = 0; k < 3; k++) {
        double p, l;
        vgg_view_sums(t, t->P + 12 * k, k, &p, &l);
        pss += p;
        lss += l;
    }
    f->points_rms = t->n ? sqrt(pss / (3.0 * (double)t->n)) : 0.0;
    f->lines_rms = t->m ? sqrt(lss / (6.0 * (double)t->m)) : 0.0;
    f->cost = pss + lss;
}

void vgg_fit_cost(vgg_fit *f, size_t n, size_t m)
{
    f->cost = 3.0 * (double)n * f->points_rms * f->points_rms +
              6.0 * (double)m * f->lines_rms * f->lines_rms;
}
