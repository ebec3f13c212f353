/* robust.c - tft_solve_robust and its figures. The inlier mask is the
 * handle's: allocated here, filled by robust/, kept until the solution
 * changes. */
#include <string.h>
#include "api/handle.h"

int tft_solve_robust(tft_problem *p, double threshold_px, double confidence,
                     uint64_t seed)
{
    int rc = tfti_check(p);
    size_t k;
    unsigned char *mask;
    if (rc)
        return rc;
    p->msg.text[0] = '\0';
    tfti_robust_forget(p);
    k = p->job.in.n + p->job.in.m;
    if (!(mask = tfti_alloc(&p->ctx, k)) && k > 0)
        return tfti_api_fail(p, TFT_ERR_NOMEM, "inlier mask");
    rc = tfti_robust_solve(&p->job, &p->ransac, threshold_px, confidence,
                           seed, mask, &p->robust);
    if (rc) {
        tfti_free(&p->ctx, mask, k);
        memset(&p->robust, 0, sizeof p->robust);
        return rc;
    }
    p->inliers = mask;
    tfti_cov_refined(p);
    return TFT_OK;
}

/* Handle, then output and key, then the robust result itself. */
static int robust_ready(const tft_problem *p, const void *out, int key_ok)
{
    int rc = tfti_check(p);
    if (rc)
        return rc;
    if (!out || !key_ok)
        return TFT_ERR_INVALID_ARGUMENT;
    return p->job.solved && p->inliers ? TFT_OK : TFT_ERR_NOT_SOLVED;
}

int tft_get_inliers(const tft_problem *p, unsigned char *mask)
{
    int rc = tfti_check(p);
    if (rc)
        return rc;
    size_t n = p->job.in.n + p->job.in.m; /* NULL for no features, as the
                                            * result getters take it */
    rc = robust_ready(p, mask || n == 0 ? (const void *)p : NULL, 1);
    if (rc == TFT_OK)
        memcpy(mask, p->inliers, n);
    return rc;
}

int tft_get_robust_info(const tft_problem *p, int key, double *value)
{
    int rc = robust_ready(p, value, key == TFT_RINFO_SCORE);
    if (rc == TFT_OK)
        *value = p->robust.score;
    return rc;
}

static int is_count(int key)
{
    return key >= TFT_RINFO_SAMPLES && key <= TFT_RINFO_REQUIRED_SAMPLES &&
           key != TFT_RINFO_SCORE;
}

int tft_get_robust_count(const tft_problem *p, int key, size_t *value)
{
    int rc = robust_ready(p, value, is_count(key));
    const tfti_robust_summary *s = rc ? NULL : &p->robust;
    if (rc)
        return rc;
    switch (key) {
    case TFT_RINFO_SAMPLES: *value = (size_t)s->samples; break;
    case TFT_RINFO_DEGENERATE_SAMPLES: *value = (size_t)s->degenerate; break;
    case TFT_RINFO_MODELS: *value = (size_t)s->models; break;
    case TFT_RINFO_INLIER_POINTS: *value = s->inlier_points; break;
    case TFT_RINFO_INLIER_LINES: *value = s->inlier_lines; break;
    default: *value = (size_t)s->required; break;
    }
    return TFT_OK;
}
