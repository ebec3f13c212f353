/* evaluate.c - the cost and the normal equations J^T J, J^T r of all
 * features, in the 18 gauge-free camera coordinates. */
#include <string.h>
#include "lm/lm.h"

size_t tfti_lm_feature_dim(const tfti_input *in, size_t i)
{
    return i < in->n ? 3 : 4;
}

size_t tfti_lm_w_offset(const tfti_input *in, size_t i)
{
    return i < in->n ? 54 * i : 54 * in->n + 72 * (i - in->n);
}

size_t tfti_lm_v_offset(const tfti_input *in, size_t i)
{
    return i < in->n ? 9 * i : 9 * in->n + 16 * (i - in->n);
}

size_t tfti_lm_g_offset(const tfti_input *in, size_t i)
{
    return i < in->n ? 3 * i : 3 * in->n + 4 * (i - in->n);
}

/* W (18 x k, already gauge-free), V and g into the packed arrays. */
static void store_feature(const tfti_input *in, tfti_lm_normal *nrm,
                          size_t i, const tfti_lm_block *b)
{
    int k = b->k;
    memcpy(nrm->W + tfti_lm_w_offset(in, i), b->W,
           (size_t)(18 * k) * sizeof(double));
    memcpy(nrm->V + tfti_lm_v_offset(in, i), b->V,
           (size_t)(k * k) * sizeof(double));
    memcpy(nrm->g + tfti_lm_g_offset(in, i), b->g,
           (size_t)k * sizeof(double));
}

/* U18 = Bc^T U24 Bc (lm.h), one column of U24 Bc at a time (the same
 * sums in the same order as with the whole product, without its 3.4 KB on
 * the stack). The terms fill U24's upper triangle only; the lower one is
 * copied from it first (in place: a copy would be 4.6 KB of stack). */
void tfti_lm_project_u24(double U24[24 * 24], const double Bc[24 * 18],
                         double U18[18 * 18])
{
    for (int a = 0; a < 24; a++)
        for (int c = 0; c < a; c++)
            U24[24 * a + c] = U24[24 * c + a];
    for (int c = 0; c < 18; c++) {
        double t[24];
        for (int a = 0; a < 24; a++) {
            double acc = 0.0;
            for (int k = 0; k < 24; k++)
                acc += U24[24 * a + k] * Bc[k + 24 * c];
            t[a] = acc;
        }
        for (int r = 0; r < 18; r++) {
            double u = 0.0;
            for (int a = 0; a < 24; a++)
                u += Bc[a + 24 * r] * t[a];
            U18[18 * r + c] = u;
        }
    }
}

/* U18 and gc18 = Bc^T gc24 of the normal equations. */
static void project_cameras(tfti_lm_normal *nrm)
{
    const double *Bc = nrm->Bc;
    for (int r = 0; r < 18; r++) {
        double acc = 0.0;
        for (int a = 0; a < 24; a++)
            acc += Bc[a + 24 * r] * nrm->g24[a];
        nrm->gc[r] = acc;
    }
    tfti_lm_project_u24(nrm->U24, Bc, nrm->U);
}

double tfti_lm_evaluate(const tfti_lm_problem *lp, const tfti_lm_state *s,
                        tfti_lm_normal *nrm)
{
    const tfti_input *in = lp->in;
    double cost = 0.0;
    tfti_lm_block blk, *b = NULL;
    if (nrm) { /* the accumulators only when the equations are wanted */
        memset(nrm->U24, 0, 24 * 24 * sizeof(double));
        memset(nrm->g24, 0, 24 * sizeof(double));
        blk.U = nrm->U24;
        blk.gc = nrm->g24;
        blk.Bc = nrm->Bc;
        b = &blk;
    }
    for (size_t i = 0; i < in->n + in->m; i++) {
        cost += i < in->n ? tfti_lm_point_terms(lp, s, i, b)
                          : tfti_lm_line_terms(lp, s, i - in->n, b);
        if (b)
            store_feature(in, nrm, i, b);
    }
    if (nrm)
        project_cameras(nrm);
    return cost;
}
