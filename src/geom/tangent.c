/* tangent.c - local coordinates of a unit 4-vector (a homogeneous point)
 * and of a 3D line, shared by triangulation and the LM. */
#include <math.h>
#include "geom/geom.h"

/* Orthonormal basis (4 x 3, row-major) of the complement of unit X, from
 * a Householder reflection (deterministic, so Jacobian and update agree). */
void tfti_point_tangent(const double X[4], double B[12])
{
    int k = 0;
    double v[4];
    for (int i = 1; i < 4; i++)
        if (fabs(X[i]) > fabs(X[k]))
            k = i;
    for (int i = 0; i < 4; i++)
        v[i] = X[i];
    v[k] += X[k] < 0.0 ? -1.0 : 1.0;
    double f = 2.0 / (v[0] * v[0] + v[1] * v[1] + v[2] * v[2] + v[3] * v[3]);
    for (int c = 0, col = 0; c < 4; c++) {
        if (c == k)
            continue;
        for (int i = 0; i < 4; i++)
            B[3 * i + col] = (i == c ? 1.0 : 0.0) - f * v[i] * v[c];
        col++;
    }
}

/* Two orthonormal 4-vectors N1, N2 orthogonal to the orthonormal pair
 * L = (A, B): Gram-Schmidt of the unit vectors best left by the projector. */
void tfti_line_complement(const double L[8], double N[8])
{
    double cand[4][4], len[4];
    for (int e = 0; e < 4; e++) {
        for (int i = 0; i < 4; i++)
            cand[e][i] = (i == e) - L[e] * L[i] - L[4 + e] * L[4 + i];
        len[e] = cand[e][0] * cand[e][0] + cand[e][1] * cand[e][1] +
                 cand[e][2] * cand[e][2] + cand[e][3] * cand[e][3];
    }
    int first = 0;
    for (int e = 1; e < 4; e++)
        if (len[e] > len[first])
            first = e;
    double n1 = sqrt(len[first]);
    for (int i = 0; i < 4; i++)
        N[i] = cand[first][i] / n1;
    int second = -1;
    double best = -1.0, w[4];
    for (int e = 0; e < 4; e++) {
        if (e == first)
            continue;
        double d = 0.0, t[4], ll = 0.0;
        for (int i = 0; i < 4; i++)
            d += cand[e][i] * N[i];
        for (int i = 0; i < 4; i++) {
            t[i] = cand[e][i] - d * N[i];
            ll += t[i] * t[i];
        }
        if (ll > best) {
            best = ll;
            second = e;
            for (int i = 0; i < 4; i++)
                w[i] = t[i];
        }
    }
    (void)second;
    double n2 = sqrt(best);
    for (int i = 0; i < 4; i++)
        N[4 + i] = w[i] / n2;
}
