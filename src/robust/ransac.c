/* ransac.c - the sampling loop: minimal samples, MSAC scores, adaptive
 * stopping (Fischler & Bolles 1981; Hartley & Zisserman Algorithm 4.5),
 * and local optimisation (Chum, Matas & Kittler 2003): every sample model
 * that is the best sample model so far is re-estimated from its inliers
 * while the score improves. The trigger compares sample models with
 * sample models, so that a clean but loose minimal model still gets
 * optimised after a contaminated sample's optimised model set the best. */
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

static int enough_for_final(long points, long lines)
{
    return 4 * points + 2 * lines >= 26;
}

/* Score P, a model of a sample of make-up mix (into r->err2); keep it if
 * it beats the best. */
static double consider(tfti_ransac *r, const double P[36], tfti_mix mix)
{
    double s;
    size_t a, b, na, nb;
    r->sum.models++;
    tfti_score(r, P, 0, &s, &a, &b);
    if (!r->supported)
        r->supported = enough_for_final((long)a - mix.points,
                                        (long)b - mix.lines);
    if (s < r->best_score) {
        r->best_score = s;
        r->best_in_pts = a;
        r->best_in_lines = b;
        memcpy(r->best_P, P, sizeof r->best_P);
        tfti_inliers_of(r, r->mask, &na, &nb);
    }
    return s;
}

/* Local optimisation from the model just scored (r->err2): re-estimate
 * from its inliers with the caller's settings while the score falls. The
 * first round takes inliers at twice the threshold, since a minimal
 * sample's model fits even clean data loosely. */
static int local_optimise(tfti_ransac *r, double score, tfti_mix mix)
{
    unsigned char *scratch = r->mask + r->n + r->m;
    for (int k = 0; k < r->opt->local_rounds; k++) {
        tfti_job sub;
        double P[36], thr2 = r->thr2;
        size_t a, b;
        if (k == 0)
            r->thr2 *= 4.0;
        tfti_inliers_of(r, scratch, &a, &b);
        r->thr2 = thr2;
        if (4 * a + 2 * b < 26)
            return TFT_OK;
        tfti_sub_problem(r, a, b, 1, &sub);
        int rc = tfti_sub_model(&sub, 0, P);
        if (rc == TFT_ERR_NOMEM)
            return rc;
        if (rc)
            return TFT_OK;
        double s = consider(r, P, mix);
        if (!(s < score))
            return TFT_OK;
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
        tfti_job sub;
        tfti_sub_problem(r, (size_t)mix.points, (size_t)mix.lines, 1, &sub);
        rc = tfti_sub_model(&sub, 1, P[0]);
        count = 1;
    }
    if (rc == TFT_ERR_NOMEM)
        return -1;
    return rc ? 0 : count;
}

/* Samples needed for the confidence (the adaptive bound of the best
 * model, or the floor's while no model supports a final solve). */
static long required(const tfti_ransac *r, tfti_mix mix, double prob, long cap)
{
    if (!(r->best_score < HUGE_VAL))
        return cap;
    if (r->supported)
        return tfti_samples_needed(r->confidence, prob, cap);
    return tfti_samples_needed(r->confidence,
                               pow(TFTI_INLIER_FLOOR, mix.points + mix.lines),
                               cap);
}

/* "no model reaches 7 inliers ... at threshold T px: the best has ...". */
static int no_model(const tfti_ransac *r)
{
    char what[TFTI_MSG_SIZE];
    size_t at = tfti_text_put(what, sizeof what, 0, "no model reaches 7 "
                              "inliers beyond its sample (or 4 per point + "
                              "2 per line >= 26) at threshold ");
    at = tfti_text_g(what, sizeof what, at, sqrt(r->thr2));
    at = tfti_text_put(what, sizeof what, at, " px: the best has ");
    at = tfti_text_uint(what, sizeof what, at, r->best_in_pts);
    at = tfti_text_put(what, sizeof what, at, " points and ");
    at = tfti_text_uint(what, sizeof what, at, r->best_in_lines);
    at = tfti_text_put(what, sizeof what, at, " lines after ");
    at = tfti_text_uint(what, sizeof what, at, (size_t)r->sum.samples);
    tfti_text_put(what, sizeof what, at, " samples");
    return tfti_fail(r->j->c->msg, TFT_ERR_NO_GOOD_SAMPLE, what);
}

int tfti_ransac_run(tfti_ransac *r)
{
    long cap = r->opt->max_samples;
    double best_sample = HUGE_VAL; /* of the samples' own models */
    r->best_score = HUGE_VAL;
    for (long k = 0; k < cap; k++) {
        tfti_mix mix;
        double prob, P[3][36];
        tfti_mix_choose(r, &mix, &prob);
        r->sum.required = required(r, mix, prob, cap);
        if (k >= r->sum.required)
            break;
        if (r->sum.models == 0 && r->sum.degenerate >= TFTI_DEGENERATE_LIMIT)
            break;
        tfti_sample_draw(r, mix);
        r->sum.samples++;
        int count = sample_models(r, mix, P);
        if (count < 0)
            return tfti_fail(r->j->c->msg, TFT_ERR_NOMEM, "robust sample");
        r->sum.degenerate += count == 0;
        for (int s = 0; s < count; s++) {
            double score = consider(r, P[s], mix);
            if (!(score < best_sample))
                continue; /* LO only from the best sample model so far */
            best_sample = score;
            if (local_optimise(r, score, mix) == TFT_ERR_NOMEM)
                return tfti_fail(r->j->c->msg, TFT_ERR_NOMEM,
                                 "local optimisation");
        }
    }
    if (!(r->best_score < HUGE_VAL))
        return tfti_fail(r->j->c->msg, TFT_ERR_NO_GOOD_SAMPLE,
                         "every sample was degenerate");
    if (!r->supported)
        return no_model(r);
    r->sum.score = r->best_score;
    return TFT_OK;
}
