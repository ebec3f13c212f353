/*
 * point_terms.c - one point's residuals (pixels) in the three views and
 * their Jacobians: r_e = (x_e / x_3 - u_e) / s_v with x = P_v X, u the
 * measured point in view v's normalised frame and s_v its scale.
 */
#include <string.h>
#include "lm/lm.h"

/* Accumulate one residual with camera Jacobian jc (12, camera cam, -1 for
 * the fixed P1) and feature Jacobian jf (k) into the block. */
void tfti_lm_project_rows(const double *Bc, int cam, const double X[4],
                          double Y[3 * 18])
{
    for (int j = 0; j < 18; j++) {
        const double *col = Bc + 24 * j + 12 * cam;
        for (int r = 0; r < 3; r++)
            Y[18 * r + j] = col[4 * r] * X[0] + col[4 * r + 1] * X[1] +
                            col[4 * r + 2] * X[2] + col[4 * r + 3] * X[3];
    }
}

static inline void accumulate_k(tfti_lm_block *b, int k, int cam,
                                const double jc[12], const double *jc18,
                                const double *jf, double r, double w)
{
    int o = 12 * cam;
    for (int a = 0; a < k; a++) {
        b->g[a] += w * jf[a] * r;
        for (int c = 0; c < k; c++)
            b->V[k * a + c] += w * jf[a] * jf[c];
    }
    if (cam < 0)
        return;
    for (int a = 0; a < 12; a++) {
        double wa = w * jc[a];
        b->gc[o + a] += wa * r;
        for (int c = 0; c < 12; c++)
            b->U[24 * (o + a) + o + c] += wa * jc[c];
    }
    for (int a = 0; a < 18; a++) {
        double wa = w * jc18[a];
        for (int c = 0; c < k; c++)
            b->W[k * a + c] += wa * jf[c];
    }
}

void tfti_lm_accumulate(tfti_lm_block *b, int cam, const double jc[12],
                        const double *jc18, const double *jf, double r,
                        double w)
{
    if (b->k == 3)
        accumulate_k(b, 3, cam, jc, jc18, jf, r, w);
    else
        accumulate_k(b, 4, cam, jc, jc18, jf, r, w);
}

void tfti_lm_block_reset(tfti_lm_block *b, int k)
{
    memset(b->W, 0, sizeof b->W);
    memset(b->V, 0, sizeof b->V);
    memset(b->g, 0, sizeof b->g);
    b->k = k;
}

double tfti_lm_point_terms(const tfti_lm_problem *lp, const tfti_lm_state *s,
                           size_t i, tfti_lm_block *b)
{
    const double *X = s->X + 4 * i;
    double B[12], cost = 0.0;
    if (b) {
        tfti_lm_block_reset(b, 3);
        tfti_point_tangent(X, B);
    }
    for (int v = 0; v < 3; v++) {
        const double *P = s->P[v];
        double u[3], x[3], rho, w;
        tfti_norm_point(lp->in, lp->f, i, v, u);
        for (int r = 0; r < 3; r++)
            x[r] = P[4 * r] * X[0] + P[4 * r + 1] * X[1] +
                   P[4 * r + 2] * X[2] + P[4 * r + 3] * X[3];
        double is = 1.0 / lp->scale[v], iw = 1.0 / x[2];
        double pe[2] = {x[0] * iw, x[1] * iw};
        double res[2] = {(pe[0] - u[0]) * is, (pe[1] - u[1]) * is};
        tfti_loss(&lp->opt, res[0] * res[0] + res[1] * res[1], &rho, &w);
        cost += rho;
        if (!b)
            continue;
        double Y[3 * 18];
        if (v > 0)
            tfti_lm_project_rows(b->Bc, v - 1, X, Y);
        for (int e = 0; e < 2; e++) {
            double jc[12] = {0.0}, g4[4], jf[3], jc18[18];
            for (int j = 0; j < 18 && v > 0; j++)
                jc18[j] = is * iw * (Y[18 * e + j] - pe[e] * Y[36 + j]);
            for (int c = 0; c < 4; c++) {
                jc[4 * e + c] = is * iw * X[c];
                jc[8 + c] = -is * iw * pe[e] * X[c];
                g4[c] = is * iw * (P[4 * e + c] - pe[e] * P[8 + c]);
            }
            for (int a = 0; a < 3; a++)
                jf[a] = g4[0] * B[a] + g4[1] * B[3 + a] + g4[2] * B[6 + a] +
                        g4[3] * B[9 + a];
            tfti_lm_accumulate(b, v - 1, jc, jc18, jf, res[e], w);
        }
    }
    return cost;
}
