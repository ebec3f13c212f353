/* solve_robust.c - the robust solve of one job: checks, buffers, the
 * sampling loop and the final solve. */
#include <math.h>
#include <string.h>
#include "robust/robust.h"

/* TFT_SAMPLER_AUTO: the 6-point solver when points make up at least half
 * of the data (it reaches the confidence 2.5x faster than 7-point linear
 * samples on points at 30-50 % outliers, see tests/bench/bench_robust.c),
 * else minimal linear samples mixing points and lines. */
static int resolve_sampler(const tfti_robust_options *o, const tfti_input *in)
{
    if (o->sampler != TFT_SAMPLER_AUTO)
        return o->sampler;
    return in->n >= 12 && in->n >= in->m ? TFT_SAMPLER_SIX_POINT
                                         : TFT_SAMPLER_LINEAR;
}

int tfti_ransac_init(tfti_ransac *r, tfti_job *j)
{
    const tfti_ctx *c = j->c;
    size_t k = j->in.n + j->in.m;
    r->j = j;
    r->quiet.mem = c->mem;
    r->quiet.msg = NULL;
    r->sampler = resolve_sampler(r->opt, &j->in);
    r->n = j->in.n;
    r->m = j->in.m;
    r->err2 = tfti_alloc(c, tfti_mul(k, sizeof(double)));
    r->mask = tfti_alloc(c, tfti_mul(k, 2)); /* best + scratch */
    r->idx = tfti_alloc(c, tfti_mul(k, sizeof(size_t)));
    r->pts = tfti_alloc(c, tfti_mul(r->n, 6 * sizeof(double)));
    r->lines = tfti_alloc(c, tfti_mul(r->m, sizeof(tfti_line)));
    if (!r->err2 || !r->mask || !r->idx || (r->n && !r->pts) ||
        (r->m && !r->lines))
        return tfti_fail(c->msg, TFT_ERR_NOMEM, "robust estimation buffers");
    return TFT_OK;
}

void tfti_ransac_free(tfti_ransac *r)
{
    const tfti_ctx *c = r->j->c;
    size_t k = r->n + r->m;
    tfti_free(c, r->err2, tfti_mul(k, sizeof(double)));
    tfti_free(c, r->mask, tfti_mul(k, 2));
    tfti_free(c, r->idx, tfti_mul(k, sizeof(size_t)));
    tfti_free(c, r->pts, tfti_mul(r->n, 6 * sizeof(double)));
    tfti_free(c, r->lines, tfti_mul(r->m, sizeof(tfti_line)));
}

/* The buffers of tfti_ransac_init (errors, the two masks, the index list,
 * the copies of the correspondences) and, at the end, a second set of
 * result arrays: final.c stores the inliers' solution in j while the
 * sub-problem's is still alive. The sub-problems' solves and refinements
 * never exceed those of the whole data and run while j holds no results. */
void tfti_robust_workspace(tfti_wsum *w, size_t n, size_t m)
{
    size_t k = n + m;
    if (k < n)
        w->overflow = 1;
    tfti_wsum_block(w, tfti_wsum_mul(w, k, sizeof(double)));
    tfti_wsum_block(w, tfti_wsum_mul(w, k, 2));
    tfti_wsum_block(w, tfti_wsum_mul(w, k, sizeof(size_t)));
    tfti_wsum_block(w, tfti_wsum_mul(w, n, 6 * sizeof(double)));
    tfti_wsum_block(w, tfti_wsum_mul(w, m, sizeof(tfti_line)));
    tfti_results_workspace(w, n, m);
}

static int check_input(const tfti_job *j, const tfti_robust_options *o,
                       double threshold, double confidence)
{
    tfti_msg *m = j->c->msg;
    if (!isfinite(threshold) || !(threshold > 0.0))
        return tfti_fail(m, TFT_ERR_BAD_THRESHOLD, "robust threshold");
    if (!(confidence > 0.0 && confidence < 1.0))
        return tfti_fail(m, TFT_ERR_BAD_CONFIDENCE, "robust confidence");
    if (4 * j->in.n + 2 * j->in.m < 26)
        return tfti_fail(m, TFT_ERR_TOO_FEW,
                         "fewer correspondences than a minimal sample");
    if (o->sampler == TFT_SAMPLER_SIX_POINT && j->in.n < 6)
        return tfti_fail(m, TFT_ERR_TOO_FEW,
                         "the 6-point sampler needs 6 points");
    return TFT_OK;
}

int tfti_robust_solve(tfti_job *j, const tfti_robust_options *o,
                      double threshold, double confidence, uint64_t seed,
                      unsigned char *mask, tfti_robust_summary *sum)
{
    tfti_ransac r;
    int rc;
    tfti_results_free(j);
    memset(&j->diag, 0, sizeof j->diag); /* the inliers' solve measures */
    for (int i = 0; i < 16; i++)
        j->frame_inv[i] = i % 5 == 0 ? 1.0 : 0.0;
    if ((rc = check_input(j, o, threshold, confidence)) != TFT_OK)
        return rc;
    memset(&r, 0, sizeof r);
    r.opt = o;
    r.out = mask;
    r.thr2 = threshold * threshold;
    r.confidence = confidence;
    tfti_rng_seed(&r.rng, seed);
    if (!(rc = tfti_ransac_init(&r, j)) && !(rc = tfti_job_frames(j, &r.f)) &&
        !(rc = tfti_ransac_run(&r)))
        rc = tfti_ransac_finish(&r);
    if (!rc)
        *sum = r.sum;
    tfti_ransac_free(&r);
    return rc;
}
