/*
 * check_errors.c - every status code asserted exactly: bad handles and
 * pointers, non-finite and degenerate input (all-or-nothing), too few
 * correspondences, degenerate images, results before solving, options
 * out of range, status texts.
 */
#include <math.h>
#include <string.h>
#include "suites.h"
#include "api/handle.h"
#include "tscene.h"

#define EINV TFT_ERR_INVALID_ARGUMENT

static void assert_counts(const tft_problem *p, size_t n, size_t m)
{
    size_t a = 99, b = 99;
    ck_assert_int_eq(tft_point_count(p, &a), TFT_OK);
    ck_assert_int_eq(tft_line_count(p, &b), TFT_OK);
    ck_assert_uint_eq(a, n);
    ck_assert_uint_eq(b, m);
}

static void assert_failed_with(tft_problem *p, int got, int want)
{
    const char *msg = tft_errmsg(p);
    ck_assert_msg(got == want, "got %d (%s), want %d (%s)", got,
                  tft_strerror(got), want, tft_strerror(want));
    ck_assert_ptr_nonnull(msg);
    ck_assert_msg(msg[0] != '\0', "empty tft_errmsg after code %d", want);
}

/* Every result getter returns code on p. */
static void assert_getters(const tft_problem *p, int code)
{
    double b[64], c[64];
    unsigned char fin[8];
    ck_assert_int_eq(tft_get_tensor(p, b), code);
    ck_assert_int_eq(tft_get_tensor_linear(p, b), code);
    ck_assert_int_eq(tft_get_singular_values(p, b), code);
    ck_assert_int_eq(tft_get_cameras(p, b), code);
    ck_assert_int_eq(tft_get_epipoles(p, b, c), code);
    ck_assert_int_eq(tft_get_fundamental(p, b, c), code);
    ck_assert_int_eq(tft_get_points(p, b, fin), code);
    ck_assert_int_eq(tft_get_points_h(p, b), code);
    ck_assert_int_eq(tft_get_lines(p, b), code);
    ck_assert_int_eq(tft_get_lines_h(p, b), code);
    ck_assert_int_eq(tft_get_residuals(p, TFT_RESIDUALS_LINEAR, b, c), code);
    ck_assert_int_eq(tft_get_feature_residuals(p, b, c), code);
}

/* Input and option entries on p all return code. */
static void assert_inputs(tft_problem *p, int code)
{
    double xy[18] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12}, v;
    const size_t n[3] = {3, 3, 3};
    size_t k, line = 0;
    ck_assert_int_eq(tft_problem_clear(p), code);
    ck_assert_int_eq(tft_add_point(p, xy), code);
    ck_assert_int_eq(tft_add_points(p, xy, 2), code);
    ck_assert_int_eq(tft_add_line(p, xy), code);
    ck_assert_int_eq(tft_add_lines(p, xy, 1), code);
    ck_assert_int_eq(tft_add_line_points(p, xy, n), code);
    ck_assert_int_eq(tft_add_text(p, "p 1 2 3 4 5 6\n", 14, &line), code);
    ck_assert_int_eq(tft_point_count(p, &k), code);
    ck_assert_int_eq(tft_line_count(p, &k), code);
    ck_assert_int_eq(tft_set_option(p, TFT_OPT_CAMERA_METHOD, 1), code);
    ck_assert_int_eq(tft_get_option(p, TFT_OPT_CAMERA_METHOD, &v), code);
    ck_assert_int_eq(tft_solve(p), code);
}

START_TEST(test_null_handle)
{
    const char *m = tft_errmsg(NULL);
    ck_assert_int_eq(tft_problem_create(NULL), EINV);
    ck_assert_int_eq(tft_problem_create_with(NULL, NULL, NULL), EINV);
    tft_problem_destroy(NULL);
    assert_inputs(NULL, EINV);
    assert_getters(NULL, EINV);
    ck_assert_ptr_nonnull(m);
    ck_assert(m[0] != '\0');
}
END_TEST

/* A struct whose magic is not that of a live handle: TFT_ERR_MISUSE
 * (internal.h gives the layout; a really freed handle cannot be probed). */
