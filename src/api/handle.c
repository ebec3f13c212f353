/* handle.c - life cycle of a tft_problem. */
#include <math.h>
#include <string.h>
#include "internal.h"

/* The linear method is chosen by measurement (README, "Choice of the
 * linear method"; examples/experiments/weighting): 4 equations per point
 * and the algebraic minimisation over the epipoles beat the paper's 9
 * equations and Proposition 2 on every scene class; no re-weighting. */
static void set_defaults(tft_problem *p)
{
    p->eq_per_point = 4;
    p->camera_method = TFT_CAMERAS_RECOMPUTE;
    p->line_reweight = 0;
    p->epipole_method = TFT_EPIPOLES_ALGEBRAIC;
    p->point_reweight = 0;
    p->point_weight_kind = TFTI_PW_SAMPSON;
    p->tri_iters = 20;
    p->lm.max_iterations = 500;
    p->lm.ftol = 1e-12;
    p->lm.ptol = 1e-12;
    p->lm.gtol = 1e-14;
    p->lm.damping = 1e-4;
    p->lm.loss = TFT_LOSS_NONE;
    p->lm.loss_scale = 1.0;
    p->ransac.max_samples = 100000;
    p->ransac.sampler = TFT_SAMPLER_AUTO;
    p->ransac.local_rounds = 4;
    for (int i = 0; i < 16; i++)
        p->frame_inv[i] = i % 5 == 0 ? 1.0 : 0.0;
}

int tft_problem_create_with(tft_alloc_fn fn, void *ud, tft_problem **out)
{
    if (!out)
        return TFT_ERR_INVALID_ARGUMENT;
    *out = NULL;
    if (!fn)
        return TFT_ERR_INVALID_ARGUMENT;
    tft_problem *p = fn(ud, NULL, 0, sizeof *p);
    if (!p)
        return TFT_ERR_NOMEM;
    memset(p, 0, sizeof *p);
    p->magic = TFTI_MAGIC;
    p->alloc = fn;
    p->ud = ud;
    set_defaults(p);
    *out = p;
    return TFT_OK;
}

int tft_problem_create(tft_problem **out)
{
    return tft_problem_create_with(tfti_default_alloc, NULL, out);
}

void tfti_results_free(tft_problem *p)
{
    tfti_result *r = &p->res;
    tfti_free(p, r->X, tfti_mul(p->n_points, 4 * sizeof(double)));
    tfti_free(p, r->point_res, tfti_mul(p->n_points, sizeof(double)));
    tfti_free(p, r->L, tfti_mul(p->n_lines, 8 * sizeof(double)));
    tfti_free(p, r->line_res, tfti_mul(p->n_lines, sizeof(double)));
    tfti_free(p, r->inliers, p->n_points + p->n_lines);
    memset(r, 0, sizeof *r);
    p->solved = 0;
}

static void input_free(tft_problem *p)
{
    tfti_free(p, p->pts, tfti_mul(p->cap_points, 6 * sizeof(double)));
    tfti_free(p, p->lines, tfti_mul(p->cap_lines, sizeof(tfti_line)));
    p->pts = NULL;
    p->lines = NULL;
    p->n_points = p->cap_points = 0;
    p->n_lines = p->cap_lines = 0;
}

void tft_problem_destroy(tft_problem *p)
{
    if (!p || p->magic != TFTI_MAGIC)
        return;
    tfti_results_free(p);
    input_free(p);
    p->magic = TFTI_DEAD;
    p->alloc(p->ud, p, sizeof *p, 0);
}

int tft_problem_clear(tft_problem *p)
{
    int rc = tfti_check(p);
    if (rc)
        return rc;
    tfti_results_free(p);
    input_free(p);
    p->diag.valid = 0;
    p->msg[0] = '\0';
    return TFT_OK;
}

int tfti_check(const tft_problem *p)
{
    if (!p)
        return TFT_ERR_INVALID_ARGUMENT;
    return p->magic == TFTI_MAGIC ? TFT_OK : TFT_ERR_MISUSE;
}

int tfti_all_finite(const double *x, size_t n)
{
    for (size_t i = 0; i < n; i++)
        if (!isfinite(x[i]))
            return 0;
    return 1;
}
