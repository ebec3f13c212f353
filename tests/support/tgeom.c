/*
 * tgeom.c - small dense geometry used by the tests only.
 */
#include <math.h>
#include <string.h>
#include "tgeom.h"

void tg_cross(const double a[3], const double b[3], double c[3])
{
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}

double tg_dot(const double *a, const double *b, size_t n)
{
    double s = 0.0;
    size_t i;
    for (i = 0; i < n; i++)
        s += a[i] * b[i];
    return s;
}

double tg_norm(const double *x, size_t n)
{
    return sqrt(tg_dot(x, x, n));
}

void tg_unit_sign(double *x, size_t n)
{
    double nrm = tg_norm(x, n), big = 0.0;
    size_t i;
    for (i = 0; i < n; i++)
        if (fabs(x[i]) > fabs(big))
            big = x[i];
    if (nrm == 0.0)
        return;
    for (i = 0; i < n; i++)
        x[i] = x[i] / nrm * (big < 0 ? -1.0 : 1.0);
}

double tg_max_abs_diff(const double *a, const double *b, size_t n)
{
    double m = 0.0;
    size_t i;
    for (i = 0; i < n; i++)
        if (!(fabs(a[i] - b[i]) <= m))
            m = fabs(a[i] - b[i]); /* NaN propagates as NaN */
    return m;
}

double tg_diff_projective(const double *a, const double *b, size_t n)
{
    double na = tg_norm(a, n), nb = tg_norm(b, n), dp = 0.0, dm = 0.0;
    size_t i;
    for (i = 0; i < n; i++) {
        double p = fabs(a[i] / na - b[i] / nb), m = fabs(a[i] / na + b[i] / nb);
        dp = p > dp ? p : dp;
        dm = m > dm ? m : dm;
    }
    if (na == 0.0 || nb == 0.0 || !isfinite(dp) || !isfinite(dm))
        return INFINITY;
    return dp < dm ? dp : dm;
}

void tg_matmul(const double *A, const double *B, int m, int k, int n,
               double *C)
{
    int i, j, l;
    for (i = 0; i < m; i++)
        for (j = 0; j < n; j++) {
            double s = 0.0;
            for (l = 0; l < k; l++)
                s += A[i * k + l] * B[l * n + j];
            C[i * n + j] = s;
        }
}

double tg_det3(const double A[9])
{
    return A[0] * (A[4] * A[8] - A[5] * A[7]) -
           A[1] * (A[3] * A[8] - A[5] * A[6]) +
           A[2] * (A[3] * A[7] - A[4] * A[6]);
}

int tg_inv3(const double A[9], double Ainv[9])
{
    double d = tg_det3(A);
    int i, j;
    if (d == 0.0)
        return 0;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++) {
            /* adjugate: cofactor of A[j][i] */
            int r0 = (j + 1) % 3, r1 = (j + 2) % 3;
            int c0 = (i + 1) % 3, c1 = (i + 2) % 3;
            Ainv[3 * i + j] = (A[3 * r0 + c0] * A[3 * r1 + c1] -
                               A[3 * r0 + c1] * A[3 * r1 + c0]) / d;
        }
    return 1;
}

/* Swap rows so the pivot of column c is the largest remaining entry. */
static int pivot_rows(double M[4][8], int c)
{
    int r, best = c;
    double tmp[8];
    for (r = c + 1; r < 4; r++)
        if (fabs(M[r][c]) > fabs(M[best][c]))
            best = r;
    if (M[best][c] == 0.0)
        return 0;
    memcpy(tmp, M[c], sizeof tmp);
    memcpy(M[c], M[best], sizeof tmp);
    memcpy(M[best], tmp, sizeof tmp);
    return 1;
}

int tg_inv4(const double A[16], double Ainv[16])
{
    double M[4][8];
    int r, c, k;
    for (r = 0; r < 4; r++)
        for (c = 0; c < 8; c++)
            M[r][c] = c < 4 ? A[4 * r + c] : (c - 4 == r ? 1.0 : 0.0);
    for (c = 0; c < 4; c++) {
        if (!pivot_rows(M, c))
            return 0;
        for (r = 0; r < 4; r++) {
            double f = M[r][c] / M[c][c];
            if (r == c)
                continue;
            for (k = 0; k < 8; k++)
                M[r][k] -= f * M[c][k];
        }
    }
    for (r = 0; r < 4; r++)
        for (c = 0; c < 4; c++)
            Ainv[4 * r + c] = M[r][c + 4] / M[r][r];
    return 1;
}

void tg_project_h(const double P[12], const double X[4], double x[3])
{
    tg_matmul(P, X, 3, 4, 1, x);
}

void tg_project(const double P[12], const double X[4], double xy[2])
{
    double x[3];
    tg_project_h(P, X, x);
    xy[0] = x[0] / x[2];
    xy[1] = x[1] / x[2];
}

/* det of the 3x3 matrix made of P's columns other than skip. */
static double minor3(const double P[12], int skip)
{
    double M[9];
    int r, c, k;
    for (r = 0; r < 3; r++)
        for (c = 0, k = 0; c < 4; c++)
            if (c != skip)
                M[3 * r + k++] = P[4 * r + c];
    return tg_det3(M);
}

void tg_camera_centre(const double P[12], double C[4])
{
    int i;
    for (i = 0; i < 4; i++)
        C[i] = (i % 2 ? -1.0 : 1.0) * minor3(P, i);
}

