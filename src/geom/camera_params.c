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
 * a4; V' = the last 15 right singular vectors of C. */
int tfti_constraint_basis(const double a4[3], double Vp[18 * 15])
{
    double C[3 * 18] = {0.0}, s[3], Vt[18 * 18];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            C[i + 3 * (3 * i + j)] = a4[j]; /* column-major 3 x 18 */
    int rc = tfti_svd_small(3, 18, C, s, NULL, Vt);
    if (rc)
        return rc;
    for (int c = 0; c < 15; c++)
        for (int r = 0; r < 18; r++)
            Vp[r + 18 * c] = Vt[(3 + c) + 18 * r];
    return TFT_OK;
}
