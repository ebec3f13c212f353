/* free_transfer.c - point (eq. 7) and line (eq. 4) transfer. */
#include <float.h>
#include <math.h>
#include "api/handle.h"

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

/* x (homogeneous: its scale is free) scaled to unit norm, so that
 * products of huge or tiny entries neither overflow nor underflow. A
 * subnormal norm has lost digits: x is scaled up (exactly) first. */
static int unit_copy(const double *x, size_t n, double *out)
{
    double nrm = tfti_norm(x, n), up = nrm < DBL_MIN ? 0x1p600 : 1.0;
    if (!(nrm > 0.0))
        return 0;
    for (size_t i = 0; i < n; i++)
        out[i] = x[i] * up; /* exact */
    nrm = tfti_norm(out, n);
    for (size_t i = 0; i < n; i++)
        out[i] /= nrm;
    return 1;
}

int tft_transfer_line(const double T[27], const double l2[3],
                      const double l3[3], double l1[3])
{
    double out[3], Tu[27], a[3], b[3];
    if (!T || !l2 || !l3 || !l1)
        return TFT_ERR_INVALID_ARGUMENT;
    if (!tfti_all_finite(T, 27) || !tfti_all_finite(l2, 3) ||
        !tfti_all_finite(l3, 3))
        return TFT_ERR_NONFINITE;
    if (!unit_copy(T, 27, Tu) || !unit_copy(l2, 3, a) || !unit_copy(l3, 3, b))
        return TFT_ERR_DEGENERATE;
    tfti_transfer_line_raw(Tu, a, b, out);
    return unit_copy(out, 3, l1) ? TFT_OK : TFT_ERR_DEGENERATE;
}
