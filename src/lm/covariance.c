/*
 * covariance.c - the reduced camera system of the undamped normal
 * equations at the refined state, one feature at a time (cov.h), its
 * pseudo-inverse, and a feature's own blocks by back-substitution.
 */
#include <float.h>
#include <math.h>
#include <string.h>
#include "lm/cov.h"

/* Inverse of the SPD k x k block by Cholesky; 0 if not PD. */
static int chol_inverse(const double *V, int k, double *Vi)
{
    double L[16] = {0.0};
    for (int i = 0; i < k; i++)
        for (int j = 0; j <= i; j++) {
            double s = V[k * i + j];
            for (int m = 0; m < j; m++)
                s -= L[4 * i + m] * L[4 * j + m];
            if (i == j && !(s > 0.0))
                return 0;
            L[4 * i + j] = i == j ? sqrt(s) : s / L[4 * j + j];
        }
    for (int c = 0; c < k; c++) { /* L L^T x = e_c */
        double y[4];
        for (int i = 0; i < k; i++) {
            double s = i == c ? 1.0 : 0.0;
            for (int m = 0; m < i; m++)
                s -= L[4 * i + m] * y[m];
            y[i] = s / L[4 * i + i];
        }
        for (int i = k - 1; i >= 0; i--) {
            double s = y[i];
            for (int m = i + 1; m < k; m++)
                s -= L[4 * m + i] * Vi[k * m + c];
            Vi[k * i + c] = s / L[4 * i + i];
        }
    }
    return 1;
}

/* V^+ of a symmetric PSD block: Cholesky when it is definite, else its
 * eigen-decomposition without the eigenvalues below 1e-12 of the largest
 * (a direction no residual sees has no covariance of its own). */
static void block_pinv(const double *V, int k, double *Vi)
{
    double A[16] = {0.0}, E[16], w[4];
    if (chol_inverse(V, k, Vi))
        return;
    for (int r = 0; r < k; r++)
        for (int c = 0; c < k; c++)
            A[4 * r + c] = V[k * r + c];
    tfti_sym4_eigen(A, E, w);
    for (int r = 0; r < k; r++)
        for (int c = 0; c < k; c++) {
            double acc = 0.0;
            for (int e = 0; e < 4; e++)
                if (w[e] > 1e-12 * w[3])
                    acc += E[4 * r + e] * E[4 * c + e] / w[e];
            Vi[k * r + c] = acc;
        }
}

/* Feature i's terms into b (U accumulates into U24); its cost. */
static double terms(const tfti_lm_problem *lp, const tfti_lm_state *s,
                    size_t i, const double *Bc, double *U24,
                    tfti_lm_block *b)
{
    double g24[24] = {0.0};
    b->U = U24;
    b->gc = g24;
    b->Bc = Bc;
    return i < lp->in->n ? tfti_lm_point_terms(lp, s, i, b)
                         : tfti_lm_line_terms(lp, s, i - lp->in->n, b);
}

void tfti_lm_cov_begin(tfti_lm_cov_sum *a)
{
    memset(a, 0, sizeof *a);
    a->params = 18.0;
}

/* R += W V^+ W^T (lower triangle) for a k x k block; k a constant at
 * each call, so that the loops unroll (as schur.c's). */
static inline void eliminate(const double *W, const double *Vi, int k,
                             double *R)
{
    double Y[18 * 4];
    for (int r = 0; r < 18; r++)
        for (int c = 0; c < k; c++) {
            double acc = 0.0;
            for (int m = 0; m < k; m++)
                acc += W[k * r + m] * Vi[k * m + c];
            Y[k * r + c] = acc;
        }
    for (int r = 0; r < 18; r++)
        for (int c = 0; c <= r; c++) {
            double acc = 0.0;
            for (int m = 0; m < k; m++)
                acc += Y[k * r + m] * W[k * c + m];
            R[18 * r + c] += acc;
        }
}

