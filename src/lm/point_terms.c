/*
 * point_terms.c - one point's residuals (pixels) in the three views and
 * their Jacobians: r_e = (x_e / x_3 - u_e) / s_v with x = P_v X, u the
 * measured point in view v's normalised frame and s_v its scale. The
 * LM's terms and the covariance's rows (lm.h) share view_terms.
 */
#include <string.h>
#include "lm/lm.h"

void tfti_lm_project_rows(const double *Bc, int cam, const double X[4],
                          double Y[3 * 18])
{
    for (int j = 0; j < 18; j++) {
        const double *col = Bc + 24 * j + 12 * cam;
        for (int r = 0; r < 3; r++) /* pairwise sums: SIMD-friendly */
            Y[18 * r + j] = (col[4 * r] * X[0] + col[4 * r + 1] * X[1]) +
                            (col[4 * r + 2] * X[2] + col[4 * r + 3] * X[3]);
    }
}

/* g, V and (with jc18) W of one residual. */
static inline void accumulate_feature(tfti_lm_block *b, int k,
                                      const double *jc18, const double *jf,
                                      double r, double w)
{
    for (int a = 0; a < k; a++) {
        b->g[a] += w * jf[a] * r;
        for (int c = 0; c < k; c++)
            b->V[k * a + c] += w * jf[a] * jf[c];
    }
    for (int a = 0; a < 18 && jc18; a++) {
        double wa = w * jc18[a];
        for (int c = 0; c < k; c++)
            b->W[k * a + c] += wa * jf[c];
    }
}

void tfti_lm_accumulate_feature(tfti_lm_block *b, const double *jc18,
                                const double *jf, double r, double w)
{
    if (b->k == 3)
        accumulate_feature(b, 3, jc18, jf, r, w);
    else
        accumulate_feature(b, 4, jc18, jf, r, w);
}

void tfti_lm_accumulate(tfti_lm_block *b, int cam, const double jc[12],
                        const double *jc18, const double *jf, double r,
                        double w)
{
    tfti_lm_accumulate_feature(b, cam >= 0 ? jc18 : NULL, jf, r, w);
    if (cam < 0)
        return;
    int o = 12 * cam;
    for (int a = 0; a < 12; a++) { /* U: upper triangle (evaluate.c) */
        double wa = w * jc[a];
        b->gc[o + a] += wa * r;
        for (int c = a; c < 12; c++)
            b->U[24 * (o + a) + o + c] += wa * jc[c];
    }
}

void tfti_lm_block_reset(tfti_lm_block *b, int k)
{
    if (b->Bc) /* W only with the cameras' terms */
        memset(b->W, 0, sizeof b->W);
    memset(b->V, 0, sizeof b->V);
    memset(b->g, 0, sizeof b->g);
    b->k = k;
}

/* The camera part of a point's two residuals in one view: their camera
 * Jacobians are a_e (x) X with a_e = c (u_e - pe_e u_3) (u the unit
 * vectors, c = 1 / (s_v x_3)), so U += A (x) X X^T and gc += q (x) X with
 * A = sum_e w a_e a_e^T, q = sum_e w r_e a_e: 78 products in place of
 * 2 x 144. Upper triangle of U only. */
static void point_cameras(tfti_lm_block *b, int cam, const double X[4],
                          const double pe[2], double c, const double res[2],
                          double w)
{
    double a[2][3] = {{c, 0.0, -c * pe[0]}, {0.0, c, -c * pe[1]}};
    double A[3][3], q[3], XX[4][4];
    double *U = b->U + 300 * cam, *gc = b->gc + 12 * cam;
    for (int r = 0; r < 3; r++) {
        q[r] = w * (res[0] * a[0][r] + res[1] * a[1][r]);
        for (int t = 0; t < 3; t++)
            A[r][t] = w * (a[0][r] * a[0][t] + a[1][r] * a[1][t]);
    }
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            XX[i][j] = X[i] * X[j];
    for (int r1 = 0; r1 < 3; r1++) {
        for (int c1 = 0; c1 < 4; c1++)
            gc[4 * r1 + c1] += q[r1] * X[c1];
        for (int r2 = r1; r2 < 3; r2++) { /* block (r1, r2) of U */
            double f = A[r1][r2];
            for (int c1 = 0; c1 < 4; c1++) {
                double *row = U + 24 * (4 * r1 + c1) + 4 * r2;
                for (int c2 = r1 == r2 ? c1 : 0; c2 < 4; c2++)
                    row[c2] += f * XX[c1][c2];
            }
        }
    }
}

