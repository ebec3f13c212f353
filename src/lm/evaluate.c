/* evaluate.c - the cost and the normal equations J^T J, J^T r of all
 * features, in the 18 gauge-free camera coordinates. */
#include <string.h>
#include "lm/lm.h"

size_t tfti_lm_feature_dim(const tft_problem *p, size_t i)
{
    return i < p->n_points ? 3 : 4;
}

size_t tfti_lm_w_offset(const tft_problem *p, size_t i)
{
    return i < p->n_points ? 54 * i
                           : 54 * p->n_points + 72 * (i - p->n_points);
}

size_t tfti_lm_v_offset(const tft_problem *p, size_t i)
{
    return i < p->n_points ? 9 * i : 9 * p->n_points + 16 * (i - p->n_points);
}

size_t tfti_lm_g_offset(const tft_problem *p, size_t i)
{
    return i < p->n_points ? 3 * i : 3 * p->n_points + 4 * (i - p->n_points);
}

/* W (18 x k, already gauge-free), V and g into the packed arrays. */
static void store_feature(const tft_problem *p, tfti_lm_normal *nrm,
                          size_t i, const tfti_lm_block *b)
{
    int k = b->k;
    memcpy(nrm->W + tfti_lm_w_offset(p, i), b->W, (size_t)(18 * k) * sizeof(double));
    memcpy(nrm->V + tfti_lm_v_offset(p, i), b->V, (size_t)(k * k) * sizeof(double));
    memcpy(nrm->g + tfti_lm_g_offset(p, i), b->g, (size_t)k * sizeof(double));
}

/* U18 = Bc^T U24 Bc, gc18 = Bc^T gc24. */
static void project_cameras(tfti_lm_normal *nrm, const double *U24,
                            const double *g24)
{
    double T[24 * 18];
    for (int a = 0; a < 24; a++)
        for (int c = 0; c < 18; c++) {
            double acc = 0.0;
            for (int k = 0; k < 24; k++)
                acc += U24[24 * a + k] * nrm->Bc[k + 24 * c];
            T[18 * a + c] = acc;
        }
    for (int r = 0; r < 18; r++) {
        double acc = 0.0;
        for (int a = 0; a < 24; a++)
            acc += nrm->Bc[a + 24 * r] * g24[a];
        nrm->gc[r] = acc;
        for (int c = 0; c < 18; c++) {
            double u = 0.0;
            for (int a = 0; a < 24; a++)
                u += nrm->Bc[a + 24 * r] * T[18 * a + c];
            nrm->U[18 * r + c] = u;
        }
    }
}

double tfti_lm_evaluate(const tfti_lm_problem *lp, const tfti_lm_state *s,
                        tfti_lm_normal *nrm)
{
    const tft_problem *p = lp->p;
    double cost = 0.0, U24[24 * 24] = {0.0}, g24[24] = {0.0};
    tfti_lm_block blk, *b = nrm ? &blk : NULL;
    blk.U = U24;
    blk.gc = g24;
    blk.Bc = nrm ? nrm->Bc : NULL;
    for (size_t i = 0; i < p->n_points + p->n_lines; i++) {
        cost += i < p->n_points
                    ? tfti_lm_point_terms(lp, s, i, b)
                    : tfti_lm_line_terms(lp, s, i - p->n_points, b);
        if (b)
            store_feature(p, nrm, i, b);
    }
    if (nrm)
        project_cameras(nrm, U24, g24);
    return cost;
}