START_TEST(test_misuse)
{
    struct tft_problem fake;
    const char *m;
    memset(&fake, 0, sizeof fake);
    fake.magic = _i ? TFTI_DEAD : 0u;
    assert_inputs(&fake, TFT_ERR_MISUSE);
    assert_getters(&fake, TFT_ERR_MISUSE);
    m = tft_errmsg(&fake);
    ck_assert_ptr_nonnull(m);
    ck_assert(m[0] != '\0');
}
END_TEST

START_TEST(test_null_arrays)
{
    double xy[18] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
    const size_t n[3] = {3, 3, 3}, one[3] = {3, 1, 3};
    size_t line;
    tft_problem *p;
    ck_assert_int_eq(tft_problem_create(&p), TFT_OK);
    ck_assert_int_eq(tft_add_point(p, NULL), EINV);
    ck_assert_int_eq(tft_add_points(p, NULL, 2), EINV);
    ck_assert_int_eq(tft_add_line(p, NULL), EINV);
    ck_assert_int_eq(tft_add_lines(p, NULL, 1), EINV);
    ck_assert_int_eq(tft_add_line_points(p, NULL, n), TS_LEFT_OUT(EINV));
    ck_assert_int_eq(tft_add_line_points(p, xy, NULL), TS_LEFT_OUT(EINV));
    ck_assert_int_eq(tft_add_line_points(p, xy, one), TS_LEFT_OUT(EINV));
    /* empty arrays add nothing and need no pointer */
    ck_assert_int_eq(tft_add_points(p, xy, 0), TFT_OK);
    ck_assert_int_eq(tft_add_points(p, NULL, 0), TFT_OK);
    ck_assert_int_eq(tft_add_lines(p, xy, 0), TFT_OK);
    ck_assert_int_eq(tft_add_lines(p, NULL, 0), TFT_OK);
    ck_assert_int_eq(tft_add_text(p, NULL, 4, &line), TS_LEFT_OUT(EINV));
    ck_assert_int_eq(tft_add_text(p, NULL, 0, &line), TS_LEFT_OUT(TFT_OK));
    ck_assert_int_eq(tft_get_inliers(p, NULL),
                     TS_LEFT_OUT(TFT_ERR_NOT_SOLVED));
    ck_assert_int_eq(tft_point_count(p, NULL), EINV);
    ck_assert_int_eq(tft_line_count(p, NULL), EINV);
    ck_assert_int_eq(tft_get_option(p, TFT_OPT_CAMERA_METHOD, NULL), EINV);
    assert_counts(p, 0, 0);
    tft_problem_destroy(p);
}
END_TEST

/* After a successful solve, NULL output arrays are still refused. */
START_TEST(test_null_outputs)
{
    tfs_scene s;
    tft_problem *p;
    double b[64];
    unsigned char fin[16];
    ts_scene(&s, 8, 0, 3);
    p = ts_problem(&s);
    ts_solve(p);
    ck_assert_int_eq(tft_get_tensor(p, NULL), EINV);
    ck_assert_int_eq(tft_get_tensor_linear(p, NULL), EINV);
    ck_assert_int_eq(tft_get_singular_values(p, NULL), EINV);
    ck_assert_int_eq(tft_get_cameras(p, NULL), EINV);
    ck_assert_int_eq(tft_get_epipoles(p, NULL, b), EINV);
    ck_assert_int_eq(tft_get_epipoles(p, b, NULL), EINV);
    ck_assert_int_eq(tft_get_fundamental(p, NULL, b), EINV);
    ck_assert_int_eq(tft_get_fundamental(p, b, NULL), EINV);
    ck_assert_int_eq(tft_get_points(p, NULL, fin), EINV);
    ck_assert_int_eq(tft_get_points_h(p, NULL), EINV);
    ck_assert_int_eq(tft_get_residuals(p, 77, b, b + 1), EINV);
    /* documented as optional */
    ck_assert_int_eq(tft_get_points(p, b, NULL), TFT_OK);
    ck_assert_int_eq(tft_get_feature_residuals(p, NULL, b), TFT_OK);
    ck_assert_int_eq(tft_get_feature_residuals(p, b, NULL), TFT_OK);
    tft_problem_destroy(p);
    tfs_scene_free(&s);
}
END_TEST

