/*
 * check_minimal.c - what the build has. The minimal core (TFT_MINIMAL,
 * src/minimal.txt) returns TFT_ERR_UNSUPPORTED from every entry point of a
 * feature it leaves out (after the handle check), carries no option help
 * texts (check_options.c), flags the options of
 * those features TFT_OPTION_DEFAULT_ONLY and takes their default only,
 * measures the singular values' indicators alone, and refuses an
 * undetermined tensor with TFT_ERR_DEGENERATE; the full library has all
 * of it and flags no option.
 */
#include <math.h>
#include <string.h>
#include "suites.h"
#include "api/handle.h"
#include "tscene.h"

#define UNSUP TFT_ERR_UNSUPPORTED

/* The options whose feature the minimal core leaves out. */
static int left_out_option(int key)
{
    return key == TFT_OPT_CAMERA_METHOD || key == TFT_OPT_POINT_REWEIGHT ||
           key == TFT_OPT_LINE_REWEIGHT ||
           key == TFT_OPT_RANSAC_MAX_SAMPLES ||
           key == TFT_OPT_RANSAC_SAMPLER || key == TFT_OPT_RANSAC_LOCAL_ROUNDS;
}

/* Flags, and in the minimal core: the default is taken, another valid
 * value is refused with UNSUPPORTED and leaves the option as it was. */
START_TEST(test_option_flags)
{
    tft_problem *p = NULL;
    ck_assert_int_eq(tft_problem_create(&p), TFT_OK);
    for (int key = 1; key <= tft_option_count(); key++) {
        int flags = -1;
        double lo, hi, def, v = -1.0;
        ck_assert_int_eq(tft_option_info(key, NULL, NULL, &flags, &lo, &hi,
                                         &def), TFT_OK);
        int only = (flags & TFT_OPTION_DEFAULT_ONLY) != 0;
        ck_assert_int_eq(only, !TS_FULL && left_out_option(key));
        ck_assert_int_eq(tft_set_option(p, key, def), TFT_OK);
        double other = def == hi ? lo : hi; /* valid, not the default */
        if (isinf(other))
            other = def + 1.0;
        ck_assert_int_eq(tft_set_option(p, key, other),
                         only ? UNSUP : TFT_OK);
        ck_assert_int_eq(tft_get_option(p, key, &v), TFT_OK);
        ck_assert(v == (only ? def : other));
        if (only)
            ck_assert_str_ne(tft_errmsg(p), "");
    }
    tft_problem_destroy(p);
}
END_TEST

/* The left-out entry points on a solved handle: UNSUPPORTED with a
 * message where there is a handle to hold one; a dead handle is still
 * MISUSE. In the full library they work. */
