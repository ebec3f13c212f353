/* solve_robust.c - tft_solve_robust and its getters. */
#include <math.h>
#include <string.h>
#include "robust/robust.h"

/* TFT_SAMPLER_AUTO: the 6-point solver when points make up at least half
 * of the data (it reaches the confidence 2.5x faster than 7-point linear
 * samples on points at 30-50 % outliers, see tests/bench/bench_robust.c),
 * else minimal linear samples mixing points and lines. */
static int resolve_sampler(const tft_problem *p)
{
    if (p->ransac.sampler != TFT_SAMPLER_AUTO)
        return p->ransac.sampler;
    return p->n_points >= 12 && p->n_points >= p->n_lines
               ? TFT_SAMPLER_SIX_POINT : TFT_SAMPLER_LINEAR;
}

int tfti_ransac_init(tfti_ransac *r, tft_problem *p)
{
    size_t k = p->n_points + p->n_lines;
    r->p = p;
    r->sampler = resolve_sampler(p);
    r->n = p->n_points;
    r->m = p->n_lines;
    r->err2 = tfti_alloc(p, tfti_mul(k, sizeof(double)));
    r->mask = tfti_alloc(p, tfti_mul(k, 2)); /* best + scratch */
    r->idx = tfti_alloc(p, tfti_mul(k, sizeof(size_t)));
    r->pts = tfti_alloc(p, tfti_mul(r->n, 6 * sizeof(double)));
    r->lines = tfti_alloc(p, tfti_mul(r->m, sizeof(tfti_line)));
    if (!r->err2 || !r->mask || !r->idx || (r->n && !r->pts) ||
        (r->m && !r->lines))
        return tfti_fail(p, TFT_ERR_NOMEM, "robust estimation buffers");
    return TFT_OK;
}

void tfti_ransac_free(tfti_ransac *r)
{
    tft_problem *p = r->p;
    size_t k = r->n + r->m;
    tfti_free(p, r->err2, tfti_mul(k, sizeof(double)));
    tfti_free(p, r->mask, tfti_mul(k, 2));
    tfti_free(p, r->idx, tfti_mul(k, sizeof(size_t)));
    tfti_free(p, r->pts, tfti_mul(r->n, 6 * sizeof(double)));
    tfti_free(p, r->lines, tfti_mul(r->m, sizeof(tfti_line)));
}

static int check_input(tft_problem *p, double threshold, double confidence)
{
    if (!isfinite(threshold) || !(threshold > 0.0))
        return tfti_fail(p, TFT_ERR_BAD_THRESHOLD, "robust threshold");
    if (!(confidence > 0.0 && confidence < 1.0))
        return tfti_fail(p, TFT_ERR_BAD_CONFIDENCE, "robust confidence");
    if (4 * p->n_points + 2 * p->n_lines < 26)
        return tfti_fail(p, TFT_ERR_TOO_FEW,
                         "fewer correspondences than a minimal sample");
    if (p->ransac.sampler == TFT_SAMPLER_SIX_POINT && p->n_points < 6)
        return tfti_fail(p, TFT_ERR_TOO_FEW, "the 6-point sampler needs 6 points");
    return TFT_OK;
}

int tft_solve_robust(tft_problem *p, double threshold_px, double confidence,
                     unsigned long long seed)
{
    tfti_ransac r;
    int rc = tfti_check(p);
    if (rc)
        return rc;
    tfti_results_free(p);
    p->msg[0] = '\0';
    p->diag.valid = 0; /* the final solve of the inliers measures them */
    for (int i = 0; i < 16; i++)
        p->frame_inv[i] = i % 5 == 0 ? 1.0 : 0.0;
    if ((rc = check_input(p, threshold_px, confidence)) != TFT_OK)
        return rc;
    memset(&r, 0, sizeof r);
    r.thr2 = threshold_px * threshold_px;
    r.confidence = confidence;
    tfti_rng_seed(&r.rng, (uint64_t)seed);
    if (!(rc = tfti_ransac_init(&r, p)) && !(rc = tfti_make_frames(p, &r.f)) &&
        !(rc = tfti_ransac_run(&r)))
        rc = tfti_ransac_finish(&r);
    tfti_ransac_free(&r);
    return rc;
}

void tfti_robust_forget(tft_problem *p)
{
    tfti_free(p, p->res.inliers, p->n_points + p->n_lines);
    p->res.inliers = NULL;
    memset(&p->res.robust, 0, sizeof p->res.robust);
}

int tft_get_inliers(const tft_problem *p, unsigned char *mask)
{
    int rc = tfti_check(p);
    if (rc)
        return rc;
    if (!mask)
        return TFT_ERR_INVALID_ARGUMENT;
    if (!p->solved || !p->res.inliers)
        return TFT_ERR_NOT_SOLVED;
    memcpy(mask, p->res.inliers, p->n_points + p->n_lines);
    return TFT_OK;
}

int tft_get_robust_info(const tft_problem *p, int key, double *value)
{
    int rc = tfti_check(p);
    if (rc)
        return rc;
    if (!value)
        return TFT_ERR_INVALID_ARGUMENT;
    if (!p->solved || !p->res.inliers)
        return TFT_ERR_NOT_SOLVED;
    const tfti_robust_summary *s = &p->res.robust;
    switch (key) {
    case TFT_RINFO_SAMPLES: *value = (double)s->samples; break;
    case TFT_RINFO_DEGENERATE_SAMPLES: *value = (double)s->degenerate; break;
    case TFT_RINFO_MODELS: *value = (double)s->models; break;
    case TFT_RINFO_INLIER_POINTS: *value = (double)s->inlier_points; break;
    case TFT_RINFO_INLIER_LINES: *value = (double)s->inlier_lines; break;
    case TFT_RINFO_SCORE: *value = s->score; break;
    case TFT_RINFO_REQUIRED_SAMPLES: *value = (double)s->required; break;
    default: return TFT_ERR_INVALID_ARGUMENT;
    }
    return TFT_OK;
}
