/*
 * covariance.c - a feature's own blocks of the covariance by
 * back-substitution (cov.h), and the pseudo-inverse of its V.
 */
#include <math.h>
#include <string.h>
#include "lm/cov.h"

/* Inverse of the SPD k x k block by Cholesky; 0 if not PD. Inlined with
 * k a constant (tfti_lm_block_pinv), so that its loops unroll. */
static inline int chol_inverse(const double *V, int k, double *Vi)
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

/* Cholesky when V is definite, else its eigen-decomposition (cov.h). */
void tfti_lm_block_pinv(const double *V, int k, double *Vi)
{
    double A[16] = {0.0}, E[16], w[4];
    if (k == 3 ? chol_inverse(V, 3, Vi) : chol_inverse(V, 4, Vi))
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

/* Feature i's terms into b in the 18 gauge-free coordinates (its U into
 * the scratch U24); its cost. */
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

int tfti_lm_cov_feature(const tfti_lm_problem *lp, const tfti_lm_state *s,
                        size_t i, const double *Bc, const double C[18 * 18],
                        double *Cii, double *Cic, double U24[24 * 24])
{
    tfti_lm_block b;
    double Vi[16], Z[18 * 4], WV[18 * 4];
    memset(U24, 0, 24 * 24 * sizeof(double));
    terms(lp, s, i, Bc, U24, &b); /* its U is not needed here */
    int k = b.k;
    tfti_lm_block_pinv(b.V, k, Vi);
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
