/* transfer.c - line transfer (eq. 4) and point transfer (eq. 7). */
#include <math.h>
#include "geom/geom.h"

void tfti_transfer_line_raw(const double T[27], const double l2[3],
                            const double l3[3], double l1[3])
{
    for (int i = 0; i < 3; i++) {
        double acc = 0.0;
        for (int j = 0; j < 3; j++)
            for (int k = 0; k < 3; k++)
                acc += l2[j] * l3[k] * T[9 * i + 3 * j + k];
        l1[i] = acc;
    }
}

#ifndef TFT_MINIMAL /* its users are left out of the minimal core */
/* Eq. (7): u3^l ~ u1^k (u2^i T_k^{jl} - u2^j T_k^{il}) for each pair
 * i < j; the pair giving the largest vector is the best conditioned. */
void tfti_transfer_point_raw(const double T[27], const double u1[3],
                             const double u2[3], double u3[3])
{
    static const int pairs[3][2] = {{0, 1}, {0, 2}, {1, 2}};
    double best = -1.0;
    for (int p = 0; p < 3; p++) {
        int i = pairs[p][0], j = pairs[p][1];
        double x[3];
        for (int l = 0; l < 3; l++) {
            x[l] = 0.0;
            for (int k = 0; k < 3; k++)
                x[l] += u1[k] * (u2[i] * T[9 * k + 3 * j + l] -
                                 u2[j] * T[9 * k + 3 * i + l]);
        }
        double nrm = tfti_norm(x, 3);
        if (nrm > best) {
            best = nrm;
            u3[0] = x[0];
            u3[1] = x[1];
            u3[2] = x[2];
        }
    }
}
#endif