/* An output of zero length may be NULL: the lines' of a points-only
 * problem, the points' of a lines-only one (bindings pass empty arrays). */
START_TEST(test_null_empty_outputs)
{
    tfs_scene s;
    tft_problem *p;
    double b[256];
    ts_scene(&s, 8, 0, 3);
    p = ts_problem(&s);
    ts_solve(p);
    ck_assert_int_eq(tft_get_lines(p, NULL), TFT_OK);
    ck_assert_int_eq(tft_get_lines_h(p, NULL), TFT_OK);
    ck_assert_int_eq(tft_set_lines_h(p, NULL), TS_LEFT_OUT(TFT_OK));
    ck_assert_int_eq(tft_set_points_h(p, NULL), TS_LEFT_OUT(EINV));
    tft_problem_destroy(p);
    tfs_scene_free(&s);
    ts_scene(&s, 0, 14, 4);
    p = ts_problem(&s);
    ts_solve(p);
    ck_assert_int_eq(tft_get_points(p, NULL, NULL), TFT_OK);
    ck_assert_int_eq(tft_get_points_h(p, NULL), TFT_OK);
    ck_assert_int_eq(tft_set_points_h(p, NULL), TS_LEFT_OUT(TFT_OK));
    ck_assert_int_eq(tft_get_lines(p, NULL), EINV);
    ck_assert_int_eq(tft_get_lines_h(p, NULL), EINV);
    ck_assert_int_eq(tft_set_lines_h(p, NULL), TS_LEFT_OUT(EINV));
    ck_assert_int_eq(tft_get_lines(p, b), TFT_OK);
    tft_problem_destroy(p);
    tfs_scene_free(&s);
}
END_TEST

static double bad_value(int i)
{
    return i % 3 == 0 ? NAN : i % 3 == 1 ? INFINITY : -INFINITY;
}

/* Coordinate k poisoned (NaN / +Inf / -Inf in turn) in every input. */
static void check_nonfinite(int k)
{
    tfs_scene s;
    tft_problem *p;
    double pts[18], segs[36];
    size_t n[3] = {4, 4, 4};
    ts_scene(&s, 3, 3, 8);
    ck_assert_int_eq(tft_problem_create(&p), TFT_OK);
    memcpy(pts, s.pts, sizeof pts);
    memcpy(segs, s.segs, sizeof segs);
    pts[6 + k % 6] = bad_value(k);
    segs[12 + k % 12] = bad_value(k);
    assert_failed_with(p, tft_add_point(p, pts + 6), TFT_ERR_NONFINITE);
    assert_failed_with(p, tft_add_points(p, pts, 3), TFT_ERR_NONFINITE);
    assert_failed_with(p, tft_add_line(p, segs + 12), TFT_ERR_NONFINITE);
    assert_failed_with(p, tft_add_lines(p, segs, 3), TFT_ERR_NONFINITE);
    {
        double q[8] = {10, 10, 20, 30, 30, 50, 40, 70}, bad[8];
        const double *lq[3];
        lq[0] = lq[1] = lq[2] = q;
        memcpy(bad, q, sizeof q);
        bad[k % 8] = bad_value(k);
        lq[k % 3] = bad;
        assert_failed_with(p, ts_add_line_points(p, lq, n),
                           TS_LEFT_OUT(TFT_ERR_NONFINITE));
    }
    assert_counts(p, 0, 0);
    tft_problem_destroy(p);
    tfs_scene_free(&s);
}

/* Loop: four poisoned positions per iteration. */
START_TEST(test_nonfinite)
{
    int k;
    for (k = 4 * _i; k < 4 * _i + 4; k++)
        check_nonfinite(k);
}
END_TEST