void tfti_lm_cov_add(const tfti_lm_problem *lp, const tfti_lm_state *s,
                     size_t i, const double *Bc, tfti_lm_cov_sum *a)
{
    tfti_lm_block b;
    double Vi[16];
    const tfti_input *in = lp->in;
    a->cost += terms(lp, s, i, Bc, a->U24, &b);
    block_pinv(b.V, b.k, Vi);
    if (b.k == 3)
        eliminate(b.W, Vi, 3, a->R);
    else
        eliminate(b.W, Vi, 4, a->R);
    a->params += b.k;
    if (i < in->n) {
        a->residuals += 6.0;
        return;
    }
    for (int v = 0; v < 3; v++) /* one per measured point (Appendix C) */
        a->residuals += in->lines[i - in->n].count[v];
}

/* S = Bc^T U24 Bc - R, full (symmetric; R holds its lower triangle). */
static void reduced(tfti_lm_cov_sum *a, const double *Bc, double S[18 * 18])
{
    tfti_lm_project_u24(a->U24, Bc, S);
    for (int c = 0; c < 18; c++)
        for (int r = c; r < 18; r++)
            S[18 * r + c] = S[18 * c + r] = S[18 * r + c] - a->R[18 * r + c];
}

int tfti_lm_cov_cameras(tfti_lm_cov_sum *a, const double *Bc,
                        double C[18 * 18])
{
    /* U and V^T in the sums' place once S is formed (off the stack) */
    double *S = a->S, *U = a->U24, *Vt = a->R, sv[18];
    reduced(a, Bc, S);
    if (!tfti_all_finite(S, 18 * 18))
        return TFT_ERR_DEGENERATE;
    int rc = tfti_svd_small(18, 18, S, sv, U, Vt);
    if (rc)
        return rc;
    if (!(sv[0] > 0.0))
        return TFT_ERR_DEGENERATE;
    /* S^+ = V diag(1 / s) U^T over the numerical rank */
    for (int r = 0; r < 18; r++)
        for (int c = 0; c <= r; c++) {
            double acc = 0.0;
            for (int k = 0; k < 18; k++)
                if (sv[k] > 18.0 * DBL_EPSILON * sv[0])
                    acc += Vt[k + 18 * r] * U[c + 18 * k] / sv[k];
            C[18 * r + c] = C[18 * c + r] = acc; /* symmetric */
        }
    return TFT_OK;
}

int tfti_lm_cov_feature(const tfti_lm_problem *lp, const tfti_lm_state *s,
                        size_t i, const double *Bc, const double C[18 * 18],
                        double *Cii, double *Cic, double U24[24 * 24])
{
    tfti_lm_block b;
    double Vi[16], Z[18 * 4], WV[18 * 4];
    memset(U24, 0, 24 * 24 * sizeof(double));
    terms(lp, s, i, Bc, U24, &b); /* its U is not needed here */
    int k = b.k;
    block_pinv(b.V, k, Vi);
    for (int r = 0; r < 18; r++)
        for (int m = 0; m < k; m++) {
            double z = 0.0, wv = 0.0;
            for (int c = 0; c < 18; c++)
                z += C[18 * r + c] * b.W[k * c + m];
            for (int c = 0; c < k; c++)
                wv += b.W[k * r + c] * Vi[k * c + m];
            Z[k * r + m] = z;  /* C W */
            WV[k * r + m] = wv; /* W V^+ */
        }
    for (int a = 0; a < k; a++)
        for (int r = 0; r < 18; r++) {
            double acc = 0.0;
            for (int m = 0; m < k; m++)
                acc += Vi[k * a + m] * Z[k * r + m];
            Cic[18 * a + r] = -acc;
        }
    for (int a = 0; a < k; a++)
        for (int c = 0; c < k; c++) {
            double acc = Vi[k * a + c];
            for (int r = 0; r < 18; r++)
                acc -= Cic[18 * a + r] * WV[k * r + c];
            Cii[k * a + c] = acc;
        }
    return k;
}
