/*
 * check_robust.c - tft_solve_robust: RANSAC/MSAC over mixed minimal samples
 * on scenes with 30 % and 50 % wrong matches (points and lines), the
 * 6-point sampler, determinism, bad input, allocation failures.
 */
#include <check.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "suites.h"
#include "talloc.h"
#include "tscene.h"
#include "toutlier.h"
#include "tlight.h"

#define THRESHOLD 3.0 /* 3 sigma */
#define SIGMA 1.0

typedef struct outcome {
    double recall;    /* true inliers found / true inliers */
    double accepted;  /* outliers accepted / outliers */
    double pts_ratio, lines_ratio; /* refined RMS: robust / clean data */
    double samples;
} outcome;

/* Solve and refine the true inliers alone: the outlier-free reference. */
static void clean_reference(const tfs_scene *s, const unsigned char *truth,
                            double *prms, double *lrms)
{
    tft_problem *p = NULL;
    ck_assert_int_eq(tft_problem_create(&p), TFT_OK);
    for (size_t i = 0; i < s->n_points; i++)
        if (truth[i])
            ck_assert_int_eq(tft_add_point(p, s->pts + 6 * i), TFT_OK);
    for (size_t j = 0; j < s->n_lines; j++)
        if (truth[s->n_points + j])
            ck_assert_int_eq(tft_add_line(p, s->segs + 12 * j), TFT_OK);
    ts_solve(p);
    ck_assert_int_eq(tft_refine(p), TFT_OK);
    ck_assert_int_eq(tft_get_residuals(p, TFT_RESIDUALS_REFINED, prms, lrms),
                     TFT_OK);
    tft_problem_destroy(p);
}

static outcome run_case(size_t n, size_t m, double frac, int sampler,
                        unsigned long seed)
{
    tfs_scene s;
    outcome o;
    unsigned char *truth = malloc(n + m), *mask = malloc(n + m);
    double prms, lrms, cp = 0.0, cl = 0.0;
    ck_assert_ptr_nonnull(truth);
    ck_assert_ptr_nonnull(mask);
    ts_scene(&s, n, m, seed);
    tfs_scene_add_noise(&s, SIGMA, seed + 1);
    to_corrupt(&s, frac, 15.0, seed + 2, truth);
    clean_reference(&s, truth, &cp, &cl);
    tft_problem *p = ts_problem(&s);
    ts_option(p, TFT_OPT_RANSAC_SAMPLER, sampler);
    int rc = tft_solve_robust(p, THRESHOLD, 0.99, 7);
    ck_assert_msg(rc == TFT_OK, "robust: %s", tft_errmsg(p));
    ck_assert_int_eq(tft_get_inliers(p, mask), TFT_OK);
    ck_assert_int_eq(tft_get_residuals(p, TFT_RESIDUALS_REFINED, &prms, &lrms),
                     TFT_OK);
    size_t samples = 0;
    ck_assert_int_eq(tft_get_robust_count(p, TFT_RINFO_SAMPLES, &samples),
                     TFT_OK);
    o.samples = (double)samples;
    size_t good = 0, found = 0, bad = 0, taken = 0;
    for (size_t i = 0; i < n + m; i++) {
        good += truth[i];
        found += truth[i] && mask[i];
        bad += !truth[i];
        taken += !truth[i] && mask[i];
    }
    o.recall = (double)found / (double)good;
    o.accepted = bad ? (double)taken / (double)bad : 0.0;
    o.pts_ratio = n ? prms / cp : 1.0;
    o.lines_ratio = m ? lrms / cl : 1.0;
    tft_problem_destroy(p);
    tfs_scene_free(&s);
    free(truth);
    free(mask);
    return o;
}

static void assert_case(const char *what, outcome o)
{
    printf("robust %s: inliers found %.4f, outliers accepted %.4f, refined "
           "RMS / clean points %.4f lines %.4f, %.0f samples\n", what,
           o.recall, o.accepted, o.pts_ratio, o.lines_ratio, o.samples);
    ck_assert_msg(o.recall >= 0.99, "%s: recall %g", what, o.recall);
    ck_assert_msg(o.accepted <= 0.01, "%s: accepted %g", what, o.accepted);
    ck_assert_msg(o.pts_ratio <= 1.05 && o.lines_ratio <= 1.05,
                  "%s: residual ratios %g %g", what, o.pts_ratio,
                  o.lines_ratio);
}

