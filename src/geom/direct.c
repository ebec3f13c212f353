/* direct.c - Section 5.1, the direct method: least-squares solution of
 * t = H y, restricted to the gauge C y = 0 (y = V' y') so it is unique. */
#include "geom/cameras.h"

int tfti_cameras_direct(const double t[27], const double a4[3],
                        const double b4[3], double P2[12], double P3[12])
{
    double Vp[18 * 15], HV[27 * 15], rhs[27], yp[15], y[18];
    int rc = tfti_constraint_basis(a4, Vp);
    if (rc)
        return rc;
    for (int c = 0; c < 15; c++) { /* column c of H V' */
        double yc[18], tc[27];
        for (int r = 0; r < 18; r++)
            yc[r] = Vp[r + 18 * c];
        tfti_h_apply(a4, b4, yc, tc);
        for (int r = 0; r < 27; r++)
            HV[r + 27 * c] = tc[r];
    }
    for (int r = 0; r < 27; r++)
        rhs[r] = t[r];
    if ((rc = tfti_lstsq_small(27, 15, HV, rhs, yp)) != TFT_OK)
        return rc;
    for (int r = 0; r < 18; r++) {
        y[r] = 0.0;
        for (int c = 0; c < 15; c++)
            y[r] += Vp[r + 18 * c] * yp[c];
    }
    tfti_cameras_from_y(a4, b4, y, P2, P3);
    return TFT_OK;
}
