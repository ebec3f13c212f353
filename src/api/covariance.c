/*
 * covariance.c - tft_covariance_size, tft_get_covariance and
 * tft_transfer_point_cov: validation, the camera blocks formed once per
 * solution (pipeline/cov_prepare.c, kept in the handle), sigma, and the
 * block asked for (pipeline/cov_blocks.c).
 */
#include <math.h>
#include "api/handle.h"

static const size_t sizes[] = {0, 27 * 27, 4, 4, 24 * 24, 9, 1, 1};

int tft_covariance_size(int kind, size_t *count)
{
    if (!count || kind < TFT_COV_TENSOR || kind > TFT_COV_SIGMA_ESTIMATED)
        return TFT_ERR_INVALID_ARGUMENT;
    *count = sizes[kind];
    return TFT_OK;
}

/* The refined solution, its camera blocks formed (p->cov: allocated on
 * the first request after a refinement, freed when the solution changes;
 * counted in tft_workspace_size's TFT_WORK_REFINE). */
static int blocks(tft_problem *p)
{
    int rc;
    if (!p->job.solved || !p->job.res.refined)
        return tfti_api_fail(p, TFT_ERR_NOT_SOLVED,
                             "a covariance needs tft_refine() (or a "
                             "robust solve that refined)");
    if (p->cov && p->cov->valid)
        return TFT_OK;
    if (!p->cov && !(p->cov = tfti_alloc(&p->ctx, sizeof *p->cov)))
        return tfti_api_fail(p, TFT_ERR_NOMEM, "covariance blocks");
    p->msg.text[0] = '\0';
    p->cov->valid = 0;
    p->cov->lm = p->cov_lm;
    if ((rc = tfti_cov_prepare(&p->job, p->inliers, p->cov)) != TFT_OK)
        tfti_cov_forget(p);
    return rc;
}

/* sigma^2 of the covariances: the option, else cost / (N - d). */
static int variance(tft_problem *p, int estimated, double *s2)
{
    const tfti_cov *cv = p->cov;
    if (!estimated && p->noise_sigma > 0.0) {
        *s2 = p->noise_sigma * p->noise_sigma;
        return TFT_OK;
    }
    if (!(cv->redundancy > 0.0))
        return tfti_api_fail(p, TFT_ERR_TOO_FEW,
                             "no redundancy (N <= d) to estimate sigma: set "
                             "TFT_OPT_NOISE_SIGMA");
    *s2 = cv->cost / cv->redundancy;
    return TFT_OK;
}

/* Arguments of tft_get_covariance, then the state they ask about. */
static int check_request(tft_problem *p, int kind, size_t index,
                         const double *out)
{
    int rc = tfti_check(p);
    size_t count;
    if (rc)
        return rc;
    if (!out)
        return tfti_api_fail(p, TFT_ERR_INVALID_ARGUMENT, "output");
    if (tft_covariance_size(kind, &count))
        return tfti_api_fail(p, TFT_ERR_INVALID_ARGUMENT,
                             "unknown covariance kind");
    if (kind == TFT_COV_POINT && index >= p->job.in.n)
        return tfti_fail_at(&p->msg, TFT_ERR_INVALID_ARGUMENT,
                            "index beyond the points", "point", index);
    if (kind != TFT_COV_POINT && index != 0)
        return tfti_api_fail(p, TFT_ERR_INVALID_ARGUMENT,
                             "index must be 0 but for TFT_COV_POINT");
    if ((rc = blocks(p)) != TFT_OK)
        return rc;
    if (kind == TFT_COV_POINT && p->inliers && !p->inliers[index])
        return tfti_fail_at(&p->msg, TFT_ERR_NOT_SOLVED,
                            "an outlier of the robust solve was not refined",
                            "point", index);
    return TFT_OK;
}

int tft_get_covariance(tft_problem *p, int kind, size_t index, double *out)
{
    double s2 = 0.0;
    int rc = check_request(p, kind, index, out);
    if (!rc)
        rc = variance(p, kind == TFT_COV_SIGMA_ESTIMATED, &s2);
    if (rc)
        return rc;
    switch (kind) {
    case TFT_COV_TENSOR: tfti_cov_tensor(&p->job, p->cov, s2, out); break;
    case TFT_COV_CAMERAS:
        tfti_cov_cameras(&p->job, p->cov, s2, out);
        break;
    case TFT_COV_POINT:
        return tfti_cov_point(&p->job, p->cov, index, s2, out);
    case TFT_COV_E21:
    case TFT_COV_E31:
        if (!tfti_cov_epipole(&p->job, p->cov, kind == TFT_COV_E21 ? 1 : 2,
                              s2, out))
            return tfti_api_fail(p, TFT_ERR_AT_INFINITY,
                                 kind == TFT_COV_E21 ? "epipole e21"
                                                     : "epipole e31");
        break;
    default: *out = sqrt(s2); break;
    }
    return TFT_OK;
}

/* A measurement covariance: finite, symmetric, diagonal >= 0. */
static int measurement_ok(tft_problem *p, const double *c)
{
    double big = 0.0;
    if (!tfti_all_finite(c, 16))
        return tfti_api_fail(p, TFT_ERR_NONFINITE, "cov12");
    for (int k = 0; k < 16; k++)
        big = fmax(big, fabs(c[k]));
    for (int r = 0; r < 4; r++) {
        if (c[5 * r] < 0.0)
            return tfti_api_fail(p, TFT_ERR_INVALID_ARGUMENT,
                                 "cov12 has a negative variance");
        for (int k = 0; k < r; k++)
            if (fabs(c[4 * r + k] - c[4 * k + r]) > 1e-12 * big)
                return tfti_api_fail(p, TFT_ERR_INVALID_ARGUMENT,
                                     "cov12 is not symmetric");
    }
    return TFT_OK;
}

int tft_transfer_point_cov(tft_problem *p, const double x1[2],
                           const double x2[2], const double cov12[16],
                           double x3[2], double cov3[4])
{
    double s2 = 0.0;
    int rc = tfti_check(p);
    if (rc)
        return rc;
    if (!x1 || !x2 || !x3 || !cov3)
        return tfti_api_fail(p, TFT_ERR_INVALID_ARGUMENT, "points");
    if (!tfti_all_finite(x1, 2) || !tfti_all_finite(x2, 2))
        return tfti_api_fail(p, TFT_ERR_NONFINITE, "points");
    if (cov12 && (rc = measurement_ok(p, cov12)) != TFT_OK)
        return rc;
    if ((rc = blocks(p)) || (rc = variance(p, 0, &s2)))
        return rc;
    if (!tfti_cov_transfer(&p->job, p->cov, s2, x1, x2, cov12, x3, cov3))
        return tfti_api_fail(p, TFT_ERR_DEGENERATE,
                             "the transferred point is undefined or at "
                             "infinity");
    return TFT_OK;
}
