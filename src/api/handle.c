/* handle.c - life cycle of a tft_problem. */
#include <string.h>
#include "api/handle.h"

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
    p->ctx.mem.fn = fn;
    p->ctx.mem.ud = ud;
    p->ctx.msg = &p->msg;
    p->job.c = &p->ctx;
    tfti_options_defaults(p);
    for (int i = 0; i < 16; i++)
        p->job.frame_inv[i] = i % 5 == 0 ? 1.0 : 0.0;
    *out = p;
    return TFT_OK;
}

int tft_problem_create(tft_problem **out)
{
    return tft_problem_create_with(tfti_default_alloc, NULL, out);
}

void tfti_robust_forget(tft_problem *p)
{
    tfti_free(&p->ctx, p->inliers, p->job.in.n + p->job.in.m);
    p->inliers = NULL;
    memset(&p->robust, 0, sizeof p->robust);
    tfti_cov_forget(p);
}

void tfti_cov_forget(tft_problem *p)
{
    tfti_free(&p->ctx, p->cov, sizeof *p->cov);
    p->cov = NULL;
}

void tfti_cov_refined(tft_problem *p)
{
    tfti_cov_forget(p);
    p->cov_lm = p->job.lm;
}

void tfti_input_changed(tft_problem *p)
{
    tfti_robust_forget(p);
    tfti_results_free(&p->job);
    p->job.diag.valid = 0;
}

static void input_free(tft_problem *p)
{
    tfti_free(&p->ctx, p->pts, tfti_mul(p->cap_points, 6 * sizeof(double)));
    tfti_free(&p->ctx, p->lines, tfti_mul(p->cap_lines, sizeof(tfti_line)));
    p->pts = NULL;
    p->lines = NULL;
    p->cap_points = p->cap_lines = 0;
    memset(&p->job.in, 0, sizeof p->job.in);
}

void tft_problem_destroy(tft_problem *p)
{
    if (!p || p->magic != TFTI_MAGIC)
        return;
    tfti_input_changed(p);
    input_free(p);
    p->magic = TFTI_DEAD;
    p->ctx.mem.fn(p->ctx.mem.ud, p, sizeof *p, 0);
}

int tft_problem_clear(tft_problem *p)
{
    int rc = tfti_check(p);
    if (rc)
        return rc;
    tfti_input_changed(p);
    input_free(p);
    p->msg.text[0] = '\0';
    return TFT_OK;
}

int tfti_check(const tft_problem *p)
{
    if (!p)
        return TFT_ERR_INVALID_ARGUMENT;
    return p->magic == TFTI_MAGIC ? TFT_OK : TFT_ERR_MISUSE;
}

int tfti_api_fail(tft_problem *p, int code, const char *what)
{
    return tfti_fail(&p->msg, code, what);
}
