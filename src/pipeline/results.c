/* results.c - the per-feature result arrays of a job, sized by its
 * counts; everything else of tfti_result lives inside the struct. */
#include <string.h>
#include "pipeline/pipeline.h"

int tfti_results_alloc(tfti_job *j)
{
    tfti_result *r = &j->res;
    size_t n = j->in.n, m = j->in.m;
    r->X = tfti_alloc(j->c, tfti_mul(n, 4 * sizeof(double)));
    r->point_res = tfti_alloc(j->c, tfti_mul(n, sizeof(double)));
    r->L = tfti_alloc(j->c, tfti_mul(m, 8 * sizeof(double)));
    r->line_res = tfti_alloc(j->c, tfti_mul(m, sizeof(double)));
    if ((n && (!r->X || !r->point_res)) || (m && (!r->L || !r->line_res)))
        return tfti_fail(j->c->msg, TFT_ERR_NOMEM, "result arrays");
    return TFT_OK;
}

void tfti_results_free_arrays(tfti_job *j)
{
    tfti_result *r = &j->res;
    size_t n = j->in.n, m = j->in.m;
    tfti_free(j->c, r->X, tfti_mul(n, 4 * sizeof(double)));
    tfti_free(j->c, r->point_res, tfti_mul(n, sizeof(double)));
    tfti_free(j->c, r->L, tfti_mul(m, 8 * sizeof(double)));
    tfti_free(j->c, r->line_res, tfti_mul(m, sizeof(double)));
    r->X = r->point_res = r->L = r->line_res = NULL;
    j->solved = 0;
}

void tfti_results_free(tfti_job *j)
{
    tfti_results_free_arrays(j);
    memset(&j->res, 0, sizeof j->res);
}

void tfti_job_residuals(tfti_job *j)
{
    tfti_result *r = &j->res;
    tfti_residuals(&j->in, r->P, r->X, r->L, r->point_res, r->line_res,
                   &r->points_rms, &r->lines_rms);
}
