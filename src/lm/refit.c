/*
 * refit.c - every point and line re-fitted to fixed cameras: after each
 * trust-region step the structure is moved towards its optimum given the
 * new cameras (the variable-projection view of bundle adjustment: the cost
 * as a function of the cameras alone), which the linear prediction of the
 * Schur step only approximates. Each feature is an independent small
 * least-squares problem (3 or 4 unknowns, 6 residuals), solved by damped
 * Gauss-Newton steps that never raise its cost.
 */
#include <math.h>
#include <string.h>
#include "lm/lm.h"

static double feature_terms(const tfti_lm_problem *lp, const tfti_lm_state *s,
                            size_t i, tfti_lm_block *b)
{
    return i < lp->in->n ? tfti_lm_point_terms(lp, s, i, b)
                         : tfti_lm_line_terms(lp, s, i - lp->in->n, b);
}

static double floored(double v)
{
    return v > 1e-12 ? v : 1e-12;
}

/* (V + mu diag V) d = -g by Cholesky (k <= 4); 0 if not positive. */
static int damped_solve(const double *V, const double *g, int k, double mu,
                        double *d)
{
    double L[16], y[4];
    for (int i = 0; i < k; i++)
        for (int j = 0; j <= i; j++) {
            double s = V[k * i + j];
            if (i == j)
                s += mu * floored(V[k * i + i]);
            for (int m = 0; m < j; m++)
                s -= L[k * i + m] * L[k * j + m];
            if (i == j && !(s > 0.0))
                return 0;
            L[k * i + j] = i == j ? sqrt(s) : s / L[k * j + j];
        }
    for (int i = 0; i < k; i++) {
        double s = -g[i];
        for (int m = 0; m < i; m++)
            s -= L[k * i + m] * y[m];
        y[i] = s / L[k * i + i];
    }
    for (int i = k - 1; i >= 0; i--) {
        double s = y[i];
        for (int m = i + 1; m < k; m++)
            s -= L[k * m + i] * d[m];
        d[i] = s / L[k * i + i];
    }
    return 1;
}

/* Feature i re-fitted in s by at most iters steps; returns its cost. A
 * trial is evaluated without derivatives first: they are only needed when
 * another step follows, which is when the model's prediction was off. */
static double refit_one(const tfti_lm_problem *lp, tfti_lm_state *s,
                        size_t i, int iters)
{
    size_t n = lp->in->n;
    int k = (int)tfti_lm_feature_dim(lp->in, i), dim = k == 3 ? 4 : 8;
    double *x = i < n ? s->X + 4 * i : s->L + 8 * (i - n);
    double x0[8], d[4], mu = 1e-8;
    tfti_lm_block blk, *b = &blk;
    blk.U = blk.gc = NULL;
    blk.Bc = NULL; /* the feature's own terms only */
    double c = feature_terms(lp, s, i, b);
    for (int it = 0; it < iters && mu < 1e8; it++) {
        if (!damped_solve(b->V, b->g, k, mu, d)) {
            mu *= 10.0;
            continue;
        }
        double pred = 0.0; /* the model's decrease d^T (mu D d - g) */
        for (int a = 0; a < k; a++)
            pred += d[a] * (mu * floored(b->V[k * a + a]) * d[a] - b->g[a]);
        if (!(pred > 1e-14 * c))
            break; /* converged */
        memcpy(x0, x, (size_t)dim * sizeof(double));
        if (k == 3)
            tfti_lm_move_point(x0, d, x);
        else
            tfti_lm_move_line(x0, d, x);
        double ct = feature_terms(lp, s, i, NULL);
        if (!(ct < c)) {
            memcpy(x, x0, (size_t)dim * sizeof(double));
            mu *= 10.0;
            continue;
        }
        /* the model foretold the decrease: another step gains little */
        double rho = (c - ct) / pred;
        c = ct;
        if (fabs(rho - 1.0) < 0.1 || it + 1 == iters)
            break;
        c = feature_terms(lp, s, i, b); /* derivatives for the next step */
        mu = mu * 0.1 > 1e-12 ? mu * 0.1 : 1e-12;
    }
    return c;
}

double tfti_lm_refit(const tfti_lm_problem *lp, tfti_lm_state *s, int iters)
{
    double cost = 0.0;
    for (size_t i = 0; i < lp->in->n + lp->in->m; i++)
        cost += refit_one(lp, s, i, iters);
    return cost;
}
