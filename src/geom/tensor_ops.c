/* tensor_ops.c - tensor of cameras (eq. 3) and change of coordinates
 * (eq. 12). */
#include "geom/geom.h"

/* Eq. (3): T_i^{jk} = a_i^j b_4^k - a_4^j b_i^k with P1 = [I | 0],
 * a_i^j = P2[j][i], b_i^k = P3[k][i]. */
void tfti_tensor_of_cameras_I(const double P2[12], const double P3[12],
                              double T[27])
{
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            for (int k = 0; k < 3; k++)
                T[9 * i + 3 * j + k] = P2[4 * j + i] * P3[4 * k + 3] -
                                       P2[4 * j + 3] * P3[4 * k + i];
}

/* Eq. (12) for point coordinate changes x'_v = H_v x_v:
 * T'_i^{jk} = (H1^-1)^r_i H2^j_s H3^k_t T_r^{st}. */
void tfti_tensor_change(const double T[27], const double H1inv[9],
                        const double H2[9], const double H3[9],
                        double out[27])
{
    double a[27], b[27];
    for (int r = 0; r < 3; r++) /* contract t with H3 */
        for (int s = 0; s < 3; s++)
            for (int k = 0; k < 3; k++) {
                double acc = 0.0;
                for (int t = 0; t < 3; t++)
                    acc += H3[3 * k + t] * T[9 * r + 3 * s + t];
                a[9 * r + 3 * s + k] = acc;
            }
    for (int r = 0; r < 3; r++) /* contract s with H2 */
        for (int j = 0; j < 3; j++)
            for (int k = 0; k < 3; k++) {
                double acc = 0.0;
                for (int s = 0; s < 3; s++)
                    acc += H2[3 * j + s] * a[9 * r + 3 * s + k];
                b[9 * r + 3 * j + k] = acc;
            }
    for (int i = 0; i < 3; i++) /* contract r with H1^-1 (covariant) */
        for (int jk = 0; jk < 9; jk++) {
            double acc = 0.0;
            for (int r = 0; r < 3; r++)
                acc += H1inv[3 * r + i] * b[9 * r + jk];
            out[9 * i + jk] = acc;
        }
}
