/*
 * line_points.c - Appendix C: a line given by many points u_i. With
 * E = sum u_i u_i^T and xi0 the smallest root of det(E - xi J) = 0,
 * J = diag(1, 1, 0), E - xi0 J = r v1 v1^T + s v2 v2^T is positive
 * semi-definite, so for l1^2 + l2^2 = 1:
 *   sum (u_i . l)^2 = xi0 + (sqrt(r) v1 . l)^2 + (sqrt(s) v2 . l)^2.
 */
#include <math.h>
#include "geom/geom.h"

typedef struct scatter {
    double cx, cy, E[9]; /* E in coordinates centred at (cx, cy) */
} scatter;

static void build_scatter(const double *xy, size_t n, scatter *sc)
{
    sc->cx = sc->cy = 0.0;
    for (size_t i = 0; i < n; i++) {
        sc->cx += xy[2 * i] / (double)n;
        sc->cy += xy[2 * i + 1] / (double)n;
    }
    for (int k = 0; k < 9; k++)
        sc->E[k] = 0.0;
    for (size_t i = 0; i < n; i++) {
        double u[3] = {xy[2 * i] - sc->cx, xy[2 * i + 1] - sc->cy, 1.0};
        for (int r = 0; r < 3; r++)
            for (int c = 0; c < 3; c++)
                sc->E[3 * r + c] += u[r] * u[c];
    }
}

/* Smallest root of det(E - xi J) = f xi^2 - B xi + det(E) = 0. */
static double smallest_root(const double E[9])
{
    double a = E[0], c = E[2], d = E[4], e = E[5], f = E[8];
    double B = (a + d) * f - e * e - c * c, det = tfti_det3(E);
    double disc = sqrt(fmax(B * B - 4.0 * f * det, 0.0));
    /* xi0 is a sum of squares; rounding makes it slightly negative for
     * exactly collinear points, and a negative xi0 gives NaN residuals. */
    return B + disc > 0.0 ? fmax(2.0 * det / (B + disc), 0.0) : 0.0;
}

/* Extreme points of the set along the fitted line direction. */
static void extent(const double *xy, size_t n, const scatter *sc,
                   const double dir[2], double ends[4])
{
    double lo = 0.0, hi = 0.0;
    for (size_t i = 0; i < n; i++) {
        double t = (xy[2 * i] - sc->cx) * dir[0] +
                   (xy[2 * i + 1] - sc->cy) * dir[1];
        lo = i == 0 || t < lo ? t : lo;
        hi = i == 0 || t > hi ? t : hi;
    }
    ends[0] = sc->cx + lo * dir[0];
    ends[1] = sc->cy + lo * dir[1];
    ends[2] = sc->cx + hi * dir[0];
    ends[3] = sc->cy + hi * dir[1];
}

int tfti_line_view_from_points(const double *xy, size_t n, double q[2][3],
                               double *xi0, double ends[4])
{
    scatter sc;
    double A[9], s[3], V[9];
    build_scatter(xy, n, &sc);
    if (!tfti_all_finite(sc.E, 9)) /* squares of huge coordinates */
        return TFT_ERR_NONFINITE;
    if (!(sc.E[0] + sc.E[4] > 0.0))
        return TFT_ERR_ZERO_LENGTH;
    *xi0 = smallest_root(sc.E);
    for (int k = 0; k < 9; k++)
        A[k] = sc.E[k] - (k == 0 || k == 4 ? *xi0 : 0.0); /* symmetric */
    if (tfti_svd3(A, s, V) != TFT_OK) /* symmetric PSD: U = V */
        return TFT_ERR_LAPACK;
    for (int e = 0; e < 2; e++) {
        double w = sqrt(s[e]), v[3] = {V[e], V[3 + e], V[6 + e]};
        /* back to pixels: q = Tc^-1 q_centred keeps q . l invariant */
        q[e][0] = w * (v[0] + sc.cx * v[2]);
        q[e][1] = w * (v[1] + sc.cy * v[2]);
        q[e][2] = w * v[2];
    }
    double lc[3], dir[2];
    tfti_cross(q[0], q[1], lc); /* the fitted line */
    double h = hypot(lc[0], lc[1]);
    if (!(h > 0.0))
        return TFT_ERR_ZERO_LENGTH;
    dir[0] = -lc[1] / h;
    dir[1] = lc[0] / h;
    extent(xy, n, &sc, dir, ends);
    if (ends[0] == ends[2] && ends[1] == ends[3])
        return TFT_ERR_ZERO_LENGTH;
    return TFT_OK;
}
