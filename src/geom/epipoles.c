/*
 * epipoles.c - Proposition 2: every T_i is singular; the left null vectors
 * of T_1, T_2, T_3 have the common perpendicular e21, the right null
 * vectors e31.
 */
#include <math.h>
#include "geom/geom.h"

/* Null vectors of T_i (3x3, rows j, columns k) by SVD. */
static int null_vectors(const double T[27], double left[9], double right[9])
{
    for (int i = 0; i < 3; i++) {
        double A[9], s[3], U[9], Vt[9];
        for (int j = 0; j < 3; j++)
            for (int k = 0; k < 3; k++)
                A[j + 3 * k] = T[9 * i + 3 * j + k]; /* column-major */
        if (tfti_svd_small(3, 3, A, s, U, Vt) != TFT_OK)
            return TFT_ERR_LAPACK;
        for (int c = 0; c < 3; c++) {
            left[3 * i + c] = U[c + 3 * 2];   /* column 3 of U */
            right[3 * i + c] = Vt[2 + 3 * c]; /* row 3 of Vt */
        }
    }
    return TFT_OK;
}

/* Unit vector perpendicular to the three rows of M (row-major 3x3). */
static int common_perpendicular(const double M[9], double e[3])
{
    double A[9], s[3], Vt[9];
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++)
            A[r + 3 * c] = M[3 * r + c];
    if (tfti_svd_small(3, 3, A, s, NULL, Vt) != TFT_OK)
        return TFT_ERR_LAPACK;
    if (!(s[1] > 1e-10 * s[0])) /* null vectors not spanning a plane */
        return TFT_ERR_DEGENERATE;
    for (int c = 0; c < 3; c++)
        e[c] = Vt[2 + 3 * c];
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
