/* sample.c - minimal samples mixing points and lines. A point gives 4
 * independent equations and a line 2 (Section 4), so a sample needs
 * 4 * points + 2 * lines >= 26; these are the make-ups with no item to
 * spare. */
#include <math.h>
#include "robust/robust.h"

static const tfti_mix mixes[] = {{7, 0}, {6, 1}, {5, 3}, {4, 5},
                                 {3, 7}, {2, 9}, {1, 11}, {0, 13}};

/* Inlier fractions of the best model so far, 1/2 while no model is
 * supported beyond its sample: an unsupported best (a few chance fits,
 * maybe none of a kind) would rule out every make-up with that kind and
 * leave only the samples least likely to be clean. */
static void fractions(const tfti_ransac *r, double *wp, double *wl)
{
    int any = r->supported;
    *wp = any && r->n ? (double)r->best_in_pts / (double)r->n : 0.5;
    *wl = any && r->m ? (double)r->best_in_lines / (double)r->m : 0.5;
}

/* The feasible make-up most likely to be outlier-free; ties are broken
 * at random so that equally good make-ups all get drawn. */
int tfti_mix_choose(tfti_ransac *r, tfti_mix *mix, double *prob)
{
    double wp, wl, best = -1.0;
    int ties = 0;
    fractions(r, &wp, &wl);
    if (r->sampler == TFT_SAMPLER_SIX_POINT) {
        mix->points = 6;
        mix->lines = 0;
        *prob = pow(wp, 6.0);
        return r->n >= 6;
    }
    for (size_t i = 0; i < sizeof mixes / sizeof mixes[0]; i++) {
        if ((size_t)mixes[i].points > r->n || (size_t)mixes[i].lines > r->m)
            continue;
        double q = pow(wp, mixes[i].points) * pow(wl, mixes[i].lines);
        if (q > best * (1.0 + 1e-12)) {
            best = q;
            *mix = mixes[i];
            ties = 1;
        } else if (q >= best * (1.0 - 1e-12) &&
                   tfti_rng_below(&r->rng, (size_t)++ties) == 0) {
            *mix = mixes[i];
        }
    }
    *prob = best;
    return best >= 0.0;
}

/* k distinct indices of [0, n) into out (partial Fisher-Yates on the
 * fly: k is tiny, so rejection of repeats is cheaper than a shuffle). */
static void draw(tfti_rng *g, size_t n, int k, size_t offset, size_t *out)
{
    for (int i = 0; i < k; i++) {
        size_t x;
        int again;
        do {
            x = offset + tfti_rng_below(g, n);
            again = 0;
            for (int j = 0; j < i; j++)
                again |= out[j] == x;
        } while (again);
        out[i] = x;
    }
}

void tfti_sample_draw(tfti_ransac *r, tfti_mix mix)
{
    draw(&r->rng, r->n, mix.points, 0, r->idx);
    draw(&r->rng, r->m, mix.lines, r->n, r->idx + mix.points);
}

/* The standard bound k = log(1 - confidence) / log(1 - prob). */
long tfti_samples_needed(double confidence, double prob, long cap)
{
    if (!(prob > 0.0))
        return cap;
    if (prob >= 1.0)
        return 1;
    double k = log1p(-confidence) / log1p(-prob);
    return k >= (double)cap ? cap : (long)ceil(k);
}
