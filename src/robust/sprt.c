/* sprt.c - early rejection of bad models by Wald's sequential probability
 * ratio test (Matas & Chum 2005; Chum & Matas 2008, "Optimal randomized
 * RANSAC"). A model of a minimal sample is checked correspondence by
 * correspondence in random order; each fit multiplies the likelihood
 * ratio of "bad" (a correspondence fits with probability delta) against
 * "good" (probability eps) by delta / eps, each misfit by
 * (1 - delta) / (1 - eps), and the model is rejected once the ratio
 * exceeds A. A good model is then rejected with probability at most 1 / A,
 * so a clean sample succeeds with probability (1 - 1 / A) and the stopping
 * rule counts the samples drawn under each A. A minimises the expected
 * time per sample (Chum & Matas eq. 13). */
#include <math.h>
#include "robust/robust.h"

/* Time to generate the models of one sample, over the models per sample,
 * in correspondence checks (instruction counts, tests/bench/bench_robust):
 * the 6-point solver about 120 checks for 2.4 models, a minimal linear
 * solve about 400 checks for one model. */
#define COST_SIX_POINT 100.0
#define COST_LINEAR 1000.0
/* The prior of delta and its weight in checks; the estimate is then the
 * fits per check of the rejected models (their samples excluded; at 3x a
 * 2 px threshold about 0.004 for points, 0.03 with a quarter lines). */
#define DELTA_PRIOR 0.05
#define DELTA_WEIGHT 20.0
#define DELTA_MIN 1e-3
/* delta moves A when it changes by this factor */
#define DELTA_STEP 1.1

/* A from A = K + log A, K = cost C + 1, with C the expected log-ratio
 * step of a bad model; no test (A infinite) unless eps clearly exceeds
 * delta. */
static double decision_threshold(double eps, double delta, double cost)
{
    if (!(eps > 1.5 * delta) || !(eps < 1.0))
        return HUGE_VAL;
    double c = (1.0 - delta) * log((1.0 - delta) / (1.0 - eps)) +
               delta * log(delta / eps);
    double k = cost * c + 1.0, a = k;
    for (int i = 0; i < 8; i++)
        a = k + log(a);
    return a;
}

/* A new A opens a segment; when none is left the two oldest merge with
 * the smaller A (the stopping rule stays conservative). */
static void update_threshold(tfti_sprt *s)
{
    double a = decision_threshold(s->eps, s->delta, s->cost);
    s->delta_at = s->delta;
    if (a == s->A)
        return;
    s->A = a;
    s->prob_at = -1.0; /* segment logs to recompute */
    if (s->seg_k[s->segments - 1] == 0) {
        s->seg_A[s->segments - 1] = a;
        return;
    }
    if (s->segments == TFTI_SPRT_SEGMENTS) {
        s->seg_A[0] = fmin(s->seg_A[0], s->seg_A[1]);
        s->seg_k[0] += s->seg_k[1];
        for (int i = 1; i + 1 < s->segments; i++) {
            s->seg_A[i] = s->seg_A[i + 1];
            s->seg_k[i] = s->seg_k[i + 1];
        }
        s->segments--;
    }
    s->seg_A[s->segments] = a;
    s->seg_k[s->segments] = 0;
    s->segments++;
}

void tfti_sprt_init(tfti_sprt *s, int sampler)
{
    s->cost = sampler == TFT_SAMPLER_SIX_POINT ? COST_SIX_POINT : COST_LINEAR;
    s->delta = DELTA_PRIOR;
    s->rej_in = s->rej_checked = 0.0;
    s->eps = 0.0;
    s->A = HUGE_VAL;
    s->segments = 1;
    s->seg_A[0] = HUGE_VAL;
    s->seg_k[0] = 0;
    s->prob_at = -1.0;
    update_threshold(s);
}

void tfti_sprt_set_eps(tfti_sprt *s, double eps)
{
    s->eps = eps;
    update_threshold(s);
}

void tfti_sprt_count_sample(tfti_sprt *s)
{
    s->seg_k[s->segments - 1]++;
}