START_TEST(test_mixed_30)
{
    for (unsigned long seed = 1; seed <= (tl_light() ? 1u : 3u); seed++)
        assert_case("150 points + 50 lines, 30 %",
                    run_case(150, 50, 0.3, TFT_SAMPLER_LINEAR, 100 * seed));
}
END_TEST

START_TEST(test_mixed_50)
{
    for (unsigned long seed = 1; seed <= (tl_light() ? 1u : 3u); seed++)
        assert_case("150 points + 50 lines, 50 %",
                    run_case(150, 50, 0.5, TFT_SAMPLER_LINEAR, 200 * seed));
}
END_TEST

START_TEST(test_lines_only_30)
{
    assert_case("60 lines, 30 %", run_case(0, 60, 0.3, TFT_SAMPLER_AUTO, 31));
}
END_TEST

START_TEST(test_six_point_sampler)
{
    assert_case("150 points, 30 %, 6-point",
                run_case(150, 0, 0.3, TFT_SAMPLER_SIX_POINT, 41));
    assert_case("150 points, 50 %, 6-point",
                run_case(150, 0, 0.5, TFT_SAMPLER_SIX_POINT, 43));
}
END_TEST

START_TEST(test_auto_sampler)
{
    assert_case("150 points + 20 lines, 50 %, auto",
                run_case(150, 20, 0.5, TFT_SAMPLER_AUTO, 47));
}
END_TEST

/* The same seed gives the same result bit for bit; the tensor of a
 * different seed agrees to the noise level. */
START_TEST(test_deterministic)
{
    tfs_scene s;
    unsigned char truth[120], m1[120], m2[120];
    double T1[27], T2[27];
    ts_scene(&s, 80, 40, 5);
    tfs_scene_add_noise(&s, SIGMA, 6);
    to_corrupt(&s, 0.4, 15.0, 7, truth);
    tft_problem *p = ts_problem(&s), *q = ts_problem(&s);
    ck_assert_int_eq(tft_solve_robust(p, THRESHOLD, 0.99, 11), TFT_OK);
    ck_assert_int_eq(tft_solve_robust(q, THRESHOLD, 0.99, 11), TFT_OK);
    tft_get_tensor(p, T1);
    tft_get_tensor(q, T2);
    tft_get_inliers(p, m1);
    tft_get_inliers(q, m2);
    ck_assert_int_eq(memcmp(T1, T2, sizeof T1), 0);
    ck_assert_int_eq(memcmp(m1, m2, sizeof m1), 0);
    ck_assert_int_eq(tft_solve_robust(q, THRESHOLD, 0.99, 12345), TFT_OK);
    tft_get_tensor(q, T2);
    double d = 0.0;
    for (int i = 0; i < 27; i++)
        d = fmax(d, fabs(T1[i] - T2[i]));
    ck_assert_msg(d < 1e-3, "seeds disagree by %g", d);
    tft_problem_destroy(p);
    tft_problem_destroy(q);
    tfs_scene_free(&s);
}
END_TEST

