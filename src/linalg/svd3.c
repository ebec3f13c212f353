/*
 * svd3.c - the SVD of a 3 x 3 matrix by one-sided Jacobi (Hestenes):
 * plane rotations make the columns of A V orthogonal; their norms are the
 * singular values and V the right singular vectors, each to about eps
 * relative to its own size (the accuracy of an SVD, not of an eigenvalue
 * problem of A^T A, which would square the conditioning). For 3 x 3 it
 * costs a few hundred flops against LAPACK's dgesvd set-up of tens of
 * thousands of instructions, and it runs several times per solve.
 */
#include <float.h>
#include <math.h>
#include "linalg/linalg.h"

#define SWEEPS 30

/* Rotate columns p, q of the row-major 3 x 3 B (and V) to orthogonal;
 * returns 1 if they were not orthogonal to rounding already. */
static int rotate(double B[9], double V[9], int p, int q)
{
    double a = 0.0, b = 0.0, g = 0.0;
    for (int r = 0; r < 3; r++) {
        a += B[3 * r + p] * B[3 * r + p];
        b += B[3 * r + q] * B[3 * r + q];
        g += B[3 * r + p] * B[3 * r + q];
    }
    if (!(fabs(g) > DBL_EPSILON * sqrt(a) * sqrt(b)))
        return 0;
    double z = (b - a) / (2.0 * g);
    double t = (z >= 0.0 ? 1.0 : -1.0) / (fabs(z) + sqrt(1.0 + z * z));
    double c = 1.0 / sqrt(1.0 + t * t), s = c * t;
    for (int r = 0; r < 3; r++) {
        double x = B[3 * r + p], y = B[3 * r + q];
        B[3 * r + p] = c * x - s * y;
        B[3 * r + q] = s * x + c * y;
        x = V[3 * r + p];
        y = V[3 * r + q];
        V[3 * r + p] = c * x - s * y;
        V[3 * r + q] = s * x + c * y;
    }
    return 1;
}

int tfti_svd3(const double A[9], double s[3], double V[9])
{
    double B[9], w[3], big = 0.0;
    int order[3] = {0, 1, 2}, e = 0;
    if (!tfti_all_finite(A, 9))
        return TFT_ERR_LAPACK;
    for (int k = 0; k < 9; k++)
        big = fmax(big, fabs(A[k]));
    if (big > 0.0)
        frexp(big, &e); /* scaled by 2^-e: exact, and no overflow below */
    for (int k = 0; k < 9; k++) {
        B[k] = ldexp(A[k], -e);
        V[k] = k % 4 == 0 ? 1.0 : 0.0;
    }
    /* quadratic convergence: a few sweeps; the bound only guards the loop */
    for (int sweep = 0, moved = 1; moved && sweep < SWEEPS; sweep++)
        moved = rotate(B, V, 0, 1) | rotate(B, V, 0, 2) | rotate(B, V, 1, 2);
    for (int c = 0; c < 3; c++)
        w[c] = sqrt(B[c] * B[c] + B[3 + c] * B[3 + c] + B[6 + c] * B[6 + c]);
    for (int i = 0; i < 2; i++) /* descending */
        for (int j = i + 1; j < 3; j++)
            if (w[order[j]] > w[order[i]]) {
                int t = order[i];
                order[i] = order[j];
                order[j] = t;
            }
    double W[9];
    for (int k = 0; k < 9; k++)
        W[k] = V[k];
    for (int c = 0; c < 3; c++) {
        s[c] = ldexp(w[order[c]], e);
        for (int r = 0; r < 3; r++)
            V[3 * r + c] = W[3 * r + order[c]];
    }
    return TFT_OK;
}