/* A rejected model had fits of checks: delta's estimate. */
static void rejected(tfti_sprt *s, long fits, long checks)
{
    s->rej_in += (double)fits;
    s->rej_checked += (double)checks;
    s->delta = fmax((s->rej_in + DELTA_PRIOR * DELTA_WEIGHT) /
                    (s->rej_checked + DELTA_WEIGHT), DELTA_MIN);
    if (s->delta > DELTA_STEP * s->delta_at ||
        s->delta * DELTA_STEP < s->delta_at)
        update_threshold(s);
}

/* log(1 - prob (1 - 1 / A)) of segment i, kept for the last prob. */
static double segment_log(tfti_sprt *s, int i, double prob)
{
    if (prob != s->prob_at) {
        for (int k = 0; k < s->segments; k++)
            s->seg_log[k] = log1p(-prob * (1.0 - 1.0 / s->seg_A[k]));
        s->prob_at = prob;
    }
    return s->seg_log[i];
}

/* Every sample so far failed with probability 1 - prob (1 - 1 / A) under
 * its A; the samples still needed under the current A for the
 * confidence. */
long tfti_sprt_required(tfti_sprt *s, double confidence, double prob,
                        long cap)
{
    double failed = 0.0, step;
    long done = 0;
    if (!(prob > 0.0))
        return cap;
    prob = fmin(prob, 1.0);
    for (int i = 0; i < s->segments; i++) {
        failed += (double)s->seg_k[i] * segment_log(s, i, prob);
        done += s->seg_k[i];
    }
    step = segment_log(s, s->segments - 1, prob);
    if (!(step < 0.0))
        return cap;
    if (isinf(step)) /* prob 1 and no test: the next sample succeeds */
        return done + 1 > cap ? cap : done + 1;
    double more = (log1p(-confidence) - failed) / step;
    if (!(more > 0.0))
        return done;
    more = ceil(more);
    return more >= (double)(cap - done) ? cap : done + (long)more;
}

/* Marks (or clears) the members of the sample in r->idx. */
static void mark_sample(tfti_ransac *r, tfti_mix mix, unsigned char on)
{
    unsigned char *mark = r->mask + 2 * (r->n + r->m);
    for (int i = 0; i < mix.points + mix.lines; i++)
        mark[r->idx[i]] = on;
}

/* The exact errors of an accepted model where they can matter, and its
 * MSAC score. */
static void complete(tfti_ransac *r, tfti_model *md, double *score,
                     size_t *in_pts, size_t *in_lines)
{
    double sc = 0.0;
    size_t a = 0, b = 0;
    tfti_model_views(r, md);
    for (size_t i = 0; i < r->n + r->m; i++) {
        double e = r->err2[i];
        if (!(e > r->far2))
            r->err2[i] = e = tfti_err2_exact(r, md, i, 0);
        if (e < r->thr2)
            *(i < r->n ? &a : &b) += 1;
        sc += e < r->thr2 ? e : r->thr2;
    }
    *score = sc;
    *in_pts = a;
    *in_lines = b;
}

int tfti_sprt_verify(tfti_ransac *r, tfti_model *md, tfti_mix mix,
                     double *score, size_t *in_pts, size_t *in_lines)
{
    tfti_sprt *s = &r->sprt;
    const unsigned char *mark = r->mask + 2 * (r->n + r->m);
    size_t total = r->n + r->m, at = tfti_rng_below(&r->test_rng, total);
    double lambda = 1.0, fit = s->delta / s->eps;
    double misfit = (1.0 - s->delta) / (1.0 - s->eps);
    long fits = 0, checks = 0;
    mark_sample(r, mix, 1);
    for (size_t t = 0; t < total; t++, at = at + 1 == total ? 0 : at + 1) {
        size_t i = r->perm[at];
        double e = tfti_err2_first(r, md, i);
        int in = !(e >= r->test2); /* no first-order error: a fit */
        r->err2[i] = e;
        if (mark[i]) /* the sample fits its own model */
            continue;
        checks++;
        fits += in;
        lambda *= in ? fit : misfit;
        if (lambda > s->A) {
            mark_sample(r, mix, 0);
            rejected(s, fits, checks);
            return 0;
        }
    }
    mark_sample(r, mix, 0);
    complete(r, md, score, in_pts, in_lines);
    return 1;
}
