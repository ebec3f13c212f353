/* camera_params.c - the linear map t = H y of eq. (3) and the cameras of
 * its coefficients y. */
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
