/* solve.c - the linear pipeline of Section 6, driven step by step. */
#include <string.h>
#include "pipeline/pipeline.h"

/* Results are in the P1 = [I | 0] frame of the solve. */
static void identity_frame(tfti_job *j)
{
    for (int i = 0; i < 16; i++)
        j->frame_inv[i] = i % 5 == 0 ? 1.0 : 0.0;
}

static int enough(const tfti_job *j)
{
    if (2 * j->in.m + 4 * j->in.n >= 26)
        return TFT_OK;
    return tfti_fail(j->c->msg, TFT_ERR_TOO_FEW,
                     "need 7 points, 13 lines or a mix");
}

/* The solution's own sum of squares, as tfti_residuals counts it. */
static double reported_cost(const tfti_job *j)
{
    double lines = 0.0, pr = j->res.points_rms, lr = j->res.lines_rms;
    for (size_t i = 0; i < j->in.m; i++)
        for (int v = 0; v < 3; v++)
            lines += j->in.lines[i].count[v];
    return pr * pr * 3.0 * (double)j->in.n + lr * lr * lines;
}

/* Keep Proposition 2's cameras alt instead when their reconstruction has
 * the lower reprojection error (see tfti_estimate). */
static int keep_better(tfti_job *j, const tfti_frames *f, const double *t,
                       double alt[3][12])
{
    if (!(tfti_camera_cost(j, f, alt) < reported_cost(j)))
        return TFT_OK;
    tfti_results_free_arrays(j);
    return tfti_finish(j, f, t, alt);
}

int tfti_job_solve(tfti_job *j)
{
    tfti_frames f;
    double t[27], Pn[3][12], alt[3][12];
    int rc, has_alt = 0;
    tfti_results_free(j);
    identity_frame(j);
    if ((rc = enough(j)) || (rc = tfti_job_frames(j, &f)) ||
        (rc = tfti_estimate(j, &f, t, Pn, alt, &has_alt)) ||
        (rc = tfti_finish(j, &f, t, Pn)))
        return rc;
    return has_alt ? keep_better(j, &f, t, alt) : TFT_OK;
}

#ifndef TFT_MINIMAL /* for robust/ only */
int tfti_job_model(tfti_job *j, double P[36])
{
    tfti_frames f;
    double t[27], Pn[3][12];
    int rc;
    if ((rc = tfti_job_frames(j, &f)) || (rc = tfti_estimate(j, &f, t, Pn, NULL, NULL)))
        return rc;
    memset(P, 0, 12 * sizeof(double));
    P[0] = P[5] = P[10] = 1.0;
    for (int v = 1; v < 3; v++) {
        tfti_denormalize_camera(&f, v, Pn[v], P + 12 * v);
        tfti_unit_sign(P + 12 * v, 12);
    }
    return TFT_OK;
}
#endif
