/* state.c - storage of the LM's parameters and normal equations. */
#include <string.h>
#include "lm/lm.h"

int tfti_lm_state_alloc(tft_problem *p, tfti_lm_state *s)
{
    memset(s, 0, sizeof *s);
    s->X = tfti_alloc(p, tfti_mul(p->n_points, 4 * sizeof(double)));
    s->L = tfti_alloc(p, tfti_mul(p->n_lines, 8 * sizeof(double)));
    if ((p->n_points && !s->X) || (p->n_lines && !s->L)) {
        tfti_lm_state_free(p, s);
        return TFT_ERR_NOMEM;
    }
    return TFT_OK;
}

void tfti_lm_state_free(tft_problem *p, tfti_lm_state *s)
{
    tfti_free(p, s->X, p->n_points * 4 * sizeof(double));
    tfti_free(p, s->L, p->n_lines * 8 * sizeof(double));
    s->X = s->L = NULL;
}

void tfti_lm_state_copy(const tft_problem *p, const tfti_lm_state *src,
                        tfti_lm_state *dst)
{
    memcpy(dst->P, src->P, sizeof dst->P);
    if (p->n_points)
        memcpy(dst->X, src->X, p->n_points * 4 * sizeof(double));
    if (p->n_lines)
        memcpy(dst->L, src->L, p->n_lines * 8 * sizeof(double));
}

static size_t feature_doubles(const tft_problem *p, size_t per_point,
                              size_t per_line)
{
    return p->n_points * per_point + p->n_lines * per_line;
}

int tfti_lm_normal_alloc(tft_problem *p, tfti_lm_normal *n)
{
    memset(n, 0, sizeof *n);
    n->W = tfti_alloc(p, feature_doubles(p, 54, 72) * sizeof(double));
    n->V = tfti_alloc(p, feature_doubles(p, 9, 16) * sizeof(double));
    n->g = tfti_alloc(p, feature_doubles(p, 3, 4) * sizeof(double));
    n->Vi = tfti_alloc(p, feature_doubles(p, 9, 16) * sizeof(double));
    if (!n->W || !n->V || !n->g || !n->Vi) {
        tfti_lm_normal_free(p, n);
        return TFT_ERR_NOMEM;
    }
    return TFT_OK;
}

void tfti_lm_normal_free(tft_problem *p, tfti_lm_normal *n)
{
    tfti_free(p, n->W, feature_doubles(p, 54, 72) * sizeof(double));
    tfti_free(p, n->V, feature_doubles(p, 9, 16) * sizeof(double));
    tfti_free(p, n->g, feature_doubles(p, 3, 4) * sizeof(double));
    tfti_free(p, n->Vi, feature_doubles(p, 9, 16) * sizeof(double));
    n->W = n->V = n->g = n->Vi = NULL;
}
