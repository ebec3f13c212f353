/* ransac.c - the sampling loop: minimal samples, MSAC scores, adaptive
 * stopping (Fischler & Bolles 1981; Hartley & Zisserman Algorithm 4.5),
 * early rejection of the samples' models by the sequential test (sprt.c),
 * and local optimisation (Chum, Matas & Kittler 2003): every sample model
 * that is the best sample model so far (and passed the test) is
 * re-estimated from its inliers while the score improves. The trigger
 * compares sample models with sample models, so that a clean but loose
 * minimal model still gets optimised after a contaminated sample's
 * optimised model set the best. */
#include <math.h>
#include <string.h>
#include "robust/robust.h"

/* A model with no clean sample found yet is given up on after this many
 * degenerate samples in a row (e.g. every subset planar). */
#define TFTI_DEGENERATE_LIMIT 1000

/* While no model is supported by inliers beyond its own sample (enough of
 * them for a solve: 4 per point + 2 per line >= 26), the sampling stops
 * when a clean sample would have been drawn, at the requested confidence,
 * had this fraction of the data been inliers: a threshold far below the
 * noise (where only a sample's own correspondences fit its model) or data
 * with fewer inliers ends after thousands of samples, not after the cap.
 * Support beyond the sample, not the inliers' count, is asked, since a
 * minimal model fits its sample exactly and a few others by chance. */
#define TFTI_INLIER_FLOOR 0.3

/* The sequential test assumes a good model fits (at its threshold) this
 * share of the inlier fraction of the best model so far, or of the floor
 * while no model is supported: a loose minimal model of a clean sample
 * fits fewer than the optimised best. */
#define TFTI_SPRT_EPS_SHARE 0.4

static int enough_for_final(long points, long lines)
{
    return 4 * points + 2 * lines >= 26;
}

static void update_eps(tfti_ransac *r)
{
    double f = (double)(r->best_in_pts + r->best_in_lines) /
               (double)(r->n + r->m);
    if (!r->supported || f < TFTI_INLIER_FLOOR)
        f = TFTI_INLIER_FLOOR;
    tfti_sprt_set_eps(&r->sprt, TFTI_SPRT_EPS_SHARE * f);
}

/* Score P, a model of a sample of make-up mix (into r->err2; by the
 * sequential test when sampled, which may reject it: HUGE_VAL); keep it if
 * it beats the best. */
static double consider(tfti_ransac *r, const double P[36], tfti_mix mix,
                       int sampled)
{
    double s;
    size_t a, b, na, nb;
    tfti_model md;
    int was = r->supported;
    r->sum.models++;
    tfti_model_of(r, P, &md);
    if (!sampled) {
        tfti_score_model(r, &md, 0, &s, &a, &b);
    } else if (!tfti_sprt_verify(r, &md, mix, &s, &a, &b)) {
        r->sum.rejected++;
        return HUGE_VAL;
    }
    if (!r->supported)
        r->supported = enough_for_final((long)a - mix.points,
                                        (long)b - mix.lines);
    if (s < r->best_score) {
        r->best_score = s;
        r->best_in_pts = a;
        r->best_in_lines = b;
        memcpy(r->best_P, P, sizeof r->best_P);
        tfti_inliers_of(r, r->mask, &na, &nb);
        update_eps(r);
    } else if (r->supported != was) {
        update_eps(r);
    }
    return s;
}

/* Every inlier of mask is one of the best model's (r->mask). */
static int within_best(const tfti_ransac *r, const unsigned char *mask)
{
    for (size_t i = 0; i < r->n + r->m; i++)
        if (mask[i] && !r->mask[i])
            return 0;
    return 1;
}

/* Local optimisation from the model just scored (r->err2): re-estimate
 * from its inliers with the caller's settings while the score falls. The
 * first round takes inliers at twice the threshold, since a minimal
 * sample's model fits even clean data loosely. The rounds end early when
 * a round's inliers are the last round's (the same model again) or, after
 * a round that set no new best, all among the best model's: the trigger
 * is converging to the best model again, a solve per round for nothing
 * (at 30 % outliers a third of the time of the robust solve). */