START_TEST(test_left_out_entries)
{
    tfs_scene s;
    double T[27], P[36], x[3], F[9], H[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    const double l2[3] = {0.3, -0.7, 100.0}, l3[3] = {0.5, 0.2, -80.0};
    double xy[12], Xh[41 * 4], Lh[3 * 8];
    const size_t n[3] = {2, 2, 2};
    unsigned char mask[42]; /* 40 points, 2 lines */
    size_t line = 0, k = 0, bytes = 1;
    struct tft_problem dead;
    ts_scene(&s, 40, 2, 71);
    tft_problem *p = ts_problem(&s);
    ts_solve(p);
    ck_assert_int_eq(tft_solve_robust(p, 1.0, 0.99, 1), TS_LEFT_OUT(TFT_OK));
    if (!TS_FULL)
        ck_assert_str_ne(tft_errmsg(p), "");
    ck_assert_int_eq(tft_get_inliers(p, mask), TS_LEFT_OUT(TFT_OK));
    ck_assert_int_eq(tft_get_robust_info(p, TFT_RINFO_SCORE, x),
                     TS_LEFT_OUT(TFT_OK));
    ck_assert_int_eq(tft_get_robust_count(p, TFT_RINFO_SAMPLES, &k),
                     TS_LEFT_OUT(TFT_OK));
    ck_assert_int_eq(tft_add_text(p, "p 1 2 3 4 5 6\n", 14, &line),
                     TS_LEFT_OUT(TFT_OK));
    memcpy(xy, s.segs, sizeof xy); /* a segment's endpoints in each view */
    ck_assert_int_eq(tft_add_line_points(p, xy, n), TS_LEFT_OUT(TFT_OK));
    ck_assert_int_eq(tft_get_tensor(p, T), TS_FULL ? TFT_ERR_NOT_SOLVED
                                                   : TFT_OK);
    ck_assert_int_eq(tft_workspace_size(7, 0, TFT_WORK_ROBUST, &bytes),
                     TS_LEFT_OUT(TFT_OK));
    ck_assert_uint_eq(bytes > 0, TS_FULL);
    ck_assert_int_eq(tft_covariance_size(TFT_COV_TENSOR, &k),
                     TS_LEFT_OUT(TFT_OK));
    ck_assert_uint_eq(k, TS_FULL ? 27 * 27 : 0);
    if (TS_FULL) /* a covariance needs a refinement */
        ck_assert_int_ne(tft_get_covariance(p, TFT_COV_TENSOR, 0, T), UNSUP);
    else
        ck_assert_int_eq(tft_get_covariance(p, TFT_COV_TENSOR, 0, T), UNSUP);
    ck_assert_int_eq(tft_transfer_point_cov(p, s.pts, s.pts + 2, NULL, x, F),
                     TS_FULL ? TFT_ERR_NOT_SOLVED : UNSUP);
    ts_true_tensor(&s, T);
    memcpy(P, s.P, sizeof P);
    ck_assert_int_eq(tft_tensor_from_cameras(P, P + 12, P + 24, T),
                     TS_LEFT_OUT(TFT_OK));
    ck_assert_int_eq(tft_transfer_point(T, s.pts, s.pts + 2, x),
                     TS_LEFT_OUT(TFT_OK));
    ck_assert_int_eq(tft_transfer_line(T, l2, l3, x), TS_LEFT_OUT(TFT_OK));
    ck_assert_int_eq(tft_tensor_transform(T, H, H, H, P), TS_LEFT_OUT(TFT_OK));
    ck_assert_int_eq(tft_epipoles_from_tensor(T, x, P), TS_LEFT_OUT(TFT_OK));
    ck_assert_int_eq(tft_fundamental_from_tensor(T, F, P),
                     TS_LEFT_OUT(TFT_OK));
    ck_assert_int_eq(tft_set_cameras(p, s.P), TS_LEFT_OUT(TFT_OK));
    /* the full build added a point (the text) and a line (its points) */
    memcpy(Xh, s.X, 40 * 4 * sizeof(double));
    memcpy(Xh + 40 * 4, s.X, 4 * sizeof(double));
    memcpy(Lh, s.L, 2 * 8 * sizeof(double));
    memcpy(Lh + 2 * 8, s.L, 8 * sizeof(double));
    ck_assert_int_eq(tft_set_points_h(p, Xh), TS_LEFT_OUT(TFT_OK));
    ck_assert_int_eq(tft_set_lines_h(p, Lh), TS_LEFT_OUT(TFT_OK));
    if (!TS_FULL)
        ck_assert_str_ne(tft_errmsg(p), "");
    memset(&dead, 0, sizeof dead);
    dead.magic = TFTI_DEAD;
    ck_assert_int_eq(tft_set_cameras(&dead, s.P), TFT_ERR_MISUSE);
    ck_assert_int_eq(tft_set_points_h(&dead, s.X), TFT_ERR_MISUSE);
    ck_assert_int_eq(tft_solve_robust(&dead, 1.0, 0.99, 1), TFT_ERR_MISUSE);
    ck_assert_int_eq(tft_get_inliers(&dead, mask), TFT_ERR_MISUSE);
    ck_assert_int_eq(tft_add_text(&dead, "", 0, &line), TFT_ERR_MISUSE);
    ck_assert_int_eq(tft_add_line_points(&dead, xy, n), TFT_ERR_MISUSE);
    ck_assert_int_eq(tft_get_covariance(&dead, TFT_COV_TENSOR, 0, T),
                     TFT_ERR_MISUSE);
    tft_problem_destroy(p);
    tfs_scene_free(&s);
}
END_TEST

/* Diagnostics: the singular values' two everywhere; the cause
 * indicators are UNSUPPORTED in the minimal core (NOT_SOLVED before a
 * solve, as for the others). */
START_TEST(test_diagnostics)
{
    tfs_scene s;
    double v = -1.0, sv[27];
    ts_scene(&s, 9, 3, 72);
    tft_problem *p = ts_problem(&s);
    ck_assert_int_eq(tft_get_diagnostic(p, TFT_DIAG_HOMOGRAPHY_12, &v),
                     TFT_ERR_NOT_SOLVED);
    ts_solve(p);
    ck_assert_int_eq(tft_get_singular_values(p, sv), TFT_OK);
    ck_assert_int_eq(tft_get_diagnostic(p, TFT_DIAG_NULL_GAP, &v), TFT_OK);
    ck_assert_double_eq_tol(v, sv[25] / sv[0], 1e-15 * v);
    ck_assert_int_eq(tft_get_diagnostic(p, TFT_DIAG_SV_RATIO, &v), TFT_OK);
    ck_assert_double_eq_tol(v, sv[26] / sv[25], 1e-15 + 1e-12 * v);
    for (int k = TFT_DIAG_HOMOGRAPHY_12; k <= TFT_DIAG_IMAGE_COLLINEARITY;
         k++)
        ck_assert_int_eq(tft_get_diagnostic(p, k, &v), TS_LEFT_OUT(TFT_OK));
    tft_problem_destroy(p);
    tfs_scene_free(&s);
}
END_TEST

/* Exact data, nine points of which six differ (the last three repeat the
 * sixth): 24 independent equations leave the tensor undetermined (s26 =
 * 0): DEGENERATE in both builds (the full library names no configuration
 * either). */
START_TEST(test_exact_degenerate)
{
    tfs_scene s;
    ts_scene(&s, 9, 0, 73);
    for (size_t i = 6; i < 9; i++)
        memcpy(s.pts + 6 * i, s.pts + 6 * 5, 6 * sizeof *s.pts);
    tft_problem *p = ts_problem(&s);
    ck_assert_int_eq(tft_solve(p), TFT_ERR_DEGENERATE);
    ck_assert_str_ne(tft_errmsg(p), "");
    tft_problem_destroy(p);
    tfs_scene_free(&s);
}
END_TEST

Suite *minimal_suite(void)
{
    Suite *s = suite_create("minimal");
    TCase *tc = tcase_create("build");
    tcase_set_timeout(tc, TFT_TEST_TIMEOUT);
    tcase_add_test(tc, test_option_flags);
    tcase_add_test(tc, test_left_out_entries);
    tcase_add_test(tc, test_diagnostics);
    tcase_add_test(tc, test_exact_degenerate);
    suite_add_tcase(s, tc);
    return s;
}
