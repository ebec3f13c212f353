/* state.c - storage of the LM's parameters and normal equations, and the
 * bytes they take (the workspace bound). */
#include <string.h>
#include "lm/lm.h"

int tfti_lm_state_alloc(const tfti_ctx *c, const tfti_input *in,
                        tfti_lm_state *s)
{
    memset(s, 0, sizeof *s);
    s->X = tfti_alloc(c, tfti_mul(in->n, 4 * sizeof(double)));
    s->L = tfti_alloc(c, tfti_mul(in->m, 8 * sizeof(double)));
    if ((in->n && !s->X) || (in->m && !s->L)) {
        tfti_lm_state_free(c, in, s);
        return TFT_ERR_NOMEM;
    }
    return TFT_OK;
}

void tfti_lm_state_free(const tfti_ctx *c, const tfti_input *in,
                        tfti_lm_state *s)
{
    tfti_free(c, s->X, in->n * 4 * sizeof(double));
    tfti_free(c, s->L, in->m * 8 * sizeof(double));
    s->X = s->L = NULL;
}

void tfti_lm_state_copy(const tfti_input *in, const tfti_lm_state *src,
                        tfti_lm_state *dst)
{
    memcpy(dst->P, src->P, sizeof dst->P);
    if (in->n)
        memcpy(dst->X, src->X, in->n * 4 * sizeof(double));
    if (in->m)
        memcpy(dst->L, src->L, in->m * 8 * sizeof(double));
}

static size_t feature_doubles(const tfti_input *in, size_t per_point,
                              size_t per_line)
{
    return in->n * per_point + in->m * per_line;
}

/* The camera part of tfti_lm_normal in one block: Bc, U, gc, U24, g24. */
#define CAM_DOUBLES (24 * 18 + 18 * 18 + 18 + 24 * 24 + 24)

int tfti_lm_normal_alloc(const tfti_ctx *c, const tfti_input *in,
                         tfti_lm_normal *n)
{
    memset(n, 0, sizeof *n);
    n->Bc = tfti_alloc(c, CAM_DOUBLES * sizeof(double));
    n->W = tfti_alloc(c, feature_doubles(in, 54, 72) * sizeof(double));
    n->V = tfti_alloc(c, feature_doubles(in, 9, 16) * sizeof(double));
    n->g = tfti_alloc(c, feature_doubles(in, 3, 4) * sizeof(double));
    n->Vi = tfti_alloc(c, feature_doubles(in, 9, 16) * sizeof(double));
    if (!n->Bc || !n->W || !n->V || !n->g || !n->Vi) {
        tfti_lm_normal_free(c, in, n);
        return TFT_ERR_NOMEM;
    }
    n->U = n->Bc + 24 * 18;
    n->gc = n->U + 18 * 18;
    n->U24 = n->gc + 18;
    n->g24 = n->U24 + 24 * 24;
    return TFT_OK;
}

void tfti_lm_normal_free(const tfti_ctx *c, const tfti_input *in,
                         tfti_lm_normal *n)
{
    tfti_free(c, n->Bc, CAM_DOUBLES * sizeof(double));
    tfti_free(c, n->W, feature_doubles(in, 54, 72) * sizeof(double));
    tfti_free(c, n->V, feature_doubles(in, 9, 16) * sizeof(double));
    tfti_free(c, n->g, feature_doubles(in, 3, 4) * sizeof(double));
    tfti_free(c, n->Vi, feature_doubles(in, 9, 16) * sizeof(double));
    memset(n, 0, sizeof *n);
}

void tfti_lm_state_workspace(tfti_wsum *w, size_t n, size_t m)
{
    tfti_wsum_features(w, 0, n, 4, m, 0);
    tfti_wsum_features(w, 0, n, 0, m, 8);
}

/* lm.c's work: the step, the damping diagonal D, the camera block, W, V,
 * g, Vi and the trial state, all allocated before any is freed. */
void tfti_lm_run_workspace(tfti_wsum *w, size_t n, size_t m)
{
    tfti_wsum_features(w, 18, n, 3, m, 4); /* step */
    tfti_wsum_features(w, 18, n, 3, m, 4); /* D */
    tfti_wsum_doubles(w, CAM_DOUBLES);      /* Bc, U, gc, U24, g24 */
    tfti_wsum_features(w, 0, n, 54, m, 72); /* W */
    tfti_wsum_features(w, 0, n, 9, m, 16);  /* V */
    tfti_wsum_features(w, 0, n, 3, m, 4);   /* g */
    tfti_wsum_features(w, 0, n, 9, m, 16);  /* Vi */
    tfti_lm_state_workspace(w, n, m);       /* trial */
}
