/*
 * robust_house - tft_solve_robust on the Oxford VGG Model House triple
 * 000-001-002 (data: Visual Geometry Group, University of Oxford,
 * http://www.robots.ox.ac.uk/~vgg/data/data-mview.html; not shipped).
 *
 * 1. The triple as measured (298 points, 30 lines seen in all three
 *    views): the robust solve against the plain solve + refine, and the
 *    correspondences it flags, with their reference reprojection errors.
 * 2. The same triple with real mismatches injected: a tenth of the points
 *    and of the lines get the view-2 and view-3 features of another
 *    correspondence (at least 20 px away). The robust solve must flag
 *    every injected mismatch, keep >= 99 % of the rest, and its refined
 *    residual on its inliers must be below the plain solve's on all the
 *    data and within 5 % of the plain solve on the unmodified triple.
 * Usage: robust_house DATA_DIR [THRESHOLD_PX]. Exit 0 when all hold.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <trifocal.h>
#include "dataset.h"
#include "triple.h"

#define MISMATCH_FRACTION 0.1
#define MIN_SHIFT_PX 20.0

typedef struct fit {
    double points_rms, lines_rms; /* refined, over the inliers */
    size_t in_points, in_lines;
    unsigned char *mask;          /* NULL for the plain solve */
} fit;

/* Largest reference reprojection error (pixels) of point i. */
static double reference_error(const vgg_triple *t, size_t i)
{
    double worst = 0.0;
    for (int v = 0; v < 3; v++) {
        const double *P = t->P + 12 * v, *X = t->X + 4 * i;
        double x[3];
        for (int r = 0; r < 3; r++)
            x[r] = P[4 * r] * X[0] + P[4 * r + 1] * X[1] +
                   P[4 * r + 2] * X[2] + P[4 * r + 3] * X[3];
        worst = fmax(worst, hypot(x[0] / x[2] - t->xy[6 * i + 2 * v],
                                  x[1] / x[2] - t->xy[6 * i + 2 * v + 1]));
    }
    return worst;
}

static void must(tft_problem *p, int rc, const char *what)
{
    if (rc != TFT_OK) {
        fprintf(stderr, "robust_house: %s: %s\n", what,
                p ? tft_errmsg(p) : tft_strerror(rc));
        exit(1);
    }
}

/* Plain (tft_solve + tft_refine) or robust solve of xy/seg. */
static fit solve(const vgg_triple *t, const double *xy, const double *seg,
                 double thr)
{
    tft_problem *p = NULL;
    fit f = {0, 0, t->n, t->m, NULL};
    must(NULL, tft_problem_create(&p), "tft_problem_create");
    must(p, tft_add_points(p, xy, t->n), "tft_add_points");
    must(p, tft_add_lines(p, seg, t->m), "tft_add_lines");
    if (thr > 0.0) {
        must(p, tft_solve_robust(p, thr, 0.999, 1), "tft_solve_robust");
        f.mask = malloc(t->n + t->m);
        if (!f.mask)
            exit(1);
        must(p, tft_get_inliers(p, f.mask), "tft_get_inliers");
        f.in_points = f.in_lines = 0;
        for (size_t i = 0; i < t->n + t->m; i++)
            *(i < t->n ? &f.in_points : &f.in_lines) += f.mask[i];
    } else {
        must(p, tft_solve(p), "tft_solve");
        must(p, tft_refine(p), "tft_refine");
    }
    must(p, tft_get_residuals(p, TFT_RESIDUALS_REFINED, &f.points_rms,
                              &f.lines_rms), "tft_get_residuals");
    tft_problem_destroy(p);
    return f;
}

/* Mean squared residual per correspondence (6 squares each). */
static double mean_cost(const fit *f)
{
    double c = f->points_rms * f->points_rms * (double)f->in_points +
               f->lines_rms * f->lines_rms * (double)f->in_lines;
    return c / (double)(f->in_points + f->in_lines);
}

static void print_fit(const char *what, const fit *f)
{
    printf("  %-34s inliers %3zu + %2zu, points RMS %.4f px, lines RMS "
           "%.4f px\n", what, f->in_points, f->in_lines, f->points_rms,
           f->lines_rms);
}

/* A small deterministic stream (LCG) for choosing the mismatches. */
static size_t pick(unsigned long long *s, size_t n)
{
    *s = *s * 6364136223846793005ull + 1442695040888963407ull;
    return (size_t)((*s >> 33) % n);
}

/* Feature k's views 2 and 3 go to correspondence i (w doubles each). */
static int swap_in(double *dst, const double *src, size_t i, size_t k,
                   size_t w, size_t view)
{
    const double *a = dst + w * i + view, *b = src + w * k + view;
    if (k == i || hypot(a[0] - b[0], a[1] - b[1]) < MIN_SHIFT_PX)
        return 0;
    memcpy(dst + w * i + view, src + w * k + view, 2 * view * sizeof *dst);
    return 1;
}

