/*
 * cov_prepare.c - the camera blocks of the covariance (covariance.h):
 * the returned solution moved into the normalised frames as tft_refine
 * does it, each feature's normal-equation blocks formed and eliminated on
 * the spot (lm/cov.h), and the 18 x 18 pseudo-inverse. The frames are the job's (all its correspondences), also
 * after a robust solve whose refinement used the inliers': they define
 * the gauge (covariance.h); the tensor's and the epipoles' covariances do
 * not depend on them (the residuals are pixels).
 */
#include <string.h>
#include "lm/cov.h"
#include "pipeline/covariance.h"

/* Feature i of j alone: in1 (one point or one line), its state in s1
 * (whose cameras are set), buf holding the structure. */
static int one_feature(const tfti_job *j, const tfti_cov *cv, size_t i,
                       tfti_input *in1, tfti_lm_state *s1, double buf[8])
{
    memset(in1, 0, sizeof *in1);
    if (i < j->in.n) {
        in1->pts = j->in.pts + 6 * i;
        in1->n = 1;
        tfti_point_to_normalised(&cv->f, j->res.X + 4 * i, buf);
        s1->X = buf;
        return TFT_OK;
    }
    size_t q = i - j->in.n;
    double L[8];
    in1->lines = j->in.lines + q;
    in1->m = 1;
    tfti_point_to_normalised(&cv->f, j->res.L + 8 * q, L);
    tfti_point_to_normalised(&cv->f, j->res.L + 8 * q + 4, L + 4);
    s1->L = buf;
    if (!tfti_line_basis(L, buf))
        return tfti_fail_at(j->c->msg, TFT_ERR_DEGENERATE,
                            "3D line given by coincident points", "line",
                            q);
    return TFT_OK;
}

/* The cameras of the normalised frames and their gauge basis. */
static int cameras(const tfti_job *j, tfti_cov *cv)
{
    memset(cv->Pn[0], 0, sizeof cv->Pn[0]);
    cv->Pn[0][0] = cv->Pn[0][5] = cv->Pn[0][10] = 1.0;
    for (int v = 1; v < 3; v++)
        tfti_camera_to_normalised(&cv->f, v, j->res.P + 12 * v, cv->Pn[v]);
    int rc = tfti_lm_gauge_basis(cv->Pn[1], cv->Pn[2], cv->Bc);
    return rc ? tfti_fail(j->c->msg, rc, "gauge of the cameras") : TFT_OK;
}

/* The reduced camera system over the features in mask, and C. */
static int camera_blocks(const tfti_job *j, const unsigned char *mask,
                         tfti_cov *cv)
{
    tfti_lm_problem lp, lp1;
    tfti_lm_state s1;
    tfti_input in1;
    tfti_lm_cov_sum *sum = tfti_alloc(j->c, sizeof *sum);
    double buf[8];
    int rc = TFT_OK;
    if (!sum)
        return tfti_fail(j->c->msg, TFT_ERR_NOMEM, "covariance sums");
    tfti_lm_problem_init(&lp, j->c, &j->in, &cv->f, &cv->lm);
    memcpy(s1.P, cv->Pn, sizeof s1.P);
    lp1 = lp;
    lp1.in = &in1;
    tfti_lm_cov_begin(sum);
    for (size_t i = 0; !rc && i < j->in.n + j->in.m; i++)
        if (!mask || mask[i])
            if (!(rc = one_feature(j, cv, i, &in1, &s1, buf)))
                tfti_lm_cov_add(&lp1, &s1, 0, sum);
    if (!rc) {
        cv->cost = sum->cost;
        cv->redundancy = sum->residuals - sum->params;
        if ((rc = tfti_lm_cov_cameras(sum, cv->Bc, cv->C)))
            tfti_fail(j->c->msg, rc, "reduced camera system");
    }
    tfti_free(j->c, sum, sizeof *sum);
    return rc;
}

void tfti_cov_prepare_workspace(tfti_wsum *w)
{
    tfti_wsum_block(w, sizeof(tfti_lm_cov_sum));
}

int tfti_cov_prepare(const tfti_job *j, const unsigned char *mask,
                     tfti_cov *cv)
{
    int rc;
    cv->valid = 0;
    if ((rc = tfti_job_frames(j, &cv->f)) || (rc = cameras(j, cv)) ||
        (rc = camera_blocks(j, mask, cv)))
        return rc;
    cv->valid = 1;
    return TFT_OK;
}

int tfti_cov_feature_view(const tfti_job *j, const tfti_cov *cv, size_t i,
                          tfti_lm_problem *lp1, tfti_input *in1,
                          tfti_lm_state *s1, double buf[8])
{
    tfti_lm_problem_init(lp1, j->c, in1, &cv->f, &cv->lm);
    memcpy(s1->P, cv->Pn, sizeof s1->P);
    return one_feature(j, cv, i, in1, s1, buf);
}