/* Loop index: the view whose segment has coinciding endpoints. */
START_TEST(test_zero_length)
{
    tfs_scene s;
    tft_problem *p;
    double segs[36], q[8] = {5, 6, 5, 6, 5, 6, 5, 6};
    double ok[8] = {10, 10, 20, 30, 30, 50, 40, 70};
    const double *lq[3] = {ok, ok, ok};
    size_t n[3] = {4, 4, 4};
    int v = _i;
    ts_scene(&s, 0, 3, 9);
    ck_assert_int_eq(tft_problem_create(&p), TFT_OK);
    memcpy(segs, s.segs, sizeof segs);
    segs[12 + 4 * v + 2] = segs[12 + 4 * v];
    segs[12 + 4 * v + 3] = segs[12 + 4 * v + 1];
    assert_failed_with(p, tft_add_line(p, segs + 12), TFT_ERR_ZERO_LENGTH);
    assert_failed_with(p, tft_add_lines(p, segs, 3), TFT_ERR_ZERO_LENGTH);
    lq[v] = q;
    assert_failed_with(p, ts_add_line_points(p, lq, n),
                       TS_LEFT_OUT(TFT_ERR_ZERO_LENGTH));
    lq[v] = ok;
    n[v] = 1; /* a line needs two points per view */
    assert_failed_with(p, ts_add_line_points(p, lq, n), TS_LEFT_OUT(EINV));
    assert_counts(p, 0, 0);
    /* the valid ones still go in */
    ck_assert_int_eq(tft_add_line(p, segs), TFT_OK);
    n[v] = 4;
    ck_assert_int_eq(ts_add_line_points(p, lq, n), TS_LEFT_OUT(TFT_OK));
    assert_counts(p, 0, TS_FULL ? 2 : 1);
    tft_problem_destroy(p);
    tfs_scene_free(&s);
}
END_TEST

/* Loop: 2 lines + 4 points against 26. */
START_TEST(test_too_few)
{
    static const size_t cases[][3] = {
        /* points, lines, enough */
        {0, 0, 0}, {6, 0, 0}, {0, 12, 0}, {5, 2, 0}, {1, 10, 0},
        {7, 0, 1}, {0, 13, 1}, {6, 1, 1}, {5, 3, 1}};
    const size_t *c = cases[_i];
    tfs_scene s;
    tft_problem *p;
    int rc;
    ts_scene(&s, c[0], c[1], 20u + (unsigned long)_i);
    p = ts_problem(&s);
    rc = tft_solve(p);
    if (c[2]) {
        ck_assert_msg(rc == TFT_OK, "%zu points + %zu lines: %d (%s)", c[0],
                      c[1], rc, tft_errmsg(p));
    } else {
        assert_failed_with(p, rc, TFT_ERR_TOO_FEW);
        assert_getters(p, TFT_ERR_NOT_SOLVED);
    }
    assert_counts(p, c[0], c[1]);
    tft_problem_destroy(p);
    tfs_scene_free(&s);
}
END_TEST

/* Loop: view _i % 3 (or, for _i == 3, every view) has all points equal. */
START_TEST(test_coincident)
{
    tfs_scene s;
    tft_problem *p;
    size_t i;
    int v;
    ts_scene(&s, 9, 0, 31);
    for (i = 0; i < s.n_points; i++)
        for (v = 0; v < 3; v++)
            if (_i == 3 || v == _i) {
                s.pts[6 * i + 2 * v] = 123.0;
                s.pts[6 * i + 2 * v + 1] = 321.0;
            }
    p = ts_problem(&s);
    assert_failed_with(p, tft_solve(p), TFT_ERR_COINCIDENT);
    assert_getters(p, TFT_ERR_NOT_SOLVED);
    tft_problem_destroy(p);
    tfs_scene_free(&s);
}
END_TEST

/* Loop: view _i's points all on one image line. */
START_TEST(test_collinear)
{
    tfs_scene s;
    tft_problem *p;
    size_t i;
    ts_scene(&s, 9, 0, 32);
    for (i = 0; i < s.n_points; i++) {
        double t = 20.0 * (double)i;
        s.pts[6 * i + 2 * _i] = 100.0 + 3.0 * t;
        s.pts[6 * i + 2 * _i + 1] = 50.0 + 2.0 * t;
    }
    p = ts_problem(&s); /* the minimal core names no cause */
    assert_failed_with(p, tft_solve(p),
                       TS_FULL ? TFT_ERR_COLLINEAR : TFT_ERR_DEGENERATE);
    assert_getters(p, TFT_ERR_NOT_SOLVED);
    tft_problem_destroy(p);
    tfs_scene_free(&s);
}
END_TEST

