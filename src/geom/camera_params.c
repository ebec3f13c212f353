/* camera_params.c - the linear map t = H y of eq. (3) and the gauge
 * constraints C y = 0 of Section 5.2. */
#include "geom/cameras.h"

void tfti_h_apply(const double a4[3], const double b4[3], const double y[18],
                  double t[27])
{
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            for (int k = 0; k < 3; k++)
                t[9 * i + 3 * j + k] =
                    y[3 * i + j] * b4[k] - a4[j] * y[9 + 3 * i + k];
}

void tfti_cameras_from_y(const double a4[3], const double b4[3],
                         const double y[18], double P2[12], double P3[12])
{
    for (int r = 0; r < 3; r++) {
        for (int i = 0; i < 3; i++) {
            P2[4 * r + i] = y[3 * i + r];
            P3[4 * r + i] = y[9 + 3 * i + r];
        }
        P2[4 * r + 3] = a4[r];
        P3[4 * r + 3] = b4[r];
    }
}

/* Section 5.2 steps 4-5: C (3 x 18) says column i of P2 is orthogonal to
 * a4, and V' is an orthonormal basis of C's null space. The paper takes
 * the last 15 right singular vectors of C; C's rows have disjoint
 * supports, so the basis is written down instead (any orthonormal basis
 * gives the same minimiser, y = V' y'): for each column of P2 two unit
 * vectors orthogonal to a4, and P3's 9 coefficients as they are. */
int tfti_constraint_basis(const double a4[3], double Vp[18 * 15])
{
    double U[2][3], n = tfti_norm(a4, 3), a[3];
    if (!(n > 0.0))
        return TFT_ERR_DEGENERATE;
    for (int j = 0; j < 3; j++)
        a[j] = a4[j] / n;
    tfti_perp_basis(a, U);
    for (int k = 0; k < 18 * 15; k++)
        Vp[k] = 0.0;
    for (int c = 0; c < 6; c++)
        for (int j = 0; j < 3; j++)
            Vp[3 * (c / 2) + j + 18 * c] = U[c % 2][j];
    for (int c = 6; c < 15; c++)
        Vp[3 + c + 18 * c] = 1.0;
    return TFT_OK;
}
