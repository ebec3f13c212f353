/*
 * equations.c - rows of A t = 0 in normalised coordinates, t indexed
 * t[9i + 3j + k] = T_i^{jk}.
 */
#include <math.h>
#include "geom/geom.h"

/* Eq. (9): row (p, q) is u1^k [u2]_x[p][j] [u3]_x[q][m] on T_k^{jm}, i.e.
 * the 9 rows are u1^T (x) [u2]_x (x) [u3]_x. */
void tfti_point_rows9(const double u1[3], const double u2[3],
                      const double u3[3], double rows[9 * 27])
{
    double S2[9], S3[9];
    tfti_skew(u2, S2);
    tfti_skew(u3, S3);
    for (int p = 0; p < 3; p++)
        for (int q = 0; q < 3; q++) {
            double *r = rows + 27 * (3 * p + q);
            for (int k = 0; k < 3; k++)
                for (int j = 0; j < 3; j++)
                    for (int m = 0; m < 3; m++)
                        r[9 * k + 3 * j + m] =
                            u1[k] * S2[3 * p + j] * S3[3 * q + m];
        }
}

/* Eq. (11): j = m = 3 and i, l in {1, 2}, with u2^3 = u3^3 = 1. */
void tfti_point_rows4(const double u1[3], const double u2[3],
                      const double u3[3], double rows[4 * 27])
{
    for (int i = 0; i < 2; i++)
        for (int l = 0; l < 2; l++) {
            double *r = rows + 27 * (2 * i + l);
            for (int c = 0; c < 27; c++)
                r[c] = 0.0;
            for (int k = 0; k < 3; k++) {
                r[9 * k + 8] += u1[k] * u2[i] * u3[l];
                r[9 * k + 3 * i + 2] -= u1[k] * u3[l];
                r[9 * k + 6 + l] -= u1[k] * u2[i];
                r[9 * k + 3 * i + l] += u1[k];
            }
        }
}

/* Two orthonormal vectors orthogonal to x, scaled by |x|: W^T W equals
 * [x]_x^T [x]_x = |x|^2 I - x x^T. Built from a Householder reflection. */
static void skew_factor(const double x[3], double W[2][3])
{
    double nrm = sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]), n[3], v[3];
    int k = 0;
    double inrm = 1.0 / nrm;
    for (int i = 0; i < 3; i++)
        n[i] = x[i] * inrm;
    for (int i = 1; i < 3; i++)
        if (fabs(n[i]) > fabs(n[k]))
            k = i;
    for (int i = 0; i < 3; i++)
        v[i] = n[i];
    v[k] += n[k] < 0.0 ? -1.0 : 1.0;
    double f = 2.0 / tfti_dot3(v, v);
    for (int c = 0, w = 0; c < 3; c++) {
        if (c == k)
            continue;
        double fc = f * v[c];
        for (int i = 0; i < 3; i++)
            W[w][i] = nrm * ((i == c ? 1.0 : 0.0) - fc * v[i]);
        w++;
    }
}

/*
 * The 9 rows of eq. (9) have rank 4: replacing [u]_x by its 2 x 3 factor W
 * (W^T W = [u]_x^T [u]_x) gives 4 rows u1^T (x) W2 (x) W3 with exactly the
 * same normal matrix, so the least-squares problem, its R factor and the
 * solution are those of the 9 equations, at 4/9 of the cost.
 */
void tfti_point_rows9_compact(const double u1[3], const double u2[3],
                              const double u3[3], double rows[4 * 27])
{
    double W2[2][3], W3[2][3];
    skew_factor(u2, W2);
    skew_factor(u3, W3);
    for (int a = 0; a < 2; a++)
        for (int b = 0; b < 2; b++) {
            double *r = rows + 27 * (2 * a + b);
            for (int k = 0; k < 3; k++)
                for (int j = 0; j < 3; j++) {
                    double f = u1[k] * W2[a][j];
                    for (int m = 0; m < 3; m++)
                        r[9 * k + 3 * j + m] = f * W3[b][m];
                }
        }
}

/* Eq. (5): u^i l2_j l3_k T_i^{jk} = 0 for the two points q1 of view 1
 * (third coordinate 1 for segment endpoints), weighted by w. */
void tfti_line_rows(const double q1[2][3], const double l2[3],
                    const double l3[3], const double w[2],
                    double rows[2 * 27])
{
    for (int e = 0; e < 2; e++)
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                for (int k = 0; k < 3; k++)
                    rows[27 * e + 9 * i + 3 * j + k] =
                        w[e] * q1[e][i] * l2[j] * l3[k];
}
