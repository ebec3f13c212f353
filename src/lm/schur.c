/*
 * schur.c - the damped normal equations [U W; W^T V] d = -[gc; g] solved by
 * eliminating every point (3x3) and line (4x4) block:
 *   (U - sum W_i V_i^-1 W_i^T) dc = -gc + sum W_i V_i^-1 g_i,
 *   d_i = -V_i^-1 (g_i + W_i^T dc),
 * so a step costs O(points + lines) time and memory.
 */
#include <math.h>
#include <string.h>
#include "lm/lm.h"

/* Marquardt damping: (1 + lambda) on the diagonal, with a floor. */
static double damped(double d, double lambda)
{
    return d + lambda * (d > 1e-12 ? d : 1e-12);
}

/* Inverse of the damped k x k block by Cholesky; 0 if not PD. */
static inline int damped_inverse(const double *V, int k, double lambda, double *Vi)
{
    double L[16] = {0.0};
    for (int i = 0; i < k; i++)
        for (int j = 0; j <= i; j++) {
            double s = i == j ? damped(V[k * i + i], lambda) : V[k * i + j];
            for (int m = 0; m < j; m++)
                s -= L[k * i + m] * L[k * j + m];
            if (i == j) {
                if (!(s > 0.0))
                    return 0;
                L[k * i + i] = sqrt(s);
            } else {
                L[k * i + j] = s / L[k * j + j];
            }
        }
    for (int c = 0; c < k; c++) { /* solve L L^T x = e_c */
        double y[4];
        for (int i = 0; i < k; i++) {
            double s = i == c ? 1.0 : 0.0;
            for (int m = 0; m < i; m++)
                s -= L[k * i + m] * y[m];
            y[i] = s / L[k * i + i];
        }
        for (int i = k - 1; i >= 0; i--) {
            double s = y[i];
            for (int m = i + 1; m < k; m++)
                s -= L[k * m + i] * Vi[k * m + c];
            Vi[k * i + c] = s / L[k * i + i];
        }
    }
    return 1;
}

/* S -= W Vi W^T, b += W Vi g for one feature. */
static inline void eliminate(const double *W, const double *Vi, const double *g,
                      int k, double *S, double *b)
{
    double Y[18 * 4];
    for (int r = 0; r < 18; r++)
        for (int c = 0; c < k; c++) {
            double acc = 0.0;
            for (int m = 0; m < k; m++)
                acc += W[k * r + m] * Vi[k * m + c];
            Y[k * r + c] = acc;
        }
    for (int r = 0; r < 18; r++) {
        for (int c = 0; c < k; c++)
            b[r] += Y[k * r + c] * g[c];
        for (int c = 0; c <= r; c++) {
            double acc = 0.0;
            for (int m = 0; m < k; m++)
                acc += Y[k * r + m] * W[k * c + m];
            S[r + 18 * c] -= acc; /* lower triangle, column-major */
        }
    }
}

static inline void back_substitute(const double *W, const double *Vi,
                            const double *g, int k, const double *dc,
                            double *d)
{
    double t[4];
    for (int m = 0; m < k; m++) {
        t[m] = g[m];
        for (int r = 0; r < 18; r++)
            t[m] += W[k * r + m] * dc[r];
    }
    for (int i = 0; i < k; i++) {
        d[i] = 0.0;
        for (int m = 0; m < k; m++)
            d[i] -= Vi[k * i + m] * t[m];
    }
}

static int elim_k(const double *V, const double *W, const double *g, int k,
                  double lambda, double *vi, double *S, double *b)
{
    if (k == 3) {
        if (!damped_inverse(V, 3, lambda, vi))
            return 0;
        eliminate(W, vi, g, 3, S, b);
    } else {
        if (!damped_inverse(V, 4, lambda, vi))
            return 0;
        eliminate(W, vi, g, 4, S, b);
    }
    return 1;
}

static void back_k(const double *W, const double *vi, const double *g, int k,
                   const double *dc, double *d)
{
    if (k == 3)
        back_substitute(W, vi, g, 3, dc, d);
    else
        back_substitute(W, vi, g, 4, dc, d);
}

int tfti_lm_solve_step(const tfti_lm_problem *lp, const tfti_lm_normal *nrm,
                       double lambda, double *step)
{
    const tfti_input *in = lp->in;
    size_t nf = in->n + in->m;
    double S[18 * 18], *Vi = nrm->Vi;
    for (int r = 0; r < 18; r++) {
        step[r] = -nrm->gc[r];
        for (int c = 0; c < 18; c++)
            S[r + 18 * c] = r == c ? damped(nrm->U[18 * r + r], lambda)
                                   : nrm->U[18 * r + c];
    }
    for (size_t i = 0; i < nf; i++) {
        int k = (int)tfti_lm_feature_dim(in, i);
        double *vi = Vi + tfti_lm_v_offset(in, i);
        if (!elim_k(nrm->V + tfti_lm_v_offset(in, i),
                    nrm->W + tfti_lm_w_offset(in, i),
                    nrm->g + tfti_lm_g_offset(in, i), k, lambda, vi, S, step))
            return TFT_ERR_DEGENERATE;
    }
    int rc = tfti_spd_solve(18, S, step);
    if (rc)
        return rc;
    double *d = step + 18;
    for (size_t i = 0; i < nf; i++) {
        int k = (int)tfti_lm_feature_dim(in, i);
        back_k(nrm->W + tfti_lm_w_offset(in, i), Vi + tfti_lm_v_offset(in, i),
               nrm->g + tfti_lm_g_offset(in, i), k, step, d);
        d += k;
    }
    return TFT_OK;
}
