/*
 * recompute_small.c - the recomputation method (Section 5.2) on a 27 x 27
 * triangle R (|R t| = |A t|) with stack memory only: for fixed epipoles,
 * t = H V' y' with y' the right singular vector of the smallest singular
 * value of R H V'. The same solution as tfti_cameras_recompute (without
 * its refinement against the equations), cheap enough for the many
 * start of the minimisation over the epipoles; its memory is the
 * caller's (TFTI_RECOMPUTE_SMALL_SCRATCH doubles).
 */
#include "geom/cameras.h"

/* Tensor t_c = H y_c of basis vector c of an orthonormal basis y_c of the
 * constraint space (columns of P2 orthogonal to a4; P3 free): any such
 * basis gives the same minimiser, and this one needs no SVD. H V' is
 * then an isometry. */
static void basis_tensor(const double a4[3], const double b4[3],
                         const double U[2][3], int c, double tc[27])
{
    double y[18] = {0.0};
    if (c < 6)
        for (int j = 0; j < 3; j++)
            y[3 * (c / 2) + j] = U[c % 2][j];
    else
        y[3 + c] = 1.0; /* 9 + (c - 6) */
    tfti_h_apply(a4, b4, y, tc);
}

/* B = R H V' (27 x 15, column-major): column c is R t_c. */
static void form_b(const double R[27 * 27], const double a4[3],
                   const double b4[3], double B[27 * 15])
{
    double U[2][3], tc[27];
    tfti_perp_basis(a4, U);
    for (int c = 0; c < 15; c++) {
        basis_tensor(a4, b4, U, c, tc);
        for (int r = 0; r < 27; r++) {
            double acc = 0.0;
            for (int k = 0; k < 27; k++) /* R need not be triangular */
                acc += R[r + 27 * k] * tc[k];
            B[r + 27 * c] = acc;
        }
    }
}

/* y = V' y' (the cameras' coefficients, t = H y) of the basis above. */
static void coefficients(const double a4[3], const double yp[15],
                         double y[18])
{
    double U[2][3];
    tfti_perp_basis(a4, U);
    for (int k = 0; k < 18; k++)
        y[k] = 0.0;
    for (int c = 0; c < 6; c++)
        for (int j = 0; j < 3; j++)
            y[3 * (c / 2) + j] += yp[c] * U[c % 2][j];
    for (int c = 6; c < 15; c++)
        y[3 + c] = yp[c];
}

int tfti_recompute_small(const double R[27 * 27], const double a4[3],
                         const double b4[3], double *scratch, double t[27],
                         double y[18])
{
    double *B = scratch, *Rb = B + 27 * 15, *work = Rb + 15 * 15;
    double *Vt = work + 120, *s = Vt + 15 * 15, yp[15];
    int rc;
    form_b(R, a4, b4, B);
    if (tfti_qr_work_size(15, 27) > 120)
        return TFT_ERR_LAPACK; /* cannot happen: 2 * 4 * 15 */
    for (int k = 0; k < 15 * 15; k++)
        Rb[k] = 0.0;
    /* fold B into a 15 x 15 triangle: same singular values and vectors */
    if ((rc = tfti_qr_update(15, 27, 27, Rb, B, work)) != TFT_OK)
        return rc;
    if ((rc = tfti_svd_small(15, 15, Rb, s, NULL, Vt)) != TFT_OK)
        return rc;
    for (int c = 0; c < 15; c++)
        yp[c] = Vt[14 + 15 * c];
    coefficients(a4, yp, y);
    tfti_h_apply(a4, b4, y, t); /* = H V' y' */
    return TFT_OK;
}
