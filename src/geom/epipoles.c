/*
 * epipoles.c - Proposition 2: every T_i is singular; the left null vectors
 * of T_1, T_2, T_3 have the common perpendicular e21, the right null
 * vectors e31.
 */
#include <math.h>
#include "geom/geom.h"

/* Null vectors of T_i (3x3, rows j, columns k): the right singular
 * vectors of the least singular value of T_i and of its transpose
 * (tfti_svd3: LAPACK's set-up would cost more than the solve here). */
static int null_vectors(const double T[27], double left[9], double right[9])
{
    for (int i = 0; i < 3; i++) {
        double A[9], At[9], s[3], V[9], W[9];
        for (int j = 0; j < 3; j++)
            for (int k = 0; k < 3; k++) {
                A[3 * j + k] = T[9 * i + 3 * j + k];
                At[3 * k + j] = T[9 * i + 3 * j + k];
            }
        if (tfti_svd3(A, s, V) != TFT_OK || tfti_svd3(At, s, W) != TFT_OK)
            return TFT_ERR_LAPACK;
        for (int c = 0; c < 3; c++) {
            left[3 * i + c] = W[3 * c + 2];
            right[3 * i + c] = V[3 * c + 2];
        }
    }
    return TFT_OK;
}

/* Unit vector perpendicular to the three rows of M (row-major 3x3). */
static int common_perpendicular(const double M[9], double e[3])
{
    double s[3], V[9];
    if (tfti_svd3(M, s, V) != TFT_OK)
        return TFT_ERR_LAPACK;
    if (!(s[1] > 1e-10 * s[0])) /* null vectors not spanning a plane */
        return TFT_ERR_DEGENERATE;
    for (int c = 0; c < 3; c++)
        e[c] = V[3 * c + 2];
    return TFT_OK;
}

int tfti_epipoles(const double T[27], double e21[3], double e31[3])
{
    double left[9], right[9];
    int rc = null_vectors(T, left, right);
    if (rc == TFT_OK)
        rc = common_perpendicular(left, e21);
    if (rc == TFT_OK)
        rc = common_perpendicular(right, e31);
    return rc;
}
