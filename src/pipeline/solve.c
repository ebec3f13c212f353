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

int tfti_job_solve(tfti_job *j)
{
    tfti_frames f;
    double t[27], Pn[3][12];
    int rc;
    tfti_results_free(j);
    identity_frame(j);
    if ((rc = enough(j)) || (rc = tfti_job_frames(j, &f)) ||
        (rc = tfti_estimate(j, &f, t, Pn)))
        return rc;
    return tfti_finish(j, &f, t, Pn);
}

int tfti_job_model(tfti_job *j, double P[36])
{
    tfti_frames f;
    double t[27], Pn[3][12];
    int rc;
    if ((rc = tfti_job_frames(j, &f)) || (rc = tfti_estimate(j, &f, t, Pn)))
        return rc;
    memset(P, 0, 12 * sizeof(double));
    P[0] = P[5] = P[10] = 1.0;
    for (int v = 1; v < 3; v++) {
        tfti_denormalize_camera(&f, v, Pn[v], P + 12 * v);
        tfti_unit_sign(P + 12 * v, 12);
    }
    return TFT_OK;
}
