/* set_solution.c - the caller's start instead of tft_solve: tft_set_cameras,
 * tft_set_points_h, tft_set_lines_h (pipeline/set_solution.c does the
 * work). Left out of the minimal core (src/minimal.txt). */
#include "api/handle.h"

int tft_set_cameras(tft_problem *p, const double P[36])
{
    int rc = tfti_check(p);
    if (rc)
        return rc;
    if (!P)
        return tfti_api_fail(p, TFT_ERR_INVALID_ARGUMENT, "cameras");
    if (!tfti_all_finite(P, 36))
        return tfti_api_fail(p, TFT_ERR_NONFINITE, "cameras");
    p->msg.text[0] = '\0';
    rc = tfti_job_set_cameras(&p->job, P);
    if (rc == TFT_OK || !p->job.solved) /* the old solution is gone */
        tfti_robust_forget(p);
    return rc;
}

int tft_set_points_h(tft_problem *p, const double *X)
{
    int rc = tfti_check(p);
    if (rc)
        return rc;
    if (!X && p->job.in.n > 0)
        return tfti_api_fail(p, TFT_ERR_INVALID_ARGUMENT, "points");
    if ((rc = tfti_job_set_points(&p->job, X)) == TFT_OK)
        tfti_robust_forget(p);
    return rc;
}

int tft_set_lines_h(tft_problem *p, const double *L)
{
    int rc = tfti_check(p);
    if (rc)
        return rc;
    if (!L && p->job.in.m > 0)
        return tfti_api_fail(p, TFT_ERR_INVALID_ARGUMENT, "lines");
    if ((rc = tfti_job_set_lines(&p->job, L)) == TFT_OK)
        tfti_robust_forget(p);
    return rc;
}
