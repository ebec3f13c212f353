/* solve_robust.c - the robust solve of one job: checks, buffers, the
 * sampling loop and the final solve. */
#include <math.h>
#include <string.h>
#include "robust/robust.h"

/* The sequential test fits at 3x the threshold: a minimal model is loose
 * (at 2 px and 1 px noise a clean 6-point sample's model fits 5-50 % of
 * the inliers, at 6 px 10-100 %), and its inliers at 3x still tell it
 * from a contaminated sample's (which fit 0.35 % of the data there). */
#define TFTI_TEST_FACTOR 9.0
/* First-order errors above this multiple of the largest squared threshold
 * an exact error is compared with (4x thr^2, local optimisation's first
 * round; the test decides on first-order errors alone) are taken for
 * exact: the two agree within a few per cent below it
 * (tests/check_first_order.c), and the exact error is never below the
 * optimal one. */
#define TFTI_FIRST_ORDER_FAR 4.0

/* TFT_SAMPLER_AUTO: the 6-point solver when points make up at least half
 * of the data (it reaches the confidence 2-8x faster than 7-point linear
 * samples on points at 30-50 % outliers, see tests/bench/bench_robust.c),
 * else minimal linear samples mixing points and lines. */
static int resolve_sampler(const tfti_robust_options *o, const tfti_input *in)
{
    if (o->sampler != TFT_SAMPLER_AUTO)
        return o->sampler;
    return in->n >= 12 && in->n >= in->m ? TFT_SAMPLER_SIX_POINT
                                         : TFT_SAMPLER_LINEAR;
}

/* The buffers of one robust solve in one block, 8-byte items first: the
 * errors, the normalised copies (first-order errors), the sub-problem
 * copies, the minimal models' scratch, a sample's models, the index lists
 * and the masks (best, scratch, sample marks, the last local
 * optimisation's inliers).
 * Byte offsets into it, or the overflow flag of w. */
typedef struct layout {
    size_t err2, un, qn, pts, minimal, models, lines, idx, perm, mask, bytes;
} layout;

static void layout_of(size_t n, size_t m, tfti_wsum *w, layout *l)
{
    size_t k = n + m;
    if (k < n)
        w->overflow = 1;
    l->err2 = w->v;
    tfti_wsum_add(w, tfti_wsum_mul(w, k, sizeof(double)));
    l->un = w->v;
    tfti_wsum_add(w, tfti_wsum_mul(w, n, 6 * sizeof(double)));
    l->qn = w->v;
    tfti_wsum_add(w, tfti_wsum_mul(w, m, 18 * sizeof(double)));
    l->pts = w->v;
    tfti_wsum_add(w, tfti_wsum_mul(w, n, 6 * sizeof(double)));
    l->minimal = w->v;
    tfti_wsum_add(w, TFTI_MINIMAL_SCRATCH * sizeof(double));
    l->models = w->v;
    tfti_wsum_add(w, 3 * 36 * sizeof(double));
    l->lines = w->v;
    tfti_wsum_add(w, tfti_wsum_mul(w, m, sizeof(tfti_line)));
    l->idx = w->v;
    tfti_wsum_add(w, tfti_wsum_mul(w, k, sizeof(size_t)));
    l->perm = w->v;
    tfti_wsum_add(w, tfti_wsum_mul(w, k, sizeof(size_t)));
    l->mask = w->v;
    tfti_wsum_add(w, tfti_wsum_mul(w, k, 4));
    l->bytes = w->v;
}

/* The normalised copies (first-order errors), the marks cleared, the
 * random order of the sequential test. */
static void prepare(tfti_ransac *r)
{
    const tfti_input *in = &r->j->in;
    size_t k = r->n + r->m;
    for (size_t i = 0; i < r->n; i++)
        for (int v = 0; v < 3; v++) {
            double u[3];
            tfti_norm_point(in, &r->f, i, v, u);
            r->un[6 * i + 2 * v] = u[0];
            r->un[6 * i + 2 * v + 1] = u[1];
        }
    for (size_t i = 0; i < r->m; i++)
        for (int v = 0; v < 3; v++) {
            double q[2][3], l[3];
            tfti_norm_line(in, &r->f, i, v, q, l);
            memcpy(r->qn + 18 * i + 6 * v, q, sizeof q);
        }
    memset(r->mask, 0, 4 * k);
    for (int v = 0; v < 3; v++)
        r->k[v] = r->f.N[v][0];
    for (size_t i = 0; i < k; i++) /* Fisher-Yates */
        r->perm[i] = i;
    for (size_t i = k; i > 1; i--) {
        size_t x = tfti_rng_below(&r->test_rng, i), t = r->perm[i - 1];
        r->perm[i - 1] = r->perm[x];
        r->perm[x] = t;
    }
}