/* A point's two residuals in view v: res, the loss's rho and weight w,
 * the projection pe (normalised frame), c = 1 / (s_v x_3) and, with the
 * tangent basis B of X, their feature Jacobians jf. */
typedef struct point_view {
    double res[2], rho, w, pe[2], c, jf[2][3];
} point_view;

static inline void view_terms(const tfti_lm_problem *lp,
                              const tfti_lm_state *s, size_t i, int v,
                              const double *B, point_view *o)
{
    const double *P = s->P[v], *X = s->X + 4 * i;
    double u[3], x[3];
    tfti_norm_point(lp->in, lp->f, i, v, u);
    for (int r = 0; r < 3; r++)
        x[r] = P[4 * r] * X[0] + P[4 * r + 1] * X[1] +
               P[4 * r + 2] * X[2] + P[4 * r + 3] * X[3];
    double is = 1.0 / lp->scale[v], iw = 1.0 / x[2];
    o->pe[0] = x[0] * iw;
    o->pe[1] = x[1] * iw;
    o->res[0] = (o->pe[0] - u[0]) * is;
    o->res[1] = (o->pe[1] - u[1]) * is;
    tfti_loss(&lp->opt, o->res[0] * o->res[0] + o->res[1] * o->res[1],
              &o->rho, &o->w);
    o->c = is * iw;
    for (int e = 0; e < 2 && B; e++) {
        double g4[4];
        for (int c = 0; c < 4; c++)
            g4[c] = o->c * (P[4 * e + c] - o->pe[e] * P[8 + c]);
        for (int a = 0; a < 3; a++)
            o->jf[e][a] = g4[0] * B[a] + g4[1] * B[3 + a] +
                          g4[2] * B[6 + a] + g4[3] * B[9 + a];
    }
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
        point_view o;
        view_terms(lp, s, i, v, b ? B : NULL, &o);
        cost += o.rho;
        if (!b)
            continue;
        double Y[3 * 18];
        int cam = b->Bc ? v - 1 : -1; /* no Bc: the point's terms only */
        if (cam >= 0)
            tfti_lm_project_rows(b->Bc, cam, X, Y);
        for (int e = 0; e < 2; e++) {
            double jc18[18];
            for (int j = 0; j < 18 && cam >= 0; j++)
                jc18[j] = o.c * (Y[18 * e + j] - o.pe[e] * Y[36 + j]);
            tfti_lm_accumulate_feature(b, cam >= 0 ? jc18 : NULL, o.jf[e],
                                       o.res[e], o.w);
        }
        if (cam >= 0)
            point_cameras(b, cam, X, o.pe, o.c, o.res, o.w);
    }
    return cost;
}

#ifndef TFT_MINIMAL /* its user is left out of the minimal core */
double tfti_lm_point_rows(const tfti_lm_problem *lp, const tfti_lm_state *s,
                          size_t i, tfti_lm_block *b, tfti_lm_rows *rows)
{
    double B[12], cost = 0.0;
    tfti_lm_block_reset(b, 3);
    tfti_point_tangent(s->X + 4 * i, B);
    for (int v = 0; v < 3; v++) {
        point_view o;
        view_terms(lp, s, i, v, B, &o);
        cost += o.rho;
        for (int e = 0; e < 2; e++) {
            accumulate_feature(b, 3, NULL, o.jf[e], o.res[e], o.w);
            if (v == 0)
                continue;
            int j = 2 * (v - 1) + e; /* a_e of point_cameras */
            rows->w[j] = o.w;
            rows->jc[j][0] = e == 0 ? o.c : 0.0;
            rows->jc[j][1] = e == 1 ? o.c : 0.0;
            rows->jc[j][2] = -o.c * o.pe[e];
            memcpy(rows->jf[j], o.jf[e], 3 * sizeof(double));
        }
    }
    return cost;
}
#endif
