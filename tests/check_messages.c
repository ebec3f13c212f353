/*
 * check_messages.c - errors that name the real cause: coordinates beyond
 * what the pipeline can take (not "coincident"), the collinear view named
 * once, a robust solve at a threshold no model can meet.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "suites.h"
#include "api/handle.h"
#include "tscene.h"

static void assert_msg(const tft_problem *p, const char *want)
{
    ck_assert_msg(strstr(tft_errmsg(p), want) != NULL, "'%s' lacks '%s'",
                  tft_errmsg(p), want);
}

static size_t occurrences(const char *s, const char *what)
{
    size_t k = 0;
    for (const char *at = strstr(s, what); at; at = strstr(at + 1, what))
        k++;
    return k;
}

/* 1e308 is a double, but squares and sums of such coordinates are not:
 * refused at input, by every input path, with the value and the item. */
START_TEST(test_coordinate_out_of_range)
{
    double xy[6] = {1, 2, 3, 4, 5, 6}, seg[12] = {0, 0, 1, 1, 0, 0,
                                                  1, 1, 0, 0, 1, 1};
    double lp[12] = {0, 0, 1, 1, 0, 0, 1e150, 1, 0, 0, 1, 1};
    const size_t n[3] = {2, 2, 2};
    tft_problem *p = NULL;
    size_t line = 0;
    ck_assert_int_eq(tft_problem_create(&p), TFT_OK);
    xy[3] = 1e308;
    ck_assert_int_eq(tft_add_point(p, xy), TFT_ERR_OUT_OF_RANGE);
    /* the minimal core's messages carry no numbers */
    assert_msg(p, TS_FULL ? "coordinate 1.00e+308 beyond +-1e100 px (point 0)"
                          : "coordinate beyond +-1e100 px (point 0)");
    xy[3] = -2e100;
    ck_assert_int_eq(tft_add_points(p, xy, 1), TFT_ERR_OUT_OF_RANGE);
    assert_msg(p, TS_FULL ? "-2.00e+100" : "(point 0)");
    seg[7] = 1e101;
    ck_assert_int_eq(tft_add_lines(p, seg, 1), TFT_ERR_OUT_OF_RANGE);
    assert_msg(p, "(line 0)");
    if (TS_FULL) { /* input paths the minimal core leaves out */
        ck_assert_int_eq(tft_add_line_points(p, lp, n),
                         TFT_ERR_OUT_OF_RANGE);
        assert_msg(p, "(view 2)");
        ck_assert_int_eq(tft_add_text(p, "p 1 2 3 4 5 1e300\n", 18, &line),
                         TFT_ERR_OUT_OF_RANGE);
        ck_assert_uint_eq(line, 1);
    }
    ck_assert_int_eq(tft_status_base(TFT_ERR_OUT_OF_RANGE),
                     TFT_ERR_INVALID_ARGUMENT);
    size_t np = 9, nl = 9;
    ck_assert_int_eq(tft_point_count(p, &np), TFT_OK);
    ck_assert_int_eq(tft_line_count(p, &nl), TFT_OK);
    ck_assert_uint_eq(np + nl, 0); /* nothing was added */
    xy[3] = 1e100; /* the bound itself is fine */
    ck_assert_int_eq(tft_add_point(p, xy), TFT_OK);
    tft_problem_destroy(p);
}
END_TEST

/* Loop: view _i's points on one line: the message names that view, and
 * says "one line" once. */
START_TEST(test_collinear_names_view)
{
    tfs_scene s;
    tft_problem *p;
    char want[32];
    ts_scene(&s, 9, 0, 32);
    for (size_t i = 0; i < s.n_points; i++) {
        double t = 20.0 * (double)i;
        s.pts[6 * i + 2 * _i] = 100.0 + 3.0 * t;
        s.pts[6 * i + 2 * _i + 1] = 50.0 + 2.0 * t;
    }
    p = ts_problem(&s);
    ck_assert_int_eq(tft_solve(p), TFT_ERR_COLLINEAR);
    snprintf(want, sizeof want, ": view %d (RMS", _i + 1);
    assert_msg(p, want);
    ck_assert_uint_eq(occurrences(tft_errmsg(p), "one line"), 1);
    ck_assert_uint_eq(occurrences(tft_errmsg(p), "view"), 1);
    tft_problem_destroy(p);
    tfs_scene_free(&s);
}
END_TEST

/* A threshold far below the noise: no model fits even its own sample, so
 * the solve ends with its own message after thousands of samples, not
 * after the 100000 of the cap. */
START_TEST(test_robust_no_model)
{
    tfs_scene s;
    tft_problem *p;
    const char *at;
    ts_scene(&s, 300, 0, 61);
    tfs_scene_add_noise(&s, 1.0, 62);
    p = ts_problem(&s);
    ck_assert_int_eq(tft_solve_robust(p, 0.01, 0.999, 1),
                     TFT_ERR_NO_GOOD_SAMPLE);
    assert_msg(p, "no model reaches 7 inliers");
    assert_msg(p, "at threshold 0.01 px");
    ck_assert_ptr_nonnull(at = strstr(tft_errmsg(p), " after "));
    ck_assert_int_le(atol(at + 7), 20000);
    ck_assert_int_eq(tft_status_base(TFT_ERR_NO_GOOD_SAMPLE),
                     TFT_ERR_DEGENERATE);
    tft_problem_destroy(p);
    tfs_scene_free(&s);
}
END_TEST

Suite *messages_suite(void)
{
    Suite *s = suite_create("messages");
    TCase *tc = tcase_create("causes");
    tcase_set_timeout(tc, TFT_TEST_TIMEOUT);
    tcase_add_test(tc, test_coordinate_out_of_range);
    if (TS_FULL) { /* the degeneracy text and robust estimation */
        tcase_add_loop_test(tc, test_collinear_names_view, 0, 3);
        tcase_add_test(tc, test_robust_no_model);
    }
    suite_add_tcase(s, tc);
    return s;
}
