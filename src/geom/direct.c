/* direct.c - Section 5.1, the direct method: least-squares solution of
 * t = H y, restricted to the gauge C y = 0 (y = V' y') so it is unique.
 * With unit epipoles and the orthonormal V' of tfti_constraint_basis, H V'
 * has orthonormal columns (|H y|^2 = sum_i |a_i|^2 + |b_i|^2 when every
 * a_i is orthogonal to a4), so the least-squares y' is (H V')^T t: no
 * factorisation is needed. */
#include <math.h>
#include "geom/cameras.h"

static int unit(const double v[3], double u[3])
{
    double n = tfti_norm(v, 3);
    if (!(n > 0.0) || !isfinite(n))
        return 0;
    for (int i = 0; i < 3; i++)
        u[i] = v[i] / n;
    return 1;
}

/* Section 5.2 steps 4-5: C (3 x 18) says column i of P2 is orthogonal to
 * a4, and V' is an orthonormal basis of C's null space; the basis of
 * recompute.c (two unit vectors orthogonal to a4 per column of P2, P3's 9
 * coefficients as they are), written out as a matrix. */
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

int tfti_cameras_direct(const double t[27], const double a4[3],
                        const double b4[3], double P2[12], double P3[12])
{
    double a[3], b[3], Vp[18 * 15], y[18] = {0.0};
    if (!unit(a4, a) || !unit(b4, b))
        return TFT_ERR_DEGENERATE;
    int rc = tfti_constraint_basis(a, Vp);
    if (rc)
        return rc;
    for (int c = 0; c < 15; c++) { /* y += (column c of H V' . t) V'_c */
        double tc[27], yp = 0.0;
        tfti_h_apply(a, b, Vp + 18 * c, tc);
        for (int r = 0; r < 27; r++)
            yp += tc[r] * t[r];
        for (int r = 0; r < 18; r++)
            y[r] += yp * Vp[r + 18 * c];
    }
    tfti_cameras_from_y(a, b, y, P2, P3);
    return TFT_OK;
}
