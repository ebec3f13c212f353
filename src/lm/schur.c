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

/* Diagonal entry r of a block with diagonal d: D's entry when given. */
static double damped_at(const double *D, int r, double d, double lambda)
{
    return D ? d + lambda * D[r] : damped(d, lambda);
}

/* Inverse of the damped k x k block by Cholesky; 0 if not PD. */
static inline int damped_inverse(const double *V, int k, double lambda,
                                 const double *D, double *Vi)
{
    double L[16] = {0.0};
    for (int i = 0; i < k; i++)
        for (int j = 0; j <= i; j++) {
            double s = i == j ? damped_at(D, i, V[k * i + i], lambda)
                              : V[k * i + j];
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

/* S -= W Vi W^T, b += W Vi g for one feature (W: 18 x k row-major).
 * Transposed copies make every inner loop a contiguous run over the 18
 * rows, which the compiler vectorises. */
static inline void eliminate(const double *W, const double *Vi, const double *g,
                             int k, double *S, double *b)
{
    double Wt[4][18], Yt[4][18]; /* W^T and Y^T = Vi W^T */
    for (int r = 0; r < 18; r++)
        for (int m = 0; m < k; m++)
            Wt[m][r] = W[k * r + m];
    for (int c = 0; c < k; c++) {
        for (int r = 0; r < 18; r++)
            Yt[c][r] = Vi[k * c] * Wt[0][r];
        for (int m = 1; m < k; m++)
            for (int r = 0; r < 18; r++)
                Yt[c][r] += Vi[k * c + m] * Wt[m][r];
        for (int r = 0; r < 18; r++)
            b[r] += Yt[c][r] * g[c];
    }
    for (int col = 0; col < 18; col++) { /* lower triangle, column-major */
        double f[4], *Sc = S + 18 * col;
        for (int c = 0; c < k; c++)
            f[c] = Wt[c][col];
        for (int r = col; r < 18; r++) {
            double acc = Yt[0][r] * f[0];
            for (int c = 1; c < k; c++)
                acc += Yt[c][r] * f[c];
            Sc[r] -= acc;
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
                  double lambda, const double *D, double *vi, double *S,
                  double *b)
{
    if (k == 3) {
        if (!damped_inverse(V, 3, lambda, D, vi))
            return 0;
        eliminate(W, vi, g, 3, S, b);
    } else {
        if (!damped_inverse(V, 4, lambda, D, vi))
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
    return tfti_lm_solve_damped(lp, nrm, lambda, lambda, step);
}

int tfti_lm_reduce(const tfti_lm_problem *lp, const tfti_lm_normal *nrm,
                   double lambda_f, double S[18 * 18], double b[18])
{
    const tfti_input *in = lp->in;
    size_t nf = in->n + in->m;
    for (int r = 0; r < 18; r++) {
        b[r] = -nrm->gc[r];
        for (int c = 0; c < 18; c++)
            S[r + 18 * c] = nrm->U[18 * r + c];
    }
    for (size_t i = 0; i < nf; i++) {
        int k = (int)tfti_lm_feature_dim(in, i);
        double *vi = nrm->Vi + tfti_lm_v_offset(in, i);
        const double *D = nrm->D ? nrm->D + 18 + tfti_lm_g_offset(in, i)
                                 : NULL;
        if (!elim_k(nrm->V + tfti_lm_v_offset(in, i),
                    nrm->W + tfti_lm_w_offset(in, i),
                    nrm->g + tfti_lm_g_offset(in, i), k, lambda_f, D, vi, S,
                    b))
            return TFT_ERR_DEGENERATE;
    }
    return TFT_OK;
}

void tfti_lm_back_substitute(const tfti_lm_problem *lp,
                             const tfti_lm_normal *nrm, double *step)
{
    const tfti_input *in = lp->in;
    double *d = step + 18;
    for (size_t i = 0; i < in->n + in->m; i++) {
        int k = (int)tfti_lm_feature_dim(in, i);
        back_k(nrm->W + tfti_lm_w_offset(in, i),
               nrm->Vi + tfti_lm_v_offset(in, i),
               nrm->g + tfti_lm_g_offset(in, i), k, step, d);
        d += k;
    }
}

int tfti_lm_solve_damped(const tfti_lm_problem *lp, const tfti_lm_normal *nrm,
                         double lambda, double lambda_f, double *step)
{
    double S[18 * 18];
    int rc = tfti_lm_reduce(lp, nrm, lambda_f, S, step);
    if (rc)
        return rc;
    for (int r = 0; r < 18; r++)
        S[r + 18 * r] = damped_at(nrm->D, r, nrm->U[18 * r + r], lambda) +
                        (S[r + 18 * r] - nrm->U[18 * r + r]);
    rc = tfti_spd_solve(18, S, step);
    if (rc)
        return rc;
    tfti_lm_back_substitute(lp, nrm, step);
    return TFT_OK;
}
