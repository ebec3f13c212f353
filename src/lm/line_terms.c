/*
 * line_terms.c - one line's residuals: for each (weighted) measured point q
 * of view v, r = (q . l) / (|l_12| s_v) with l = (P A) x (P B) the image of
 * the 3D line spanned by A and B (pixels). The line moves by A + N alpha,
 * B + N beta with N the complement of span(A, B): 4 parameters.
 */
#include <math.h>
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
        double a[3], bb[3], l[3], pn[2][3];
        project(s->P[v], L, a);
        project(s->P[v], L + 4, bb);
        tfti_cross(a, bb, l);
        double h = sqrt(l[0] * l[0] + l[1] * l[1]), is = 1.0 / lp->scale[v];
        double YA[3 * 18], YB[3 * 18];
        int cam = b && b->Bc ? v - 1 : -1; /* no Bc: the line's terms only */
        cost += ln->xi0[v];
        if (cam >= 0) {
            tfti_lm_project_rows(b->Bc, cam, L, YA);
            tfti_lm_project_rows(b->Bc, cam, L + 4, YB);
        }
        if (b) {
            project(s->P[v], N, pn[0]);
            project(s->P[v], N + 4, pn[1]);
        }
        for (int e = 0; e < 2; e++) {
            double q[3], rho, w, g[3], jc[12], jf[4], jc18[18];
            tfti_mat3_vec(lp->f->N[v], ln->q[v][e], q);
            double f = tfti_dot3(q, l), r = f / h * is;
            tfti_loss(&lp->opt, r * r, &rho, &w);
            cost += rho;
            if (!b)
                continue;
            double c = f / (h * h);
            for (int k = 0; k < 3; k++)
                g[k] = (q[k] - (k < 2 ? c * l[k] : 0.0)) / h * is;
            double da[3], db[3];
            line_jacobian(L, pn, a, bb, g, cam >= 0 ? jc : NULL, jf, da, db);
            for (int j = 0; j < 18 && cam >= 0; j++)
                jc18[j] = da[0] * YA[j] + da[1] * YA[18 + j] +
                          da[2] * YA[36 + j] + db[0] * YB[j] +
                          db[1] * YB[18 + j] + db[2] * YB[36 + j];
            tfti_lm_accumulate(b, cam, jc, jc18, jf, r, w);
        }
    }
    return cost;
}
