/* solve.c - the entry points of the pipeline: tft_solve, tft_refine and the
 * refinement report (the caller's start: set_solution.c). Each validates,
 * then hands the job to pipeline/. */
#include "api/handle.h"

/* A new solution replaces the last one, robust result included. */
static int begin(tft_problem *p)
{
    int rc = tfti_check(p);
    if (rc)
        return rc;
    p->msg.text[0] = '\0';
    tfti_robust_forget(p);
    return TFT_OK;
}

int tft_solve(tft_problem *p)
{
    int rc = begin(p);
    return rc ? rc : tfti_job_solve(&p->job);
}

/* The refinement works on every correspondence, so a robust result (the
 * inliers' solution) ends with it; a failed run leaves both. */
int tft_refine(tft_problem *p)
{
    int rc = tfti_check(p);
    if (rc)
        return rc;
    if ((rc = tfti_job_refine(&p->job)) == TFT_OK) {
        tfti_robust_forget(p);
        tfti_cov_refined(p);
    }
    return rc;
}

static int is_cost(int key)
{
    return key == TFT_INFO_INITIAL_COST || key == TFT_INFO_FINAL_COST;
}

static int is_count(int key)
{
    return key == TFT_INFO_ITERATIONS || key == TFT_INFO_SUCCESSFUL_STEPS ||
           key == TFT_INFO_UNSUCCESSFUL_STEPS || key == TFT_INFO_TERMINATION ||
           key == TFT_INFO_COST_EVALUATIONS ||
           key == TFT_INFO_JACOBIAN_EVALUATIONS;
}

/* Handle, then output and key, then the refinement itself. */
static int refined(const tft_problem *p, const void *value, int key_ok)
{
    int rc = tfti_check(p);
    if (rc)
        return rc;
    if (!value || !key_ok)
        return TFT_ERR_INVALID_ARGUMENT;
    return p->job.solved && p->job.res.refined ? TFT_OK : TFT_ERR_NOT_SOLVED;
}

int tft_get_refine_info(const tft_problem *p, int key, double *value)
{
    int rc = refined(p, value, is_cost(key));
    if (rc == TFT_OK)
        *value = key == TFT_INFO_INITIAL_COST ? p->job.res.summary.initial_cost
                                              : p->job.res.summary.final_cost;
    return rc;
}

int tft_get_refine_count(const tft_problem *p, int key, int *value)
{
    int rc = refined(p, value, is_count(key));
    const tfti_lm_summary *m = rc ? NULL : &p->job.res.summary;
    if (rc)
        return rc;
    switch (key) {
    case TFT_INFO_ITERATIONS: *value = m->iterations; break;
    case TFT_INFO_SUCCESSFUL_STEPS: *value = m->successful; break;
    case TFT_INFO_UNSUCCESSFUL_STEPS: *value = m->unsuccessful; break;
    case TFT_INFO_TERMINATION: *value = m->termination; break;
    case TFT_INFO_COST_EVALUATIONS: *value = m->f_evals; break;
    default: *value = m->j_evals; break;
    }
    return TFT_OK;
}
