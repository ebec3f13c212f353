/*
 * check_refine_stats.c - the refinement is the maximum-likelihood
 * estimate: with N(0, sigma^2) noise on every image coordinate its mean
 * squared residual approaches sigma^2 (N - d) (N residuals: 6 per point
 * and per line; d parameters: 3 per point, 4 per line, 18 for the
 * cameras). Pooled over seeded trials at sigma = 0.5 .. 10 px, the ratio
 * must be within 3 % of 1 for scenes of at least 20 features; the paper's
 * small setups (10 points; 7 points + 10 lines), where this first-order
 * expectation is only approximate, print it. Every trial also checks that
 * the refined cost is not above the linear one and agrees with the
 * refined residuals.
 */
#include <math.h>
#include <stdio.h>
#include "suites.h"
#include "trefine.h"
#include "tscene.h"
#include "tlight.h"

#define FULL_TRIALS 50 /* per sigma (fewer in light mode, tlight.h) */
#define ML_TOL 0.03
#define N_SIGMA 5

static const double sigmas[N_SIGMA] = {0.5, 1.0, 2.0, 5.0, 10.0};

typedef struct setting {
    const char *name;
    size_t n, m;
    int house;
    /* sigmas[0 .. asserted - 1] enter the asserted pooled ratio; 0 = print
     * only. The houses' segments are as short as 9 px, so at 5 and 10 px
     * of noise the first-order expectation does not hold for them. */
    int asserted;
} setting;

static const setting settings[] = {
    {"50 points", 50, 0, 0, N_SIGMA},
    {"20 points + 20 lines", 20, 20, 0, N_SIGMA},
    {"the houses (20 points + 34 lines)", 0, 0, 1, 3},
    {"paper: 10 points", 10, 0, 0, 0},
    {"paper: 7 points + 10 lines", 7, 10, 0, 0}};

/* One trial: refined cost / (sigma^2 (N - d)); *lin gets the linear one. */
static double trial(const setting *st, double sigma, unsigned long seed,
                    double *lin)
{
    tfs_scene s;
    tft_problem *p;
    double ic, fc, expect;
    if (st->house)
        ck_assert_int_eq(tfs_scene_house(&s, seed), 0);
    else
        ts_scene(&s, st->n, st->m, seed);
    tfs_scene_add_noise(&s, sigma, seed * 7919u + 13u);
    p = ts_problem(&s);
    ts_solve(p);
    tr_refine(p);
    ic = tr_info(p, TFT_INFO_INITIAL_COST);
    fc = tr_info(p, TFT_INFO_FINAL_COST);
    ck_assert_msg(fc <= ic, "seed %lu: refined %.17g > linear %.17g", seed,
                  fc, ic);
    ck_assert_double_lt(tr_rel(ic, tr_rms_cost(p, TFT_RESIDUALS_LINEAR)),
                        1e-9);
    ck_assert_double_lt(tr_rel(fc, tr_rms_cost(p, TFT_RESIDUALS_REFINED)),
                        1e-9);
    expect = sigma * sigma * tr_dof(s.n_points, s.n_lines);
    *lin = ic / expect;
    tft_problem_destroy(p);
    tfs_scene_free(&s);
    return fc / expect;
}

START_TEST(test_ml_expectation)
{
    const setting *st = &settings[_i];
    double pooled = 0, all = 0;
    int k, t, trials = tl_trials(FULL_TRIALS);
    for (k = 0; k < N_SIGMA; k++) {
        double sum = 0, lsum = 0, lin;
        for (t = 0; t < trials; t++) {
            unsigned long seed = 5000u + 1000u * (unsigned long)k + t;
            sum += trial(st, sigmas[k], seed, &lin);
            lsum += lin;
        }
        printf("refine_stats: %s, sigma %4.1f px, %d trials: refined / "
               "ML expectation %.4f (linear %.4f)\n", st->name, sigmas[k],
               trials, sum / trials, lsum / trials);
        if (k < st->asserted)
            pooled += sum;
        all += sum;
    }
    printf("refine_stats: %s: pooled over all %d sigmas %.4f", st->name,
           N_SIGMA, all / (N_SIGMA * trials));
    if (st->asserted)
        printf("; asserted (sigma <= %g) %.4f", sigmas[st->asserted - 1],
               pooled / (st->asserted * trials));
    printf("\n");
    fflush(stdout);
    if (st->asserted)
        ck_assert_double_lt(fabs(pooled / (st->asserted * trials) - 1),
                            tl_tolerance(ML_TOL, FULL_TRIALS));
}
END_TEST

Suite *refine_stats_suite(void)
{
    Suite *s = suite_create("refine_stats");
    TCase *tc = tcase_create("maximum likelihood");
    tcase_set_timeout(tc, TFT_TEST_TIMEOUT);
    tcase_add_loop_test(tc, test_ml_expectation, 0,
                        (int)(sizeof settings / sizeof settings[0]));
    suite_add_tcase(s, tc);
    return s;
}
