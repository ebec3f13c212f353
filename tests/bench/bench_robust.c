/*
 * bench_robust.c - which RANSAC sampler reaches the confidence faster:
 * 7-point linear samples or the 6-point minimal solver, on points-only
 * scenes with 30 % and 50 % wrong matches (views 2 and 3 matched to random
 * features). Prints, per sampler, the CPU time of the sampling loop (the
 * final refinement off: TFT_OPT_MAX_ITERATIONS 0), samples and models
 * drawn, and the inlier recall, as means over seeded scenes; then the
 * ratio. Usage: bench_robust [POINTS [SCENES [SAMPLER]]]; SAMPLER 0
 * (7-point linear) or 1 (6-point) runs that one alone (for timing the whole
 * process from outside).
 */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include "trifocal.h"
#include "scene.h"
#include "toutlier.h"

typedef struct figures { double ms, samples, models, recall; } figures;

static double cpu_ms(void)
{
    return 1e3 * (double)clock() / CLOCKS_PER_SEC;
}

static figures run(size_t n, double frac, int sampler, unsigned seed)
{
    tfs_scene s;
    figures f = {0, 0, 0, 0};
    unsigned char *truth = malloc(n), *mask = malloc(n);
    tft_problem *p = NULL;
    if (!truth || !mask || tfs_scene_random(&s, n, 0, seed) != 0)
        exit(1);
    tfs_scene_add_noise(&s, 1.0, seed + 1);
    to_corrupt(&s, frac, 15.0, seed + 2, truth);
    tft_problem_create(&p);
    tft_add_points(p, s.pts, n);
    tft_set_option(p, TFT_OPT_RANSAC_SAMPLER, sampler);
    tft_set_option(p, TFT_OPT_MAX_ITERATIONS, 0);
    double t0 = cpu_ms();
    int rc = tft_solve_robust(p, 3.0, 0.99, seed);
    f.ms = cpu_ms() - t0;
    if (rc != TFT_OK) {
        fprintf(stderr, "bench_robust: %s\n", tft_errmsg(p));
        exit(1);
    }
    size_t samples = 0, models = 0;
    tft_get_robust_count(p, TFT_RINFO_SAMPLES, &samples);
    tft_get_robust_count(p, TFT_RINFO_MODELS, &models);
    f.samples = (double)samples;
    f.models = (double)models;
    tft_get_inliers(p, mask);
    size_t good = 0, found = 0;
    for (size_t i = 0; i < n; i++) {
        good += truth[i];
        found += truth[i] && mask[i];
    }
    f.recall = (double)found / (double)good;
    tft_problem_destroy(p);
    tfs_scene_free(&s);
    free(truth);
    free(mask);
    return f;
}

int main(int argc, char **argv)
{
    size_t n = argc > 1 ? (size_t)atol(argv[1]) : 200;
    int scenes = argc > 2 ? atoi(argv[2]) : 20;
    int only = argc > 3 ? atoi(argv[3]) : -1;
    const double fracs[] = {0.3, 0.5};
    const char *names[] = {"7-point linear", "6-point solver"};
    printf("RANSAC to 99 %% confidence, %zu points, sigma 1 px, threshold "
           "3 px, mean over %d scenes (CPU ms, refinement off)\n", n, scenes);
    for (int c = 0; c < 2; c++) {
        double ms[2] = {0, 0};
        for (int k = 0; k < 2; k++) {
            figures sum = {0, 0, 0, 0};
            if (only >= 0 && k != only)
                continue;
            int sampler = k ? TFT_SAMPLER_SIX_POINT : TFT_SAMPLER_LINEAR;
            for (int i = 0; i < scenes; i++) {
                figures f = run(n, fracs[c], sampler, 1000u * (unsigned)c +
                                                        (unsigned)i + 1);
                sum.ms += f.ms / scenes;
                sum.samples += f.samples / scenes;
                sum.models += f.models / scenes;
                sum.recall += f.recall / scenes;
            }
            ms[k] = sum.ms;
            printf("  %2.0f %% outliers, %-15s %8.2f ms  %7.0f samples  %7.0f "
                   "models  recall %.4f\n", 100 * fracs[c], names[k], sum.ms,
                   sum.samples, sum.models, sum.recall);
        }
        if (only < 0)
            printf("  %2.0f %% outliers: 7-point / 6-point time %.2fx\n",
                   100 * fracs[c], ms[0] / ms[1]);
    }
    return 0;
}
