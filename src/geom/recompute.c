/*
 * recompute.c - Section 5.2, the recomputation method: with the epipoles
 * fixed, minimise |A H V' y'| over |y'| = 1, y = V' y'. Since R^T R =
 * A^T A, |A z| = |R z| and the triangle R stands in for A.
 */
#include "geom/cameras.h"

/* (M H V')(:, c) for the h x 27 column-major M. */
static void form_mhv(const tfti_sys *s, const double a4[3],
                     const double b4[3], const double *Vp, double *mhv,
                     double *mh)
{
    size_t h = tfti_sys_height(s), ld = s->ld;
    for (size_t r = 0; r < h; r++) {
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++) {
                double ya = 0.0, yb = 0.0;
                for (int k = 0; k < 3; k++) { /* H's two entries per t */
                    ya += s->M[r + ld * (size_t)(9 * i + 3 * j + k)] * b4[k];
                    yb -= s->M[r + ld * (size_t)(9 * i + 3 * k + j)] * a4[k];
                }
                mh[r + h * (size_t)(3 * i + j)] = ya;
                mh[r + h * (size_t)(9 + 3 * i + j)] = yb;
            }
    }
    for (int c = 0; c < 15; c++)
        for (size_t r = 0; r < h; r++) {
            double acc = 0.0;
            for (int y = 0; y < 18; y++)
                acc += mh[r + h * (size_t)y] * Vp[y + 18 * c];
            mhv[r + h * (size_t)c] = acc;
        }
}

int tfti_cameras_recompute(tft_problem *p, const tfti_sys *s,
                           const double a4[3], const double b4[3],
                           double P2[12], double P3[12])
{
    double Vp[18 * 15], sv[15], Vt[15 * 15], y[18];
    size_t h = tfti_sys_height(s);
    int rc = tfti_constraint_basis(a4, Vp);
    if (rc)
        return rc;
    size_t bytes = tfti_mul(h, 33 * sizeof(double));
    double *buf = tfti_alloc(p, bytes);
    if (!buf)
        return TFT_ERR_NOMEM;
    form_mhv(s, a4, b4, Vp, buf, buf + 15 * h);
    rc = tfti_svd_vt(p, (int)h, 15, buf, sv, Vt); /* step 6, jobu = 'N' */
    tfti_free(p, buf, bytes);
    if (rc)
        return rc;
    for (int r = 0; r < 18; r++) { /* step 7: y = V' y' */
        y[r] = 0.0;
        for (int c = 0; c < 15; c++)
            y[r] += Vp[r + 18 * c] * Vt[14 + 15 * c];
    }
    tfti_cameras_from_y(a4, b4, y, P2, P3);
    return TFT_OK;
}
