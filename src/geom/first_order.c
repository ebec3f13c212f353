/*
 * first_order.c - Sampson errors (Hartley & Zisserman Section 4.2.6) of
 * point and line correspondences under three fixed cameras: for
 * constraints c(x) = 0 on the measurements x, the smallest |dx|^2 with
 * c(x) + J dx = 0 is c^T (J J^T)^-1 c, J = dc/dx in pixels.
 */
#include <math.h>
#include "geom/first_order.h"

/* The six 2x2 minors m[cd] (columns c < d, in the order 01 02 03 12 13
 * 23) of the rows r, s. */
static void minors(const double *r, const double *s, double m[6])
{
    static const int c[6] = {0, 0, 0, 1, 1, 2}, d[6] = {1, 2, 3, 2, 3, 3};
    for (int k = 0; k < 6; k++)
        m[k] = r[c[k]] * s[d[k]] - r[d[k]] * s[c[k]];
}

/* Rows of P other than row i, in order. */
static void other_rows(const double P[12], int i, const double *o[2])
{
    o[0] = P + 4 * (i == 0);
    o[1] = P + 4 * (i == 2 ? 1 : 2);
}

void tfti_fundamental_of(const double Pa[12], const double Pb[12],
                         double F[9])
{
    double ma[3][6], mb[3][6];
    for (int i = 0; i < 3; i++) {
        const double *o[2];
        other_rows(Pa, i, o);
        minors(o[0], o[1], ma[i]);
        other_rows(Pb, i, o);
        minors(o[0], o[1], mb[i]);
    }
    /* Laplace along the first two rows of the 4x4 [Pa~i; Pb~j] */
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            const double *a = ma[i], *b = mb[j];
            double det = a[0] * b[5] - a[1] * b[4] + a[2] * b[3] +
                         a[3] * b[2] - a[4] * b[1] + a[5] * b[0];
            F[3 * j + i] = (i + j) % 2 ? -det : det;
        }
}

/* F = [e]x M for P1 = [I | 0] and Pb = [M | e] (H&Z eq. 9.1 with
 * P1^+ = [I; 0]). */
static void fundamental_I(const double Pb[12], double F[9])
{
    const double e[3] = {Pb[3], Pb[7], Pb[11]};
    for (int c = 0; c < 3; c++) {
        double m0 = Pb[c], m1 = Pb[4 + c], m2 = Pb[8 + c];
        F[c] = e[1] * m2 - e[2] * m1;
        F[3 + c] = e[2] * m0 - e[0] * m2;
        F[6 + c] = e[0] * m1 - e[1] * m0;
    }
}

void tfti_first_order_init(const double *P, tfti_first_order *m)
{
    fundamental_I(P + 12, m->F[0]);
    fundamental_I(P + 24, m->F[1]);
    tfti_fundamental_of(P + 12, P + 24, m->F[2]);
    tfti_tensor_of_cameras_I(P + 12, P + 24, m->T);
}

/* c^T S^-1 c for the symmetric positive definite 3x3 S (row-major);
 * negative when S is not positive definite to rounding: a pivot below
 * 1e-12 of its diagonal entry (the constraints' gradients nearly
 * dependent; the test does not depend on their scales). */
static double quad3(const double S[9], const double c[3])
{
    double d0 = S[0];
    if (!(d0 > 0.0))
        return -1.0;
    double l10 = S[3] / d0, l20 = S[6] / d0;
    double d1 = S[4] - l10 * S[3];
    if (!(d1 > 1e-12 * S[4]))
        return -1.0;
    double l21 = (S[7] - l20 * S[3]) / d1;
    double d2 = S[8] - l20 * S[6] - l21 * l21 * d1;
    if (!(d2 > 1e-12 * S[8]))
        return -1.0;
    /* S = L D L^T with unit lower L: c^T S^-1 c = sum y_i^2 / d_i */
    double y0 = c[0], y1 = c[1] - l10 * y0, y2 = c[2] - l20 * y0 - l21 * y1;
    return y0 * y0 / d0 + y1 * y1 / d1 + y2 * y2 / d2;
}

/* Constraint c = xb^T F xa of one view pair: its value and its gradients
 * (pixels) in xa and xb, the third coordinates 1. */
typedef struct epipolar {
    double c, ga[2], gb[2];
} epipolar;

static void epipolar_of(const double F[9], const double *a, const double *b,
                        double ka, double kb, epipolar *e)
{
    double fa0 = F[0] * a[0] + F[1] * a[1] + F[2];
    double fa1 = F[3] * a[0] + F[4] * a[1] + F[5];
    double fa2 = F[6] * a[0] + F[7] * a[1] + F[8];
    e->c = b[0] * fa0 + b[1] * fa1 + fa2;
    e->gb[0] = kb * fa0;
    e->gb[1] = kb * fa1;
    e->ga[0] = ka * (F[0] * b[0] + F[3] * b[1] + F[6]);
    e->ga[1] = ka * (F[1] * b[0] + F[4] * b[1] + F[7]);
}

