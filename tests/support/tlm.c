/*
 * tlm.c - the LM problem of a solved handle, set up as tft_refine() does
 * (normalised frames, unit cameras and points, orthonormal line pairs).
 */
#include <check.h>
#include <stdlib.h>
#include <string.h>
#include "api/handle.h"
#include "tlm.h"

void tlm_init(tlm_setup *t, tft_problem *p, int loss, double loss_scale)
{
    memset(t, 0, sizeof *t);
    const tfti_ctx *c = &p->ctx;
    const tfti_input *in = &p->job.in;
    ck_assert_int_eq(tfti_job_frames(&p->job, &t->f), TFT_OK);
    ck_assert_int_eq(tfti_lm_state_alloc(c, in, &t->s), TFT_OK);
    ck_assert_int_eq(tfti_lm_state_alloc(c, in, &t->trial), TFT_OK);
    ck_assert_int_eq(tfti_lm_normal_alloc(c, in, &t->nrm), TFT_OK);
    ck_assert_int_eq(tfti_refine_setup(&p->job, &t->f, &t->lp, &t->s),
                     TFT_OK);
    t->lp.opt.loss = loss;
    t->lp.opt.loss_scale = loss_scale;
    ck_assert_int_eq(tfti_lm_gauge_basis(t->s.P[1], t->s.P[2], t->nrm.Bc),
                     TFT_OK);
    tfti_lm_evaluate(&t->lp, &t->s, &t->nrm);
    t->nstep = 18 + 3 * in->n + 4 * in->m;
}

void tlm_free(tlm_setup *t)
{
    tfti_lm_state_free(t->lp.c, t->lp.in, &t->s);
    tfti_lm_state_free(t->lp.c, t->lp.in, &t->trial);
    tfti_lm_normal_free(t->lp.c, t->lp.in, &t->nrm);
}

double tlm_cost_along(tlm_setup *t, size_t k, double h, tfti_lm_normal *nrm2)
{
    double *step = calloc(t->nstep, sizeof *step), cost;
    ck_assert_ptr_nonnull(step);
    step[k] = h;
    tfti_lm_apply(&t->lp, &t->s, &t->nrm, step, &t->trial);
    if (nrm2)
        memcpy(nrm2->Bc, t->nrm.Bc, 24 * 18 * sizeof(double));
    cost = tfti_lm_evaluate(&t->lp, &t->trial, nrm2);
    free(step);
    return cost;
}

double tlm_gradient(const tfti_lm_normal *nrm, size_t k)
{
    return k < 18 ? nrm->gc[k] : nrm->g[k - 18];
}

/* Feature holding step coordinate k >= 18, and k's place in its block. */
static size_t feature_of(const tfti_input *p, size_t k, size_t *local)
{
    size_t j = k - 18;
    if (j < 3 * p->n) {
        *local = j % 3;
        return j / 3;
    }
    j -= 3 * p->n;
    *local = j % 4;
    return p->n + j / 4;
}

double tlm_gn_entry(const tlm_setup *t, size_t r, size_t c)
{
    const tfti_input *p = t->lp.in;
    size_t a, b, fr, fc, k;
    if (r < 18 && c < 18)
        return t->nrm.U[18 * r + c];
    if (r >= 18 && c < 18)
        return tlm_gn_entry(t, c, r);
    fc = feature_of(p, c, &b);
    k = tfti_lm_feature_dim(p, fc);
    if (r < 18)
        return t->nrm.W[tfti_lm_w_offset(p, fc) + k * r + b];
    fr = feature_of(p, r, &a);
    if (fr != fc)
        return 0.0;
    return t->nrm.V[tfti_lm_v_offset(p, fc) + k * a + b];
}
