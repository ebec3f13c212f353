/* free_tensor.c - tensor of cameras and change of image coordinates. */
#include <math.h>
#include "api/handle.h"

static double det4(const double r[4][4])
{
    double d = 0.0;
    for (int c = 0; c < 4; c++) { /* expansion along the first row */
        double m[9];
        for (int i = 1, k = 0; i < 4; i++)
            for (int j = 0; j < 4; j++)
                if (j != c)
                    m[k++] = r[i][j];
        d += (c % 2 ? -1.0 : 1.0) * r[0][c] * tfti_det3(m);
    }
    return d;
}

/* T_i^{jk} = (-1)^i det[P1 without row i; P2 row j; P3 row k] (0-based
 * i); for P1 = [I | 0] this is eq. (3). */
int tft_tensor_from_cameras(const double P1[12], const double P2[12],
                            const double P3[12], double T[27])
{
    if (!P1 || !P2 || !P3 || !T)
        return TFT_ERR_INVALID_ARGUMENT;
    if (!tfti_all_finite(P1, 12) || !tfti_all_finite(P2, 12) ||
        !tfti_all_finite(P3, 12))
        return TFT_ERR_NONFINITE;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            for (int k = 0; k < 3; k++) {
                double r[4][4];
                for (int c = 0, row = 0; c < 3; c++)
                    if (c != i) {
                        for (int x = 0; x < 4; x++)
                            r[row][x] = P1[4 * c + x];
                        row++;
                    }
                for (int x = 0; x < 4; x++) {
                    r[2][x] = P2[4 * j + x];
                    r[3][x] = P3[4 * k + x];
                }
                T[9 * i + 3 * j + k] = (i % 2 ? -1.0 : 1.0) * det4(r);
            }
    return tfti_unit_sign(T, 27) ? TFT_OK : TFT_ERR_DEGENERATE;
}

int tft_tensor_transform(const double T[27], const double H1[9],
                         const double H2[9], const double H3[9],
                         double Tout[27])
{
    double H1inv[9], out[27];
    if (!T || !H1 || !H2 || !H3 || !Tout)
        return TFT_ERR_INVALID_ARGUMENT;
    if (!tfti_all_finite(T, 27) || !tfti_all_finite(H1, 9) ||
        !tfti_all_finite(H2, 9) || !tfti_all_finite(H3, 9))
        return TFT_ERR_NONFINITE;
    if (!tfti_inv3(H1, H1inv))
        return TFT_ERR_DEGENERATE;
    tfti_tensor_change(T, H1inv, H2, H3, out); /* eq. (12) */
    if (!tfti_unit_sign(out, 27))
        return TFT_ERR_DEGENERATE;
    for (int i = 0; i < 27; i++)
        Tout[i] = out[i];
    return TFT_OK;
}
