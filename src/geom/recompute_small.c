/*
 * recompute_small.c - the recomputation method (Section 5.2) on a 27 x 27
 * triangle R (|R t| = |A t|) with stack memory only: for fixed epipoles,
 * t = H V' y' with y' the right singular vector of the smallest singular
 * value of R H V'. The same solution as tfti_cameras_recompute (without
 * its refinement against the equations), cheap enough for the many
 * evaluations of the minimisation over the epipoles: near a known tensor
 * (ref) y' comes from a few steps of inverse iteration, else from an SVD.
 */
#include <math.h>
#include "geom/cameras.h"

/* Tensors t_c = H y_c of an orthonormal basis y_c of the constraint space
 * (columns of P2 orthogonal to a4; P3 free): any such basis gives the same
 * minimiser, and this one needs no SVD. H V' is then an isometry. */
static void basis_tensors(const double a4[3], const double b4[3],
                          double tc[15 * 27])
{
    double U[2][3];
    tfti_perp_basis(a4, U);
    for (int c = 0; c < 15; c++) {
        double y[18] = {0.0};
        if (c < 6)
            for (int j = 0; j < 3; j++)
                y[3 * (c / 2) + j] = U[c % 2][j];
        else
            y[3 + c] = 1.0; /* 9 + (c - 6) */
        tfti_h_apply(a4, b4, y, tc + 27 * c);
    }
}

/* B = R H V' (27 x 15, column-major): column c is R t_c. */
static void form_b(const double R[27 * 27], const double tc[15 * 27],
                   double B[27 * 15])
{
    for (int c = 0; c < 15; c++)
        for (int r = 0; r < 27; r++) {
            double acc = 0.0;
            for (int k = 0; k < 27; k++)
                acc += R[r + 27 * k] * tc[27 * c + k];
            B[r + 27 * c] = acc;
        }
}

/* Smallest right singular vector y of the upper triangle Rb (15 x 15,
 * column-major) by inverse iteration from y (y <- Rb^-1 Rb^-T y): a few
 * solves when y starts near it. 0 if it did not settle in 30 steps. */
static int inverse_iteration(const double Rb[15 * 15], double y[15])
{
    for (int it = 0; it < 30; it++) {
        double x[15], d = 0.0;
        for (int i = 0; i < 15; i++) { /* Rb^T x = y: forward */
            double acc = y[i];
            for (int k = 0; k < i; k++)
                acc -= Rb[k + 15 * i] * x[k];
            x[i] = acc / Rb[i + 15 * i];
        }
        for (int i = 14; i >= 0; i--) { /* Rb x' = x: backward */
            double acc = x[i];
            for (int k = i + 1; k < 15; k++)
                acc -= Rb[i + 15 * k] * x[k];
            x[i] = acc / Rb[i + 15 * i];
        }
        double n = tfti_norm(x, 15);
        if (!(n > 0.0) || !isfinite(n))
            return 0;
        for (int i = 0; i < 15; i++) {
            x[i] /= n;
            d = fmax(d, fabs(x[i] - y[i]));
            y[i] = x[i];
        }
        if (d <= 1e-15)
            return 1;
    }
    return 0;
}

/* y from the SVD of Rb (destroyed). */
static int smallest_svd(double Rb[15 * 15], double y[15])
{
    double s[15], Vt[15 * 15];
    int rc = tfti_svd_small(15, 15, Rb, s, NULL, Vt);
    for (int c = 0; !rc && c < 15; c++)
        y[c] = Vt[14 + 15 * c];
    return rc;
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
                         const double b4[3], const double *ref,
                         double t[27], double *y18)
{
    double tc[15 * 27], B[27 * 15], Rb[15 * 15] = {0.0}, y[15];
    double work[120];
    int rc = TFT_OK, done = 0;
    basis_tensors(a4, b4, tc);
    form_b(R, tc, B);
    if (tfti_qr_work_size(15, 27) > sizeof work / sizeof work[0])
        return TFT_ERR_LAPACK; /* cannot happen: 2 * 4 * 15 */
    /* fold B into a 15 x 15 triangle: same singular values and vectors */
    if ((rc = tfti_qr_update(15, 27, 27, Rb, B, work)) != TFT_OK)
        return rc;
    if (ref) { /* start from ref's coordinates (H V' is an isometry) */
        for (int c = 0; c < 15; c++) {
            y[c] = 0.0;
            for (int k = 0; k < 27; k++)
                y[c] += tc[27 * c + k] * ref[k];
        }
        double n = tfti_norm(y, 15);
        if (n > 0.5) {
            tfti_scale(y, 15, 1.0 / n);
            done = inverse_iteration(Rb, y);
        }
    }
    if (!done && (rc = smallest_svd(Rb, y)) != TFT_OK)
        return rc;
    for (int k = 0; k < 27; k++) {
        t[k] = 0.0;
        for (int c = 0; c < 15; c++)
            t[k] += y[c] * tc[27 * c + k];
    }
    if (y18)
        coefficients(a4, y, y18);
    return TFT_OK;
}
