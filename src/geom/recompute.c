/*
 * recompute.c - Section 5.2, the recomputation method: with the epipoles
 * fixed, minimise |A H V' y'| over |y'| = 1, y = V' y'. Since R^T R =
 * A^T A, |A z| = |R z| and the triangle R stands in for A (its rounding
 * removed by refine_yp).
 */
#include "geom/cameras.h"

#define R_ROWS 27 /* rows of R */

/* (R H V')(:, c) for the 27 x 27 column-major triangle R. */
static void form_mhv(const tfti_sys *s, const double a4[3],
                     const double b4[3], const double *Vp, double *mhv,
                     double *mh)
{
    const size_t h = R_ROWS, ld = 27;
    const double *M = tfti_sys_matrix(s);
    for (size_t r = 0; r < h; r++) {
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++) {
                double ya = 0.0, yb = 0.0;
                for (int k = 0; k < 3; k++) { /* H's two entries per t */
                    ya += M[r + ld * (size_t)(9 * i + 3 * j + k)] * b4[k];
                    yb -= M[r + ld * (size_t)(9 * i + 3 * k + j)] * a4[k];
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

/* y = V' y' and t = H y. */
static void expand(const double a4[3], const double b4[3], const double *Vp,
                   const double yp[15], double y[18], double t[27])
{
    for (int r = 0; r < 18; r++) {
        y[r] = 0.0;
        for (int c = 0; c < 15; c++)
            y[r] += Vp[r + 18 * c] * yp[c];
    }
    tfti_h_apply(a4, b4, y, t);
}

/* (H V')^T g: H^T g by eq. (3)'s two terms, then V'^T. */
static void project_back(const double a4[3], const double b4[3],
                         const double *Vp, const double g[27], double q[15])
{
    double hg[18] = {0.0};
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            for (int k = 0; k < 3; k++) {
                hg[3 * i + j] += g[9 * i + 3 * j + k] * b4[k];
                hg[9 + 3 * i + k] -= g[9 * i + 3 * j + k] * a4[j];
            }
    for (int c = 0; c < 15; c++) {
        q[c] = 0.0;
        for (int r = 0; r < 18; r++)
            q[c] += Vp[r + 18 * c] * hg[r];
    }
}

/* With R from the normal matrix: correct y' against the equations as in
 * refine_null.c. H V' is an isometry (unit epipoles, columns of P2
 * orthogonal to e21), so R H V' has the eigenvalues of (A H V')^T A H V'
 * plus the same shift. */
static void refine_yp(const tfti_sys *s, const double a4[3],
                      const double b4[3], const double *Vp, const double sv[15],
                      const double Wt[15 * 15], double yp[15])
{
    for (int pass = 0; pass < 1; pass++) {
        double y[18], t[27], g[27], q[15], d[15] = {0.0};
        expand(a4, b4, Vp, yp, y, t);
        double lambda = tfti_normal_apply(s, t, g);
        project_back(a4, b4, Vp, g, q);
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
}

/* The heap block: R H V' and R H (27 x 15, 27 x 18), V' (18 x 15) and the
 * SVD's V^T (15 x 15); 11 KB that embedded threads' stacks need not hold. */
#define BLOCK_DOUBLES (R_ROWS * 33 + 18 * 15 + 15 * 15)

int tfti_cameras_recompute(const tfti_ctx *c, const tfti_sys *s,
                           const double a4[3], const double b4[3],
                           double P2[12], double P3[12])
{
    double sv[15], yp[15], y[18], t[27], *buf, *Vp, *Wt;
    size_t h = R_ROWS;
    if (!(buf = tfti_alloc(c, BLOCK_DOUBLES * sizeof(double))))
        return TFT_ERR_NOMEM;
    Vp = buf + h * 33;
    Wt = Vp + 18 * 15;
    int rc = tfti_constraint_basis(a4, Vp);
    if (!rc) {
        form_mhv(s, a4, b4, Vp, buf, buf + 15 * h);
        rc = tfti_svd_vt(c, (int)h, 15, buf, sv, Wt); /* step 6, jobu='N' */
    }
    if (!rc) {
        for (int k = 0; k < 15; k++)
            yp[k] = Wt[14 + 15 * k];
        if (s->mode == TFTI_SYS_GRAM)
            refine_yp(s, a4, b4, Vp, sv, Wt, yp);
        expand(a4, b4, Vp, yp, y, t); /* step 7: y = V' y' */
        tfti_cameras_from_y(a4, b4, y, P2, P3);
    }
    tfti_free(c, buf, BLOCK_DOUBLES * sizeof(double));
    return rc;
}

void tfti_recompute_workspace(tfti_wsum *w)
{
    tfti_wsum_doubles(w, BLOCK_DOUBLES);
    tfti_wsum_doubles(w, tfti_svd_vt_lwork(R_ROWS, 15));
}
