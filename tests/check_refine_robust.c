/*
 * check_refine_robust.c - robust losses: a few gross outliers (tens of
 * pixels in one view) pull the least-squares refinement away from the
 * solution of the clean data; with the Huber or Cauchy loss the inliers'
 * refined residuals and the tensor stay closer to the clean ones.
 */
#include <math.h>
#include <stdio.h>
#include "suites.h"
#include "tgeom.h"
#include "trefine.h"
#include "tscene.h"

#define N_POINTS 40
#define N_LINES 12
#define N_OUT 4 /* the first N_OUT points and lines are outliers */

typedef struct outcome {
    double rms; /* RMS over the inliers' (feature, view) residuals */
    double T[27];
} outcome;

/* Shift view (k % 3)'s measurement of every outlier by tens of pixels. */
static void add_outliers(tfs_scene *s)
{
    size_t k;
    for (k = 0; k < N_OUT; k++) {
        int v = (int)(k % 3);
        s->pts[6 * k + 2 * v] += 35.0 + 10.0 * (double)k;
        s->pts[6 * k + 2 * v + 1] -= 25.0;
        if (k < s->n_lines) { /* a segment moved off its line */
            double *e = s->segs + 12 * k + 4 * v;
            e[0] += 30.0;
            e[1] -= 20.0;
            e[2] -= 25.0;
            e[3] += 30.0;
        }
    }
}

/* Inlier residuals from the per-feature RMS (3 per point, 6 per line). */
static double inlier_rms(const tft_problem *p, const tfs_scene *s)
{
    double pr[N_POINTS], lr[N_LINES], sum = 0, count = 0;
    size_t i;
    ck_assert_int_eq(tft_get_feature_residuals(p, pr, lr), TFT_OK);
    for (i = N_OUT; i < s->n_points; i++) {
        sum += 3 * pr[i] * pr[i];
        count += 3;
    }
    for (i = N_OUT; i < s->n_lines; i++) {
        sum += 6 * lr[i] * lr[i];
        count += 6;
    }
    return sqrt(sum / count);
}

static void refine_with(const tfs_scene *s, int loss, outcome *o)
{
    tft_problem *p = ts_problem(s);
    ts_option(p, TFT_OPT_LOSS, loss);
    ts_option(p, TFT_OPT_LOSS_SCALE, 2.0);
    ts_solve(p);
    tr_refine(p);
    ck_assert_double_le(tr_info(p, TFT_INFO_FINAL_COST),
                        tr_info(p, TFT_INFO_INITIAL_COST));
    o->rms = inlier_rms(p, s);
    ck_assert_int_eq(tft_get_tensor(p, o->T), TFT_OK);
    tft_problem_destroy(p);
}

/* Loop index: loss (Huber, Cauchy) x scene (points; points and lines). */
START_TEST(test_outliers_lose_influence)
{
    int loss = _i % 2 ? TFT_LOSS_CAUCHY : TFT_LOSS_HUBER;
    size_t m = _i / 2 ? N_LINES : 0;
    tfs_scene s, bad;
    outcome clean, plain, robust;
    double dp, dr;
    ts_scene(&s, N_POINTS, m, 1100 + (unsigned long)_i);
    tfs_scene_add_noise(&s, 1.0, 1101 + (unsigned long)_i);
    ts_scene_copy(&s, &bad);
    add_outliers(&bad);
    refine_with(&s, TFT_LOSS_NONE, &clean);
    refine_with(&bad, TFT_LOSS_NONE, &plain);
    refine_with(&bad, loss, &robust);
    dp = tg_diff_projective(plain.T, clean.T, 27);
    dr = tg_diff_projective(robust.T, clean.T, 27);
    printf("refine_robust: %s, %zu points + %zu lines (%d outliers each): "
           "inlier RMS clean %.4f, no loss %.4f, robust %.4f px; tensor "
           "off clean by %.2e (no loss), %.2e (robust)\n",
           loss == TFT_LOSS_HUBER ? "Huber" : "Cauchy", s.n_points,
           s.n_lines, N_OUT, clean.rms, plain.rms, robust.rms, dp, dr);
    fflush(stdout);
    ck_assert_double_lt(fabs(robust.rms - clean.rms),
                        0.5 * fabs(plain.rms - clean.rms));
    ck_assert_double_lt(dr, 0.5 * dp);
    tfs_scene_free(&bad);
    tfs_scene_free(&s);
}
END_TEST

/* Without outliers a robust loss at 3 sigma hardly matters: the result
 * stays near the least-squares one. */
START_TEST(test_clean_data_unaffected)
{
    tfs_scene s;
    outcome plain, robust;
    tft_problem *p;
    ts_scene(&s, N_POINTS, N_LINES, 1110 + (unsigned long)_i);
    tfs_scene_add_noise(&s, 0.5, 1111);
    refine_with(&s, TFT_LOSS_NONE, &plain);
    p = ts_problem(&s);
    ts_option(p, TFT_OPT_LOSS, _i ? TFT_LOSS_CAUCHY : TFT_LOSS_HUBER);
    ts_option(p, TFT_OPT_LOSS_SCALE, 1.5);
    ts_solve(p);
    tr_refine(p);
    robust.rms = inlier_rms(p, &s);
    ck_assert_double_lt(fabs(robust.rms - plain.rms), 0.05 * plain.rms);
    tft_problem_destroy(p);
    tfs_scene_free(&s);
}
END_TEST

Suite *refine_robust_suite(void)
{
    Suite *s = suite_create("refine_robust");
    TCase *tc = tcase_create("losses");
    tcase_set_timeout(tc, TFT_TEST_TIMEOUT);
    tcase_add_loop_test(tc, test_outliers_lose_influence, 0, 4);
    tcase_add_loop_test(tc, test_clean_data_unaffected, 0, 2);
    suite_add_tcase(s, tc);
    return s;
}