static int local_optimise(tfti_ransac *r, double score, tfti_mix mix)
{
    size_t k_all = r->n + r->m;
    unsigned char *scratch = r->mask + k_all, *last = r->mask + 3 * k_all;
    int was_best = 1;
    for (int k = 0; k < r->opt->local_rounds; k++) {
        tfti_job sub;
        double P[36], thr2 = r->thr2;
        size_t a, b;
        if (k == 0)
            r->thr2 *= 4.0;
        tfti_inliers_of(r, scratch, &a, &b);
        r->thr2 = thr2;
        if (4 * a + 2 * b < 26 || (k > 0 && !memcmp(scratch, last, k_all)))
            return TFT_OK; /* too few, or the last round's model again */
        if (k > 0 && !was_best && within_best(r, scratch))
            return TFT_OK; /* heading for the best model again */
        memcpy(last, scratch, k_all);
        tfti_sub_problem(r, a, b, 1, &sub);
        int rc = tfti_job_model(&sub, P);
        if (rc == TFT_ERR_NOMEM)
            return rc;
        if (rc)
            return TFT_OK;
        double best = r->best_score, s = consider(r, P, mix, 0);
        if (!(s < score))
            return TFT_OK;
        was_best = s < best;
        score = s;
    }
    return TFT_OK;
}

/* The models of one sample, into P; returns their number (0: degenerate)
 * or -1 when memory ran out. */
static int sample_models(tfti_ransac *r, tfti_mix mix, double P[3][36])
{
    int count = 0, rc;
    if (r->sampler == TFT_SAMPLER_SIX_POINT) {
        rc = tfti_six_point_models(r, P, &count);
    } else {
        rc = tfti_minimal_model(r, mix, P[0]);
        count = 1;
    }
    if (rc == TFT_ERR_NOMEM)
        return -1;
    return rc ? 0 : count;
}

/* Samples needed for the confidence (the adaptive bound of the best
 * model, or the floor's while no model supports a final solve). */
static long required(tfti_ransac *r, tfti_mix mix, double prob, long cap)
{
    if (!r->supported)
        prob = pow(TFTI_INLIER_FLOOR, mix.points + mix.lines);
    return tfti_sprt_required(&r->sprt, r->confidence, prob, cap);
}

/* "no model reaches 7 inliers ... at threshold T px: the best has ..."
 * (or "the sequential test rejected every model ..."). */
static int no_model(const tfti_ransac *r)
{
    char what[TFTI_MSG_SIZE];
    size_t at = tfti_text_put(what, sizeof what, 0, "no model reaches 7 "
                              "inliers beyond its sample (or 4 per point + "
                              "2 per line >= 26) at threshold ");
    at = tfti_text_g(what, sizeof what, at, sqrt(r->thr2));
    if (r->best_score < HUGE_VAL) {
        at = tfti_text_put(what, sizeof what, at, " px: the best has ");
        at = tfti_text_uint(what, sizeof what, at, r->best_in_pts);
        at = tfti_text_put(what, sizeof what, at, " points and ");
        at = tfti_text_uint(what, sizeof what, at, r->best_in_lines);
        at = tfti_text_put(what, sizeof what, at, " lines after ");
    } else {
        at = tfti_text_put(what, sizeof what, at, " px: the sequential test "
                           "rejected every model after ");
    }
    at = tfti_text_uint(what, sizeof what, at, (size_t)r->sum.samples);
    tfti_text_put(what, sizeof what, at, " samples");
    return tfti_fail(r->j->c->msg, TFT_ERR_NO_GOOD_SAMPLE, what);
}

int tfti_ransac_run(tfti_ransac *r)
{
    long cap = r->opt->max_samples;
    double best_sample = HUGE_VAL; /* of the samples' own models */
    r->best_score = HUGE_VAL;
    update_eps(r);
    for (long k = 0; k < cap; k++) {
        tfti_mix mix;
        double prob, (*P)[36] = r->models;
        tfti_mix_choose(r, &mix, &prob);
        r->sum.required = required(r, mix, prob, cap);
        if (k >= r->sum.required)
            break;
        if (r->sum.models == 0 && r->sum.degenerate >= TFTI_DEGENERATE_LIMIT)
            break;
        tfti_sample_draw(r, mix);
        r->sum.samples++;
        tfti_sprt_count_sample(&r->sprt);
        int count = sample_models(r, mix, P);
        if (count < 0)
            return tfti_fail(r->j->c->msg, TFT_ERR_NOMEM, "robust sample");
        r->sum.degenerate += count == 0;
        for (int s = 0; s < count; s++) {
            double score = consider(r, P[s], mix, 1);
            if (!(score < best_sample))
                continue; /* LO only from the best sample model so far */
            best_sample = score;
            if (local_optimise(r, score, mix) == TFT_ERR_NOMEM)
                return tfti_fail(r->j->c->msg, TFT_ERR_NOMEM,
                                 "local optimisation");
        }
    }
    if (r->sum.models == 0)
        return tfti_fail(r->j->c->msg, TFT_ERR_NO_GOOD_SAMPLE,
                         "every sample was degenerate");
    if (!r->supported)
        return no_model(r);
    r->sum.score = r->best_score;
    return TFT_OK;
}