START_TEST(test_bad_input)
{
    tfs_scene s;
    unsigned char mask[40];
    double v;
    size_t cnt = 0;
    ts_scene(&s, 30, 10, 9);
    tft_problem *p = ts_problem(&s);
    const double bad_thr[] = {0.0, -1.0, NAN, INFINITY};
    const double bad_conf[] = {0.0, 1.0, -0.5, 1.5, NAN};
    for (size_t i = 0; i < 4; i++)
        ck_assert_int_eq(tft_solve_robust(p, bad_thr[i], 0.99, 1),
                         TFT_ERR_BAD_THRESHOLD);
    for (size_t i = 0; i < 5; i++)
        ck_assert_int_eq(tft_solve_robust(p, 2.0, bad_conf[i], 1),
                         TFT_ERR_BAD_CONFIDENCE);
    ck_assert_int_eq(tft_solve_robust(NULL, 2.0, 0.99, 1),
                     TFT_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(tft_get_inliers(p, mask), TFT_ERR_NOT_SOLVED);
    ck_assert_int_eq(tft_get_robust_count(p, TFT_RINFO_SAMPLES, &cnt),
                     TFT_ERR_NOT_SOLVED);
    ck_assert_int_eq(tft_get_robust_info(p, TFT_RINFO_SCORE, &v),
                     TFT_ERR_NOT_SOLVED);
    ts_solve(p); /* a plain solve has no mask */
    ck_assert_int_eq(tft_get_inliers(p, mask), TFT_ERR_NOT_SOLVED);
    ck_assert_int_eq(tft_solve_robust(p, 2.0, 0.99, 1), TFT_OK);
    ck_assert_int_eq(tft_get_inliers(p, NULL), TFT_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(tft_get_robust_info(p, 99, &v), TFT_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(tft_get_robust_count(p, 99, &cnt),
                     TFT_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(tft_get_robust_count(p, TFT_RINFO_SAMPLES, NULL),
                     TFT_ERR_INVALID_ARGUMENT);
    /* each getter takes its own kind of figure */
    ck_assert_int_eq(tft_get_robust_info(p, TFT_RINFO_SAMPLES, &v),
                     TFT_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(tft_get_robust_count(p, TFT_RINFO_SCORE, &cnt),
                     TFT_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(tft_get_robust_count(p, TFT_RINFO_SAMPLES, &cnt), TFT_OK);
    ck_assert_uint_ge(cnt, 1);
    /* bad arguments lose nothing: the robust result and its mask stay */
    ck_assert_int_eq(tft_solve_robust(p, NAN, 0.99, 1), TFT_ERR_BAD_THRESHOLD);
    ck_assert_int_eq(tft_solve_robust(p, 2.0, 1.0, 1),
                     TFT_ERR_BAD_CONFIDENCE);
    ck_assert_int_eq(tft_get_inliers(p, mask), TFT_OK);
    size_t cnt2 = 0;
    ck_assert_int_eq(tft_get_robust_count(p, TFT_RINFO_SAMPLES, &cnt2), TFT_OK);
    ck_assert_uint_eq(cnt2, cnt);
    ck_assert_int_eq(tft_set_option(p, TFT_OPT_RANSAC_SAMPLER, 3),
                     TFT_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(tft_set_option(p, TFT_OPT_RANSAC_MAX_SAMPLES, 0),
                     TFT_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(tft_set_option(p, TFT_OPT_RANSAC_LOCAL_ROUNDS, 1.5),
                     TFT_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(tft_get_option(p, TFT_OPT_RANSAC_LOCAL_ROUNDS, &v),
                     TFT_OK);
    ck_assert(v == 4.0);
    /* refining everything again ends the robust result */
    ck_assert_int_eq(tft_get_inliers(p, mask), TFT_OK);
    ck_assert_int_eq(tft_refine(p), TFT_OK);
    ck_assert_int_eq(tft_get_inliers(p, mask), TFT_ERR_NOT_SOLVED);
    ck_assert_int_eq(tft_get_robust_count(p, TFT_RINFO_SAMPLES, &cnt),
                     TFT_ERR_NOT_SOLVED);
    ck_assert_int_eq(tft_get_robust_info(p, TFT_RINFO_SCORE, &v),
                     TFT_ERR_NOT_SOLVED);
    tft_problem_destroy(p);
    /* fewer correspondences than a minimal sample: 6 points + 0 lines,
     * 5 points + 2 lines; 5 points + 3 lines for the 6-point sampler */
    const size_t np[] = {6, 5, 5}, nl[] = {0, 2, 3};
    for (int c = 0; c < 3; c++) {
        tfs_scene t;
        ts_scene(&t, np[c], nl[c], 10 + (unsigned long)c);
        p = ts_problem(&t);
        if (c == 2)
            ts_option(p, TFT_OPT_RANSAC_SAMPLER, TFT_SAMPLER_SIX_POINT);
        ck_assert_int_eq(tft_solve_robust(p, 2.0, 0.99, 1), TFT_ERR_TOO_FEW);
        tft_problem_destroy(p);
        tfs_scene_free(&t);
    }
    tfs_scene_free(&s);
}
END_TEST

/* Every sample degenerate: all 3D points on one plane, no lines. */
START_TEST(test_all_degenerate)
{
    tfs_scene s;
    ts_scene(&s, 40, 0, 13);
    for (size_t i = 0; i < s.n_points; i++) { /* project onto z = 5 */
        double *X = s.X + 4 * i;
        X[2] = 5.0 * X[3];
        for (int v = 0; v < 3; v++) {
            const double *P = s.P + 12 * v;
            double x[3];
            for (int r = 0; r < 3; r++)
                x[r] = P[4 * r] * X[0] + P[4 * r + 1] * X[1] +
                       P[4 * r + 2] * X[2] + P[4 * r + 3] * X[3];
            s.pts[6 * i + 2 * v] = x[0] / x[2];
            s.pts[6 * i + 2 * v + 1] = x[1] / x[2];
        }
    }
    tft_problem *p = ts_problem(&s);
    ts_option(p, TFT_OPT_RANSAC_SAMPLER, TFT_SAMPLER_LINEAR);
    ck_assert_int_eq(tft_solve_robust(p, 2.0, 0.99, 1),
                     TFT_ERR_NO_GOOD_SAMPLE);
    tft_problem_destroy(p);
    tfs_scene_free(&s);
}
END_TEST

/* A handle on the test allocator t holding the scene. */
static tft_problem *counted_problem(const tfs_scene *s, talloc *t)
{
    tft_problem *p = NULL;
    talloc_init(t, -1);
    ck_assert_int_eq(tft_problem_create_with(talloc_fn, t, &p), TFT_OK);
    ck_assert_int_eq(tft_add_points(p, s->pts, s->n_points), TFT_OK);
    ck_assert_int_eq(tft_add_lines(p, s->segs, s->n_lines), TFT_OK);
    return p;
}

/* Refusing the k-th allocation for every k: NOMEM, no leak, handle usable. */
START_TEST(test_alloc_failures)
{
    tfs_scene s;
    unsigned char truth[50];
    ts_scene(&s, 36, 14, 17);
    tfs_scene_add_noise(&s, SIGMA, 18);
    to_corrupt(&s, 0.3, 15.0, 19, truth);
    long total;
    { /* count the requests of a full run */
        talloc t;
        tft_problem *p = counted_problem(&s, &t);
        long before = t.requests;
        ck_assert_int_eq(tft_solve_robust(p, THRESHOLD, 0.99, 3), TFT_OK);
        total = t.requests - before;
        tft_problem_destroy(p);
        ck_assert_int_eq((long)t.live, 0);
    }
    for (long k = 0; k < total; k += tl_stride()) {
        talloc t;
        tft_problem *p = counted_problem(&s, &t);
        t.fail_at = t.requests + k;
        ck_assert_int_eq(tft_solve_robust(p, THRESHOLD, 0.99, 3),
                         TFT_ERR_NOMEM);
        t.fail_at = -1;
        ck_assert_int_eq(tft_solve_robust(p, THRESHOLD, 0.99, 3), TFT_OK);
        tft_problem_destroy(p);
        ck_assert_int_eq((long)t.live, 0);
        ck_assert_int_eq(t.bad_size, 0);
    }
    printf("robust: %ld allocation requests, each refused once\n", total);
    tfs_scene_free(&s);
}
END_TEST

Suite *robust_suite(void)
{
    Suite *s = suite_create("robust");
    TCase *tc = tcase_create("core");
    tcase_set_timeout(tc, TFT_TEST_TIMEOUT);
    tcase_add_test(tc, test_mixed_30);
    tcase_add_test(tc, test_mixed_50);
    tcase_add_test(tc, test_lines_only_30);
    tcase_add_test(tc, test_six_point_sampler);
    tcase_add_test(tc, test_auto_sampler);
    tcase_add_test(tc, test_deterministic);
    tcase_add_test(tc, test_bad_input);
    tcase_add_test(tc, test_all_degenerate);
    tcase_add_test(tc, test_alloc_failures);
    suite_add_tcase(s, tc);
    return s;
}
