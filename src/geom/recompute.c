/*
 * recompute.c - Section 5.2, the recomputation method: with the epipoles
 * fixed, minimise |A H V' y'| over |y'| = 1, y = V' y'. Since R^T R =
 * A^T A, |A z| = |R z| and a 27 x 27 R stands in for A. Two forms share
 * the basis V' and the product R H V': the pipeline's (dgesvd on heap
 * memory, refined against the equations in the normal-matrix mode) and a
 * stack-only one for the many starts of the minimisation over the
 * epipoles and the robust minimal models. The pipeline's also finishes
 * from the stack form's SVD: the default's alternative cameras, at the
 * epipoles the minimisation started from, without a second dgesvd (10-13
 * % of a solve of 7-54 correspondences, in instructions).
 */
#include "geom/cameras.h"

/* y += w V'_c: column c of an orthonormal basis V' of the constraint space
 * of steps 4-5 (columns of P2 orthogonal to a4 by U = tfti_perp_basis(a4),
 * P3's 9 coefficients free). The paper takes C's last 15 right singular
 * vectors; any orthonormal basis gives the same minimiser and this one
 * needs no SVD. With unit epipoles H V' is an isometry. */
static void add_basis(const double U[2][3], int c, double w, double y[18])
{
    if (c < 6)
        for (int j = 0; j < 3; j++)
            y[3 * (c / 2) + j] += w * U[c % 2][j];
    else
        y[3 + c] += w; /* 9 + (c - 6) */
}

/* B = X H V' for the n x 27 X (column-major, ld n; n x 15 B): column c is
 * X t_c, t_c = H V'_c, over t_c's 9 or 3 non-zero entries. */
static void times_hv(const double *X, size_t n, const double a4[3],
                     const double b4[3], const double U[2][3], double *B)
{
    for (int c = 0; c < 15; c++) {
        double y[18] = {0.0}, tc[27], *b = B + n * (size_t)c;
        add_basis(U, c, 1.0, y);
        tfti_h_apply(a4, b4, y, tc);
        for (size_t r = 0; r < n; r++)
            b[r] = 0.0;
        for (int k = 0; k < 27; k++)
            if (tc[k] != 0.0)
                for (size_t r = 0; r < n; r++)
                    b[r] += X[r + n * (size_t)k] * tc[k];
    }
}

/* Step 7: y = V' y' and t = H y. */
static void expand(const double a4[3], const double b4[3],
                   const double U[2][3], const double yp[15], double y[18],
                   double t[27])
{
    for (int k = 0; k < 18; k++)
        y[k] = 0.0;
    for (int c = 0; c < 15; c++)
        add_basis(U, c, yp[c], y);
    tfti_h_apply(a4, b4, y, t);
}

/* With R from the normal matrix: correct y' against the equations as in
 * refine_null.c. H V' is an isometry (unit epipoles, columns of P2
 * orthogonal to e21), so R H V' has the eigenvalues of (A H V')^T A H V'
 * plus the same shift. */
static void refine_yp(const tfti_sys *s, const double a4[3],
                      const double b4[3], const double U[2][3],
                      const double sv[15], const double Wt[15 * 15],
                      double yp[15], double y[18], double t[27])
{
    double g[27], q[15], d[15] = {0.0}; /* y, t: work (one frame less) */
    expand(a4, b4, U, yp, y, t);
    double lambda = tfti_normal_apply(s, t, g);
    times_hv(g, 1, a4, b4, U, q); /* q = (H V')^T g */
    for (int k = 0; k < 14; k++) {
        double wr = 0.0, gap = sv[k] * sv[k] - s->shift - lambda;
        for (int c = 0; c < 15; c++)
            wr += Wt[k + 15 * c] * (q[c] - lambda * yp[c]);
        if (gap > 0.0)
            for (int c = 0; c < 15; c++)
                d[c] -= Wt[k + 15 * c] * wr / gap;
    }
    for (int c = 0; c < 15; c++)
        yp[c] += d[c];
    tfti_scale(yp, 15, 1.0 / tfti_norm(yp, 15));
}

/* The heap block: R H V' (27 x 15) and the SVD's V^T (15 x 15); 5 KB that
 * embedded threads' stacks need not hold. */
#define BLOCK_DOUBLES (27 * 15 + 15 * 15)

/* Steps 6-7: with svd, from it; else dgesvd on R H V'. */
int tfti_cameras_recompute(const tfti_ctx *c, const tfti_sys *s,
                           const double a4[3], const double b4[3],
                           const double *svd, double P2[12], double P3[12])
{
    double U[2][3], sv[15], yp[15], y[18], t[27], *B = NULL;
    const double *Wt = svd, *svs = svd ? svd + 15 * 15 : sv;
    int rc = TFT_OK;
    if (!(tfti_norm(a4, 3) > 0.0))
        return TFT_ERR_DEGENERATE;
    tfti_perp_basis(a4, U);
    if (!svd) { /* c is used only here */
        if (!(B = tfti_alloc(c, BLOCK_DOUBLES * sizeof(double))))
            return TFT_ERR_NOMEM;
        times_hv(tfti_sys_matrix(s), 27, a4, b4, U, B);
        rc = tfti_svd_vt(c, 27, 15, B, sv, B + 27 * 15); /* step 6, jobu='N' */
        Wt = B + 27 * 15;
    }
    if (!rc) {
        for (int k = 0; k < 15; k++)
            yp[k] = Wt[14 + 15 * k];
        if (s->mode == TFTI_SYS_GRAM)
            refine_yp(s, a4, b4, U, svs, Wt, yp, y, t);
        expand(a4, b4, U, yp, y, t);
        tfti_cameras_from_y(a4, b4, y, P2, P3);
    }
    tfti_free(c, B, BLOCK_DOUBLES * sizeof(double)); /* B NULL: nothing */
    return rc;
}

void tfti_recompute_workspace(tfti_wsum *w)
{
    tfti_wsum_doubles(w, BLOCK_DOUBLES);
    tfti_wsum_doubles(w, tfti_svd_vt_lwork(27, 15));
}

int tfti_recompute_small(const double R[27 * 27], const double a4[3],
                         const double b4[3], double *scratch, double t[27],
                         double y[18])
{
    double *B = scratch, *Rb = B + 27 * 15, *work = Rb + 15 * 15;
    double *Vt = scratch + TFTI_RECOMPUTE_SMALL_VT, *s = Vt + 15 * 15;
    double U[2][3], yp[15];
    int rc;
    tfti_perp_basis(a4, U);
    times_hv(R, 27, a4, b4, U, B); /* R need not be triangular */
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
    expand(a4, b4, U, yp, y, t); /* t = H V' y' */
    return TFT_OK;
}