/* The buffers in the block of layout l. */
static void carve(tfti_ransac *r, char *b, const layout *l)
{
    r->block = b;
    r->block_bytes = l->bytes;
    r->err2 = (double *)(void *)(b + l->err2);
    r->un = (double *)(void *)(b + l->un);
    r->qn = (double *)(void *)(b + l->qn);
    r->pts = (double *)(void *)(b + l->pts);
    r->minimal = (double *)(void *)(b + l->minimal);
    r->models = (double (*)[36])(void *)(b + l->models);
    r->lines = (tfti_line *)(void *)(b + l->lines);
    r->idx = (size_t *)(void *)(b + l->idx);
    r->perm = (size_t *)(void *)(b + l->perm);
    r->mask = (unsigned char *)(b + l->mask);
}

int tfti_ransac_init(tfti_ransac *r, tfti_job *j, const tfti_robust_options *o,
                     double threshold, double confidence, uint64_t seed)
{
    const tfti_ctx *c = j->c;
    tfti_wsum w = {0, 0};
    layout l;
    char *b;
    int rc;
    memset(r, 0, sizeof *r);
    r->j = j;
    r->opt = o;
    r->quiet.mem = c->mem;
    r->quiet.msg = NULL;
    r->sampler = resolve_sampler(o, &j->in);
    r->n = j->in.n;
    r->m = j->in.m;
    r->thr2 = threshold * threshold;
    r->test2 = TFTI_TEST_FACTOR * r->thr2;
    r->far2 = TFTI_FIRST_ORDER_FAR * 4.0 * r->thr2;
    r->confidence = confidence;
    tfti_rng_seed(&r->rng, seed);
    tfti_rng_seed(&r->test_rng, tfti_rng_next(&r->rng)); /* a fresh stream */
    tfti_rng_seed(&r->rng, seed);
    layout_of(r->n, r->m, &w, &l);
    if (w.overflow || !(b = tfti_alloc(c, l.bytes)))
        return tfti_fail(c->msg, TFT_ERR_NOMEM, "robust estimation buffers");
    carve(r, b, &l);
    if ((rc = tfti_job_frames(j, &r->f)) != TFT_OK)
        return rc;
    prepare(r);
    tfti_sprt_init(&r->sprt, r->sampler);
    return TFT_OK;
}

void tfti_ransac_free(tfti_ransac *r)
{
    if (r->block)
        tfti_free(r->j->c, r->block, r->block_bytes);
    r->block = NULL;
}

/* The block of tfti_ransac_init and, at the end, a second set of result
 * arrays: final.c stores the inliers' solution in j while the
 * sub-problem's is still alive. The sub-problems' solves and refinements
 * never exceed those of the whole data and run while j holds no results. */
void tfti_robust_workspace(tfti_wsum *w, size_t n, size_t m)
{
    tfti_wsum b = {0, 0};
    layout l;
    layout_of(n, m, &b, &l);
    w->overflow |= b.overflow;
    tfti_wsum_block(w, b.v);
    tfti_results_workspace(w, n, m);
}

int tfti_robust_check(const tfti_job *j, const tfti_robust_options *o,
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
    int rc = tfti_robust_check(j, o, threshold, confidence);
    if (rc != TFT_OK) /* bad input loses nothing */
        return rc;
    tfti_results_free(j);
    memset(&j->diag, 0, sizeof j->diag); /* the inliers' solve measures */
    for (int i = 0; i < 16; i++)
        j->frame_inv[i] = i % 5 == 0 ? 1.0 : 0.0;
    memset(sum, 0, sizeof *sum);
    rc = tfti_ransac_init(&r, j, o, threshold, confidence, seed);
    r.out = mask;
    if (!rc && !(rc = tfti_ransac_run(&r)))
        rc = tfti_ransac_finish(&r);
    *sum = r.sum;
    tfti_ransac_free(&r);
    return rc;
}
