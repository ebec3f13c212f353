/* free_epipolar.c - epipoles (Proposition 2) and fundamental matrices
 * (eq. 15) of a given tensor. */
#include <math.h>
#include "api/handle.h"

static int check_tensor(const double T[27])
{
    if (!T)
        return TFT_ERR_INVALID_ARGUMENT;
    if (!tfti_all_finite(T, 27))
        return TFT_ERR_NONFINITE;
    return tfti_norm(T, 27) > 0.0 ? TFT_OK : TFT_ERR_DEGENERATE;
}

static void affine_scale(double e[3])
{
    double n = tfti_norm(e, 3);
    tfti_scale(e, 3, fabs(e[2]) > 1e-12 * n ? 1.0 / e[2] : 1.0 / n);
}

int tft_epipoles_from_tensor(const double T[27], double e21[3],
                             double e31[3])
{
    double a[3], b[3];
    int rc = check_tensor(T);
    if (rc)
        return rc;
    if (!e21 || !e31)
        return TFT_ERR_INVALID_ARGUMENT;
    if ((rc = tfti_epipoles(T, a, b)) != TFT_OK)
        return rc;
    affine_scale(a);
    affine_scale(b);
    for (int i = 0; i < 3; i++) {
        e21[i] = a[i];
        e31[i] = b[i];
    }
    return TFT_OK;
}

int tft_fundamental_from_tensor(const double T[27], double F21[9],
                                double F31[9])
{
    double a[3], b[3], F2[9], F3[9];
    int rc = check_tensor(T);
    if (rc)
        return rc;
    if (!F21 || !F31)
        return TFT_ERR_INVALID_ARGUMENT;
    if ((rc = tfti_epipoles(T, a, b)) != TFT_OK)
        return rc;
    tfti_fundamental(T, a, b, F2, F3);
    if (!tfti_unit_sign(F2, 9) || !tfti_unit_sign(F3, 9))
        return TFT_ERR_DEGENERATE;
    for (int i = 0; i < 9; i++) {
        F21[i] = F2[i];
        F31[i] = F3[i];
    }
    return TFT_OK;
}