/* Injects mismatches into copies of the triple; bad[i] marks them. */
static void inject(const vgg_triple *t, double *xy, double *seg,
                   unsigned char *bad)
{
    unsigned long long s = 2026;
    size_t np = (size_t)(MISMATCH_FRACTION * (double)t->n + 0.5);
    size_t nl = (size_t)(MISMATCH_FRACTION * (double)t->m + 0.5);
    memcpy(xy, t->xy, 6 * t->n * sizeof *xy);
    memcpy(seg, t->seg, 12 * t->m * sizeof *seg);
    memset(bad, 0, t->n + t->m);
    for (size_t c = 0; c < np;) {
        size_t i = pick(&s, t->n);
        if (!bad[i] && swap_in(xy, t->xy, i, pick(&s, t->n), 6, 2))
            bad[i] = 1, c++;
    }
    for (size_t c = 0; c < nl;) {
        size_t j = pick(&s, t->m);
        if (!bad[t->n + j] && swap_in(seg, t->seg, j, pick(&s, t->m), 12, 4))
            bad[t->n + j] = 1, c++;
    }
}

/* Part 1: what the robust solve flags in the measured triple. */
static int measured(const vgg_triple *t, double thr, fit *plain)
{
    *plain = solve(t, t->xy, t->seg, 0.0);
    fit r = solve(t, t->xy, t->seg, thr);
    printf("Model House 000-001-002 as measured (%zu points, %zu lines), "
           "threshold %.2f px:\n", t->n, t->m, thr);
    print_fit("plain solve + refine:", plain);
    print_fit("robust solve:", &r);
    for (size_t i = 0; i < t->n + t->m; i++)
        if (!r.mask[i] && i < t->n)
            printf("    flagged point %zu (reference error %.2f px)\n", i,
                   reference_error(t, i));
        else if (!r.mask[i])
            printf("    flagged line %zu\n", i - t->n);
    int ok = mean_cost(&r) <= mean_cost(plain) * (1.0 + 1e-9);
    free(r.mask);
    return ok;
}

/* Part 2: injected mismatches. */
static int mismatched(const vgg_triple *t, double thr, const fit *clean)
{
    double *xy = malloc(6 * t->n * sizeof *xy);
    double *seg = malloc(12 * t->m * sizeof *seg);
    unsigned char *bad = malloc(t->n + t->m);
    if (!xy || !seg || !bad)
        exit(1);
    inject(t, xy, seg, bad);
    fit plain = solve(t, xy, seg, 0.0), r = solve(t, xy, seg, thr);
    size_t nbad = 0, caught = 0, good = 0, kept = 0;
    for (size_t i = 0; i < t->n + t->m; i++) {
        nbad += bad[i];
        caught += bad[i] && !r.mask[i];
        good += !bad[i];
        kept += !bad[i] && r.mask[i];
    }
    printf("with %zu injected mismatches (%.0f %% of points and lines):\n",
           nbad, 100.0 * MISMATCH_FRACTION);
    print_fit("plain solve + refine:", &plain);
    print_fit("robust solve:", &r);
    printf("  mismatches flagged %zu / %zu, other correspondences kept "
           "%zu / %zu; robust / clean plain: points %.4f, lines %.4f\n",
           caught, nbad, kept, good, r.points_rms / clean->points_rms,
           r.lines_rms / clean->lines_rms);
    int ok = caught == nbad && (double)kept >= 0.99 * (double)good &&
             r.points_rms < plain.points_rms &&
             mean_cost(&r) < mean_cost(&plain) &&
             r.points_rms <= 1.05 * clean->points_rms &&
             r.lines_rms <= 1.05 * clean->lines_rms;
    free(r.mask);
    free(xy);
    free(seg);
    free(bad);
    return ok;
}

int main(int argc, char **argv)
{
    static vgg_set_info found[VGG_MAX_SETS];
    const vgg_set_info *house = NULL;
    vgg_set set;
    vgg_triple t;
    char err[256] = "cannot build the triple";
    fit clean;
    double thr = argc > 2 ? atof(argv[2]) : 2.0;
    if (argc < 2 || !(thr > 0.0)) {
        fprintf(stderr, "usage: robust_house DATA_DIR [THRESHOLD_PX]\n");
        return 64;
    }
    int count = vgg_find_sets(argv[1], found, VGG_MAX_SETS);
    for (int k = 0; k < count; k++)
        if (!strcmp(found[k].name, "model_house"))
            house = &found[k];
    if (!house) {
        fprintf(stderr, "robust_house: no model_house set in %s\n", argv[1]);
        return 2;
    }
    if (vgg_set_load(argv[1], house, &set, err, sizeof err) != 0 ||
        vgg_triple_build(&set, 0, &t) != 0) {
        fprintf(stderr, "robust_house: %s\n", err);
        return 1;
    }
    int ok = measured(&t, thr, &clean);
    ok &= mismatched(&t, thr, &clean);
    printf("%s\n", ok ? "OK" : "FAILED");
    vgg_triple_free(&t);
    vgg_set_free(&set);
    return ok ? 0 : 1;
}