void tg_line_through(const double a[2], const double b[2], double l[3])
{
    double ha[3] = {a[0], a[1], 1.0}, hb[3] = {b[0], b[1], 1.0};
    double n;
    tg_cross(ha, hb, l);
    n = tg_norm(l, 3);
    l[0] /= n;
    l[1] /= n;
    l[2] /= n;
}

void tg_project_line(const double P[12], const double X1[4],
                     const double X2[4], double l[3])
{
    double a[3], b[3], n;
    tg_project_h(P, X1, a);
    tg_project_h(P, X2, b);
    tg_cross(a, b, l);
    n = tg_norm(l, 3);
    l[0] /= n;
    l[1] /= n;
    l[2] /= n;
}

double tg_point_line_dist(const double l[3], const double xy[2])
{
    return fabs(l[0] * xy[0] + l[1] * xy[1] + l[2]) /
           sqrt(l[0] * l[0] + l[1] * l[1]);
}

double tg_dist2d(const double a[2], const double b[2])
{
    return hypot(a[0] - b[0], a[1] - b[1]);
}

void tg_tensor_eq3(const double P2[12], const double P3[12], double T[27])
{
    int i, j, k;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++)
            for (k = 0; k < 3; k++)
                T[9 * i + 3 * j + k] = P2[4 * j + i] * P3[4 * k + 3] -
                                       P2[4 * j + 3] * P3[4 * k + i];
}

/* H = [P1; e4^T]^-1 gives P1 H = [I | 0]. */
int tg_canonical(const double P[36], double Q[36])
{
    double A[16] = {0}, H[16];
    int v;
    memcpy(A, P, 12 * sizeof *A);
    A[15] = 1.0;
    if (!tg_inv4(A, H))
        return 0;
    for (v = 0; v < 3; v++)
        tg_matmul(P + 12 * v, H, 3, 4, 4, Q + 12 * v);
    return 1;
}

void tg_similarity(double s, double theta, double tx, double ty,
                   double S[9])
{
    double c = s * cos(theta), n = s * sin(theta);
    S[0] = c;
    S[1] = -n;
    S[2] = tx;
    S[3] = n;
    S[4] = c;
    S[5] = ty;
    S[6] = 0.0;
    S[7] = 0.0;
    S[8] = 1.0;
}

void tg_map_point(const double H[9], const double xy[2], double out[2])
{
    double x[3] = {xy[0], xy[1], 1.0}, y[3];
    tg_matmul(H, x, 3, 3, 1, y);
    out[0] = y[0] / y[2];
    out[1] = y[1] / y[2];
}

/* det of the 4 x 4 matrix with rows r[0..3]. */
static double det4_rows(const double *r[4])
{
    double d = 0.0;
    for (int c = 0; c < 4; c++) {
        double M[9];
        int k = 0;
        for (int i = 1; i < 4; i++)
            for (int j = 0; j < 4; j++)
                if (j != c)
                    M[k++] = r[i][j];
        d += (c % 2 ? -1.0 : 1.0) * r[0][c] * tg_det3(M);
    }
    return d;
}

int tg_tensor_of_cameras(const double P[36], double T[27])
{
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            for (int k = 0; k < 3; k++) {
                const double *r[4] = {P + 4 * ((i + 1) % 3),
                                      P + 4 * ((i + 2) % 3),
                                      P + 12 + 4 * j, P + 24 + 4 * k};
                T[9 * i + 3 * j + k] = det4_rows(r);
            }
    if (!(tg_norm(T, 27) > 0.0))
        return 0;
    tg_unit_sign(T, 27);
    return 1;
}

int tg_transfer_point(const double T[27], const double x1[2],
                      const double x2[2], double x3[2])
{
    const double u[3] = {x1[0], x1[1], 1.0};
    const double lines[2][3] = {{1.0, 0.0, -x2[0]}, {0.0, 1.0, -x2[1]}};
    double best[3] = {0.0, 0.0, 0.0};
    for (int a = 0; a < 2; a++) { /* the better of two lines through x2 */
        double y[3] = {0.0, 0.0, 0.0};
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                for (int k = 0; k < 3; k++)
                    y[k] += u[i] * lines[a][j] * T[9 * i + 3 * j + k];
        if (tg_norm(y, 3) > tg_norm(best, 3))
            memcpy(best, y, sizeof best);
    }
    if (!(fabs(best[2]) > 1e-12 * tg_norm(best, 3)))
        return 0;
    x3[0] = best[0] / best[2];
    x3[1] = best[1] / best[2];
    return 1;
}

void tg_transfer_line(const double T[27], const double l2[3],
                      const double l3[3], double l1[3])
{
    for (int i = 0; i < 3; i++) {
        l1[i] = 0.0;
        for (int j = 0; j < 3; j++)
            for (int k = 0; k < 3; k++)
                l1[i] += l2[j] * l3[k] * T[9 * i + 3 * j + k];
    }
}

int tg_tensor_transform(const double T[27], const double H1[9],
                        const double H2[9], const double H3[9],
                        double Tout[27])
{
    double G[9]; /* H1^-1: the covariant index moves as a line of view 1 */
    if (!tg_inv3(H1, G))
        return 0;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            for (int k = 0; k < 3; k++) {
                double acc = 0.0;
                for (int r = 0; r < 3; r++)
                    for (int s = 0; s < 3; s++)
                        for (int t = 0; t < 3; t++)
                            acc += G[3 * r + i] * H2[3 * j + s] *
                                   H3[3 * k + t] * T[9 * r + 3 * s + t];
                Tout[9 * i + 3 * j + k] = acc;
            }
    tg_unit_sign(Tout, 27);
    return 1;
}