/* Results exist only after a successful solve and vanish with new input
 * or a failed solve. */
START_TEST(test_not_solved)
{
    tfs_scene s;
    tft_problem *p;
    ts_scene(&s, 8, 2, 33);
    ck_assert_int_eq(tft_problem_create(&p), TFT_OK);
    assert_getters(p, TFT_ERR_NOT_SOLVED);
    ck_assert_int_eq(tft_add_points(p, s.pts, 7), TFT_OK);
    assert_getters(p, TFT_ERR_NOT_SOLVED);
    ts_solve(p);
    assert_getters(p, TFT_OK);
    ck_assert_int_eq(tft_add_point(p, s.pts + 42), TFT_OK);
    assert_getters(p, TFT_ERR_NOT_SOLVED);
    ts_solve(p);
    ck_assert_int_eq(tft_add_line(p, s.segs), TFT_OK);
    assert_getters(p, TFT_ERR_NOT_SOLVED);
    ts_solve(p);
    ck_assert_int_eq(tft_problem_clear(p), TFT_OK);
    assert_getters(p, TFT_ERR_NOT_SOLVED);
    ck_assert_int_eq(tft_add_points(p, s.pts, 6), TFT_OK);
    ck_assert_int_eq(tft_solve(p), TFT_ERR_TOO_FEW);
    assert_getters(p, TFT_ERR_NOT_SOLVED);
    tft_problem_destroy(p);
    tfs_scene_free(&s);
}
END_TEST

static double option(const tft_problem *p, int key)
{
    double v = -12345.0;
    ck_assert_int_eq(tft_get_option(p, key, &v), TFT_OK);
    return v;
}

/* Try value on key: code want, and the option keeps its old value when it
 * fails. */
static void try_option(tft_problem *p, int key, double value, int want)
{
    double before = option(p, key);
    ck_assert_msg(tft_set_option(p, key, value) == want,
                  "option %d = %g: want %d", key, value, want);
    if (want == TFT_OK)
        ck_assert(option(p, key) == value);
    else
        ck_assert(option(p, key) == before);
}

START_TEST(test_options)
{
    const int E = EINV, NF = TFT_ERR_NONFINITE;
    tft_problem *p;
    double v;
    ck_assert_int_eq(tft_problem_create(&p), TFT_OK);
    ck_assert(option(p, TFT_OPT_EQUATIONS_PER_POINT) == 4.0);
    ck_assert(option(p, TFT_OPT_CAMERA_METHOD) == TFT_CAMERAS_RECOMPUTE);
    ck_assert(option(p, TFT_OPT_LINE_REWEIGHT) == 0.0);
    ck_assert(option(p, TFT_OPT_EPIPOLES) == TFT_EPIPOLES_ALGEBRAIC);
    ck_assert(option(p, TFT_OPT_POINT_REWEIGHT) == 0.0);
    ck_assert(option(p, TFT_OPT_TRIANGULATION_ITERATIONS) == 20.0);
    try_option(p, TFT_OPT_EQUATIONS_PER_POINT, 4, TFT_OK);
    try_option(p, TFT_OPT_EQUATIONS_PER_POINT, 5, E);
    try_option(p, TFT_OPT_EQUATIONS_PER_POINT, 0, E);
    try_option(p, TFT_OPT_EQUATIONS_PER_POINT, 8.5, E);
    try_option(p, TFT_OPT_EQUATIONS_PER_POINT, NAN, NF);
    try_option(p, TFT_OPT_EQUATIONS_PER_POINT, 9, TFT_OK);
    try_option(p, TFT_OPT_CAMERA_METHOD, TFT_CAMERAS_DIRECT,
               TS_LEFT_OUT(TFT_OK));
    try_option(p, TFT_OPT_CAMERA_METHOD, 3, E);
    try_option(p, TFT_OPT_CAMERA_METHOD, -1, E);
    try_option(p, TFT_OPT_CAMERA_METHOD, 0.5, E);
    try_option(p, TFT_OPT_CAMERA_METHOD, INFINITY, NF);
    try_option(p, TFT_OPT_LINE_REWEIGHT, 5, TS_LEFT_OUT(TFT_OK));
    try_option(p, TFT_OPT_LINE_REWEIGHT, -1, E);
    try_option(p, TFT_OPT_LINE_REWEIGHT, 1.25, E);
    try_option(p, TFT_OPT_LINE_REWEIGHT, 1e12, E); /* no int holds it */
    try_option(p, TFT_OPT_LINE_REWEIGHT, -INFINITY, NF);
    try_option(p, TFT_OPT_TRIANGULATION_ITERATIONS, 0, TFT_OK);
    try_option(p, TFT_OPT_TRIANGULATION_ITERATIONS, -3, E);
    try_option(p, TFT_OPT_TRIANGULATION_ITERATIONS, 2.5, E);
    try_option(p, TFT_OPT_TRIANGULATION_ITERATIONS, NAN, NF);
    ck_assert_int_eq(tft_set_option(p, 0, 1), E);
    ck_assert_int_eq(tft_set_option(p, 99, 1), E);
    ck_assert_int_eq(tft_set_option(p, -1, 1), E);
    ck_assert_int_eq(tft_get_option(p, 0, &v), E);
    ck_assert_int_eq(tft_get_option(p, 99, &v), E);
    ck_assert(tft_errmsg(p)[0] != '\0');
    /* options survive tft_problem_clear */
    ck_assert_int_eq(tft_problem_clear(p), TFT_OK);
    ck_assert(option(p, TFT_OPT_CAMERA_METHOD) ==
              (TS_FULL ? TFT_CAMERAS_DIRECT : TFT_CAMERAS_RECOMPUTE));
    ck_assert(option(p, TFT_OPT_LINE_REWEIGHT) == (TS_FULL ? 5.0 : 0.0));
    tft_problem_destroy(p);
}
END_TEST