static double dot2(const double a[2], const double b[2])
{
    return a[0] * b[0] + a[1] * b[1];
}

/* The epipolar constraints (1, 2), (1, 3), (2, 3): each has a gradient in
 * the two views it joins, so two constraints share one view. The first
 * alone gives c0^2 / S00 <= c^T S^-1 c (a Schur complement is positive
 * semi-definite): a lower bound that settles most misfits. */
double tfti_point_first_order(const tfti_first_order *m, const double u[6],
                              const double k[3], double stop)
{
    epipolar e0, e1, e2;
    double S[9], c[3];
    epipolar_of(m->F[0], u, u + 2, k[0], k[1], &e0);
    S[0] = dot2(e0.ga, e0.ga) + dot2(e0.gb, e0.gb);
    if (e0.c * e0.c > stop * S[0])
        return e0.c * e0.c / S[0];
    epipolar_of(m->F[1], u, u + 4, k[0], k[2], &e1);
    epipolar_of(m->F[2], u + 2, u + 4, k[1], k[2], &e2);
    S[4] = dot2(e1.ga, e1.ga) + dot2(e1.gb, e1.gb);
    S[8] = dot2(e2.ga, e2.ga) + dot2(e2.gb, e2.gb);
    S[1] = S[3] = dot2(e0.ga, e1.ga); /* view 1 */
    S[2] = S[6] = dot2(e0.gb, e2.ga); /* view 2 */
    S[5] = S[7] = dot2(e1.gb, e2.gb); /* view 3 */
    c[0] = e0.c, c[1] = e1.c, c[2] = e2.c;
    return quad3(S, c);
}

/* M2[i][j] = T_i^{jk} l3_k and M3[i][k] = T_i^{jk} l2_j: l1' = M2 l2 =
 * M3 l3 is the line transferred by eq. 4. */
static void transfer_maps(const double T[27], const double l2[3],
                          const double l3[3], double M2[9], double M3[9])
{
    for (int i = 0; i < 3; i++)
        for (int a = 0; a < 3; a++) {
            double s2 = 0.0, s3 = 0.0;
            for (int b = 0; b < 3; b++) {
                s2 += T[9 * i + 3 * a + b] * l3[b];
                s3 += T[9 * i + 3 * b + a] * l2[b];
            }
            M2[3 * i + a] = s2;
            M3[3 * i + a] = s3;
        }
}

/* Gradient (pixels) of g . l(p, q), l = p x q, in the first two
 * coordinates of p and of q, scaled by k: d/dp = q x g, d/dq = -(p x g). */
static void line_gradient(const double p[3], const double q[3],
                          const double g[3], double k, double out[4])
{
    double a[3], b[3];
    tfti_cross(q, g, a);
    tfti_cross(p, g, b);
    out[0] = k * a[0];
    out[1] = k * a[1];
    out[2] = -k * b[0];
    out[3] = -k * b[1];
}

/* The constraints c_e = q1e . l1' (e = 0, 1): view 1's points on the line
 * transferred from views 2 and 3, with l2 = q20 x q21, l3 = q30 x q31. */
double tfti_line_first_order(const tfti_first_order *m, const double *q,
                             const double k[3])
{
    double l1[3], l2[3], l3[3], M2[9], M3[9], c[2], g[2][8], S[3];
    tfti_cross(q + 6, q + 9, l2);
    tfti_cross(q + 12, q + 15, l3);
    transfer_maps(m->T, l2, l3, M2, M3);
    tfti_mat3_vec(M2, l2, l1);
    for (int e = 0; e < 2; e++) {
        double h[3];
        c[e] = tfti_dot3(q + 3 * e, l1);
        tfti_mat3_tvec(M2, q + 3 * e, h);
        line_gradient(q + 6, q + 9, h, k[1], g[e]);
        tfti_mat3_tvec(M3, q + 3 * e, h);
        line_gradient(q + 12, q + 15, h, k[2], g[e] + 4);
    }
    /* view 1's point e moves only c_e */
    double own = k[0] * k[0] * (l1[0] * l1[0] + l1[1] * l1[1]);
    S[0] = own, S[1] = 0.0, S[2] = own;
    for (int t = 0; t < 8; t++) {
        S[0] += g[0][t] * g[0][t];
        S[1] += g[0][t] * g[1][t];
        S[2] += g[1][t] * g[1][t];
    }
    double det = S[0] * S[2] - S[1] * S[1];
    if (!(det > 1e-14 * (S[0] * S[2])) || !(S[0] > 0.0))
        return -1.0;
    return (S[2] * c[0] * c[0] - 2.0 * S[1] * c[0] * c[1] +
            S[0] * c[1] * c[1]) / det;
}
