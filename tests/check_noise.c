/*
 * check_noise.c - the paper's Section 7 claim (Graph 1): with 1 px of
 * noise and 10 points, the linear algorithm's residual is below the
 * injected noise. Measured as the median over 100 seeded trials.
 */
#include <stdio.h>
#include <stdlib.h>
#include "suites.h"
#include "tscene.h"

#define TRIALS 100

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double trial(unsigned long seed)
{
    tfs_scene s;
    tft_problem *p;
    double pr, lr;
    ts_scene(&s, 10, 0, seed);
    tfs_scene_add_noise(&s, 1.0, seed + 7777u);
    p = ts_problem(&s);
    ts_solve(p);
    ck_assert_int_eq(tft_get_residuals(p, TFT_RESIDUALS_LINEAR, &pr, &lr),
                     TFT_OK);
    tft_problem_destroy(p);
    tfs_scene_free(&s);
    return pr;
}

START_TEST(test_ten_points_one_pixel)
{
    double r[TRIALS], median;
    int t;
    for (t = 0; t < TRIALS; t++)
        r[t] = trial(2000u + (unsigned long)t);
    qsort(r, TRIALS, sizeof r[0], cmp_double);
    median = 0.5 * (r[TRIALS / 2 - 1] + r[TRIALS / 2]);
    printf("noise: 10 points, sigma 1 px, %d trials: median linear point "
           "residual %.4f px (min %.4f, max %.4f)\n",
           TRIALS, median, r[0], r[TRIALS - 1]);
    fflush(stdout);
    ck_assert(r[0] > 0.0); /* noise was really injected */
    ck_assert_double_lt(median, 1.0);
}
END_TEST

Suite *noise_suite(void)
{
    Suite *s = suite_create("noise");
    TCase *tc = tcase_create("paper");
    tcase_set_timeout(tc, TFT_TEST_TIMEOUT);
    tcase_add_test(tc, test_ten_points_one_pixel);
    suite_add_tcase(s, tc);
    return s;
}
