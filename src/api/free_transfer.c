/* free_transfer.c - point (eq. 7) and line (eq. 4) transfer. */
#include <math.h>
#include "internal.h"

int tft_transfer_point(const double T[27], const double x1[2],
                       const double x2[2], double x3[2])
{
    if (!T || !x1 || !x2 || !x3)
        return TFT_ERR_INVALID_ARGUMENT;
    if (!tfti_all_finite(T, 27) || !tfti_all_finite(x1, 2) ||
        !tfti_all_finite(x2, 2))
        return TFT_ERR_NONFINITE;
    double u1[3] = {x1[0], x1[1], 1.0}, u2[3] = {x2[0], x2[1], 1.0}, u3[3];
    tfti_transfer_point_raw(T, u1, u2, u3);
    double n = tfti_norm(u3, 3);
    /* vanishing relative to its inputs: x1, x2 on the baseline (epipoles) */
    double scale = tfti_norm(T, 27) * tfti_norm(u1, 3) * tfti_norm(u2, 3);
    if (!(n > 1e-10 * scale) || !(fabs(u3[2]) > 1e-14 * n))
        return TFT_ERR_DEGENERATE;
    x3[0] = u3[0] / u3[2];
    x3[1] = u3[1] / u3[2];
    return TFT_OK;
}

int tft_transfer_line(const double T[27], const double l2[3],
                      const double l3[3], double l1[3])
{
    double out[3];
    if (!T || !l2 || !l3 || !l1)
        return TFT_ERR_INVALID_ARGUMENT;
    if (!tfti_all_finite(T, 27) || !tfti_all_finite(l2, 3) ||
        !tfti_all_finite(l3, 3))
        return TFT_ERR_NONFINITE;
    tfti_transfer_line_raw(T, l2, l3, out);
    double n = tfti_norm(out, 3);
    if (!(n > 0.0))
        return TFT_ERR_DEGENERATE;
    for (int i = 0; i < 3; i++)
        l1[i] = out[i] / n;
    return TFT_OK;
}