START_TEST(test_strerror)
{
    const int last = TFT_ERR_UNSUPPORTED;
    const int unknown[] = {-1, last + 1, 100, -1000};
    const char *t[TFT_ERR_UNSUPPORTED + 1];
    int i, j;
    for (i = 0; i <= last; i++) {
        t[i] = tft_strerror(i);
        ck_assert_ptr_nonnull(t[i]);
        ck_assert_msg(t[i][0] != '\0', "empty text for code %d", i);
        for (j = 0; j < i; j++)
            ck_assert_msg(strcmp(t[i], t[j]) != 0, "codes %d and %d: %s", j,
                          i, t[i]);
    }
    for (i = 0; i < 4; i++) {
        const char *u = tft_strerror(unknown[i]);
        ck_assert_ptr_nonnull(u);
        ck_assert(u[0] != '\0');
    }
}
END_TEST

START_TEST(test_version)
{
    ck_assert_str_eq(tft_version(), TFT_VERSION_STRING);
    ck_assert_int_eq(tft_version_number(), TFT_VERSION_NUMBER);
    ck_assert_int_eq(tft_abi_version(), TFT_ABI_VERSION);
    ck_assert_int_eq(TFT_VERSION_NUMBER, TFT_VERSION_MAJOR * 1000000 +
                                             TFT_VERSION_MINOR * 1000 +
                                             TFT_VERSION_PATCH);
}
END_TEST

Suite *errors_suite(void)
{
    Suite *s = suite_create("errors");
    TCase *tc = tcase_create("codes");
    tcase_set_timeout(tc, TFT_TEST_TIMEOUT);
    tcase_add_test(tc, test_null_handle);
    tcase_add_loop_test(tc, test_misuse, 0, 2);
    tcase_add_test(tc, test_null_arrays);
    tcase_add_test(tc, test_null_outputs);
    tcase_add_test(tc, test_null_empty_outputs);
    tcase_add_loop_test(tc, test_nonfinite, 0, 6);
    tcase_add_loop_test(tc, test_zero_length, 0, 3);
    tcase_add_loop_test(tc, test_too_few, 0, 9);
    tcase_add_loop_test(tc, test_coincident, 0, 4);
    tcase_add_loop_test(tc, test_collinear, 0, 3);
    tcase_add_test(tc, test_not_solved);
    tcase_add_test(tc, test_options);
    tcase_add_test(tc, test_strerror);
    tcase_add_test(tc, test_version);
    suite_add_tcase(s, tc);
    return s;
}
