/*
 * degeneracy_errors.c - pixel errors of single features against the fits
 * of degeneracy_measure.c: total least-squares line, line pencil, and the
 * transfer by the linear tensor (eq. 7 for points, eq. 4 for lines).
 */
#include <math.h>
#include "geom/degeneracy.h"

/* Unit normal of the total least-squares line of centred features: the
 * minor axis of their scatter. Summing the distances to it (a second pass
 * over the data) stays accurate where the scatter's small eigenvalue
 * would cancel (about 1e-6 px of rounding for an exactly collinear view). */
void tfti_tls_normal(const double S[3], double n[2])
{
    double major = 0.5 * atan2(2.0 * S[1], S[0] - S[2]);
    n[0] = -sin(major);
    n[1] = cos(major);
}

double tfti_tls_sq(const double n[2], const double u[3])
{
    double d = n[0] * u[0] + n[1] * u[1];
    return d * d;
}

/* Sum over the segment's two endpoints of the squared distance to the
 * best line through x (homogeneous, pixels; finite or not). With m the
 * midpoint, h half the segment and w = x3 m - (x1, x2), the smaller
 * eigenvalue of the endpoints' scatter about x gives
 * d^2 = (w x h)^2 / (|w|^2 + x3^2 |h|^2) per endpoint. */
double tfti_pencil_sq(const double x[3], const double e[4])
{
    double h[2] = {(e[2] - e[0]) / 2, (e[3] - e[1]) / 2};
    double w[2] = {x[2] * (e[0] + h[0]) - x[0], x[2] * (e[1] + h[1]) - x[1]};
    double c = w[0] * h[1] - w[1] * h[0];
    double den = w[0] * w[0] + w[1] * w[1] + x[2] * x[2] * (h[0] * h[0] +
                                                             h[1] * h[1]);
    return den > 0.0 ? 2.0 * c * c / den : 0.0;
}

double tfti_point_transfer_sq(const double Ninv[9], const double u[3],
                              const double xy[2])
{
    double y[3];
    tfti_mat3_vec(Ninv, u, y);
    if (!(fabs(y[2]) > 1e-12 * (fabs(y[0]) + fabs(y[1]))))
        return TFTI_FAR * TFTI_FAR;
    double dx = y[0] / y[2] - xy[0], dy = y[1] / y[2] - xy[1];
    return dx * dx + dy * dy;
}

double tfti_line_transfer_sq(const double N[9], const double ln[3],
                             const double e[4])
{
    double l[3], sq = 0.0;
    tfti_mat3_tvec(N, ln, l);
    double n = hypot(l[0], l[1]);
    for (int k = 0; k < 2; k++) {
        double d = n > 0.0 ? (l[0] * e[2 * k] + l[1] * e[2 * k + 1] + l[2]) / n
                           : TFTI_FAR;
        sq += d * d;
    }
    return sq;
}

/* Squared Sampson distance (pixels^2) of the pair (xa, xb) from
 * x_b^T F x_a = 0 (Hartley & Zisserman eq. 11.9): the first-order distance
 * of the 4-vector (xa, xb) to the epipolar variety. */
double tfti_sampson_sq(const double F[9], const double xa[2],
                       const double xb[2])
{
    double a[3] = {xa[0], xa[1], 1.0}, b[3] = {xb[0], xb[1], 1.0};
    double Fa[3], Ftb[3];
    tfti_mat3_vec(F, a, Fa);
    tfti_mat3_tvec(F, b, Ftb);
    double r = tfti_dot3(b, Fa);
    double g = Fa[0] * Fa[0] + Fa[1] * Fa[1] + Ftb[0] * Ftb[0] +
               Ftb[1] * Ftb[1];
    return g > 0.0 ? r * r / g : TFTI_FAR * TFTI_FAR;
}

/* xy-part of the gradient of det[g, a, b] = g . (a x b) in a (b x g)
 * or in b (g x a), squared. */
static double grad2(const double g[3], const double a[3], const double b[3])
{
    double da[3], db[3];
    tfti_cross(b, g, da);
    tfti_cross(g, a, db);
    return da[0] * da[0] + da[1] * da[1] + db[0] * db[0] + db[1] * db[1];
}

void tfti_line_sampson_sq(const double t[27], const double u[3][2][3],
                          const double scale[3], double out[2])
{
    double l2[3], l3[3], l1[3];
    tfti_cross(u[1][0], u[1][1], l2);
    tfti_cross(u[2][0], u[2][1], l3);
    tfti_transfer_line_raw(t, l2, l3, l1);
    for (int e = 0; e < 2; e++) {
        const double *q = u[0][e];
        double g2[3] = {0.0, 0.0, 0.0}, g3[3] = {0.0, 0.0, 0.0};
        for (int i = 0; i < 3; i++) /* de/dl2 = q^T T(., ., l3), de/dl3 */
            for (int j = 0; j < 3; j++)
                for (int k = 0; k < 3; k++) {
                    g2[j] += q[i] * t[9 * i + 3 * j + k] * l3[k];
                    g3[k] += q[i] * t[9 * i + 3 * j + k] * l2[j];
                }
        double r = tfti_dot3(q, l1);
        double var = scale[0] * scale[0] * (l1[0] * l1[0] + l1[1] * l1[1]) +
                     scale[1] * scale[1] * grad2(g2, u[1][0], u[1][1]) +
                     scale[2] * scale[2] * grad2(g3, u[2][0], u[2][1]);
        out[e] = var > 0.0 ? r * r / var : TFTI_FAR * TFTI_FAR;
    }
}

/* ---- a streamed median of squares (no storage) ------------------------
 * Bins of a quarter octave over [2^-64, 2^64): the median comes back
 * within 9 % (4 % in the square root), plenty for a tolerance, and a few
 * gross outliers cannot move it as they move a mean. */
void tfti_hist_add(tfti_hist *h, double sq)
{
    int e = 0, bin = 0;
    if (sq > 0.0) {
        double m = frexp(sq, &e); /* sq = m 2^e, m in [0.5, 1) */
        bin = 4 * (e + 64) + (int)((m - 0.5) * 8.0);
    }
    if (bin < 0 || !(sq == sq))
        bin = 0;
    if (bin >= TFTI_HIST_BINS)
        bin = TFTI_HIST_BINS - 1;
    h->count[bin] += 1.0;
    h->n += 1.0;
}

double tfti_hist_median(const tfti_hist *h)
{
    double seen = 0.0;
    int b = 0;
    if (!(h->n > 0.0))
        return 0.0;
    while (b < TFTI_HIST_BINS - 1 && (seen += h->count[b]) < 0.5 * h->n)
        b++;
    if (b == 0)
        return 0.0;
    return ldexp(1.0 + ((b % 4) + 0.5) / 4.0, b / 4 - 64 - 1);
}
