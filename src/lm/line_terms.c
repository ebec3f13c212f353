/*
 * line_terms.c - one line's residuals: for each (weighted) measured point q
 * of view v, r = (q . l) / (|l_12| s_v) with l = (P A) x (P B) the image of
 * the 3D line spanned by A and B (pixels). The line moves by A + N alpha,
 * B + N beta with N the complement of span(A, B): 4 parameters. The
 * LM's terms and the covariance's rows (lm.h) share view_of and residual.
 */
#include <math.h>
#include <string.h>
#include "lm/lm.h"

static void project(const double P[12], const double X[4], double x[3])
{
    for (int r = 0; r < 3; r++)
        x[r] = P[4 * r] * X[0] + P[4 * r + 1] * X[1] + P[4 * r + 2] * X[2] +
               P[4 * r + 3] * X[3];
}

/* Derivatives of r for one measured point (g = dr/dl): da = dr/d(PA),
 * db = dr/d(PB), the feature's jf (4; pn = P N, the images of the
 * complement) and, with jc non-NULL, the camera's (12). */
static void line_jacobian(const double L[8], const double pn[2][3],
                          const double a[3], const double b[3],
                          const double g[3], double *jc, double jf[4],
                          double da[3], double db[3])
{
    tfti_cross(b, g, da);
    tfti_cross(g, a, db);
    for (int r = 0; r < 3 && jc; r++)
        for (int c = 0; c < 4; c++)
            jc[4 * r + c] = da[r] * L[c] + db[r] * L[4 + c];
    for (int j = 0; j < 2; j++) {
        jf[j] = tfti_dot3(da, pn[j]);
        jf[2 + j] = tfti_dot3(db, pn[j]);
    }
}

/* A line in view v: a = P A, bb = P B, its image l = a x bb, h = |l_12|,
 * is = 1 / s_v and, with the complement N, pn = P N. */
typedef struct line_view {
    double a[3], bb[3], l[3], h, is, pn[2][3];
} line_view;

static inline void view_of(const tfti_lm_problem *lp, const double P[12],
                           const double L[8], const double *N, int v,
                           line_view *o)
{
    project(P, L, o->a);
    project(P, L + 4, o->bb);
    tfti_cross(o->a, o->bb, o->l);
    o->h = sqrt(o->l[0] * o->l[0] + o->l[1] * o->l[1]);
    o->is = 1.0 / lp->scale[v];
    if (N) {
        project(P, N, o->pn[0]);
        project(P, N + 4, o->pn[1]);
    }
}

/* Residual e of the line in view v: r and the loss's weight w, rho
 * returned; with derivs, da, db, jf and (jc non-NULL) jc of
 * line_jacobian. */
static inline double residual(const tfti_lm_problem *lp,
                              const tfti_line *ln, int v, int e,
                              const line_view *o, const double L[8],
                              int derivs, double *jc, double jf[4],
                              double da[3], double db[3], double *r,
                              double *w)
{
    double q[3], rho, g[3];
    tfti_mat3_vec(lp->f->N[v], ln->q[v][e], q);
    double f = tfti_dot3(q, o->l);
    *r = f / o->h * o->is;
    tfti_loss(&lp->opt, *r * *r, &rho, w);
    if (!derivs)
        return rho;
    double c = f / (o->h * o->h);
    for (int k = 0; k < 3; k++)
        g[k] = (q[k] - (k < 2 ? c * o->l[k] : 0.0)) / o->h * o->is;
    line_jacobian(L, o->pn, o->a, o->bb, g, jc, jf, da, db);
    return rho;
}

double tfti_lm_line_terms(const tfti_lm_problem *lp, const tfti_lm_state *s,
                          size_t i, tfti_lm_block *b)
{
    const double *L = s->L + 8 * i;
    const tfti_line *ln = &lp->in->lines[i];
    double N[8], cost = 0.0;
    if (b) {
        tfti_lm_block_reset(b, 4);
        tfti_line_complement(L, N);
    }
    for (int v = 0; v < 3; v++) {
        line_view o;
        view_of(lp, s->P[v], L, b ? N : NULL, v, &o);
        double YA[3 * 18], YB[3 * 18];
        int cam = b && b->Bc ? v - 1 : -1; /* no Bc: the line's terms only */
        cost += ln->xi0[v];
        if (cam >= 0) {
            tfti_lm_project_rows(b->Bc, cam, L, YA);
            tfti_lm_project_rows(b->Bc, cam, L + 4, YB);
        }
        for (int e = 0; e < 2; e++) {
            double r, w, jc[12], jf[4], da[3], db[3], jc18[18];
            cost += residual(lp, ln, v, e, &o, L, b != NULL,
                             cam >= 0 ? jc : NULL, jf, da, db, &r, &w);
            if (!b)
                continue;
            for (int j = 0; j < 18 && cam >= 0; j++)
                jc18[j] = da[0] * YA[j] + da[1] * YA[18 + j] +
                          da[2] * YA[36 + j] + db[0] * YB[j] +
                          db[1] * YB[18 + j] + db[2] * YB[36 + j];
            tfti_lm_accumulate(b, cam, jc, jc18, jf, r, w);
        }
    }
    return cost;
}

#ifndef TFT_MINIMAL /* its user is left out of the minimal core */
double tfti_lm_line_rows(const tfti_lm_problem *lp, const tfti_lm_state *s,
                         size_t i, tfti_lm_block *b, tfti_lm_rows *rows)
{
    const double *L = s->L + 8 * i;
    const tfti_line *ln = &lp->in->lines[i];
    double N[8], cost = 0.0;
    tfti_lm_block_reset(b, 4);
    tfti_line_complement(L, N);
    for (int v = 0; v < 3; v++) {
        line_view o;
        view_of(lp, s->P[v], L, N, v, &o);
        cost += ln->xi0[v];
        for (int e = 0; e < 2; e++) {
            double r, w, jc[12], jf[4], da[3], db[3];
            cost += residual(lp, ln, v, e, &o, L, 1, v > 0 ? jc : NULL, jf,
                             da, db, &r, &w);
            tfti_lm_accumulate_feature(b, NULL, jf, r, w);
            if (v == 0)
                continue;
            int j = 2 * (v - 1) + e;
            rows->w[j] = w;
            memcpy(rows->jc[j], jc, 12 * sizeof(double));
            memcpy(rows->jf[j], jf, 4 * sizeof(double));
        }
    }
    return cost;
}
#endif
